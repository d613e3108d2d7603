"""Road-network geometry read with sumolib: lane shapes, connections and route centre lines."""

from __future__ import annotations

from dataclasses import dataclass
from functools import cached_property, lru_cache
from pathlib import Path

import numpy as np
import sumolib

from drivevlm_sumo.errors import ConfigError

PASSENGER = "passenger"
LANE_CHANGE_M = 30.0


def resample(points: np.ndarray, spacing: float) -> np.ndarray:
    """Points every ``spacing`` metres along a polyline (the last point kept)."""
    seg = np.linalg.norm(np.diff(points, axis=0), axis=1)
    keep = np.concatenate([[True], seg > 1e-6])
    points = points[keep]
    if len(points) < 2:
        return points.copy()
    s = np.concatenate([[0.0], np.cumsum(np.linalg.norm(np.diff(points, axis=0), axis=1))])
    grid = np.arange(0.0, s[-1], spacing)
    if s[-1] - grid[-1] > 1e-6:
        grid = np.append(grid, s[-1])
    return np.stack([np.interp(grid, s, points[:, 0]), np.interp(grid, s, points[:, 1])], axis=1)


def cut(points: np.ndarray, s0: float, s1: float) -> np.ndarray:
    """The part of a polyline between arc lengths s0 and s1."""
    s = np.concatenate([[0.0], np.cumsum(np.linalg.norm(np.diff(points, axis=0), axis=1))])
    s0, s1 = max(0.0, s0), min(s[-1], s1)
    inner = points[(s > s0) & (s < s1)]
    p0 = np.array([np.interp(s0, s, points[:, 0]), np.interp(s0, s, points[:, 1])])
    p1 = np.array([np.interp(s1, s, points[:, 0]), np.interp(s1, s, points[:, 1])])
    return np.vstack([p0, inner, p1])


@dataclass(frozen=True)
class Polyline:
    """A centre line resampled at a fixed spacing, with arc length and headings."""

    points: np.ndarray  # (N, 2)
    spacing: float

    @cached_property
    def s(self) -> np.ndarray:
        d = np.linalg.norm(np.diff(self.points, axis=0), axis=1)
        return np.concatenate([[0.0], np.cumsum(d)])

    @cached_property
    def headings(self) -> np.ndarray:
        d = np.diff(self.points, axis=0)
        h = np.arctan2(d[:, 1], d[:, 0])
        return np.append(h, h[-1]) if len(h) else np.zeros(1)

    @property
    def length(self) -> float:
        return float(self.s[-1])


class RoadNetwork:
    """A SUMO network with the geometry queries the testbed needs."""

    def __init__(self, net_path: str | Path):
        self.path = Path(net_path)
        if not self.path.is_file() or not self.path.name.endswith(".net.xml"):
            raise ConfigError(f"network {str(self.path)!r} is not an existing .net.xml file")
        try:
            self.net = sumolib.net.readNet(
                str(self.path), withInternal=True, withPedestrianConnections=True
            )
        except Exception as exc:  # sumolib raises bare xml errors
            raise ConfigError(f"network {str(self.path)!r} could not be read: {exc}") from None
        if not self.drivable_edges():
            raise ConfigError(f"network {str(self.path)!r} has no edges for passenger cars")

    def drivable_edges(self) -> list:
        return [e for e in self.net.getEdges(withInternal=False) if e.allows(PASSENGER)]

    def walkable_edges(self) -> list:
        return [
            e
            for e in self.net.getEdges(withInternal=False)
            if e.allows("pedestrian") and not e.getFunction()
        ]

    def lane_shape(self, lane_id: str) -> np.ndarray:
        return np.asarray(self.net.getLane(lane_id).getShape(), dtype=float)

    def driving_lane(self, edge) -> object:
        """The rightmost lane of an edge that admits passenger cars."""
        for lane in edge.getLanes():
            if lane.allows(PASSENGER):
                return lane
        raise ConfigError(f"edge {edge.getID()!r} has no lane for passenger cars")

    def route_lanes(self, edge_ids: list[str], start_lane: str, end_lane: str) -> list:
        """One lane per route edge, choosing lanes that connect to the next edge."""
        edges = [self.net.getEdge(e) for e in edge_ids]
        lanes = [None] * len(edges)
        lanes[-1] = self.net.getLane(end_lane)
        for k in range(len(edges) - 2, -1, -1):
            nxt = lanes[k + 1]
            cands = [
                ln
                for ln in edges[k].getLanes()
                if any(c.getToLane() is nxt for c in ln.getOutgoing())
            ]
            if not cands:
                cands = [
                    ln
                    for ln in edges[k].getLanes()
                    if any(c.getTo() is edges[k + 1] for c in ln.getOutgoing())
                ]
            if not cands:
                raise ConfigError(
                    f"route edges {edge_ids[k]!r} -> {edge_ids[k + 1]!r} are not connected"
                )
            prev_index = self.net.getLane(start_lane).getIndex() if k == 0 else 0
            lanes[k] = min(cands, key=lambda ln: abs(ln.getIndex() - prev_index))
        return lanes

    def route_centerline(
        self,
        edge_ids: list[str],
        start_lane: str,
        start_pos: float,
        end_lane: str,
        end_pos: float,
        spacing: float = 1.0,
    ) -> Polyline:
        """The centre line an ego follows from (start_lane, start_pos) to (end_lane, end_pos).

        Lanes are chosen so that each connects to the next edge; where the start lane is not
        the one the route needs, the line blends across over that edge.
        """
        lanes = self.route_lanes(edge_ids, start_lane, end_lane)
        first = self.net.getLane(start_lane)
        parts: list[np.ndarray] = []
        for k, lane in enumerate(lanes):
            shape = np.asarray(lane.getShape(), dtype=float)
            if k == 0 and lane is not first:
                # change lanes over the 30 m after the start (or what is left of the edge)
                s_to = min(start_pos + LANE_CHANGE_M, max(start_pos, lane.getLength() - 5.0))
                shape = _blend(np.asarray(first.getShape(), dtype=float), shape, start_pos, s_to)
            s0 = start_pos if k == 0 else 0.0
            s1 = end_pos if k == len(lanes) - 1 else 1e9
            # lane positions are measured along the lane's own (possibly shorter) shape
            scale = _shape_length(shape) / max(lane.getLength(), 1e-6)
            parts.append(cut(shape, s0 * scale, s1 * scale))
            if k + 1 < len(lanes):
                for conn in lane.getOutgoing():
                    if conn.getToLane() is lanes[k + 1] and conn.getViaLaneID():
                        parts.append(self.lane_shape(conn.getViaLaneID()))
                        break
        return Polyline(resample(np.vstack(parts), spacing), spacing)

    def shortest_path(self, from_edge: str, to_edge: str) -> list[str]:
        path, _ = self.net.getShortestPath(
            self.net.getEdge(from_edge), self.net.getEdge(to_edge), vClass=PASSENGER
        )
        return [e.getID() for e in path] if path else []


def _shape_length(shape: np.ndarray) -> float:
    return float(np.linalg.norm(np.diff(shape, axis=0), axis=1).sum())


def _blend(a: np.ndarray, b: np.ndarray, s_from: float, s_to: float) -> np.ndarray:
    """Follow polyline a until arc length s_from, move over to parallel b until s_to."""
    ra, rb = resample(a, 1.0), resample(b, 1.0)
    n = min(len(ra), len(rb))
    s = np.arange(n, dtype=float)
    w = np.clip((s - s_from) / max(s_to - s_from, 1e-6), 0.0, 1.0)
    w = (3 * w**2 - 2 * w**3)[:, None]  # smooth start and end of the lane change
    return (1 - w) * ra[:n] + w * rb[:n]


@lru_cache(maxsize=16)
def road_network(net_path: Path) -> RoadNetwork:
    """The parsed network, read once per process and shared by rasters, envs and tools."""
    return RoadNetwork(net_path)
