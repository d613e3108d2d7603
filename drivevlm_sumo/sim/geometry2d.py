"""Oriented rectangles in the plane: corners and the separating-axis overlap test."""

from __future__ import annotations

import math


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
