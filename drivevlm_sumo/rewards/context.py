"""What a reward sees at one step: the env's observation, info and simulator state."""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from typing import Any

import numpy as np


@dataclass
class RewardContext:
    """One step as rewards read it (built by the reward wrapper from the env).

    ``camera_window`` holds the last K+1 camera frames (oldest first) when the semantic
    back end needs images; ``detections`` the camera's ground-truth detections when the
    camera was drawn this step (else None).
    """

    step: int
    dt: float
    info: dict[str, Any]
    action: tuple[float, float]
    prev_action: tuple[float, float]
    speed_kmh: float
    prev_speed_kmh: float
    yaw_rate: float  # rad/s
    env: Any  # the unwrapped DriveVLMSumoEnv (snapshot, ego, cameras)
    bev: np.ndarray | None = None
    camera_window: list[np.ndarray] = field(default_factory=list)
    detections: list[dict[str, Any]] | None = None

    @property
    def collision(self) -> dict[str, Any] | None:
        return self.info.get("collision")

    @property
    def lateral_m(self) -> float:
        return float(self.info["lateral_deviation_m"])

    @property
    def heading_error_rad(self) -> float:
        return float(self.info["heading_error_rad"])

    @property
    def long_accel(self) -> float:
        """m/s^2 from the speed change over the step."""
        return (self.speed_kmh - self.prev_speed_kmh) / 3.6 / self.dt

    @property
    def lat_accel(self) -> float:
        """m/s^2: speed times yaw rate."""
        return self.speed_kmh / 3.6 * self.yaw_rate


def wrap_angle(a: float) -> float:
    return (a + math.pi) % (2 * math.pi) - math.pi
