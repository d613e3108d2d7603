"""Background actors brake for the ego when it stands in their way.

SUMO's drivers see the ego only through the lane it is mapped to: a vehicle follows it
when both are on one lane, but the ego is placed freely (``moveToXY``), so when it stands
inside a junction, across a lane boundary or at an angle, SUMO's right-of-way and
car-following models miss it and cars, motorcycles, cyclists and pedestrians drive into a
stopped ego (measured: 7 of 9 collisions of a trained policy in training-like driving
were actors running into an ego at 0 km/h). CARLA's traffic manager has the same stage
for its vehicles, a geometric check of each vehicle's path against every actor, the hero
included; this is that check for SUMO.

Each step, for every actor of the snapshot that moves towards the ego: its path ahead is a
corridor as wide as the actor plus ``yield_margin_m`` each side, as long as its stopping
distance (``yield_headway_s`` of travel plus v^2 / 2b, b its vType's deceleration) plus
``yield_gap_m``. When the ego's footprint lies in the corridor, the actor's speed is capped
at the speed from which it can still stop ``yield_gap_m`` short of the ego,
sqrt(2 b (d - gap)), with d the distance from its front to the ego's nearest corner;
SUMO's own safe-speed rules still apply beneath the cap. The cap is lifted as soon as
the ego is out of the corridor (``SimConfig.yield_to_ego=False`` turns all this off). The
ego can still drive into anyone; only actors running into the ego are stopped, as real
road users do.
"""

from __future__ import annotations

import math

import libsumo

from drivevlm_sumo.config import SimConfig
from drivevlm_sumo.sim.geometry2d import overlapping
from drivevlm_sumo.sim.snapshot import CLASS_SIZE, Snapshot

# braking per class: the decel of vtypes.add.xml's car, motorcycle and bicycle (read once
# here rather than from SUMO each step); pedestrians simply stop
DECEL_MPS2 = (4.5, 6.0, 3.0, 2.0)
CLASS_LENGTH = [float(v) for v in CLASS_SIZE[:, 0]]
CLASS_WIDTH = [float(v) for v in CLASS_SIZE[:, 1]]


def _stopping_reach(speed: float, cls: int, cfg: SimConfig) -> float:
    return speed * cfg.yield_headway_s + speed * speed / (2.0 * DECEL_MPS2[cls]) + cfg.yield_gap_m


def blocked_actors(
    snap: Snapshot, ego_corners: list[tuple], ego_xy: tuple[float, float], cfg: SimConfig
) -> dict[str, float]:
    """The actors whose path the ego blocks, each with its speed cap in m/s (module
    docstring). Plain Python over the few dozen actors of the snapshot."""
    ex, ey = ego_xy
    ego_reach = max(math.hypot(px - ex, py - ey) for px, py in ego_corners)
    blocked: dict[str, float] = {}
    for aid, (x, y, _z, yaw, speed, cls) in zip(snap.ids, snap.rows, strict=True):
        reach = _stopping_reach(speed, cls, cfg)
        half = 0.5 * CLASS_LENGTH[cls]
        if math.hypot(x - ex, y - ey) > half + reach + ego_reach:
            continue
        c, s = math.cos(yaw), math.sin(yaw)
        # the ego's corners in the actor's frame (x along its heading, from its centre)
        local = [
            (c * (px - x) + s * (py - y), -s * (px - x) + c * (py - y)) for px, py in ego_corners
        ]
        w = 0.5 * CLASS_WIDTH[cls] + cfg.yield_margin_m
        corridor = [(half + reach, w), (half + reach, -w), (half, -w), (half, w)]
        if overlapping(corridor, local):
            d = max(0.0, min(px for px, _ in local) - half)
            blocked[aid] = math.sqrt(max(0.0, 2.0 * DECEL_MPS2[cls] * (d - cfg.yield_gap_m)))
    return blocked


class EgoYielding:
    """Caps the speed of actors whose path the ego blocks (module docstring); one per
    simulation."""

    def __init__(self, cfg: SimConfig):
        self.cfg = cfg
        self.capped: dict[str, float] = {}  # actor -> speed to restore (pedestrians) or -1
        self.events = 0  # actors newly capped this episode

    def reset(self) -> None:
        self.capped.clear()
        self.events = 0

    def update(self, snap: Snapshot, ego_corners: list[tuple], ego_xy: tuple[float, float]):
        """Cap or release every actor of ``snap`` for the coming SUMO step."""
        if not self.cfg.yield_to_ego:
            return
        blocked = blocked_actors(snap, ego_corners, ego_xy, self.cfg)
        for aid in [a for a in self.capped if a not in blocked]:
            self._release(aid)
        for aid, v_cap in blocked.items():
            self._cap(aid, v_cap)

    def _cap(self, aid: str, v_cap: float) -> None:
        pedestrian = aid[0] == "p"
        try:
            if aid not in self.capped:
                self.events += 1
                if pedestrian:
                    walk = libsumo.person.getSpeed(aid)
                    self.capped[aid] = walk if walk > 0.3 else libsumo.person.getMaxSpeed(aid)
                else:
                    self.capped[aid] = -1.0
            if pedestrian:
                # a walker either keeps walking or waits: SUMO persons have no braking
                libsumo.person.setSpeed(aid, 0.0 if v_cap < self.capped[aid] else self.capped[aid])
            else:
                libsumo.vehicle.setSpeed(aid, v_cap)
        except libsumo.TraCIException:
            self.capped.pop(aid, None)  # it left the simulation

    def _release(self, aid: str) -> None:
        restore = self.capped.pop(aid)
        try:
            if aid[0] == "p":
                libsumo.person.setSpeed(aid, restore)
            else:
                libsumo.vehicle.setSpeed(aid, -1.0)
        except libsumo.TraCIException:
            pass  # it left the simulation
