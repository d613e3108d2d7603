"""The constants of the baseline rewards (§4.3), one frozen dataclass per baseline.

Values are those of the public VLM-RL reference code (``carla_env/rewards.py``,
``config.py``; the paper says its baselines follow it) unless a field says otherwise.
Set them with ``reward_config={"chen": {"fast_mps": 10.0}}``.
"""

from __future__ import annotations

from dataclasses import dataclass

from drivevlm_sumo.checked import Checked


@dataclass(frozen=True)
class TIRLConfig(Checked):
    collision: float = -1.0  # the only non-zero reward


@dataclass(frozen=True)
class ChenConfig(Checked):
    w_collision: float = 200.0  # times r_c = -1 on a collision
    w_speed: float = 1.0  # times the speed (m/s)
    w_fast: float = 10.0  # times r_f = -1 above fast_mps
    fast_mps: float = 8.0
    w_out: float = 1.0  # times r_o = -1 beyond out_lane_m from the lane centre
    out_lane_m: float = 4.0
    w_steer: float = 5.0  # times -steer^2
    w_lat: float = 0.2  # times r_lat = -|steer| v^2
    constant: float = -0.1


@dataclass(frozen=True)
class ASAPConfig(Checked):
    progress_per_m: float = 0.1  # 1 per 10 m driven
    arrival: float = 1.0  # on reaching a destination
    crash: float = -5.0  # on a collision (vehicles, road users, kerbs)
    overtake: float = 0.1  # per vehicle overtaken
    overtake_lateral_m: float = 1.75  # a car counts when within this of the ego's axis
    overtake_range_m: float = 30.0


@dataclass(frozen=True)
class ChatSceneConfig(Checked):
    w_collision: float = 1.0  # times r_c = -1
    w_speed: float = 1.0  # times the speed along the lane (m/s)
    w_fast: float = 10.0  # times -1 above desired_mps along the lane
    desired_mps: float = 5.5
    w_out: float = 1.0  # times -1 beyond out_lane_m
    out_lane_m: float = 4.0
    w_steer: float = 5.0  # times -steer^2
    w_lat: float = 0.2  # times -|steer| v_lon^2


@dataclass(frozen=True)
class RevolveConfig(Checked):
    collision: float = -100.0  # takes precedence, then clipped to -1
    inactivity: float = -10.0  # below inactive_mps; second precedence
    inactive_mps: float = 1.5
    w_speed: float = 2.0
    speed_window_mps: tuple[float, float] = (4.0, 6.0)
    speed_temp: float = 0.5
    w_position: float = 1.0
    position_temp: float = 0.1
    w_smooth: float = 0.5
    smooth_temp: float = 0.1
    clip: float = 1.0


@dataclass(frozen=True)
class RevolveAutoConfig(Checked):
    temp_collision: float = 5.0
    temp_inactivity: float = 10.0
    inactive_mps: float = 1.5
    temp_centering: float = 2.0
    temp_speed: float = 2.0
    speed_window_mps: tuple[float, float] = (4.0, 6.0)
    temp_smoothness: float = 1.0
    max_steering_std: float = 0.1
    view_m: float = 20.0  # the forward ray of the front-distance bonus
    clip: float = 1.0


@dataclass(frozen=True)
class VLMSRConfig(Checked):
    task: str = "A car is driving safely"
    threshold: float = 0.32  # on the similarity to the task; real CLIP scale
    success: float = 1.0
    failure: float = -1.0


@dataclass(frozen=True)
class RoboCLIPConfig(Checked):
    task: str = "A car is driving safely"
    # True: the RoboCLIP paper's sparse reward (the episode's mean similarity at its last
    # step); False: the reference code's per-step similarity
    episodic: bool = True


@dataclass(frozen=True)
class VLMRMConfig(Checked):
    task: str = "A car is driving safely"
    baseline: str = "A car"
    alpha: float = 0.5  # partial projection onto the baseline-to-task direction


@dataclass(frozen=True)
class LORDConfig(Checked):
    pass  # 1 - sim(BEV, l_neg) with RewardConfig.l_neg


BASELINE_CONFIGS = {
    "tirl": TIRLConfig,
    "chen": ChenConfig,
    "asap": ASAPConfig,
    "chatscene": ChatSceneConfig,
    "revolve": RevolveConfig,
    "revolve_auto": RevolveAutoConfig,
    "vlm_sr": VLMSRConfig,
    "roboclip": RoboCLIPConfig,
    "vlm_rm": VLMRMConfig,
    "lord": LORDConfig,
}
