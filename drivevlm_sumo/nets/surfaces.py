"""What a town's ground is, rasterised once per (network, resolution) and cached: a label
map of surfaces (road, sidewalk, crosswalk, off-road) for the static-collision check, the
autopilot and the BEV, the lane and centre lines, and the signals' stop lines. Colours are
the renderers' (``render/town_map.py``)."""

from __future__ import annotations

from dataclasses import dataclass
from functools import lru_cache
from pathlib import Path

import cv2
import numpy as np
from shapely.geometry import LineString, Polygon

from drivevlm_sumo.nets.geometry import RoadNetwork, road_network

OFFROAD, SIDEWALK, ROAD, CROSSWALK = 0, 1, 2, 3
MARGIN_M = 30.0


@dataclass(frozen=True)
class StopLine:
    tls: str
    link: int
    a: tuple[float, float]
    b: tuple[float, float]


class SurfaceMap:
    """A town's surfaces rasterised at ``ppm`` pixels per metre (north up), its lane and
    centre lines, and the stop lines of its signals."""

    def __init__(self, network: RoadNetwork, ppm: float):
        self.ppm = ppm
        xmin, ymin, xmax, ymax = network.net.getBoundary()
        self.x0, self.y0 = xmin - MARGIN_M, ymin - MARGIN_M
        self.x1, self.y1 = xmax + MARGIN_M, ymax + MARGIN_M
        self.width = int(np.ceil((self.x1 - self.x0) * ppm))
        self.height = int(np.ceil((self.y1 - self.y0) * ppm))
        self.labels = np.zeros((self.height, self.width), np.uint8)
        self.lines: list[tuple[np.ndarray, str, bool]] = []  # (points, colour, dashed)
        self.stop_lines: list[StopLine] = []
        self._draw_surfaces(network)
        self._collect_markings(network)

    def to_px(self, pts: np.ndarray) -> np.ndarray:
        pts = np.asarray(pts, dtype=float)
        return np.stack(
            [(pts[..., 0] - self.x0) * self.ppm, (self.y1 - pts[..., 1]) * self.ppm], axis=-1
        )

    def _fill(self, polygon, label: int) -> None:
        polys = getattr(polygon, "geoms", [polygon])
        for poly in polys:
            if poly.is_empty or not isinstance(poly, Polygon):
                continue
            px = np.round(self.to_px(np.asarray(poly.exterior.coords)[:, :2]) * 4).astype(np.int32)
            cv2.fillPoly(self.labels, [px], label, lineType=cv2.LINE_8, shift=2)

    def _lane_poly(self, lane):
        shape = [p[:2] for p in lane.getShape()]
        if len(shape) < 2:
            return None
        return LineString(shape).buffer(
            lane.getWidth() / 2, cap_style="flat", join_style="mitre", mitre_limit=2.0
        )

    def _draw_surfaces(self, network: RoadNetwork) -> None:
        edges = network.net.getEdges(withInternal=True)
        by_kind: dict[str, list] = {"walkingarea": [], "sidewalk": [], "road": [], "crossing": []}
        for edge in edges:
            fn = edge.getFunction()
            for lane in edge.getLanes():
                if fn == "walkingarea":
                    by_kind["walkingarea"].append(lane)
                elif fn == "crossing":
                    by_kind["crossing"].append(lane)
                elif (
                    lane.allows("pedestrian")
                    and not lane.allows("passenger")
                    and not lane.allows("bicycle")
                ):
                    by_kind["sidewalk"].append(lane)
                else:
                    by_kind["road"].append(lane)
        for lane in by_kind["walkingarea"]:
            shape = [p[:2] for p in lane.getShape()]
            if len(shape) >= 3:
                self._fill(Polygon(shape).buffer(0), SIDEWALK)
        for lane in by_kind["sidewalk"]:
            poly = self._lane_poly(lane)
            if poly is not None:
                self._fill(poly, SIDEWALK)
        for node in network.net.getNodes():
            shape = [p[:2] for p in node.getShape()]
            if len(shape) >= 3 and any(e.allows("passenger") for e in node.getIncoming()):
                self._fill(Polygon(shape).buffer(0), ROAD)
        for lane in by_kind["road"]:
            poly = self._lane_poly(lane)
            if poly is not None:
                self._fill(poly, ROAD)
        for lane in by_kind["crossing"]:
            poly = self._lane_poly(lane)
            if poly is not None:
                self._fill(poly, CROSSWALK)

    def _collect_markings(self, network: RoadNetwork) -> None:
        for edge in network.net.getEdges(withInternal=False):
            lanes = [ln for ln in edge.getLanes() if ln.allows("passenger")]
            if not lanes:
                continue
            for lane in lanes:
                line = LineString([p[:2] for p in lane.getShape()])
                left = line.offset_curve(lane.getWidth() / 2)
                if left.is_empty:
                    continue
                pts = np.asarray(left.coords)
                if lane is lanes[-1]:
                    opposite = any(
                        o.getFromNode() is edge.getToNode()
                        for o in edge.getToNode().getOutgoing()
                        if o.getToNode() is edge.getFromNode()
                    )
                    if opposite:
                        self.lines.append((pts, "center_line", False))
                else:
                    self.lines.append((pts, "lane_line", True))
            for lane in lanes:
                for conn in lane.getOutgoing():
                    if conn.getTLSID():
                        shape = np.asarray(lane.getShape())[:, :2]
                        end, prev = shape[-1], shape[-2]
                        d = (end - prev) / max(np.linalg.norm(end - prev), 1e-9)
                        n = np.array([-d[1], d[0]]) * lane.getWidth() / 2
                        self.stop_lines.append(
                            StopLine(
                                conn.getTLSID(),
                                conn.getTLLinkIndex(),
                                tuple(end + n),
                                tuple(end - n),
                            )
                        )
                        break

    def label_at(self, pts: np.ndarray) -> np.ndarray:
        """Surface label under each world point (OFFROAD outside the map)."""
        px = np.floor(self.to_px(pts)).astype(np.int64)
        inside = (
            (px[:, 0] >= 0) & (px[:, 0] < self.width) & (px[:, 1] >= 0) & (px[:, 1] < self.height)
        )
        out = np.zeros(len(pts), np.uint8)
        out[inside] = self.labels[px[inside, 1], px[inside, 0]]
        return out


@lru_cache(maxsize=16)
def surface_map(net_path: Path, ppm: float) -> SurfaceMap:
    """The cached surfaces of a town at ``ppm`` pixels per metre."""
    return SurfaceMap(road_network(net_path), ppm)
