"""Planner constants as named presets (docs/planner.md, "Constants"), every one overridable.

``default`` is the paper's planner with braking constants that can stop (an ego at 14 m/s stops
for a standing queue 60 m ahead); ``paper-literal`` reads the paper's text as SI units (its
1.5 m/s^2 emergency braking cannot stop such an ego); ``intersim`` is what the released InterSim
code effectively does (its constants are per frame). Override any field with
``PlannerConfig.from_preset("default", decel_mps2=1.0)`` or ``--planner-set decel_mps2=1.0``; every
value is checked (``validate``: type, finite, sign, range) with the field named.
"""

from __future__ import annotations

import dataclasses
import json
import math
from dataclasses import dataclass
from functools import cached_property
from pathlib import Path

from p4p_sumo.errors import InputError
from p4p_sumo.kinematics import AccelerationLimits


@dataclass(frozen=True)
class PlannerConfig:
    accel_mps2: float  # a_acc: towards the lane speed limit
    decel_mps2: float  # a_dec: towards a lower limit, and for ordinary stops
    emergency_decel_mps2: float  # a_emg
    emergency_distance_m: float  # d_emg: a stop point closer than this is an emergency stop
    stop_margin_m: float  # fixed margin before the cross point (paper: 2 m)
    # InterSim's margin is 1.5 x half the other agent's length; when set, it replaces stop_margin_m.
    stop_margin_half_length_factor: float | None = None
    lookahead_s: float = 1.0  # Bezier join target: a lane point about 1 s ahead ...
    min_lookahead_m: float = 10.0  # ... at least this far
    route_search_m: float = 300.0  # how far the route search looks for the goal
    goal_tolerance_m: float = 4.0  # a route "passes the goal" within this distance
    # Choices the paper's text leaves open (docs/planner.md):
    respect_signals: bool = True  # stop before a red link (or a yellow one it can stop for)
    respect_stop_signs: bool = True  # come to a stop before a stop-sign link once, then go
    stop_line_gap_m: float = 1.0  # the ego's front stops this far before a red link
    ignore_from_behind: bool = True  # a predicted hit from behind (a follower) is not braked for

    def validate(self, source: str = "planner option") -> None:
        """Raise ``InputError`` naming the first bad field: numbers must be real, finite numbers
        (not bools, strings or null) and the accelerations, distances and lookaheads positive
        (margins and d_emg may be 0); switches must be true/false."""
        positive = {"accel_mps2", "decel_mps2", "emergency_decel_mps2", "lookahead_s", "min_lookahead_m",
                    "route_search_m", "stop_margin_half_length_factor"}
        for f in dataclasses.fields(self):
            value = getattr(self, f.name)
            if f.name in _SWITCHES:
                if not isinstance(value, bool):
                    raise InputError(f"{source} {f.name}={value!r}: must be true or false")
                continue
            if value is None and f.name == "stop_margin_half_length_factor":
                continue
            if isinstance(value, bool) or not isinstance(value, (int, float)):
                raise InputError(f"{source} {f.name}={value!r}: must be a number")
            if not math.isfinite(value):
                raise InputError(f"{source} {f.name}={value!r}: must be finite")
            if f.name in positive and value <= 0:
                raise InputError(f"{source} {f.name}={value!r}: must be > 0")
            if value < 0:
                raise InputError(f"{source} {f.name}={value!r}: must be >= 0")
        if self.emergency_decel_mps2 < self.decel_mps2:
            raise InputError(f"{source} emergency_decel_mps2={self.emergency_decel_mps2!r}: must be >= "
                             f"decel_mps2 ({self.decel_mps2!r})")

    def to_json(self) -> dict:
        """The resolved constants, as every result records them."""
        return dataclasses.asdict(self)

    @cached_property
    def acceleration_limits(self) -> AccelerationLimits:
        """a_acc, a_dec, a_emg and d_emg, as the speed profiles (``p4p_sumo.kinematics``) take them
        (made once per config: every nominal plan asks for them)."""
        return AccelerationLimits(self.accel_mps2, self.decel_mps2, self.emergency_decel_mps2, self.emergency_distance_m)

    def stop_margin_for(self, other_length_m: float) -> float:
        if self.stop_margin_half_length_factor is not None:
            return self.stop_margin_half_length_factor * 0.5 * other_length_m
        return self.stop_margin_m

    @classmethod
    def from_preset(cls, name: str, **overrides) -> "PlannerConfig":
        if name not in PRESETS:
            raise InputError(f"--planner-preset {name}: unknown preset (known: {', '.join(PRESETS)})")
        fields = {f.name for f in dataclasses.fields(cls)}
        bad = sorted(set(overrides) - fields)
        if bad:
            raise InputError(f"planner option {bad[0]}: unknown (known: {', '.join(sorted(fields))})")
        config = dataclasses.replace(PRESETS[name], **overrides)
        config.validate()
        return config

    @classmethod
    def from_file(cls, path: str | Path, preset: str = "default") -> "PlannerConfig":
        """A JSON object of overrides on top of ``preset``."""
        try:
            overrides = json.loads(Path(path).read_text())
        except (OSError, json.JSONDecodeError) as exc:
            raise InputError(f"planner config {path}: {exc}") from None
        if not isinstance(overrides, dict):
            raise InputError(f"planner config {path}: must hold a JSON object")
        try:
            config = cls.from_preset(preset, **overrides)
        except InputError as exc:
            raise InputError(f"planner config {path}: {exc}") from None
        return config


#: The true/false fields.
_SWITCHES = frozenset({"respect_signals", "respect_stop_signs", "ignore_from_behind"})

PRESETS: dict[str, PlannerConfig] = {
    # The paper's planner with braking that can stop: a_dec 3 m/s^2 stops from 14 m/s in 33 m,
    # a_emg 6 m/s^2 when the cross point is under d_emg = 4 m.
    "default": PlannerConfig(
        accel_mps2=0.3, decel_mps2=3.0, emergency_decel_mps2=6.0, emergency_distance_m=4.0,
        stop_margin_m=2.0,
    ),
    # The paper's constants read literally as SI units: its emergency braking cannot stop an ego
    # at 14 m/s before a standing queue 60 m ahead (docs/planner.md, "Constants").
    "paper-literal": PlannerConfig(
        accel_mps2=0.3, decel_mps2=0.75, emergency_decel_mps2=1.5, emergency_distance_m=2.0,
        stop_margin_m=2.0,
    ),
    "intersim": PlannerConfig(
        accel_mps2=2.7, decel_mps2=7.5, emergency_decel_mps2=15.0, emergency_distance_m=4.0,
        stop_margin_m=2.0, stop_margin_half_length_factor=1.5,
    ),
}
