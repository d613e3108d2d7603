"""The env's observations (docs/simulation.md#observations): their spaces, built from the
env's configuration alone (a policy's network is built from them without a simulation),
and the vectors made from the ego's state and route each step. The BEV and the camera
are drawn by ``render/``."""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from typing import Any

import numpy as np
from gymnasium import spaces

from drivevlm_sumo.config import (
    DEFAULT_OBSERVATIONS,
    OBSERVATION_KEYS,
    BEVConfig,
    CameraConfig,
    EgoConfig,
    EnvConfig,
    check_observation_keys,
    typed,
)
from drivevlm_sumo.render.bev import MASK_LAYERS
from drivevlm_sumo.sim.route import N_WAYPOINTS

__all__ = ["DEFAULT_OBSERVATIONS", "OBSERVATION_KEYS", "check_observation_keys"]
WAYPOINT_LIMIT_M = 60.0
# the "standing" observation: seconds the ego has been below the stuck speed, up to the
# paper's stuck limit (§4.1.4, 90 s); the same bound in training and testing, whatever a
# run's own stuck_time_s (docs/training.md#the-standing-observation)
STANDING_LIMIT_S = 90.0


def observation_spaces(cfg: EnvConfig, keys: Sequence[str]) -> spaces.Dict:
    """The Dict space of the observations ``keys`` under ``cfg``."""
    size = cfg.bev.size
    channels = 3 if cfg.bev.mode == "rgb" else len(MASK_LAYERS)
    cam = cfg.camera
    every: dict[str, spaces.Space] = {
        "bev": spaces.Box(0, 255, shape=(size, size, channels), dtype=np.uint8),
        "ego_state": spaces.Box(
            np.array([-1.0, -1.0, 0.0], np.float32),
            np.array([1.0, 1.0, cfg.ego.max_speed_kmh], np.float32),
            dtype=np.float32,
        ),
        "waypoints": spaces.Box(
            -WAYPOINT_LIMIT_M, WAYPOINT_LIMIT_M, shape=(N_WAYPOINTS, 2), dtype=np.float32
        ),
        "camera": spaces.Box(0, 255, shape=(cam.height, cam.width, 3), dtype=np.uint8),
        "standing": spaces.Box(0.0, STANDING_LIMIT_S, shape=(1,), dtype=np.float32),
    }
    return spaces.Dict({k: every[k] for k in check_observation_keys(keys)})


def observation_space_of(env_kwargs: Mapping[str, Any]) -> spaces.Dict:
    """The observation space of an env made with ``env_kwargs`` (a run's), no SUMO started."""
    cfg = EnvConfig(
        ego=typed(EgoConfig, env_kwargs.get("ego"), "ego"),
        bev=typed(BEVConfig, env_kwargs.get("bev"), "bev"),
        camera=typed(CameraConfig, env_kwargs.get("camera"), "camera"),
    )
    return observation_spaces(cfg, env_kwargs.get("observations") or DEFAULT_OBSERVATIONS)


def ego_state_vector(steer: float, throttle: float, speed_ms: float, ego: EgoConfig) -> np.ndarray:
    """``ego_state``: steering and throttle/brake in [-1, 1], speed in km/h."""
    return np.array([steer, throttle, min(speed_ms * 3.6, ego.max_speed_kmh)], np.float32)


def waypoints_vector(waypoints: np.ndarray) -> np.ndarray:
    """``waypoints``: the next route points in the ego frame, within the space's bounds."""
    return np.clip(waypoints, -WAYPOINT_LIMIT_M, WAYPOINT_LIMIT_M)


def standing_vector(standing_s: float) -> np.ndarray:
    """``standing``: seconds below the stuck speed, up to ``STANDING_LIMIT_S``."""
    return np.array([min(standing_s, STANDING_LIMIT_S)], np.float32)
