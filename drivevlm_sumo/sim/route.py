"""The ego's route: A* between spawn points (SUMO's router), its centre line, progress along
it, the 15 waypoints of the observation, and routes chained on arrival (docs/simulation.md)."""

from __future__ import annotations

import bisect
import math
from dataclasses import dataclass

import libsumo
import numpy as np

from drivevlm_sumo.nets.geometry import RoadNetwork
from drivevlm_sumo.nets.points import SpawnPoint

ARRIVAL_RADIUS_M = 5.0  # §4.2: the destination counts as reached within 5 m
N_WAYPOINTS = 15
WAYPOINT_SPACING_M = 2.0
LINE_SPACING_M = 1.0


@dataclass(frozen=True)
class Route:
    start: int  # spawn-point indices
    end: int
    edges: tuple[str, ...]
    points: np.ndarray  # (N, 2) centre line every LINE_SPACING_M metres
    stops: tuple[tuple[float, str, int], ...]  # (arc length, tls id, link index) of stop lines

    @property
    def length(self) -> float:
        return float(np.linalg.norm(np.diff(self.points, axis=0), axis=1).sum())


def lane_index(lane_id: str) -> int:
    return int(lane_id.rsplit("_", 1)[1])


class RoutePlanner:
    """Plans routes between spawn points with SUMO's A* router (``--routing-algorithm astar``)."""

    def __init__(self, network: RoadNetwork, points: list[SpawnPoint]):
        self.network = network
        self.points = points

    def plan(self, start: int, end: int) -> Route | None:
        a, b = self.points[start], self.points[end]
        if a.edge == b.edge and b.pos > a.pos:
            edges: tuple[str, ...] = (a.edge,)
        else:
            edges = tuple(libsumo.simulation.findRoute(a.edge, b.edge, "ego").edges)
            if not edges:
                return None
        line = self.network.route_centerline(
            list(edges), a.lane, a.pos, b.lane, b.pos, LINE_SPACING_M
        )
        return Route(
            start, end, edges, line.points, self._stops(edges, line.points, a.lane, b.lane)
        )

    def random(self, rng: np.random.Generator, start: int, min_length: float = 60.0) -> Route:
        """A route from ``start`` to a random other spawn point at least min_length long."""
        for _ in range(100):
            end = int(rng.integers(len(self.points)))
            if end == start:
                continue
            route = self.plan(start, end)
            if route is not None and route.length >= min_length:
                return route
        raise RuntimeError(f"no route of {min_length} m or more from spawn point {start}")

    def _stops(self, edges, points, start_lane, end_lane) -> tuple:
        """Signalised stop lines on the route, as arc lengths along ``points``."""
        lanes = self.network.route_lanes(list(edges), start_lane, end_lane)
        s = np.concatenate([[0.0], np.cumsum(np.linalg.norm(np.diff(points, axis=0), axis=1))])
        stops = []
        for lane, nxt in zip(lanes, lanes[1:], strict=False):
            for conn in lane.getOutgoing():
                if conn.getToLane() is nxt and conn.getTLSID():
                    end = np.asarray(lane.getShape()[-1])
                    i = int(np.argmin(np.linalg.norm(points - end, axis=1)))
                    stops.append((float(s[i]), conn.getTLSID(), conn.getTLLinkIndex()))
        return tuple(stops)


class RouteTracker:
    """Where the ego is along its current route (and the chained next one).

    The centre line is kept as plain Python lists: each step looks at a handful of
    segments around the last position, where numpy's per-call overhead would dominate.
    """

    BACK, AHEAD = 2, 8  # segments searched around the last projection (1 m each)

    TAIL = 30  # points of the finished route kept behind the ego after chaining

    def __init__(self, route: Route, chained: Route | None):
        self.route = route
        self.next = chained
        self._set_line(np.zeros((0, 2)))
        self.index = 0
        self.s_now = 0.0  # arc length of the ego's projection, from the current route's start

    def _set_line(self, tail: np.ndarray) -> None:
        """Line = the end of the finished route (so the ego still projects onto something
        when it is a few metres short of the new start) + current route + chained one."""
        parts = [tail, self.route.points]
        if self.next is not None:
            parts.append(self.next.points[1:])
        self.line = np.vstack(parts)
        seg = np.diff(self.line, axis=0)
        seg_len = np.maximum(np.linalg.norm(seg, axis=1), 1e-9)
        self.seg_len = seg_len
        self.seg_dir = seg / seg_len[:, None]
        self.s = np.concatenate([[0.0], np.cumsum(seg_len)])
        self.start = len(tail)  # index of the current route's first point
        self.base = float(self.s[self.start])
        self.route_len = float(self.s[self.start + len(self.route.points) - 1]) - self.base
        self._pts = self.line.tolist()
        self._dir = self.seg_dir.tolist()
        self._len = seg_len.tolist()
        self._s = self.s.tolist()

    def advance(self, new_next: Route | None) -> None:
        """The current route is done: the chained one becomes current."""
        assert self.next is not None
        join = self.start + len(self.route.points) - 1  # index of the new route's start
        s_abs = self.s_now + self.base
        s_join = self._s[join]
        tail = self.route.points[-self.TAIL - 1 : -1]
        self.route, self.next = self.next, new_next
        self._set_line(tail)
        self.index = max(0, self.index - join + len(tail))
        self.s_now = s_abs - s_join

    def update(self, xy) -> tuple[float, float, float]:
        """Project ``xy``; returns (signed lateral deviation, route heading, arc length)."""
        x, y = float(xy[0]), float(xy[1])
        pts, dirs, lens = self._pts, self._dir, self._len
        best = (math.inf, 0, 0.0, 0.0, 0.0)
        for i in range(max(0, self.index - self.BACK), min(len(lens), self.index + self.AHEAD)):
            px, py = pts[i]
            dx, dy = dirs[i]
            rx, ry = x - px, y - py
            t = min(max(rx * dx + ry * dy, 0.0), lens[i])
            ox, oy = rx - dx * t, ry - dy * t
            d2 = ox * ox + oy * oy
            if d2 < best[0]:
                best = (d2, i, t, dx * ry - dy * rx, math.atan2(dy, dx))
        d2, i, t, side, heading = best
        self.index = i
        self.s_now = self._s[i] + t - self.base
        return math.copysign(math.sqrt(d2), side), heading, self.s_now

    def distance_to_end(self, xy) -> float:
        ex, ey = self.route.points[-1]
        return math.hypot(float(xy[0]) - ex, float(xy[1]) - ey)

    def waypoints(self, s_now: float, xy, yaw: float) -> np.ndarray:
        """The next 15 points at 2 m spacing, (x forward, y left) in the ego frame."""
        svals, pts = self._s, self._pts
        s_now += self.base
        end = svals[-1]
        ex, ey = self._dir[-1]
        c, s = math.cos(yaw), math.sin(yaw)
        x0, y0 = float(xy[0]), float(xy[1])
        out = []
        j = max(0, bisect.bisect_right(svals, s_now) - 1)
        for n in range(1, N_WAYPOINTS + 1):
            sq = s_now + WAYPOINT_SPACING_M * n
            if sq >= end:  # past the end of the known line: straight on along its heading
                px, py = pts[-1]
                px, py = px + (sq - end) * ex, py + (sq - end) * ey
            else:
                while svals[j + 1] < sq:
                    j += 1
                f = (sq - svals[j]) / max(svals[j + 1] - svals[j], 1e-9)
                (ax, ay), (bx, by) = pts[j], pts[j + 1]
                px, py = ax + f * (bx - ax), ay + f * (by - ay)
            rx, ry = px - x0, py - y0
            out.append((c * rx + s * ry, c * ry - s * rx))
        return np.array(out, np.float32)
