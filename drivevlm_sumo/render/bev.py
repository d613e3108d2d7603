"""Ego-centred, heading-up semantic bird's-eye view (the paper's §4.1.1).

The static layers (road, sidewalks, crosswalks, lane markings) come from the cached town
raster, rotated into the ego frame with one ``warpAffine`` (kept while the ego stands on
the same pose); per step only the dynamic layers are drawn: traffic-light states at the
stop lines, the planned route, the actors (one colour per class) and the ego. With
``mode="masks"`` every layer is a 0/255 channel of its own (``MASK_LAYERS``) instead of a
colour, and ``bev_rgb`` paints such a BEV for pictures.
"""

from __future__ import annotations

import math
from typing import Any

import cv2
import numpy as np

from drivevlm_sumo.actors import CLASSES
from drivevlm_sumo.config import BEVConfig
from drivevlm_sumo.render.town_map import PALETTE, STATIC_MASKS, TownMap
from drivevlm_sumo.sim.snapshot import CLASS_SIZE, Snapshot

SHIFT = 2  # cv2 fixed-point bits for sub-pixel drawing
cv2.setNumThreads(1)  # per-call thread wake-ups cost more than 224 x 224 images gain
TL_COLOURS = {"r": PALETTE["tl_red"], "y": PALETTE["tl_yellow"], "g": PALETTE["tl_green"]}
CLASS_COLOURS = [c.colour for c in CLASSES]
# the layers of mode="masks", one 0/255 channel each: the town's (town_map.STATIC_MASKS),
# then the dynamic ones: stop lines whose signal is red or yellow, the route, one per actor
# class (actors.CLASSES), the ego
MASK_LAYERS = (*STATIC_MASKS, "stop", "route", *(c.name for c in CLASSES), "ego")
N_STATIC_MASKS = len(STATIC_MASKS)
STOP, ROUTE, FIRST_CLASS = 0, 1, 2  # indices among the dynamic planes
EGO = FIRST_CLASS + len(CLASSES)
STOP_STATES = ("r", "y")
# the RGB colour of each mask layer, for pictures (bev_rgb); painted in this order
MASK_COLOURS = [
    PALETTE["road"],
    PALETTE["sidewalk"],
    PALETTE["crosswalk"],
    PALETTE["lane_line"],
    PALETTE["tl_red"],
    PALETTE["route"],
    *CLASS_COLOURS,
    PALETTE["ego"],
]


def bev_rgb(bev: np.ndarray) -> np.ndarray:
    """An RGB picture of a BEV observation of either mode (an RGB one is returned as is)."""
    if bev.shape[-1] == 3:
        return bev
    if bev.shape[-1] != len(MASK_LAYERS):
        raise ValueError(f"a BEV has 3 or {len(MASK_LAYERS)} channels, got {bev.shape}")
    img = np.zeros((*bev.shape[:2], 3), np.uint8)
    for layer, colour in enumerate(MASK_COLOURS):
        img[bev[..., layer] > 0] = colour
    return img


class BEVRenderer:
    def __init__(self, town: TownMap, cfg: BEVConfig, ego_size: tuple[float, float]):
        if abs(town.ppm - cfg.pixels_per_m) > 1e-9:
            raise ValueError("town raster and BEV must share pixels_per_m")
        self.town = town
        self.cfg = cfg
        self.masks = cfg.mode == "masks"
        self.centre = cfg.size / 2.0  # the ego's column
        self.row = cfg.size * cfg.forward_view  # the ego's row (0.5: centred)
        reach = math.hypot(0.5, max(cfg.forward_view, 1.0 - cfg.forward_view))
        self.radius = cfg.size / cfg.pixels_per_m * reach * 1.07  # farthest corner, metres
        self.half_win = int(np.ceil(cfg.size * reach)) + 2  # pixels, covers any rotation
        self.stop_rows = [(sl.tls, sl.link, *sl.a, *sl.b) for sl in town.stop_lines]
        # half (length, width) drawn per class: pedestrians get a visible minimum
        self.half_size = [
            (max(length, cfg.min_actor_m) / 2, max(width, cfg.min_actor_m) / 2)
            for length, width in CLASS_SIZE.tolist()
        ]
        h, r = self.centre, self.row
        L, W = ego_size[0] * cfg.pixels_per_m / 2, ego_size[1] * cfg.pixels_per_m / 2
        self.ego_poly = np.round(
            np.array([[h - W, r - L], [h + W, r - L], [h + W, r + L], [h - W, r + L]])
            * (1 << SHIFT)
        ).astype(np.int32)
        # the last pose's rotated static layer: a standing ego's next frame reuses it
        self._static: tuple[tuple[float, float, float], np.ndarray] | None = None

    def render(
        self,
        xy: tuple[float, float] | np.ndarray,
        yaw: float,
        snap: Snapshot,
        route_ahead: np.ndarray | None,
    ) -> np.ndarray:
        """The BEV at ego pose (xy, yaw): (size, size, 3) RGB, or (size, size,
        len(MASK_LAYERS)) masks with ``mode="masks"``. Per-actor work is plain Python: a
        few dozen actors cost less that way than numpy's per-call overhead."""
        ex, ey = float(xy[0]), float(xy[1])
        c, s = math.cos(yaw), math.sin(yaw)
        pose = (ex, ey, float(yaw))
        if self._static is not None and self._static[0] == pose:
            static = self._static[1].copy()  # the ego has not moved: the same static layer
        else:
            static = self._static_layer(ex, ey, c, s)
            self._static = (pose, static.copy())
        stops = self._stop_lines(ex, ey, c, s, snap)
        route = self._route(ex, ey, c, s, route_ahead)
        quads = self._actor_quads(ex, ey, c, s, float(yaw), snap)
        width = max(1, int(self.cfg.pixels_per_m * 0.5))
        if self.masks:
            return self._draw_masks(static, stops, route, quads, width)
        img = static
        for state, p1, p2 in stops:
            cv2.line(img, p1, p2, TL_COLOURS[state], width, cv2.LINE_8, SHIFT)
        if route is not None:
            cv2.polylines(img, [route], False, PALETTE["route"], width, cv2.LINE_8, SHIFT)
        for kls, quad_array in quads:
            cv2.fillPoly(img, quad_array, CLASS_COLOURS[kls], cv2.LINE_8, SHIFT)
        cv2.fillPoly(img, [self.ego_poly], PALETTE["ego"], cv2.LINE_8, SHIFT)
        return img

    def _draw_masks(self, static, stops, route, quads, width: int) -> np.ndarray:
        """The dynamic layers as one 0/255 plane each, after the static ones."""
        size = self.cfg.size
        planes = np.zeros((len(MASK_LAYERS) - N_STATIC_MASKS, size, size), np.uint8)
        for state, p1, p2 in stops:
            if state in STOP_STATES:
                cv2.line(planes[STOP], p1, p2, 255, width, cv2.LINE_8, SHIFT)
        if route is not None:
            cv2.polylines(planes[ROUTE], [route], False, 255, width, cv2.LINE_8, SHIFT)
        for kls, quad_array in quads:
            cv2.fillPoly(planes[FIRST_CLASS + kls], quad_array, 255, cv2.LINE_8, SHIFT)
        cv2.fillPoly(planes[EGO], [self.ego_poly], 255, cv2.LINE_8, SHIFT)
        return np.concatenate([static, planes.transpose(1, 2, 0)], axis=2)

    def _fixed_point(self) -> tuple[float, float, float]:
        """(k, cx, cy) of world -> fixed-point pixels: col = cx - k * y_ego, row = cy - k *
        x_ego."""
        k = self.cfg.pixels_per_m * (1 << SHIFT)
        return k, self.centre * (1 << SHIFT), self.row * (1 << SHIFT)

    def _stop_lines(self, ex, ey, c, s, snap: Snapshot) -> list[tuple[str, tuple, tuple]]:
        """(state letter, end, end) of each stop line in view with a red, yellow or green
        signal."""
        if not snap.tls:
            return []
        k, cx, cy = self._fixed_point()
        radius = self.radius
        out = []
        for tls, link, x1, y1, x2, y2 in self.stop_rows:
            if abs(x1 - ex) > radius or abs(y1 - ey) > radius:
                continue
            state = snap.tls.get(tls, "")
            letter = state[link].lower() if link < len(state) else ""
            if letter not in TL_COLOURS:
                continue
            d1x, d1y, d2x, d2y = x1 - ex, y1 - ey, x2 - ex, y2 - ey
            p1 = (int(cx - k * (c * d1y - s * d1x)), int(cy - k * (c * d1x + s * d1y)))
            p2 = (int(cx - k * (c * d2y - s * d2x)), int(cy - k * (c * d2x + s * d2y)))
            out.append((letter, p1, p2))
        return out

    def _route(self, ex, ey, c, s, route_ahead: np.ndarray | None) -> np.ndarray | None:
        """The planned route's points ahead as fixed-point pixels (None: none to draw)."""
        if route_ahead is None or len(route_ahead) < 2:
            return None
        k, cx, cy = self._fixed_point()
        a = np.array([[k * s, -k * c], [-k * c, -k * s]])
        b = np.array([cx - k * (s * ex - c * ey), cy + k * (c * ex + s * ey)])
        return (route_ahead @ a.T + b).astype(np.int32)

    def _actor_quads(self, ex, ey, c, s, yaw: float, snap: Snapshot) -> list[tuple[int, Any]]:
        """(class, (N, 4, 2) fixed-point corners) for each class with actors in view: one
        array draws every quad of a class in one call."""
        k, cx, cy = self._fixed_point()
        radius = self.radius
        polys: list[list] = [[] for _ in CLASS_COLOURS]
        for x, y, _, ayaw, _, kls in snap.rows:
            dx, dy = x - ex, y - ey
            if abs(dx) > radius or abs(dy) > radius:
                continue
            xe, ye = c * dx + s * dy, c * dy - s * dx
            rel = ayaw - yaw
            hl, hw = self.half_size[kls]
            cr, sr = math.cos(rel), math.sin(rel)
            fx, fy, lx, ly = cr * hl, sr * hl, -sr * hw, cr * hw
            polys[kls].append(
                [
                    (int(cx - k * (ye + fy + ly)), int(cy - k * (xe + fx + lx))),
                    (int(cx - k * (ye + fy - ly)), int(cy - k * (xe + fx - lx))),
                    (int(cx - k * (ye - fy - ly)), int(cy - k * (xe - fx - lx))),
                    (int(cx - k * (ye - fy + ly)), int(cy - k * (xe - fx + lx))),
                ]
            )
        return [(kls, np.array(q, np.int32)) for kls, q in enumerate(polys) if q]

    def _static_layer(self, ex: float, ey: float, c: float, s: float) -> np.ndarray:
        """The town raster around the ego, rotated into the heading-up frame."""
        cfg, t, ppm = self.cfg, self.town, self.cfg.pixels_per_m
        # crop the window around the ego, then rotate it
        u, v = int((ex - t.x0) * ppm) - self.half_win, int((t.y1 - ey) * ppm) - self.half_win
        u0, v0 = max(u, 0), max(v, 0)
        raster = t.masks if self.masks else t.image
        window = raster[v0 : v + 2 * self.half_win, u0 : u + 2 * self.half_win]
        if window.size == 0:  # far outside the town
            window = raster[:1, :1]
        ax, ay = ppm * (t.x0 - ex) + u0, ppm * (t.y1 - ey) - v0
        m = np.array([[s, c, self.centre + s * ax - c * ay], [-c, s, self.row - c * ax - s * ay]])
        return cv2.warpAffine(
            window,
            m,
            (cfg.size, cfg.size),
            flags=cv2.INTER_NEAREST,
            borderMode=cv2.BORDER_CONSTANT,
            borderValue=0 if self.masks else PALETTE["offroad"],
        )
