"""One read of SUMO per step into numpy arrays; everything downstream reads this snapshot."""

from __future__ import annotations

from dataclasses import dataclass

import libsumo
import numpy as np

from drivevlm_sumo.config import ACTOR_CLASSES

EGO_ID = "ego"
VEHICLE, MOTORCYCLE, BICYCLE, PEDESTRIAN = range(4)
# vehicle ids start with a class letter (see traffic.py); persons are pedestrians
PREFIX_CLASS = {"c": VEHICLE, "m": MOTORCYCLE, "b": BICYCLE}
# footprint (length, width) per class, as in vtypes.add.xml
CLASS_SIZE = np.array([[4.5, 1.8], [2.2, 0.8], [1.8, 0.65], [0.3, 0.5]])


@dataclass
class Snapshot:
    """Actors other than the ego at one step. Positions are footprint centres."""

    time_s: float
    ids: list[str]
    cls: np.ndarray  # (N,) int class index into ACTOR_CLASSES
    xy: np.ndarray  # (N, 2) centre, metres
    z: np.ndarray  # (N,)
    yaw: np.ndarray  # (N,) radians, counter-clockwise from east
    speed: np.ndarray  # (N,) m/s
    tls: dict[str, str]  # traffic light id -> red/yellow/green state string

    @property
    def size(self) -> np.ndarray:
        return CLASS_SIZE[self.cls]

    def class_name(self, i: int) -> str:
        return ACTOR_CLASSES[int(self.cls[i])]

    def count(self, cls: int) -> int:
        return int(np.count_nonzero(self.cls == cls))


def read_snapshot(tls_ids: tuple[str, ...]) -> Snapshot:
    """Read every vehicle and person (libsumo getters beat subscriptions here)."""
    veh = libsumo.vehicle
    per = libsumo.person
    vids = [v for v in veh.getIDList() if v != EGO_ID]
    pids = list(per.getIDList())
    vp, va, vs = veh.getPosition3D, veh.getAngle, veh.getSpeed
    pp, pa, ps = per.getPosition3D, per.getAngle, per.getSpeed
    rows = [(*vp(v), va(v), vs(v)) for v in vids]
    rows += [(*pp(p), pa(p), ps(p)) for p in pids]
    data = np.array(rows, dtype=float).reshape(-1, 5)
    cls = np.array([PREFIX_CLASS.get(v[0], VEHICLE) for v in vids] + [PEDESTRIAN] * len(pids),
                   dtype=np.int8)
    yaw = np.radians(90.0 - data[:, 3])
    # SUMO reports a vehicle's front bumper; move to the footprint centre
    half = CLASS_SIZE[cls, 0] * 0.5
    half[len(vids):] = 0.0
    xy = data[:, :2] - half[:, None] * np.stack([np.cos(yaw), np.sin(yaw)], axis=1)
    tls = {t: libsumo.trafficlight.getRedYellowGreenState(t) for t in tls_ids}
    return Snapshot(libsumo.simulation.getTime(), vids + pids, cls, xy, data[:, 2].copy(), yaw,
                    data[:, 4].copy(), tls)
