"""Networks on VectorNet-encoded scenes (the relation predictor, TNT, DenseTNT): what their
configs share, and the one way a net is built from a config stored in a weights file.

Every such config is a frozen dataclass holding the scene ``features`` it was trained with and
the encoder sizes (``hidden_size``, ``subgraph_layers``, ``attention_heads``,
``global_layers``), plus fields of its own; it round-trips through the plain dict a weights file
or a checkpoint stores (``to_dict`` / ``from_dict``). Every such net validates its config and
builds its encoder first, then its own heads: the encoder's parameters come first in the state
dict and take the first draws of the seeded initialisation, in every model alike.
"""

from __future__ import annotations

import dataclasses
from typing import ClassVar

from torch import nn

from p4p_sumo.models.scene_features import VECTOR_DIM
from p4p_sumo.models.vectornet import VectorNetConfig, VectorNetEncoder


class SceneNetConfig:
    """Base of the model config dataclasses. A subclass declares the fields ``features``,
    ``hidden_size``, ``subgraph_layers``, ``attention_heads`` and ``global_layers``, and sets
    ``features_type`` (the class of ``features``, rebuilt by ``from_dict``)."""

    features_type: ClassVar[type]

    def encoder_config(self) -> VectorNetConfig:
        return VectorNetConfig(VECTOR_DIM, self.hidden_size, self.subgraph_layers, self.attention_heads, self.global_layers)

    def validate(self) -> None:
        """Raises ValueError; a subclass checks its own fields after ``super().validate()``."""
        self.features.validate()
        self.encoder_config().validate()

    def to_dict(self) -> dict:
        d = dataclasses.asdict(self)
        d["features"] = self.features.to_dict()
        return d

    @classmethod
    def from_dict(cls, d: dict):
        d = dict(d)
        return cls(features=cls.features_type(**d.pop("features", {})), **d)


class SceneNet(nn.Module):
    """Base of the model networks: ``config`` and ``encoder`` (``VectorNetEncoder``); the
    subclass sets ``config_type`` and adds its heads after ``super().__init__(config)``."""

    config_type: ClassVar[type[SceneNetConfig]]

    def __init__(self, config: SceneNetConfig):
        super().__init__()
        config.validate()
        self.config = config
        self.encoder = VectorNetEncoder(config.encoder_config())

    @classmethod
    def from_config_dict(cls, config: dict) -> SceneNet:
        """The net (freshly initialised) of a config stored by ``config.to_dict()``."""
        return cls(cls.config_type.from_dict(config))
