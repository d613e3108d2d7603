"""Collisions of the ego footprint with actors (oriented-rectangle overlap) and
with static infrastructure (leaving the drivable surface)."""

from __future__ import annotations

import math

from drivevlm_sumo.nets.surfaces import OFFROAD, SIDEWALK, SurfaceMap
from drivevlm_sumo.sim.geometry2d import corners, overlapping
from drivevlm_sumo.sim.snapshot import CLASS_SIZE, Snapshot

LEVEL_GAP_M = 3.0  # actors this far above/below (bridges) cannot touch the ego
HALF_DIAGONAL = [math.hypot(length / 2, width / 2) for length, width in CLASS_SIZE.tolist()]
CLASS_SIZE_LIST = CLASS_SIZE.tolist()


def actor_collisions(
    ego: list[tuple], ego_xy: tuple[float, float], ego_z: float, snap: Snapshot
) -> list[int]:
    """Indices of every actor whose footprint overlaps the ego's, nearest first.

    Plain Python: bounding circles over the few dozen actors of the snapshot, then the
    exact test on the one or two close enough to touch.
    """
    ex, ey = ego_xy
    reach = math.hypot(ego[0][0] - ex, ego[0][1] - ey)  # the ego's half-diagonal
    hits = []
    for i, (x, y, z, yaw, _, c) in enumerate(snap.rows):
        d2 = (x - ex) ** 2 + (y - ey) ** 2
        if d2 >= (reach + HALF_DIAGONAL[c]) ** 2 or abs(z - ego_z) >= LEVEL_GAP_M:
            continue
        length, width = CLASS_SIZE_LIST[c]
        if overlapping(ego, corners(x, y, yaw, length, width)):
            hits.append((d2, i))
    return [i for _, i in sorted(hits)]


def static_collision(
    ego_corners: list[tuple], surfaces: SurfaceMap, sidewalk_collision: bool
) -> str | None:
    """'offroad' when part of the footprint leaves the road, junction and sidewalk surfaces;
    'sidewalk' when it is on a sidewalk and ``sidewalk_collision`` is set.

    Checks the four corners and the four side midpoints (plain Python: 8 points are too
    few for numpy to pay off on the hot path).
    """
    pts = list(ego_corners)
    pts += [
        ((a[0] + b[0]) * 0.5, (a[1] + b[1]) * 0.5)
        for a, b in zip(pts, pts[1:] + pts[:1], strict=True)
    ]
    labels = surfaces.labels
    ppm, x0, y1, w, h = surfaces.ppm, surfaces.x0, surfaces.y1, surfaces.width, surfaces.height
    found = None
    for x, y in pts:
        col, row = int((x - x0) * ppm), int((y1 - y) * ppm)
        label = labels[row, col] if 0 <= col < w and 0 <= row < h else OFFROAD
        if label == OFFROAD:
            return "offroad"
        if label == SIDEWALK and sidewalk_collision:
            found = "sidewalk"
    return found
