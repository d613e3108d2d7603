"""Action repeat (training/repeat.py) on the real env: held actions, summed rewards in both
annotation modes, env-step training logs, and a trained policy that holds its actions."""

from __future__ import annotations

import gymnasium as gym
import numpy as np
import pandas as pd
import pytest
from stable_baselines3.common.vec_env import DummyVecEnv

from drivevlm_sumo.errors import ConfigError
from drivevlm_sumo.policies import TrainedPolicy
from drivevlm_sumo.training.annotation import AnnotatedReplayBuffer, PendingRewards, RewardAnnotator
from drivevlm_sumo.training.config import TrainConfig
from drivevlm_sumo.training.repeat import ActionRepeat, RepeatedPending
from drivevlm_sumo.training.train import train

K = 3
MAX_STEPS = 70  # not a multiple of K: the last held action is cut by the time limit


def _env(deferred: bool):
    return gym.make(
        "DriveVLMSumo-v0",
        town="town02",
        density="regular",
        reward="drivevlm",
        max_steps=MAX_STEPS,
        deferred_reward=deferred,
        disable_env_checker=True,
    )


def _actions(n: int) -> np.ndarray:
    rng = np.random.default_rng(1)
    return np.stack([rng.uniform(-0.3, 0.3, n), rng.uniform(0.2, 1.0, n)], axis=1).astype(
        np.float32
    )


def test_a_held_action_is_k_env_steps_with_their_rewards_summed():
    actions = _actions(40)
    plain = _env(deferred=False)
    plain.reset(seed=11)
    expected = []  # (summed reward, env steps, last obs, done) per decision
    for a in actions:
        total, n, done = 0.0, 0, False
        for _ in range(K):
            obs, r, term, trunc, _ = plain.step(a)
            total, n = total + r, n + 1
            if term or trunc:
                done = True
                break
        expected.append((total, n, obs, done))
        if done:
            break
    plain.close()

    held = ActionRepeat(_env(deferred=False), K)
    held.reset(seed=11)
    try:
        for a, (total, n, obs_ref, done_ref) in zip(actions, expected, strict=False):
            obs, r, term, trunc, info = held.step(a)
            assert len(info["repeat_infos"]) == n
            assert r == pytest.approx(total, abs=1e-6)
            np.testing.assert_array_equal(obs["bev"], obs_ref["bev"])
            np.testing.assert_array_equal(obs["ego_state"], obs_ref["ego_state"])
            assert (term or trunc) == done_ref
            assert [s["step"] for s in info["repeat_infos"]] == sorted(
                s["step"] for s in info["repeat_infos"]
            )
            if term or trunc:
                break
    finally:
        held.close()
    assert expected[-1][3], "the drive crosses the episode's end"
    if sum(n for _, n, _, _ in expected) == MAX_STEPS:  # ended by the time limit
        assert expected[-1][1] == MAX_STEPS % K


def test_held_steps_are_annotated_as_the_sum_of_their_synchronous_rewards():
    actions = _actions(60)
    sync = DummyVecEnv([lambda: ActionRepeat(_env(deferred=False), K)])
    sync.seed(3)
    sync.reset()
    expected, ends = [], 0
    for a in actions:
        _, r, done, _ = sync.step(a[None])
        expected.append(float(r[0]))
        ends += int(done[0])
    sync.close()
    assert ends >= 1

    venv = PendingRewards(DummyVecEnv([lambda: ActionRepeat(_env(deferred=True), K)]))
    venv.seed(3)
    buffer = AnnotatedReplayBuffer(500, venv.observation_space, venv.action_space, "cpu")
    annotator = RewardAnnotator("drivevlm", None, n_envs=1, delta=10)
    buffer.attach(venv, annotator)
    seen_groups = []
    try:
        obs = venv.reset()
        for a in actions:
            new_obs, rewards, dones, infos = venv.step(a[None])
            seen_groups.append(venv.pending[0])
            buffer.add(obs, new_obs, a[None], rewards, dones, infos)
            obs = new_obs
        annotator.flush()
    finally:
        annotator.close()
        venv.close()
    assert all(isinstance(g, RepeatedPending) for g in seen_groups)
    assert {len(g.steps) for g in seen_groups} >= {K}
    n = len(actions)
    np.testing.assert_allclose(buffer.rewards[:n, 0], np.float32(expected), rtol=0, atol=1e-5)


def test_a_run_with_action_repeat_logs_env_steps_and_its_policy_holds_actions(tmp_path):
    cfg = TrainConfig(
        reward="drivevlm",
        density="empty",
        total_steps=60,
        checkpoint_every=60,
        max_episode_steps=40,
        action_repeat=2,
        algo_kwargs={
            "learning_starts": 16,
            "batch_size": 8,
            "buffer_size": 500,
            "train_freq": 8,
            "gradient_steps": 1,
            "net_arch": [16, 16],
        },
    )
    train(cfg, tmp_path / "run", progress=False)
    log = pd.read_csv(tmp_path / "run" / "training_episodes.csv")
    timed_out = log[log["termination_reason"] == "time_limit"]
    # 60 decisions of 2 env steps: an episode of the 40-step limit is 40 env steps and 20
    # of SB3's steps (decisions)
    assert len(timed_out) >= 2 and (timed_out["steps"] == 40).all()
    assert (np.diff(timed_out["total_steps"]) % 20 == 0).all()

    policy = TrainedPolicy(tmp_path / "run")
    assert policy.action_repeat == 2
    env = _env(deferred=False)
    env.reset(seed=5)
    try:
        actions = []
        for _ in range(10):
            a = policy(env)
            actions.append(a.copy())
            env.step(a)
    finally:
        env.close()
    for j in range(0, 10, 2):
        np.testing.assert_array_equal(actions[j], actions[j + 1])


def test_a_bad_action_repeat_is_named():
    for bad in (0, -2, 1.5, True):
        with pytest.raises(ConfigError, match="action_repeat"):
            TrainConfig(action_repeat=bad)
    with pytest.raises(ValueError, match="action_repeat=0"):
        ActionRepeat(_env(deferred=False), 0)


def test_vec_env_of_one_repeated_env_is_made_by_the_training_config():
    from drivevlm_sumo.training.train import make_vec_env

    venv = make_vec_env(TrainConfig(density="empty", action_repeat=4, annotation="sync"))
    try:
        venv.reset()
        _, _, _, infos = venv.step(np.zeros((1, 2), dtype=np.float32))
        assert len(infos[0]["repeat_infos"]) == 4
    finally:
        venv.close()
