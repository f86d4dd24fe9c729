"""Traffic profiles: how much traffic a generated scenario carries, and of what kind.

Why: real WOMD scenes are busier and messier than the generator's default. The busiest hold
150-250 tracks (50-100 valid at a step), pedestrians walk in groups, parked cars stand in rows
off the lane graph (lots and bays along the street; 11 of the shared sample's 45 vehicles that
could be an ego stand more than 4 m from any lane), and a track may end and the same car come
back under a new id (WOMD's track fragmentation). ``normal`` is the generator's original traffic
(its scenarios are byte-identical to those made before profiles existed); ``busy`` adds the
rest. Every choice is drawn from the scenario's own random streams, so a profile stays
deterministic per seed.
"""

from __future__ import annotations

from dataclasses import dataclass

from p4p_sumo.synth.pedestrians import MAX_PEDESTRIANS


@dataclass(frozen=True)
class TrafficProfile:
    name: str
    #: Arrival rates of every incoming lane times this (SUMO queues what the roads cannot take).
    flow_scale: float = 1.0
    #: Walkers (or groups) placed at most; each walker brings ``group_size`` - 1 companions.
    max_pedestrians: int = MAX_PEDESTRIANS
    group_size: tuple[int, int] = (1, 1)  # inclusive range
    #: Share of road sides (an arm's incoming or outgoing side) with a row of parked cars.
    parking_side_share: float = 0.0
    #: Share of moving vehicle tracks split into two ids (not the recording car or the pair).
    fragmented_share: float = 0.0

    def validate(self) -> None:
        if not self.flow_scale > 0:
            raise ValueError(f"traffic profile {self.name}: flow_scale must be positive")
        lo, hi = self.group_size
        if not 1 <= lo <= hi:
            raise ValueError(f"traffic profile {self.name}: group_size must be 1 <= low <= high")
        for name in ("parking_side_share", "fragmented_share"):
            if not 0.0 <= getattr(self, name) <= 1.0:
                raise ValueError(f"traffic profile {self.name}: {name} must lie in [0, 1]")


TRAFFIC_PROFILES: dict[str, TrafficProfile] = {
    "normal": TrafficProfile("normal"),
    "busy": TrafficProfile("busy", flow_scale=2.5, max_pedestrians=20, group_size=(1, 4),
                           parking_side_share=0.85, fragmented_share=0.1),
}
DEFAULT_TRAFFIC = "normal"
