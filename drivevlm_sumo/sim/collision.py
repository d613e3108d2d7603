"""Collisions of the ego footprint with actors (oriented-rectangle overlap, vectorised) and
with static infrastructure (leaving the drivable surface)."""

from __future__ import annotations

import numpy as np

from drivevlm_sumo.render.town_map import OFFROAD, SIDEWALK, TownMap
from drivevlm_sumo.sim.ego import rectangles
from drivevlm_sumo.sim.snapshot import CLASS_SIZE, Snapshot

LEVEL_GAP_M = 3.0  # actors this far above/below (bridges) cannot touch the ego
HALF_DIAGONAL = [float(np.hypot(*(size / 2))) for size in CLASS_SIZE]


def overlapping(ego_corners: np.ndarray, corners: np.ndarray) -> np.ndarray:
    """Separating-axis test of one rectangle (4, 2) against N rectangles (N, 4, 2)."""
    if len(corners) == 0:
        return np.zeros(0, bool)
    e_axes = np.array([ego_corners[1] - ego_corners[0], ego_corners[3] - ego_corners[0]])
    o_axes = np.stack([corners[:, 1] - corners[:, 0], corners[:, 3] - corners[:, 0]], axis=1)
    axes = np.concatenate([np.broadcast_to(e_axes, (len(corners), 2, 2)), o_axes], axis=1)
    pe = np.einsum("nad,kd->nak", axes, ego_corners)  # (N, 4 axes, 4 corners)
    po = np.einsum("nad,nkd->nak", axes, corners)
    separated = (pe.max(2) < po.min(2)) | (po.max(2) < pe.min(2))
    return ~separated.any(axis=1)


def actor_collision(ego_corners: np.ndarray, ego_xy: np.ndarray, ego_z: float,
                    snap: Snapshot) -> int | None:
    """Index of the nearest actor whose footprint overlaps the ego's, or None.

    A distance filter over the snapshot (plain Python: a few dozen actors cost less than
    numpy's per-call overhead), then the exact test on the one or two close enough to touch.
    """
    ex, ey = float(ego_xy[0]), float(ego_xy[1])
    reach = float(np.hypot(*(ego_corners[0] - ego_xy)))  # the ego's half-diagonal
    cls = snap.cls.tolist()
    # bounding circles first: only actors whose circle meets the ego's get the exact test
    near = [i for i, (x, y) in enumerate(snap.xy.tolist())
            if (x - ex) ** 2 + (y - ey) ** 2 < (reach + HALF_DIAGONAL[cls[i]]) ** 2
            and abs(snap.z[i] - ego_z) < LEVEL_GAP_M]
    if not near:
        return None
    idx = np.array(near)
    corners = rectangles(snap.xy[idx], snap.yaw[idx], snap.size[idx])
    hit = idx[overlapping(ego_corners, corners)]
    if len(hit) == 0:
        return None
    d2 = np.square(snap.xy[hit] - ego_xy).sum(axis=1)
    return int(hit[np.argmin(d2)])


def static_collision(ego_corners: np.ndarray, surfaces: TownMap,
                     sidewalk_collision: bool) -> str | None:
    """'offroad' when part of the footprint leaves the road, junction and sidewalk surfaces;
    'sidewalk' when it is on a sidewalk and ``sidewalk_collision`` is set.

    Checks the four corners and the four side midpoints (plain Python: 8 points are too
    few for numpy to pay off on the hot path).
    """
    pts = ego_corners.tolist()
    pts += [[(a[0] + b[0]) * 0.5, (a[1] + b[1]) * 0.5]
            for a, b in zip(pts, pts[1:] + pts[:1], strict=True)]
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
