"""Scene helpers shared by the tests (real SUMO actors placed by libsumo)."""

from __future__ import annotations

import math

import libsumo
import numpy as np

from drivevlm_sumo.nets.geometry import RoadNetwork
from drivevlm_sumo.nets.registry import town_files


def straight_start(town: str = "town02", room: float = 60.0) -> int:
    """A test route whose first edge is straight for ``room`` m ahead of the ego."""
    files = town_files(town)
    net = RoadNetwork(files.net)
    points = files.load_points()
    for i, r in enumerate(files.load_routes()):
        p = points[r.start]
        if net.net.getLane(p.lane).getLength() - p.pos > room and p.angle % 90 == 0:
            return i
    raise AssertionError("no straight start")


def standing_person(env, pid: str, ahead_m: float) -> tuple[np.ndarray, float]:
    """Add a waiting person; returns the spot ``ahead_m`` ahead of the ego and an angle
    facing along the ego, for ``libsumo.person.moveToXY(pid, "", *spot, angle, 2)``."""
    st = env.unwrapped.ego.state
    spot = st.xy + ahead_m * np.array([math.cos(st.yaw), math.sin(st.yaw)])
    walkway = env.unwrapped.network.walkable_edges()[0].getID()
    libsumo.person.add(pid, walkway, 0.0)
    libsumo.person.appendWaitingStage(pid, 1000)
    return spot, 90.0 - math.degrees(st.yaw)
