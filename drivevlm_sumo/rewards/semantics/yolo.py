"""Attentional-gate detector from an ultralytics YOLO model (optional extra `yolo`).

Weights come from a local file only (nothing is downloaded); detections are mapped to the
same dicts as the ground-truth camera's (COCO class names, pixel boxes)."""

from __future__ import annotations

from pathlib import Path
from typing import Any

from drivevlm_sumo.errors import ConfigError


class YoloDetector:
    name = "yolo"
    needs_images = True

    def __init__(self, weights: str | None, confidence: float = 0.25):
        if not weights or not Path(weights).is_file():
            raise ConfigError(
                f"the yolo detector needs a local weights file; {weights!r} does not exist"
            )
        try:
            from ultralytics import YOLO
        except ImportError as exc:
            raise ConfigError(
                f"the yolo detector needs `pip install drivevlm-sumo[yolo]` ({exc})"
            ) from None
        self.model = YOLO(weights)
        self.confidence = confidence

    def detect(self, ctx) -> list[dict[str, Any]]:
        frame = ctx.camera_window[-1] if ctx.camera_window else ctx.scene.camera()
        result = self.model.predict(frame, conf=self.confidence, verbose=False)[0]
        names = result.names
        out = []
        for box, cls in zip(result.boxes.xyxy.tolist(), result.boxes.cls.tolist(), strict=True):
            x0, y0, x1, y1 = (int(v) for v in box)
            out.append(
                {
                    "cls": names[int(cls)],
                    "bbox": (x0, y0, x1, y1),
                    "distance_m": float("nan"),
                    "actor_id": "",
                    "visible_fraction": 1.0,
                }
            )
        return out
