"""The gymnasium env: API checkers, determinism, resets, close, info keys, bad input."""

from __future__ import annotations

import math

import gymnasium as gym
import libsumo
import numpy as np
import psutil
import pytest
from gymnasium.utils.env_checker import check_env as gym_check_env
from stable_baselines3.common.env_checker import check_env as sb3_check_env

from drivevlm_sumo.errors import ConfigError
from drivevlm_sumo.schema import INFO_KEYS, check_info


def test_passes_gymnasiums_env_checker(make_env):
    env = make_env(town="town02", density="regular")
    gym_check_env(env.unwrapped, skip_render_check=True)


def test_passes_stable_baselines3_env_checker(make_env):
    env = make_env(town="town02", density="regular")
    sb3_check_env(env.unwrapped, warn=True)


def test_observation_keys_shapes_and_info(make_env):
    env = make_env(town="town03", density="regular")
    obs, info = env.reset(seed=0)
    assert set(obs) == {"bev", "ego_state", "waypoints"}
    assert obs["bev"].shape == (224, 224, 3) and obs["bev"].dtype == np.uint8
    assert obs["ego_state"].shape == (3,) and obs["waypoints"].shape == (15, 2)
    assert env.observation_space.contains(obs)
    obs, reward, terminated, truncated, info = env.step(np.array([0.0, 1.0], np.float32))
    assert set(INFO_KEYS) <= set(info) and check_info(info) == []
    assert env.observation_space.contains(obs)
    wp = obs["waypoints"]
    # 15 points 2 m apart along the route, starting ahead of the ego
    assert np.allclose(np.linalg.norm(np.diff(wp, axis=0), axis=1), 2.0, atol=0.15)
    assert wp[0, 0] > 0
    assert obs["ego_state"][1] == pytest.approx(1.0) and obs["ego_state"][2] > 0


def test_only_requested_observations_are_returned(make_env):
    env = make_env(town="town02", density="empty", observations=("ego_state", "waypoints"))
    obs, _ = env.reset(seed=0)
    assert set(obs) == {"ego_state", "waypoints"}


def run(make_env, seed: int, actions: np.ndarray):
    env = make_env(town="town02", density="regular")
    obs, _ = env.reset(seed=seed)
    out = [obs]
    for a in actions:
        obs, _, terminated, truncated, info = env.step(a)
        out.append(obs)
        if terminated or truncated:
            break
    return out, info


def test_same_seed_and_actions_give_identical_observations(make_env):
    actions = np.random.default_rng(5).uniform(-0.3, 1.0, size=(150, 2)) * [0.2, 1.0]
    a, info_a = run(make_env, 7, actions)
    b, info_b = run(make_env, 7, actions)
    assert len(a) == len(b) > 50
    for oa, ob in zip(a, b, strict=True):
        for k in oa:
            assert np.array_equal(oa[k], ob[k]), k
    assert info_a == info_b
    c, _ = run(make_env, 8, actions)
    assert not np.array_equal(a[1]["bev"], c[1]["bev"])


def test_fifty_resets_in_one_process_do_not_grow_memory(make_env):
    env = make_env(town="town02", density="regular")
    proc = psutil.Process()
    for i in range(10):
        env.reset(seed=i)
        env.step(env.action_space.sample())
    rss_10 = proc.memory_info().rss
    for i in range(10, 50):
        env.reset(seed=i)
        env.step(env.action_space.sample())
    growth_mb = (proc.memory_info().rss - rss_10) / 2**20
    assert growth_mb < 40, f"RSS grew {growth_mb:.0f} MB over 40 resets"


def test_close_ends_sumo(make_env):
    env = make_env(town="town02", density="empty")
    env.reset(seed=0)
    assert libsumo.isLoaded()
    env.close()
    assert not libsumo.isLoaded()


@pytest.mark.parametrize(
    "kwargs, match",
    [
        ({"town": "town07"}, "unknown town 'town07'.*town01, town02, town03, town04, town05"),
        ({"town": "/nowhere/x.net.xml"}, "network file '/nowhere/x.net.xml' does not exist"),
        ({"town": "town02", "density": "busy"}, "unknown density 'busy'.*empty, regular, dense"),
        (
            {"town": "town02", "observations": ("bev", "lidar")},
            "unknown observation 'lidar'.*bev, ego_state, waypoints",
        ),
        ({"town": "town02", "reward": "nonsense"}, "unknown reward 'nonsense'"),
        ({"town": "town02", "route": 12}, "route 12 is not 'random' or a test-route index in 0..9"),
        ({"town": "town02", "ego": {"wheelbase": 3}}, "unknown ego option.*'wheelbase'"),
        ({"town": "town02", "bev": {"size": 7}}, "BEVConfig.size=7"),
    ],
)
def test_bad_configuration_is_named(kwargs, match):
    with pytest.raises(ConfigError, match=match):
        gym.make("DriveVLMSumo-v0", **kwargs)


def test_malformed_net_file_is_named(tmp_path):
    bad = tmp_path / "broken.net.xml"
    bad.write_text("<net><edge id='a'")
    with pytest.raises(ConfigError, match="broken.net.xml"):
        gym.make("DriveVLMSumo-v0", town=str(bad))


@pytest.mark.parametrize(
    "action, match",
    [([np.nan, 0.0], "NaN"), ([0.0, 2.0], "out of range"), ([0.1, 0.2, 0.3], "2 numbers")],
)
def test_bad_actions_are_named_by_step(make_env, action, match):
    env = make_env(town="town02", density="empty")
    env.reset(seed=0)
    with pytest.raises(ConfigError, match=match):
        env.unwrapped.step(np.array(action))


def test_a_second_open_env_in_the_process_is_refused_and_allowed_once_the_first_closes():
    from drivevlm_sumo.env import make_env as build

    a = build(town="town02", density="empty")
    b = build(town="town01", density="empty")
    try:
        a.reset(seed=0)
        with pytest.raises(ConfigError, match="another DriveVLMSumoEnv.*subprocesses"):
            b.reset(seed=0)
        pose = a.step([0.0, 0.5])[4]["ego_pose"]  # A is untouched by B's attempt
        assert a.step([0.0, 0.5])[4]["ego_pose"] != pose
        a.close()
        b.reset(seed=0)
        assert b.unwrapped.town == "town01" and b.step([0.0, 0.0])[4]["step"] == 1
    finally:
        a.close()
        b.close()


def test_a_sumo_fault_inside_a_step_is_one_error_that_says_reset_recovers():
    import libsumo

    from drivevlm_sumo.env import make_env as build
    from drivevlm_sumo.errors import SimulationError

    env = build(town="town02", density="regular")
    try:
        env.reset(seed=3)
        env.step([0.0, 0.5])
        libsumo.close()  # the simulation dies under the env
        with pytest.raises(SimulationError, match=r"SUMO failed at step 2.*reset\(\) starts"):
            env.step([0.0, 0.5])
        with pytest.raises(RuntimeError, match="call reset"):
            env.step([0.0, 0.5])
        env.reset(seed=3)
        assert env.step([0.0, 0.5])[4]["step"] == 1
    finally:
        env.close()


def test_values_that_used_to_slip_through_are_named_at_construction(tmp_path):
    from drivevlm_sumo.config import EgoConfig, LongTailConfig
    from drivevlm_sumo.env import make_env as build
    from drivevlm_sumo.rewards import make_reward
    from drivevlm_sumo.sim.ego import validate_action
    from drivevlm_sumo.training.config import TrainConfig, load_scenario

    cases = [
        (lambda: build(town="town02", bev=5), "bev must be a mapping of BEVConfig fields"),
        (lambda: make_reward("drivevlm", {"alpha": "x"}), r"RewardConfig.alpha='x' must be"),
        (lambda: make_reward("drivevlm", {"alpha": math.nan}), "alpha=nan must be a finite"),
        (lambda: make_reward("drivevlm", {"penalty": "x"}), "penalty='x' must be a finite"),
        (lambda: EgoConfig(max_accel=math.inf), "max_accel=inf must be a finite number"),
        (lambda: LongTailConfig(ahead_m=[3, "x"]), "ahead_m=.*must be a list"),
        (lambda: TrainConfig(algo_kwargs={"batch_size": "abc"}), "batch_size='abc' must be an"),
        (lambda: TrainConfig(features={"bev_dim": -3}), "bev_dim=-3 must be an integer >= 0"),
        (lambda: validate_action([True, 0.0]), "action must be 2 numbers"),
        (lambda: validate_action(np.array([1j, 0.0])), "action must be 2 numbers"),
    ]
    for make, message in cases:
        with pytest.raises(ConfigError, match=message):
            make()
    empty = tmp_path / "empty.yaml"
    empty.write_text("")
    with pytest.raises(ConfigError, match="is empty"):
        load_scenario(empty)


def test_spawn_points_that_do_not_fit_the_net_are_refused(tmp_path):
    import json
    import shutil

    from drivevlm_sumo.env import DriveVLMSumoEnv
    from drivevlm_sumo.nets.registry import town_files

    files = town_files("town02")
    net = tmp_path / "town02.net.xml"
    shutil.copy(files.net, net)
    shutil.copy(files.routes, tmp_path / "routes.json")
    (tmp_path / "spawn_points.json").write_text("[]")
    with pytest.raises(ConfigError, match="holds no spawn points"):
        DriveVLMSumoEnv(town=str(net))
    points = json.loads(files.spawn_points.read_text())
    points[3]["lane"] = "nowhere_0"
    (tmp_path / "spawn_points.json").write_text(json.dumps(points))
    with pytest.raises(ConfigError, match=r"point 3 is on lane 'nowhere_0'"):
        DriveVLMSumoEnv(town=str(net))
