"""Plane geometry: oriented rectangles (corners, the separating-axis overlap test) and
points in the frame of a polyline."""

from __future__ import annotations

import math

import numpy as np


def corners(x: float, y: float, yaw: float, length: float, width: float) -> list[tuple]:
    """Corners of an oriented rectangle: front-left, front-right, rear-right, rear-left."""
    c, s = math.cos(yaw), math.sin(yaw)
    fx, fy = c * length / 2, s * length / 2
    lx, ly = -s * width / 2, c * width / 2
    return [
        (x + fx + lx, y + fy + ly),
        (x + fx - lx, y + fy - ly),
        (x - fx - lx, y - fy - ly),
        (x - fx + lx, y - fy + ly),
    ]


def overlapping(a: list[tuple], b: list[tuple]) -> bool:
    """Separating-axis test of two rectangles given by their corners in order."""
    for poly in (a, b):
        for (x1, y1), (x2, y2) in ((poly[0], poly[1]), (poly[0], poly[3])):
            nx, ny = x2 - x1, y2 - y1
            pa = [nx * px + ny * py for px, py in a]
            pb = [nx * px + ny * py for px, py in b]
            if max(pa) < min(pb) or max(pb) < min(pa):
                return False
    return True


def path_frame(path: np.ndarray, points: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Arc length of each point's foot on the polyline ``path`` (M, 2), its signed offset
    (left of the path positive) and the path's heading there; beyond the ends, the end
    segments' lines."""
    a, b = path[:-1], path[1:]
    seg = b - a
    seg_len = np.hypot(seg[:, 0], seg[:, 1])
    keep = seg_len > 1e-6  # waypoints may repeat (a standing ego at the route's end)
    if not keep.any():
        return points[:, 0].copy(), points[:, 1].copy(), np.zeros(len(points))
    a, seg, seg_len = a[keep], seg[keep], seg_len[keep]
    start_s = np.concatenate([[0.0], np.cumsum(seg_len)[:-1]])
    rel = points[:, None, :] - a[None, :, :]  # (N, K, 2)
    t = (rel * seg[None]).sum(axis=2) / seg_len**2
    last = len(seg) - 1
    lo = np.where(np.arange(len(seg)) == 0, -np.inf, 0.0)
    hi = np.where(np.arange(len(seg)) == last, np.inf, 1.0)
    t = np.clip(t, lo, hi)
    foot = a[None] + t[..., None] * seg[None]
    diff = points[:, None, :] - foot
    dist = np.hypot(diff[..., 0], diff[..., 1])
    k = np.argmin(dist, axis=1)
    rows = np.arange(len(points))
    ux, uy = seg[k, 0] / seg_len[k], seg[k, 1] / seg_len[k]
    side = ux * diff[rows, k, 1] - uy * diff[rows, k, 0]
    along = start_s[k] + t[rows, k] * seg_len[k]
    return along, side, np.arctan2(uy, ux)
