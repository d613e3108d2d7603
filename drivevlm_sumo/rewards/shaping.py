"""The shaping factors of Eq. 10 and the final reward of Eq. 11, shared by DriveVLM-RL and
VLM-RL. Constants are the public VLM-RL reference code's (docs/fidelity.md#drivevlm-rl)."""

from __future__ import annotations

import math
from collections import deque
from dataclasses import dataclass

from drivevlm_sumo.checked import Checked


@dataclass(frozen=True)
class ShapingConfig(Checked):
    v_max_kmh: float = 25.0
    center_max_m: float = 3.0  # f_center reaches 0 at this lateral deviation
    angle_max_deg: float = 90.0  # f_angle reaches 0 at this heading error
    stability_window: int = 30  # lateral deviations kept for f_stability
    stability_max_m: float = 0.4  # f_stability reaches 0 at this standard deviation


def f_speed(v_kmh: float, r_norm: float, v_max_kmh: float) -> float:
    """Eq. 10: speed tracking against v_desired = R_norm * v_max."""
    v_desired = r_norm * v_max_kmh
    return max(0.0, 1.0 - abs(v_kmh - v_desired) / v_max_kmh)


def f_center(lateral_m: float, max_m: float) -> float:
    return max(0.0, 1.0 - abs(lateral_m) / max_m)


def f_angle(heading_error_rad: float, max_deg: float) -> float:
    return max(0.0, 1.0 - abs(math.degrees(heading_error_rad)) / max_deg)


def f_stability(history: deque, max_m: float) -> float:
    """1 - std(recent lateral deviations) / max_m, floored at 0 (population std)."""
    n = len(history)
    if n < 2:
        return 1.0
    mean = math.fsum(history) / n
    std = math.sqrt(math.fsum((h - mean) ** 2 for h in history) / n)
    return max(0.0, 1.0 - std / max_m)


def normalise(r_combined: float, theta_min: float, theta_max: float) -> float:
    """Eq. 9: clip to [theta_min, theta_max], rescale to [0, 1]."""
    clipped = min(max(r_combined, theta_min), theta_max)
    return (clipped - theta_min) / (theta_max - theta_min)


class ShapingState:
    """The per-episode memory of the shaping factors (the lateral-deviation window)."""

    def __init__(self, cfg: ShapingConfig):
        self.cfg = cfg
        self.history: deque = deque(maxlen=cfg.stability_window)

    def reset(self) -> None:
        self.history.clear()

    def state_factors(self, lateral_m: float, heading_error_rad: float) -> dict[str, float]:
        """The factors of Eq. 10 that need no semantics (computed in the env loop)."""
        cfg = self.cfg
        self.history.append(lateral_m)
        return {
            "f_center": f_center(lateral_m, cfg.center_max_m),
            "f_angle": f_angle(heading_error_rad, cfg.angle_max_deg),
            "f_stability": f_stability(self.history, cfg.stability_max_m),
        }

    def factors(
        self, v_kmh: float, r_norm: float, lateral_m: float, heading_error_rad: float
    ) -> dict[str, float]:
        """All four factors of Eq. 10."""
        return {
            "f_speed": f_speed(v_kmh, r_norm, self.cfg.v_max_kmh),
            **self.state_factors(lateral_m, heading_error_rad),
        }
