"""Fidelity options of the env and the rewards: the step length, the penalty placement,
red lights."""

from __future__ import annotations

import numpy as np
import pytest

from drivevlm_sumo.errors import ConfigError
from drivevlm_sumo.policies import make_policy


def test_the_reference_rate_of_15_hz_steps_the_simulation_by_a_fifteenth(make_env):
    env = make_env(town="town02", density="regular", sim={"step_length_s": 1 / 15})
    env.reset(seed=0)
    for _ in range(30):
        _, _, _, _, info = env.step(np.array([0.0, 0.3]))
    # SUMO's clock counts milliseconds: 1/15 s runs as 0.067 s, and the ego integrates
    # the same step
    assert env.unwrapped.cfg.sim.step_length_s == 0.067
    assert env.unwrapped.cfg.sim.action_step_s == pytest.approx(0.201)  # 3 steps
    assert info["time_s"] == pytest.approx(30 * 0.067, abs=1e-6)
    with pytest.raises(ConfigError, match="step_length_s=0.0001 and action_step_s=0.2"):
        make_env(town="town02", sim={"step_length_s": 0.0001})


def test_the_penalty_goes_on_every_failed_terminal_step_only_when_asked(make_env):
    rewards = {}
    for placement in ("collision", "terminal"):
        env = make_env(
            town="town02",
            density="empty",
            reward="drivevlm",
            route=0,
            reward_config={"penalty_on": placement},
        )
        env.reset(seed=0)
        while True:  # full right lock: off the lane or into the kerb
            _, r, terminated, truncated, info = env.step(np.array([1.0, 0.6]))
            if terminated or truncated:
                break
        rewards[placement] = (r, info["termination_reason"])
    assert rewards["collision"][1] == rewards["terminal"][1]
    if rewards["terminal"][1] == "off_lane":
        assert rewards["terminal"][0] == -10.0 and rewards["collision"][0] >= 0.0
    else:  # a static collision: penalised either way
        assert rewards["terminal"][0] == rewards["collision"][0] == -10.0
    with pytest.raises(ConfigError, match="unknown penalty_on 'always'"):
        make_env(town="town02", reward="drivevlm", reward_config={"penalty_on": "always"})


def _red_lights(env, seed: int, ignore_lights: bool) -> tuple[int, list[bool]]:
    env.reset(seed=seed)
    policy = make_policy("autopilot", env)
    flags = []
    for _ in range(1200):
        action = policy(env)
        if ignore_lights:  # steer along at up to 25 km/h, never brake
            action = np.array([action[0], 0.6 if env.unwrapped.ego.state.speed < 7.0 else 0.0])
        _, _, terminated, truncated, info = env.step(action)
        flags.append(info["red_light"])
        if terminated or truncated:
            break
    return sum(flags), flags


@pytest.mark.slow
def test_running_a_red_light_is_recorded_once_per_crossing(make_env):
    env = make_env(town="town05", density="empty")
    runs = [_red_lights(env, seed, ignore_lights=True) for seed in range(6)]
    ran = sum(n for n, _ in runs)
    for _, flags in runs:  # one flag per crossing, never on consecutive steps
        assert not any(a and b for a, b in zip(flags, flags[1:], strict=False))
    stopped = sum(_red_lights(env, seed, ignore_lights=False)[0] for seed in range(6))
    # driving through town05's signals without braking runs reds; the autopilot waits at
    # them (one it may still run: a light that turns red when it can no longer stop)
    assert ran >= 5 and stopped <= 1
