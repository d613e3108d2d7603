"""The picture a person looks at: BEV, camera with detection boxes, and a status strip."""

from __future__ import annotations

from pathlib import Path
from typing import Any

import cv2
import numpy as np

STRIP_H = 64
BOX_COLOUR = (255, 255, 0)
FONT = cv2.FONT_HERSHEY_SIMPLEX


def draw_detections(camera: np.ndarray, detections: list[dict[str, Any]]) -> np.ndarray:
    """A copy of the camera image with a labelled rectangle per detection."""
    img = camera.copy()
    for d in detections:
        x0, y0, x1, y1 = d["bbox"]
        cv2.rectangle(img, (x0, y0), (x1, y1), BOX_COLOUR, 1)
        if y1 - y0 < 14:
            continue  # too small to carry a readable label
        label = f"{d['cls']} {d['distance_m']:.0f}m"
        cv2.putText(img, label, (x0, max(8, y0 - 2)), FONT, 0.3, BOX_COLOUR, 1, cv2.LINE_AA)
    return img


def _bar(
    img: np.ndarray, x: int, y: int, w: int, value: float, lo: float, hi: float, label: str
) -> None:
    """A labelled horizontal bar for ``value`` on [lo, hi] (zero marked when inside)."""
    cv2.putText(img, label, (x, y + 8), FONT, 0.3, (230, 230, 230), 1, cv2.LINE_AA)
    bx, bw = x + 58, w - 58
    cv2.rectangle(img, (bx, y), (bx + bw, y + 8), (90, 90, 90), 1)
    frac = (min(max(value, lo), hi) - lo) / (hi - lo)
    zero = (0.0 - lo) / (hi - lo) if lo < 0 < hi else 0.0
    a, b = sorted((zero, frac))
    cv2.rectangle(img, (bx + int(a * bw), y + 1), (bx + int(b * bw), y + 7), (0, 200, 255), -1)


def status_strip(width: int, info: dict[str, Any], action: tuple[float, float]) -> np.ndarray:
    """Ego speed, the action and (when present) the reward terms, as text and bars."""
    img = np.full((STRIP_H, width, 3), 24, np.uint8)
    text = (
        f"t={info.get('time_s', 0):6.1f}s  step {info.get('step', 0)}  "
        f"{info.get('speed_kmh', 0):5.1f} km/h  dist {info.get('distance_m', 0):6.1f} m"
    )
    cv2.putText(img, text, (4, 12), FONT, 0.38, (255, 255, 255), 1, cv2.LINE_AA)
    event = info.get("termination_reason") or ""
    if info.get("collision"):
        event = f"collision with {info['collision']['other_class']} {event}"
    if event:
        cv2.putText(
            img, event, (width - 8 - 6 * len(event), 12), FONT, 0.38, (80, 80, 255), 1, cv2.LINE_AA
        )
    _bar(img, 4, 18, 200, action[0], -1, 1, "steer")
    _bar(img, 4, 29, 200, action[1], -1, 1, "throttle")
    _bar(img, 4, 40, 200, info.get("speed_kmh", 0.0), 0, 60, "km/h")
    terms = {
        k: v for k, v in (info.get("reward_terms") or {}).items() if isinstance(v, int | float)
    }
    first = [k for k in ("r_final", "r_static", "r_dynamic", "gate") if k in terms]
    names = first + [k for k in terms if k not in first]
    for k, name in enumerate(names[:12]):
        col, row = divmod(k, 4)
        x = 214 + col * 150
        if x + 140 > width:
            break
        _bar(img, x, 18 + 11 * row, 140, float(terms[name]), -1, 1, name[:9])
    return img


def compose_frame(
    bev: np.ndarray,
    camera: np.ndarray,
    detections: list[dict[str, Any]],
    info: dict[str, Any],
    action: tuple[float, float],
) -> np.ndarray:
    """[BEV | camera with boxes] over the status strip, as one RGB image."""
    cam = draw_detections(camera, detections)
    if cam.shape[0] != bev.shape[0]:
        scale = bev.shape[0] / cam.shape[0]
        cam = cv2.resize(
            cam, (int(cam.shape[1] * scale), bev.shape[0]), interpolation=cv2.INTER_NEAREST
        )
    top = np.hstack([bev, np.full((bev.shape[0], 2, 3), 255, np.uint8), cam])
    return np.vstack([top, status_strip(top.shape[1], info, action)])


def write_strip(frames: list, path: Path, count: int = 8) -> None:
    """A row of BEV frames sampled evenly over the run, separated by white bars."""
    idx = np.linspace(0, len(frames) - 1, min(count, len(frames))).round().astype(int)
    tiles = []
    for i in idx:
        ep, step, img = frames[i]
        tile = img.copy()
        cv2.putText(
            tile,
            f"ep{ep} t={step}",
            (4, 14),
            cv2.FONT_HERSHEY_SIMPLEX,
            0.4,
            (255, 255, 255),
            1,
            cv2.LINE_AA,
        )
        tiles += [tile, np.full((img.shape[0], 4, 3), 255, np.uint8)]
    cv2.imwrite(str(path), np.hstack(tiles[:-1])[:, :, ::-1])
