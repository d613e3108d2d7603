"""Ego-centred, heading-up semantic bird's-eye view (SPEC §5).

The static layers (road, sidewalks, crosswalks, lane markings) come from the cached town
raster, rotated into the ego frame with one ``warpAffine``; per step only the dynamic
layers are drawn: traffic-light states at the stop lines, the planned route, the actors
(one colour per class) and the ego.
"""

from __future__ import annotations

import math

import cv2
import numpy as np

from drivevlm_sumo.config import ACTOR_CLASSES, BEVConfig
from drivevlm_sumo.render.town_map import PALETTE, TownMap
from drivevlm_sumo.sim.snapshot import Snapshot

SHIFT = 2  # cv2 fixed-point bits for sub-pixel drawing
cv2.setNumThreads(1)  # per-call thread wake-ups cost more than 224 x 224 images gain
TL_COLOURS = {"r": PALETTE["tl_red"], "y": PALETTE["tl_yellow"], "g": PALETTE["tl_green"]}
CLASS_COLOURS = [PALETTE[c] for c in ACTOR_CLASSES]
CORNER_SIGNS = np.array([1 + 1j, 1 - 1j, -1 - 1j, -1 + 1j])  # FL, FR, RR, RL
MIN_DRAWN_M = 0.8  # pedestrians would be a pixel wide otherwise


class BEVRenderer:
    def __init__(self, town: TownMap, cfg: BEVConfig, ego_size: tuple[float, float]):
        if abs(town.ppm - cfg.pixels_per_m) > 1e-9:
            raise ValueError("town raster and BEV must share pixels_per_m")
        self.town = town
        self.cfg = cfg
        self.centre = cfg.size / 2.0
        self.radius = cfg.size / cfg.pixels_per_m * 0.75  # half-diagonal, metres
        self.half_win = int(np.ceil(cfg.size * 0.7072)) + 2  # pixels, covers any rotation
        st = town.stop_lines
        self.stop_ab = np.array([[s.a, s.b] for s in st]).reshape(-1, 2, 2)
        self.stop_mid = self.stop_ab.mean(axis=1) if len(st) else np.zeros((0, 2))
        self.stop_keys = [(s.tls, s.link) for s in st]
        h = cfg.size / 2.0
        L, W = ego_size[0] * cfg.pixels_per_m / 2, ego_size[1] * cfg.pixels_per_m / 2
        self.ego_poly = np.round(np.array([[h - W, h - L], [h + W, h - L], [h + W, h + L],
                                           [h - W, h + L]]) * (1 << SHIFT)).astype(np.int32)

    def world_to_bev(self, pts: np.ndarray, xy: np.ndarray, yaw: float) -> np.ndarray:
        """World points (..., 2) to BEV pixel (col, row); the ego looks up the image."""
        c, s = math.cos(yaw), math.sin(yaw)
        d = np.asarray(pts, dtype=float) - xy
        xe = c * d[..., 0] + s * d[..., 1]
        ye = -s * d[..., 0] + c * d[..., 1]
        ppm = self.cfg.pixels_per_m
        return np.stack([self.centre - ppm * ye, self.centre - ppm * xe], axis=-1)

    def render(self, xy: np.ndarray, yaw: float, snap: Snapshot,
               route_ahead: np.ndarray | None) -> np.ndarray:
        cfg, t = self.cfg, self.town
        c, s = math.cos(yaw), math.sin(yaw)
        ppm = cfg.pixels_per_m
        # crop the window around the ego first: a contiguous copy stays cache-friendly,
        # where rotating straight out of the whole town raster misses the cache per pixel
        u, v = int((xy[0] - t.x0) * ppm) - self.half_win, int((t.y1 - xy[1]) * ppm) - self.half_win
        u0, v0 = max(u, 0), max(v, 0)
        window = t.image[v0: v + 2 * self.half_win, u0: u + 2 * self.half_win]
        if window.size == 0:  # far outside the town
            window = t.image[:1, :1]
        ax, ay = ppm * (t.x0 - xy[0]) + u0, ppm * (t.y1 - xy[1]) - v0
        m = np.array([[s, c, self.centre + s * ax - c * ay],
                      [-c, s, self.centre - c * ax - s * ay]])
        img = cv2.warpAffine(window, m, (cfg.size, cfg.size),
                             flags=cv2.INTER_NEAREST, borderMode=cv2.BORDER_CONSTANT,
                             borderValue=PALETTE["offroad"])
        # world -> fixed-point BEV pixels, as one affine map
        k = ppm * (1 << SHIFT)
        cx = self.centre * (1 << SHIFT)
        a = np.array([[k * s, -k * c], [-k * c, -k * s]])
        b = np.array([cx - k * (s * xy[0] - c * xy[1]), cx + k * (c * xy[0] + s * xy[1])])
        width = max(1, int(ppm * 0.5))
        if len(self.stop_mid) and snap.tls:
            near = np.flatnonzero(np.abs(self.stop_mid - xy).max(axis=1) < self.radius)
            if len(near):
                seg = (self.stop_ab[near] @ a.T + b).astype(np.int32)
                for j, i in enumerate(near.tolist()):
                    tls, link = self.stop_keys[i]
                    state = snap.tls.get(tls, "")
                    colour = TL_COLOURS.get(state[link].lower() if link < len(state) else "")
                    if colour is not None:
                        cv2.line(img, tuple(seg[j, 0]), tuple(seg[j, 1]), colour, width,
                                 cv2.LINE_8, SHIFT)
        if route_ahead is not None and len(route_ahead) > 1:
            px = (route_ahead @ a.T + b).astype(np.int32)
            cv2.polylines(img, [px], False, PALETTE["route"], width, cv2.LINE_8, SHIFT)
        if len(snap.ids):
            near = np.flatnonzero(np.abs(snap.xy - xy).max(axis=1) < self.radius)
            if len(near):
                # corners as complex numbers: centre + heading * (half-length, half-width)
                size = np.maximum(snap.size[near], MIN_DRAWN_M) * 0.5
                local = (size[:, :1] * CORNER_SIGNS.real + 1j * size[:, 1:] * CORNER_SIGNS.imag)
                centre = snap.xy[near, 0] + 1j * snap.xy[near, 1]
                corners = centre[:, None] + np.exp(1j * snap.yaw[near])[:, None] * local
                pts = np.stack([corners.real, corners.imag], axis=-1) @ a.T + b
                polys = pts.astype(np.int32)
                cls = snap.cls[near]
                for kls in range(len(CLASS_COLOURS)):
                    sel = cls == kls
                    if sel.any():
                        cv2.fillPoly(img, list(polys[sel]), CLASS_COLOURS[kls], cv2.LINE_8, SHIFT)
        cv2.fillPoly(img, [self.ego_poly], PALETTE["ego"], cv2.LINE_8, SHIFT)
        return img
