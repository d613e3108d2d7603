"""Ego-centred, heading-up semantic bird's-eye view (the paper's §4.1.1).

The static layers (road, sidewalks, crosswalks, lane markings) come from the cached town
raster, rotated into the ego frame with one ``warpAffine`` (kept while the ego stands on
the same pose); per step only the dynamic layers are drawn: traffic-light states at the
stop lines, the planned route, the actors (one colour per class) and the ego.
"""

from __future__ import annotations

import math
from typing import Any

import cv2
import numpy as np

from drivevlm_sumo.actors import CLASSES, MIN_DRAWN_BEV_M
from drivevlm_sumo.config import BEVConfig
from drivevlm_sumo.render.town_map import PALETTE, TownMap
from drivevlm_sumo.sim.snapshot import CLASS_SIZE, Snapshot

SHIFT = 2  # cv2 fixed-point bits for sub-pixel drawing
cv2.setNumThreads(1)  # per-call thread wake-ups cost more than 224 x 224 images gain
TL_COLOURS = {"r": PALETTE["tl_red"], "y": PALETTE["tl_yellow"], "g": PALETTE["tl_green"]}
CLASS_COLOURS = [c.colour for c in CLASSES]
MIN_DRAWN_M = MIN_DRAWN_BEV_M  # actors.py: drawing only


class BEVRenderer:
    def __init__(self, town: TownMap, cfg: BEVConfig, ego_size: tuple[float, float]):
        if abs(town.ppm - cfg.pixels_per_m) > 1e-9:
            raise ValueError("town raster and BEV must share pixels_per_m")
        self.town = town
        self.cfg = cfg
        self.centre = cfg.size / 2.0  # the ego's column
        self.row = cfg.size * cfg.forward_view  # the ego's row (0.5: centred)
        reach = math.hypot(0.5, max(cfg.forward_view, 1.0 - cfg.forward_view))
        self.radius = cfg.size / cfg.pixels_per_m * reach * 1.07  # farthest corner, metres
        self.half_win = int(np.ceil(cfg.size * reach)) + 2  # pixels, covers any rotation
        self.stop_rows = [(sl.tls, sl.link, *sl.a, *sl.b) for sl in town.stop_lines]
        # half (length, width) drawn per class: pedestrians get a visible minimum
        self.half_size = [
            (max(length, MIN_DRAWN_M) / 2, max(width, MIN_DRAWN_M) / 2)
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
        """The BEV at ego pose (xy, yaw). Per-actor work is plain Python: a few dozen
        actors cost less that way than numpy's per-call overhead."""
        cfg = self.cfg
        ex, ey = float(xy[0]), float(xy[1])
        c, s = math.cos(yaw), math.sin(yaw)
        ppm = cfg.pixels_per_m
        pose = (ex, ey, float(yaw))
        if self._static is not None and self._static[0] == pose:
            img = self._static[1].copy()  # the ego has not moved: the same static layer
        else:
            img = self._static_layer(ex, ey, c, s)
            self._static = (pose, img.copy())
        # world -> fixed-point pixels: col = cx - k * y_ego, row = cy - k * x_ego
        k = ppm * (1 << SHIFT)
        cx = self.centre * (1 << SHIFT)
        cy = self.row * (1 << SHIFT)
        radius = self.radius
        width = max(1, int(ppm * 0.5))
        if snap.tls:
            for tls, link, x1, y1, x2, y2 in self.stop_rows:
                if abs(x1 - ex) > radius or abs(y1 - ey) > radius:
                    continue
                state = snap.tls.get(tls, "")
                colour = TL_COLOURS.get(state[link].lower() if link < len(state) else "")
                if colour is None:
                    continue
                d1x, d1y, d2x, d2y = x1 - ex, y1 - ey, x2 - ex, y2 - ey
                p1 = (int(cx - k * (c * d1y - s * d1x)), int(cy - k * (c * d1x + s * d1y)))
                p2 = (int(cx - k * (c * d2y - s * d2x)), int(cy - k * (c * d2x + s * d2y)))
                cv2.line(img, p1, p2, colour, width, cv2.LINE_8, SHIFT)
        if route_ahead is not None and len(route_ahead) > 1:
            a = np.array([[k * s, -k * c], [-k * c, -k * s]])
            b = np.array([cx - k * (s * ex - c * ey), cy + k * (c * ex + s * ey)])
            px = (route_ahead @ a.T + b).astype(np.int32)
            cv2.polylines(img, [px], False, PALETTE["route"], width, cv2.LINE_8, SHIFT)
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
        for kls, quads in enumerate(polys):
            if quads:
                # one (N, 4, 2) array draws every quad of the class in one call
                quad_array: Any = np.array(quads, np.int32)
                cv2.fillPoly(img, quad_array, CLASS_COLOURS[kls], cv2.LINE_8, SHIFT)
        cv2.fillPoly(img, [self.ego_poly], PALETTE["ego"], cv2.LINE_8, SHIFT)
        return img

    def _static_layer(self, ex: float, ey: float, c: float, s: float) -> np.ndarray:
        """The town raster around the ego, rotated into the heading-up frame."""
        cfg, t, ppm = self.cfg, self.town, self.cfg.pixels_per_m
        # crop the window around the ego, then rotate it
        u, v = int((ex - t.x0) * ppm) - self.half_win, int((t.y1 - ey) * ppm) - self.half_win
        u0, v0 = max(u, 0), max(v, 0)
        window = t.image[v0 : v + 2 * self.half_win, u0 : u + 2 * self.half_win]
        if window.size == 0:  # far outside the town
            window = t.image[:1, :1]
        ax, ay = ppm * (t.x0 - ex) + u0, ppm * (t.y1 - ey) - v0
        m = np.array([[s, c, self.centre + s * ax - c * ay], [-c, s, self.row - c * ax - s * ay]])
        return cv2.warpAffine(
            window,
            m,
            (cfg.size, cfg.size),
            flags=cv2.INTER_NEAREST,
            borderMode=cv2.BORDER_CONSTANT,
            borderValue=PALETTE["offroad"],
        )
