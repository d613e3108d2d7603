"""Pseudo front camera (docs/simulation.md): a pinhole camera at the ego's driver position.

The ground (road, lane markings, sidewalks, crosswalks: the town raster) is one
perspective warp of the cached top-down map through the ground-plane homography; above
the horizon is sky. Every actor within range is a shaded 3-D box of its class's size and
colour, drawn far to near and clipped at the near plane; traffic lights are boxes at the
stop lines in their current colour. An id buffer drawn in the same order tells which
pixels each actor owns, so every detection carries its visible fraction after occlusion.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass
from typing import Any

import cv2
import numpy as np

from drivevlm_sumo.actors import CLASSES, MIN_DRAWN_CAMERA_M
from drivevlm_sumo.config import CameraConfig
from drivevlm_sumo.render.town_map import PALETTE, TownMap
from drivevlm_sumo.sim.snapshot import Snapshot

SKY = (150, 190, 235)
COCO_NAMES = tuple(c.coco for c in CLASSES)  # per snapshot class
CLASS_HEIGHT = tuple(c.height_m for c in CLASSES)  # metres, riders included
CLASS_COLOURS = [c.colour for c in CLASSES]
TL_COLOURS = {"r": PALETTE["tl_red"], "y": PALETTE["tl_yellow"], "g": PALETTE["tl_green"]}
MAX_BOXES = 255  # nearest boxes kept (id 0 is "no actor")
TL_BOX = (0.4, 0.4, 2.6, 3.6)  # length, width, bottom and top height (m) of a signal head
# box faces as corner indices (bottom 0-3: FL, FR, RR, RL; top 4-7 above them), outward
# normal in the box frame (forward, left, up), and shading
FACES = (
    ((4, 5, 6, 7), (0.0, 0.0, 1.0), 1.0),  # top
    ((0, 1, 5, 4), (1.0, 0.0, 0.0), 0.85),  # front
    ((2, 3, 7, 6), (-1.0, 0.0, 0.0), 0.85),  # rear
    ((3, 0, 4, 7), (0.0, 1.0, 0.0), 0.7),  # left
    ((1, 2, 6, 5), (0.0, -1.0, 0.0), 0.7),  # right
)


@dataclass
class Box:
    """A box to draw: centre on the ground, heading, size, colour and what it is."""

    x: float
    y: float
    yaw: float
    length: float
    width: float
    z0: float
    z1: float
    colour: tuple[int, int, int]
    cls: str
    actor_id: str
    distance: float


class CameraRenderer:
    """Renders the camera image and its ground-truth detections for an ego pose."""

    def __init__(self, town: TownMap, cfg: CameraConfig):
        self.town = town
        self.cfg = cfg
        w, h = cfg.width, cfg.height
        self.f = (w / 2) / math.tan(math.radians(cfg.fov_deg) / 2)
        self.cx, self.cy = w / 2, h / 2
        self.pitch = math.radians(cfg.pitch_deg)
        # rows above the horizon (and a pixel of margin) are sky
        self.horizon = int(math.floor(self.cy - self.f * math.tan(self.pitch))) + 1
        self.stop_rows = [(sl.tls, sl.link, *sl.b) for sl in town.stop_lines]
        self.half_win = int(cfg.range_m * town.ppm) + 2
        # generous: the vertical field of view can exceed the horizontal one
        self.half_fov_tan = max(w, h) / 2 / self.f

    # ------------------------------------------------------------------ geometry
    def camera_pose(self, ex: float, ey: float, eyaw: float) -> tuple[float, float, float]:
        c, s = math.cos(eyaw), math.sin(eyaw)
        return ex + self.cfg.forward_m * c, ey + self.cfg.forward_m * s, eyaw

    def to_camera(self, pts: np.ndarray, pose: tuple[float, float, float]) -> np.ndarray:
        """World points (..., 3) to camera coordinates (x right, y down, z forward)."""
        px, py, yaw = pose
        c, s = math.cos(yaw), math.sin(yaw)
        dx, dy, dz = pts[..., 0] - px, pts[..., 1] - py, pts[..., 2] - self.cfg.height_m
        fwd, left = c * dx + s * dy, -s * dx + c * dy
        x, y, z = -left, -dz, fwd
        cp, sp = math.cos(self.pitch), math.sin(self.pitch)
        return np.stack([x, cp * y - sp * z, sp * y + cp * z], axis=-1)

    def project(self, cam: np.ndarray) -> np.ndarray:
        """Camera coordinates (..., 3) with z > 0 to pixel (u, v)."""
        z = cam[..., 2]
        return np.stack(
            [self.cx + self.f * cam[..., 0] / z, self.cy + self.f * cam[..., 1] / z], axis=-1
        )

    def _ground_homography(self, pose, u0: int, v0: int) -> np.ndarray:
        """3x3 map from window pixels (of the town raster) to image pixels, ground z = 0.

        Composed by hand from K, the pitch, the camera pose and the raster's pixel grid
        (nine numbers: not worth numpy's per-call overhead on the hot path).
        """
        t, ppm = self.town, self.town.ppm
        px, py, yaw = pose
        c, s = math.cos(yaw), math.sin(yaw)
        cp, sp = math.cos(self.pitch), math.sin(self.pitch)
        h = self.cfg.height_m
        # ground point (X, Y) -> camera: each row is (a, b, offset) of a X + b Y + offset
        fwd = (c, s, -(c * px + s * py))
        left = (-s, c, s * px - c * py)
        rows = (
            (-left[0], -left[1], -left[2]),  # x: right
            (-sp * fwd[0], -sp * fwd[1], cp * h - sp * fwd[2]),  # y: down, pitched
            (cp * fwd[0], cp * fwd[1], sp * h + cp * fwd[2]),
        )  # z: forward, pitched
        f, cx, cy = self.f, self.cx, self.cy
        k_rows = (
            (f * rows[0][j] + cx * rows[2][j] for j in range(3)),
            (f * rows[1][j] + cy * rows[2][j] for j in range(3)),
            (rows[2][j] for j in range(3)),
        )
        # window pixel (u, v) -> world: X = x0 + (u0 + u) / ppm, Y = y1 - (v0 + v) / ppm
        ox, oy = t.x0 + u0 / ppm, t.y1 - v0 / ppm
        out = []
        for a, b, o in (tuple(r) for r in k_rows):
            out.append((a / ppm, -b / ppm, a * ox + b * oy + o))
        return np.array(out)

    # ------------------------------------------------------------------ rendering
    def _ground(self, pose) -> np.ndarray:
        """Sky and the ground plane seen through the ground homography."""
        cfg, t = self.cfg, self.town
        ppm = t.ppm
        u = int((pose[0] - t.x0) * ppm) - self.half_win
        v = int((t.y1 - pose[1]) * ppm) - self.half_win
        u0, v0 = max(u, 0), max(v, 0)
        window = t.image[v0 : v + 2 * self.half_win, u0 : u + 2 * self.half_win]
        if window.size == 0:
            window, u0, v0 = t.image[:1, :1], 0, 0
        img = cv2.warpPerspective(
            window,
            self._ground_homography(pose, u0, v0),
            (cfg.width, cfg.height),
            flags=cv2.INTER_NEAREST,
            borderMode=cv2.BORDER_CONSTANT,
            borderValue=PALETTE["offroad"],
        )
        if self.horizon > 0:
            img[: min(self.horizon, cfg.height)] = SKY
        return img

    def boxes(self, snap: Snapshot, ex: float, ey: float, eyaw: float) -> list[Box]:
        """Actors and traffic lights within range and (roughly) inside the field of view."""
        rng = self.cfg.range_m
        px, py, _ = self.camera_pose(ex, ey, eyaw)
        c, s = math.cos(eyaw), math.sin(eyaw)
        half_fov = self.half_fov_tan

        def in_view(x: float, y: float, extent: float) -> bool:
            dx, dy = x - px, y - py
            fwd, left = c * dx + s * dy, -s * dx + c * dy
            return fwd > -extent and abs(left) < (max(fwd, 0.0) + extent) * half_fov + extent

        out = []
        for i, (x, y, z, yaw, _, k) in enumerate(snap.rows):
            d = math.hypot(x - ex, y - ey)
            length, width = _SIZES[k]
            if d > rng or not in_view(x, y, 0.5 * length + 0.5):
                continue
            out.append(
                Box(
                    x,
                    y,
                    yaw,
                    length,
                    width,
                    z,
                    z + CLASS_HEIGHT[k],
                    CLASS_COLOURS[k],
                    COCO_NAMES[k],
                    snap.ids[i],
                    d,
                )
            )
        if snap.tls:
            length, width, z0, z1 = TL_BOX
            for tls, link, x, y in self.stop_rows:
                d = math.hypot(x - ex, y - ey)
                if d > rng or not in_view(x, y, 1.0):
                    continue
                state = snap.tls.get(tls, "")
                colour = TL_COLOURS.get(state[link].lower() if link < len(state) else "")
                if colour is None:
                    continue
                out.append(
                    Box(
                        x,
                        y,
                        0.0,
                        length,
                        width,
                        z0,
                        z1,
                        colour,
                        "traffic light",
                        f"{tls}:{link}",
                        d,
                    )
                )
        return out

    def render(
        self,
        ex: float,
        ey: float,
        eyaw: float,
        snap: Snapshot,
        obstacles: Sequence[Box] = (),
    ) -> tuple[np.ndarray, list[dict[str, Any]]]:
        """The camera image and the detections of every (partly) visible actor.

        ``obstacles`` adds boxes that are not SUMO actors (static objects, test fixtures).
        """
        cfg = self.cfg
        pose = self.camera_pose(ex, ey, eyaw)
        img = self._ground(pose)
        boxes = self.boxes(snap, ex, ey, eyaw) + list(obstacles)
        boxes.sort(key=lambda b: -b.distance)  # painter's order: far to near
        boxes = boxes[-MAX_BOXES:]  # the id buffer is one byte per pixel
        ids = np.zeros((cfg.height, cfg.width), np.uint8)
        drawn: list[tuple[int, Box, list, float]] = []
        for k, box in enumerate(boxes, start=1):
            sil = self._draw_box(img, ids, k, box, pose)
            if sil is not None:
                drawn.append((k, box, sil, _area_in_image(sil, cfg.width, cfg.height)))
        detections: list[dict[str, Any]] = []
        if drawn:
            counts = cv2.calcHist([ids], [0], None, [256], [0, 256]).ravel()
            for k, box, sil, area in drawn:
                visible = int(counts[k])
                if visible == 0 or area <= 0:
                    continue
                us, vs = [p[0] for p in sil], [p[1] for p in sil]
                x0, y0 = math.floor(min(us)), math.floor(min(vs))
                x1, y1 = math.ceil(max(us)), math.ceil(max(vs))
                detections.append(
                    {
                        "cls": box.cls,
                        "bbox": (
                            max(int(x0), 0),
                            max(int(y0), 0),
                            min(int(x1), cfg.width - 1),
                            min(int(y1), cfg.height - 1),
                        ),
                        "distance_m": box.distance,
                        "actor_id": box.actor_id,
                        "visible_fraction": min(1.0, visible / area),
                    }
                )
            detections.sort(key=lambda d: d["distance_m"])
        return img, detections

    def quick_detections(
        self, ex: float, ey: float, eyaw: float, snap: Snapshot
    ) -> list[dict[str, Any]]:
        """Actor detections without drawing: each actor's image rectangle from its
        projected corners, occlusion from the column ranges of nearer actors that stand at
        least as high in the image (an interval cover, not an id buffer). Close to
        :meth:`render`'s visible fractions for this testbed's boxes, at a fraction of the
        cost; the ground-truth attentional gate uses it when the camera is not drawn.
        Traffic lights are left out (they never open the gate).
        """
        cfg = self.cfg
        px, py, cyaw = self.camera_pose(ex, ey, eyaw)
        cc, sc = math.cos(cyaw), math.sin(cyaw)
        cp, sp = math.cos(self.pitch), math.sin(self.pitch)
        f, cx, cy, h, near = self.f, self.cx, self.cy, cfg.height_m, cfg.near_m
        w_img, h_img = cfg.width, cfg.height
        rng2 = cfg.range_m**2
        half_fov = self.half_fov_tan
        rects = []
        for i, (x, y, z, yaw, _, k) in enumerate(snap.rows):
            d2 = (x - ex) ** 2 + (y - ey) ** 2
            if d2 > rng2:
                continue
            length, width = _SIZES[k]
            extent = 0.5 * length + 0.5
            dx0, dy0 = x - px, y - py
            fwd0, left0 = cc * dx0 + sc * dy0, -sc * dx0 + cc * dy0
            if fwd0 < -extent or abs(left0) > (max(fwd0, 0.0) + extent) * half_fov + extent:
                continue
            cb, sb = math.cos(yaw), math.sin(yaw)
            hl, hw = length / 2, width / 2
            ups = (z - h, z + CLASS_HEIGHT[k] - h)
            us, vs = [], []
            for a, b in ((hl, hw), (hl, -hw), (-hl, -hw), (-hl, hw)):
                dx = dx0 + cb * a - sb * b
                dy = dy0 + sb * a + cb * b
                fwd, left = cc * dx + sc * dy, -sc * dx + cc * dy
                for up in ups:
                    zc = cp * fwd - sp * up
                    if zc < near:
                        continue
                    us.append(cx - f * left / zc)
                    vs.append(cy - f * (cp * up + sp * fwd) / zc)
            if not us:
                continue
            x0, x1 = max(min(us), 0.0), min(max(us), float(w_img))
            y0, y1 = max(min(vs), 0.0), min(max(vs), float(h_img))
            if x1 > x0 and y1 > y0:
                rects.append((math.sqrt(d2), x0, x1, y0, y1, i, k))
        rects.sort()  # near to far
        detections: list[dict[str, Any]] = []
        covers: list[tuple[float, float, float]] = []  # (x0, x1, top) of nearer actors
        for dist, x0, x1, y0, y1, i, k in rects:
            spans = sorted(
                (max(a, x0), min(b, x1)) for a, b, top in covers if top <= y0 and b > x0 and a < x1
            )
            hidden, end = 0.0, x0
            for a, b in spans:
                if b > end:
                    hidden += b - max(a, end)
                    end = b
            visible = 1.0 - hidden / (x1 - x0)
            covers.append((x0, x1, y0))
            if visible <= 1e-6:
                continue
            detections.append(
                {
                    "cls": COCO_NAMES[k],
                    "bbox": (
                        int(x0),
                        int(y0),
                        min(math.ceil(x1), w_img - 1),
                        min(math.ceil(y1), h_img - 1),
                    ),
                    "distance_m": dist,
                    "actor_id": snap.ids[i],
                    "visible_fraction": visible,
                }
            )
        return detections

    def _draw_box(
        self, img: np.ndarray, ids: np.ndarray, k: int, box: Box, pose
    ) -> list[tuple[float, float]] | None:
        """Draw one box's visible faces (and its id); returns its silhouette's pixels.

        Plain Python per corner and face: a box has 8 corners and at most 3 visible faces,
        far too few for numpy's per-call overhead to pay off.
        """
        cfg = self.cfg
        px, py, cyaw = pose
        cc, sc = math.cos(cyaw), math.sin(cyaw)
        cp, sp = math.cos(self.pitch), math.sin(self.pitch)
        cb, sb = math.cos(box.yaw), math.sin(box.yaw)
        hl, hw = box.length / 2, box.width / 2
        h = cfg.height_m
        corners_world = []
        cam = []
        for z in (box.z0, box.z1):
            for a, b in ((hl, hw), (hl, -hw), (-hl, -hw), (-hl, hw)):
                wx, wy = box.x + cb * a - sb * b, box.y + sb * a + cb * b
                dx, dy = wx - px, wy - py
                fwd, left, up = cc * dx + sc * dy, -sc * dx + cc * dy, z - h
                corners_world.append((wx, wy, z))
                cam.append((-left, cp * -up - sp * fwd, sp * -up + cp * fwd))
        near = cfg.near_m
        if all(c[2] < near for c in cam):
            return None  # wholly behind the near plane
        f, cx, cy = self.f, self.cx, self.cy
        if all(c[2] >= near for c in cam):
            us = [cx + f * c[0] / c[2] for c in cam]
            if max(us) < 0 or min(us) > cfg.width:
                return None  # beside the field of view
        polys = []
        for idx, (nf, nl, nu), shade in FACES:
            nx, ny = cb * nf - sb * nl, sb * nf + cb * nl
            fx = sum(corners_world[i][0] for i in idx) / 4 - px
            fy = sum(corners_world[i][1] for i in idx) / 4 - py
            fz = sum(corners_world[i][2] for i in idx) / 4 - h
            if nx * fx + ny * fy + nu * fz >= 0:
                continue  # faces away from the camera
            pts = [cam[i] for i in idx]
            if any(p[2] < near for p in pts):
                pts = _clip_near(pts, near)
                if len(pts) < 3:
                    continue
            uv = [(cx + f * x / z, cy + f * y / z) for x, y, z in pts]
            poly = np.array([(int(u * 4), int(v * 4)) for u, v in uv], np.int32)
            colour = (
                int(box.colour[0] * shade),
                int(box.colour[1] * shade),
                int(box.colour[2] * shade),
            )
            cv2.fillConvexPoly(img, poly, colour, cv2.LINE_8, 2)
            cv2.fillConvexPoly(ids, poly, k, cv2.LINE_8, 2)
            polys.extend(uv)
        return polys or None


MIN_DRAWN_M = MIN_DRAWN_CAMERA_M  # actors.py: drawing only
_SIZES = [(max(c.length_m, MIN_DRAWN_M), max(c.width_m, MIN_DRAWN_M)) for c in CLASSES]


def _clip_near(pts: list[tuple], near: float) -> list[tuple]:
    """Sutherland-Hodgman clip of a polygon (camera coordinates) to z >= near."""
    out = []
    n = len(pts)
    for i in range(n):
        a, b = pts[i], pts[(i + 1) % n]
        a_in, b_in = a[2] >= near, b[2] >= near
        if a_in:
            out.append(a)
        if a_in != b_in:
            t = (near - a[2]) / (b[2] - a[2])
            out.append(tuple(a[j] + t * (b[j] - a[j]) for j in range(3)))
    return out


def _area_in_image(pts: list[tuple[float, float]], w: int, h: int) -> float:
    """Area (pixels) of the convex hull of ``pts`` inside the image rectangle."""
    hull = cv2.convexHull(np.array(pts, np.float32)).reshape(-1, 2)
    rect = np.array([[0, 0], [w, 0], [w, h], [0, h]], np.float32)
    area, _ = cv2.intersectConvexConvex(hull, rect)
    return float(area)
