"""One read of SUMO per step into numpy arrays; everything downstream reads this snapshot."""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import libsumo
import numpy as np
from libsumo import constants as tc

from drivevlm_sumo.actors import (  # noqa: F401  (re-exported)
    ANIMAL,
    BICYCLE,
    BY_PREFIX,
    CLASSES,
    MOTORCYCLE,
    NAMES,
    PEDESTRIAN,
    VEHICLE,
)

EGO_ID = "ego"
# actor ids start with their class's letter (actors.py)
PREFIX_CLASS = BY_PREFIX
# footprint (length, width) per class, as in vtypes.add.xml
CLASS_SIZE = np.array([[c.length_m, c.width_m] for c in CLASSES])
# front bumper to centre: SUMO reports a vehicle's front bumper, a person's centre
HALF_OFFSET = tuple(0.0 if c.person else 0.5 * c.length_m for c in CLASSES)
IS_PERSON = tuple(c.person for c in CLASSES)
__all__ = ["ANIMAL", "BICYCLE", "MOTORCYCLE", "PEDESTRIAN", "VEHICLE"]


@dataclass
class Snapshot:
    """Actors other than the ego within the snapshot radius at one step.

    Positions are footprint centres. ``rows`` holds the same data as plain tuples
    (x, y, z, yaw, speed, class) for the per-actor Python loops of the hot path.
    """

    time_s: float
    ids: list[str]
    cls: np.ndarray  # (N,) int class index into ACTOR_CLASSES
    xy: np.ndarray  # (N, 2) centre, metres
    z: np.ndarray  # (N,)
    yaw: np.ndarray  # (N,) radians, counter-clockwise from east
    speed: np.ndarray  # (N,) m/s
    tls: dict[str, str]  # traffic light id -> red/yellow/green state string
    rows: list[tuple] = field(default_factory=list)

    @property
    def size(self) -> np.ndarray:
        return CLASS_SIZE[self.cls]

    def class_name(self, i: int) -> str:
        return NAMES[int(self.cls[i])]


CONTEXT_VARS = (tc.VAR_POSITION3D, tc.VAR_ANGLE, tc.VAR_SPEED)


def subscribe_around_ego(radius_m: float) -> None:
    """Ask SUMO for every vehicle and person within ``radius_m`` of the ego each step.

    A context subscription does the range query in C++ during the step, so the snapshot
    holds the actors that matter to the ego rather than the whole town.
    """
    veh = libsumo.vehicle
    veh.subscribeContext(EGO_ID, tc.CMD_GET_VEHICLE_VARIABLE, radius_m, CONTEXT_VARS)
    veh.subscribeContext(EGO_ID, tc.CMD_GET_PERSON_VARIABLE, radius_m, CONTEXT_VARS)


def read_snapshot(tls_ids: tuple[str, ...]) -> Snapshot:
    """The actors around the ego from its context subscriptions, plus light states."""
    found = libsumo.vehicle.getContextSubscriptionResults(EGO_ID)
    pos, ang, spd = CONTEXT_VARS
    ids, rows = [], []
    cos, sin, rad = math.cos, math.sin, math.radians
    for key, d in found.items():
        if key == EGO_ID:
            continue
        x, y, z = d[pos]
        yaw = rad(90.0 - d[ang])
        c = PREFIX_CLASS.get(key[0], VEHICLE)
        h = HALF_OFFSET[c]  # SUMO reports a vehicle's front bumper, a person's centre
        ids.append(key)
        rows.append((x - h * cos(yaw), y - h * sin(yaw), z, yaw, d[spd], c))
    data = np.array(rows, dtype=float).reshape(-1, 6)
    tls = {t: libsumo.trafficlight.getRedYellowGreenState(t) for t in tls_ids}
    return Snapshot(
        libsumo.simulation.getTime(),
        ids,
        data[:, 5].astype(np.int8),
        data[:, :2],
        data[:, 2],
        data[:, 3],
        data[:, 4],
        tls,
        rows,
    )
