"""The coloured static BEV layers of a town, drawn once per (network, resolution) and
cached, on top of its surfaces (``nets/surfaces.py``)."""

from __future__ import annotations

from functools import lru_cache
from pathlib import Path

import cv2
import numpy as np

from drivevlm_sumo.actors import CLASSES
from drivevlm_sumo.nets.geometry import RoadNetwork, road_network
from drivevlm_sumo.nets.surfaces import CROSSWALK, ROAD, SIDEWALK, SurfaceMap

PALETTE = {  # RGB, one colour per BEV layer
    "offroad": (0, 0, 0),
    "road": (64, 64, 64),
    "sidewalk": (128, 96, 64),
    "crosswalk": (176, 176, 176),
    "lane_line": (230, 230, 230),
    "center_line": (255, 200, 0),
    "tl_red": (255, 0, 0),
    "tl_yellow": (255, 120, 0),
    "tl_green": (0, 255, 0),
    "route": (0, 200, 200),
    **{c.name: c.colour for c in CLASSES},
    "ego": (255, 255, 255),
}
# the town's layers of the masks BEV (render/bev.py MASK_LAYERS), one 0/255 channel each
STATIC_MASKS = ("road", "sidewalk", "crosswalk", "lane_marking")
LABEL_COLOURS = np.array(
    [PALETTE["offroad"], PALETTE["sidewalk"], PALETTE["road"], PALETTE["crosswalk"]], dtype=np.uint8
)


class TownMap(SurfaceMap):
    """A town's surfaces with their colours: ``image`` is the static BEV layer, ``masks``
    the masks BEV's (``STATIC_MASKS``, drawn on first use)."""

    def __init__(self, network: RoadNetwork, ppm: float):
        super().__init__(network, ppm)
        self.image = self._colour()
        self._masks: np.ndarray | None = None

    @property
    def masks(self) -> np.ndarray:
        """(height, width, 4) uint8: road, sidewalk, crosswalk and lane markings, 0 or 255."""
        if self._masks is None:
            out = np.zeros((self.height, self.width, len(STATIC_MASKS)), np.uint8)
            for layer, label in enumerate((ROAD, SIDEWALK, CROSSWALK)):
                out[..., layer][self.labels == label] = 255
            markings = np.zeros((self.height, self.width), np.uint8)
            self._draw_lines(markings, lambda _: 255)
            out[..., 3] = markings
            self._masks = out
        return self._masks

    def _colour(self) -> np.ndarray:
        img = LABEL_COLOURS[self.labels].copy()
        self._draw_lines(img, lambda name: PALETTE[name])
        return img

    def _draw_lines(self, img: np.ndarray, colour_of) -> None:
        """The lane and centre lines onto ``img``, each in ``colour_of(its layer name)``."""
        for pts, name, dashed in self.lines:
            px = np.round(self.to_px(pts) * 4).astype(np.int32)
            colour = colour_of(name)
            if dashed:
                for a, b in _dashes(px):
                    cv2.line(img, tuple(a), tuple(b), colour, 1, cv2.LINE_8, shift=2)
            else:
                cv2.polylines(img, [px], False, colour, 1, cv2.LINE_8, shift=2)


def _dashes(px: np.ndarray, on: float = 3.0 * 4 * 4, off: float = 3.0 * 4 * 4):
    """Dash segments along a polyline in shifted pixel units (dash lengths at ~4 px/m)."""
    seg = np.diff(px, axis=0).astype(float)
    lengths = np.linalg.norm(seg, axis=1)
    s = np.concatenate([[0.0], np.cumsum(lengths)])
    out = []
    t = 0.0
    while t < s[-1]:
        t1 = min(t + on, s[-1])
        a = np.array([np.interp(t, s, px[:, 0]), np.interp(t, s, px[:, 1])])
        b = np.array([np.interp(t1, s, px[:, 0]), np.interp(t1, s, px[:, 1])])
        out.append((a.astype(np.int32), b.astype(np.int32)))
        t = t1 + off
    return out


@lru_cache(maxsize=16)
def town_map(net_path: Path, ppm: float) -> TownMap:
    """The cached coloured raster of a town at ``ppm`` pixels per metre."""
    return TownMap(road_network(net_path), ppm)
