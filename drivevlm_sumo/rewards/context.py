"""What a reward sees at one step: the env's observation, info and simulator state."""

from __future__ import annotations

import math
from dataclasses import dataclass, field, replace
from types import SimpleNamespace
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


class SceneRecord:
    """What the ground-truth back ends read from the env at one step, without the live
    simulator: the snapshot, the ego state and length, the step's raw detections and the
    BEV. Small and picklable; stands in for ``ctx.env`` in a detached context."""

    def __init__(self, env: Any, detections: list[dict[str, Any]] | None, bev: np.ndarray | None):
        self.snapshot = env.snapshot  # a new object every step, never changed afterwards
        self.ego = SimpleNamespace(state=env.ego.state)  # EgoState is replaced each step
        self.cfg = SimpleNamespace(ego=SimpleNamespace(length_m=env.cfg.ego.length_m))
        self._detections = detections
        self._last_bev = bev

    def detect(self) -> list[dict[str, Any]]:
        if self._detections is None:
            raise RuntimeError("this step was captured without detections")
        return self._detections

    def camera_frame(self):
        raise RuntimeError("a detached step has only the camera frames captured with it")


def detach(ctx: RewardContext, detections: bool, images: bool) -> RewardContext:
    """A copy of ``ctx`` that no longer refers to the live env (for the reward worker).

    ``detections``: keep the step's ground-truth detections (the camera's, or its quick
    pass); ``images``: keep the BEV and the camera window (copied).
    """
    env = ctx.env
    dets = None
    if detections:
        dets = ctx.detections if ctx.detections is not None else env.detect()
    bev = None
    window: list[np.ndarray] = []
    if images:
        bev = np.array(ctx.bev if ctx.bev is not None else env._last_bev)
        window = [np.array(f) for f in ctx.camera_window]
    info = {k: v for k, v in ctx.info.items() if k != "reward_pending"}
    return replace(
        ctx,
        info=info,
        env=SceneRecord(env, dets, bev),
        bev=bev,
        camera_window=window,
        detections=dets if ctx.detections is not None else None,
    )
