"""The asynchronous reward-annotation pipeline (§3.5.2, Appendix E) on the real env."""

from __future__ import annotations

import pickle
from functools import partial

import gymnasium as gym
import numpy as np
import pytest
import torch
from stable_baselines3.common.vec_env import DummyVecEnv

from drivevlm_sumo.errors import ConfigError
from drivevlm_sumo.training.annotation import (
    AnnotatedReplayBuffer,
    AnnotatedRolloutBuffer,
    PendingRewards,
    RewardAnnotator,
)
from drivevlm_sumo.training.buffer_io import load_buffer
from drivevlm_sumo.training.config import TrainConfig
from drivevlm_sumo.training.train import train


def _env(deferred: bool, reward: str = "drivevlm"):
    return gym.make(
        "DriveVLMSumo-v0",
        town="town02",
        density="regular",
        reward=reward,
        max_steps=70,
        deferred_reward=deferred,
        disable_env_checker=True,
    )


def _venv(deferred: bool, reward: str = "drivevlm") -> DummyVecEnv:
    venv = DummyVecEnv([partial(_env, deferred, reward)])
    venv.seed(3)
    return venv


def _actions(n: int) -> np.ndarray:
    rng = np.random.default_rng(0)
    steer = rng.uniform(-0.4, 0.4, n)
    throttle = rng.uniform(0.0, 1.0, n)  # forward: episodes end by time or collision
    return np.stack([steer, throttle], axis=1).astype(np.float32)[:, None, :]


def _fill(buffer, venv: PendingRewards, annotator: RewardAnnotator, actions) -> list[int]:
    obs = venv.reset()
    backlog = []
    for a in actions:
        new_obs, rewards, dones, infos = venv.step(a)
        assert np.all(rewards == 0.0)  # the algorithm sees only the placeholder
        buffer.add(obs, new_obs, a, rewards, dones, infos)
        backlog.append(annotator.backlog)
        obs = new_obs
    return backlog


def test_async_annotation_gives_the_synchronous_rewards_and_keeps_up():
    n = 200
    actions = _actions(n)
    sync = _venv(deferred=False)
    sync.reset()
    expected, ends = [], 0
    for a in actions:
        _, r, done, _ = sync.step(a)
        expected.append(float(r[0]))
        ends += int(done[0])
    sync.close()
    assert ends >= 2  # the run crosses episode boundaries (per-episode shaping state)

    venv = PendingRewards(_venv(deferred=True))
    buffer = AnnotatedReplayBuffer(1000, venv.observation_space, venv.action_space, "cpu")
    annotator = RewardAnnotator("drivevlm", None, n_envs=1, delta=10)
    buffer.attach(venv, annotator)
    try:
        backlog = _fill(buffer, venv, annotator, actions)
        # the worker keeps up at Delta = 10 with ground truth: the backlog never grows
        # past a couple of batches
        assert max(backlog) <= 30, max(backlog)
        annotator.flush()
        stats = annotator.stats()
    finally:
        annotator.close()
        venv.close()
    assert buffer.n_ready == n and buffer.ready[:n, 0].all()
    np.testing.assert_allclose(buffer.rewards[:n, 0], np.float32(expected), rtol=0, atol=1e-7)
    assert stats["annotation/annotated"] == n
    assert 0 <= stats["annotation/lag_steps_mean"] <= stats["annotation/lag_steps_max"] <= 30
    assert "reward/r_static" in stats and "reward/gate" in stats


def test_the_learner_samples_only_annotated_transitions():
    venv = PendingRewards(_venv(deferred=True))
    buffer = AnnotatedReplayBuffer(500, venv.observation_space, venv.action_space, "cpu")
    annotator = RewardAnnotator("drivevlm", None, n_envs=1, delta=10_000)  # never on its own
    buffer.attach(venv, annotator)
    try:
        actions = _actions(50)
        obs = venv.reset()
        for t, a in enumerate(actions):
            new_obs, rewards, dones, infos = venv.step(a)
            buffer.add(obs, new_obs, a, rewards, dones, infos)
            obs = new_obs
            if t == 0:
                with pytest.raises(RuntimeError, match="no reward-annotated transition"):
                    buffer.sample(8)
            if t == 29:
                annotator.flush()  # the first 30 annotated, the last 20 still NaN
        assert buffer.n_ready == 30 and np.isnan(buffer.rewards[30:50, 0]).all()
        for _ in range(200):
            batch = buffer.sample(16)
            assert np.isfinite(batch.rewards.numpy()).all()
        assert buffer.ready_indices().max() == 29
    finally:
        annotator.close()  # annotates what is left
        venv.close()
    assert buffer.n_ready == 50
    # the sampler's own guard: a transition without its reward is refused
    with pytest.raises(FloatingPointError):
        buffer.rewards[40, 0] = np.nan
        buffer._get_samples(np.array([40]), np.array([0]))


def test_next_observations_come_from_the_following_slot_or_the_terminal_one():
    venv = PendingRewards(_venv(deferred=True))
    buffer = AnnotatedReplayBuffer(1000, venv.observation_space, venv.action_space, "cpu")
    annotator = RewardAnnotator("drivevlm", None, n_envs=1, delta=10, threaded=False)
    buffer.attach(venv, annotator)
    kept = []
    obs = venv.reset()
    for a in _actions(120):
        new_obs, rewards, dones, infos = venv.step(a)
        nxt = infos[0]["terminal_observation"] if dones[0] else new_obs
        kept.append({k: np.array(v[0] if not dones[0] else v) for k, v in nxt.items()})
        nxt_batch = {k: np.array(v)[None] for k, v in kept[-1].items()} if dones[0] else new_obs
        buffer.add(obs, nxt_batch, a, rewards, dones, infos)
        obs = new_obs
    venv.close()
    assert buffer.terminal  # at least one episode ended
    for i in (0, 5, 69, *[s for s, _ in buffer.terminal]):
        got = buffer._get_samples(np.array([i]), np.array([0]))
        for k in ("bev", "ego_state"):
            np.testing.assert_array_equal(got.next_observations[k].numpy()[0], kept[i][k])
    # the buffer round-trips through pickle (checkpoints) without its pipeline
    data = pickle.dumps(buffer)
    assert len(data) < 0.2 * buffer.observations["bev"].nbytes  # only the filled rows
    clone = pickle.loads(data)
    assert clone.source is None and clone.n_ready == buffer.n_ready == 120
    assert clone.observations["bev"].shape == buffer.observations["bev"].shape
    np.testing.assert_array_equal(clone.observations["bev"], buffer.observations["bev"])
    np.testing.assert_array_equal(clone.rewards, buffer.rewards)  # NaN past the filled rows
    got = clone._get_samples(np.array([5]), np.array([0]))
    np.testing.assert_array_equal(got.next_observations["bev"].numpy()[0], kept[5]["bev"])


def test_ppo_rollouts_are_annotated_before_advantages_with_the_bootstrap_kept():
    venv = PendingRewards(_venv(deferred=True))
    buffer = AnnotatedRolloutBuffer(
        8, venv.observation_space, venv.action_space, "cpu", gamma=0.9, gae_lambda=1.0
    )
    annotator = RewardAnnotator("drivevlm", None, n_envs=1, delta=10)
    buffer.attach(venv, annotator)
    buffer.reset()
    try:
        venv.reset()
        import torch

        for t, a in enumerate(_actions(8)):
            _, rewards, _, _ = venv.step(a)
            rewards = rewards + (0.5 if t == 3 else 0.0)  # as SB3's gamma V(terminal)
            buffer.add(
                {k: np.zeros((1, *s.shape), s.dtype) for k, s in venv.observation_space.items()},
                a,
                rewards,
                np.array([t == 0]),
                torch.zeros(1),
                torch.zeros(1),
            )
        assert not buffer.ready.all()  # 8 < Delta: the worker has not run yet
        buffer.compute_returns_and_advantage(torch.zeros(1), np.array([False]))
    finally:
        annotator.close()
        venv.close()
    assert buffer.ready.all() and np.isfinite(buffer.returns).all()
    # drivevlm rewards lie in [0, 1] (or the -10 penalty); the bootstrap was added back
    r = buffer.rewards[:, 0]
    assert 0.5 <= r[3] <= 1.5 and all(0.0 <= v <= 1.0 or v == -10.0 for v in np.delete(r, 3))
    expected = np.zeros(8)
    acc = 0.0
    for t in range(7, -1, -1):
        acc = r[t] + 0.9 * acc
        expected[t] = acc
    np.testing.assert_allclose(buffer.returns[:, 0], expected, rtol=1e-5)


SMALL = {
    "learning_starts": 32,
    "batch_size": 16,
    "buffer_size": 1000,
    "train_freq": 16,
    "gradient_steps": 2,
    "net_arch": [32, 32],
}


def test_sac_waits_for_n_warmup_annotated_transitions(tmp_path):
    common = dict(
        algo="sac",
        reward="drivevlm",
        density="empty",
        total_steps=96,
        checkpoint_every=96,
        algo_kwargs=SMALL,
        max_episode_steps=60,
    )
    never = train(TrainConfig(**common, n_warmup=10_000), tmp_path / "a", progress=False)
    assert never._n_updates == 0
    soon = train(TrainConfig(**common, n_warmup=40), tmp_path / "b", progress=False)
    assert soon._n_updates > 0
    header = (tmp_path / "b" / "progress.csv").read_text().splitlines()[0]
    for key in ("annotation/backlog", "annotation/lag_steps_mean", "annotation/ready"):
        assert key in header
    # the checkpointed buffer holds no pending reward: the annotator is flushed first
    saved = soon.replay_buffer
    load_buffer(saved, tmp_path / "b" / "checkpoints" / "model_replay_buffer_96_steps.npz")
    # (saved in the step callback, before SB3 stores that step's transition)
    assert saved.pos >= 95 and saved.n_ready == saved.pos
    assert np.isfinite(saved.rewards[: saved.pos]).all()


def test_a_synchronous_run_trains_too(tmp_path):
    cfg = TrainConfig(
        algo="sac",
        reward="drivevlm",
        density="empty",
        total_steps=64,
        checkpoint_every=64,
        algo_kwargs=SMALL,
        max_episode_steps=60,
        annotation="sync",
    )
    model = train(cfg, tmp_path, progress=False)
    assert type(model).__name__ == "WarmupSAC" and model._n_updates > 0  # not AnnotatedSAC
    assert np.isfinite(model.replay_buffer.rewards[:64]).all()


def test_a_batch_asks_the_lvlm_concurrently_and_gives_the_step_by_step_rewards():
    import time

    from helpers import ChatServer

    from drivevlm_sumo.rewards import make_reward

    server = ChatServer("SELECTION: A pedestrian is crossing the road ahead", delay_s=0.15)
    cfg = {
        "semantics": {
            "describer": "openai-lvlm",
            "detector": "oracle",  # every visible road user opens the gate
            "lvlm_base_url": server.url,
            "lvlm_concurrency": 4,
            "lvlm_retries": 0,
        }
    }
    env = gym.make(
        "DriveVLMSumo-v0",
        town="town02",
        density="regular",
        reward="drivevlm",
        reward_config=cfg,
        deferred_reward=True,
        disable_env_checker=True,
    )
    try:
        env.reset(seed=1)
        pendings = [env.step(a[0])[4]["reward_pending"] for a in _actions(12)]
        assert all(len(p.ctx.camera_window) >= 1 for p in pendings)  # images captured
        one = make_reward("drivevlm", cfg)
        t0 = time.perf_counter()
        step_by_step = [one.annotate(p) for p in pendings]
        t_seq = time.perf_counter() - t0
        asked = len(server.requests)
        assert asked >= 4  # the gate opened on some steps
        batch = make_reward("drivevlm", cfg)
        t0 = time.perf_counter()
        together = batch.annotate_batch(pendings)
        t_batch = time.perf_counter() - t0
        assert len(server.requests) == 2 * asked  # the same gated steps, asked once each
        assert [r for r, _ in together] == [r for r, _ in step_by_step]
        assert t_batch < 0.6 * t_seq
    finally:
        env.close()
        server.close()


def test_subprocess_envs_send_their_captured_steps_to_the_worker(tmp_path):
    cfg = TrainConfig(
        algo="sac",
        reward="drivevlm",
        density="regular",
        total_steps=96,
        n_envs=2,
        checkpoint_every=96,
        algo_kwargs=SMALL,
        max_episode_steps=40,
        n_warmup=32,
    )
    model = train(cfg, tmp_path, progress=False)
    buffer = model.replay_buffer
    assert buffer.n_envs == 2 and model._n_updates > 0
    stored = buffer.pos  # 48 steps of 2 envs
    assert stored == 48 and buffer.ready[:stored].all()
    assert np.isfinite(buffer.rewards[:stored]).all()
    # both envs' rewards are the DriveVLM-RL ones: in [0, 1], or the -10 penalty
    r = buffer.rewards[:stored]
    assert ((r >= 0) & (r <= 1) | (r == -10)).all()


def test_openclip_rewards_annotated_later_equal_the_synchronous_ones():
    """Images travel with the captured step: the worker's OpenCLIP sees the same BEV and
    camera frames as the env loop would have."""
    cfg = {
        "semantics": {
            "similarity": "openclip",
            "openclip_model": "ViT-S-32",
            "openclip_pretrained": None,
            "openclip_device": "cpu",
        }
    }

    def make(deferred):
        return gym.make(
            "DriveVLMSumo-v0",
            town="town02",
            density="regular",
            reward="drivevlm",
            reward_config=cfg,
            max_steps=200,
            deferred_reward=deferred,
            disable_env_checker=True,
        )

    actions = _actions(15)
    live = make(False)  # one after the other: libsumo runs one simulation per process
    try:
        live_reward = live.get_wrapper_attr("reward_fn")
        live.reset(seed=4)
        expected = [live.step(a[0])[1] for a in actions]
    finally:
        live.close()
    later = make(True)
    try:
        later.reset(seed=4)
        pendings = [later.step(a[0])[4]["reward_pending"] for a in actions]
    finally:
        later.close()
    assert pendings[-1].ctx.scene.bev is not None and len(pendings[-1].ctx.camera_window) == 4
    worker = RewardAnnotator("drivevlm", cfg, n_envs=1, threaded=False)
    worker.rewards[0].semantics = live_reward.semantics  # the same (random) CLIP weights
    got = [r for r, _ in worker.rewards[0].annotate_batch(pendings)]
    np.testing.assert_allclose(got, expected, rtol=0, atol=1e-6)
    assert len(set(np.round(got, 6))) > 1  # the images matter: not a constant


def test_inline_annotation_makes_a_run_repeat_itself(tmp_path):
    """annotation_thread=False: the same seed and config train the same weights."""
    cfg = TrainConfig(
        profile="cpu",
        density="regular",
        total_steps=160,
        checkpoint_every=160,
        max_episode_steps=60,
        annotation_thread=False,
        algo_kwargs={
            "learning_starts": 40,
            "batch_size": 8,
            "buffer_size": 500,
            "train_freq": 4,
            "net_arch": [16, 16],
        },
    )
    weights, logs = [], []
    for name in ("a", "b"):
        model = train(cfg, tmp_path / name, progress=False)
        weights.append([p.detach().clone() for p in model.policy.parameters()])
        logs.append((tmp_path / name / "training_episodes.csv").read_text())
    assert logs[0] == logs[1] and len(logs[0].splitlines()) >= 3
    for a, b in zip(*weights, strict=True):
        assert torch.equal(a, b)
    assert model.replay_buffer.n_ready == 160  # every batch of Delta = 10 annotated in step


def test_n_step_samples_sum_their_window_up_to_the_episode_end():
    n, gamma = 3, 0.9
    venv = PendingRewards(_venv(deferred=True))
    buffer = AnnotatedReplayBuffer(
        1000, venv.observation_space, venv.action_space, "cpu", n_steps=n, gamma=gamma
    )
    annotator = RewardAnnotator("drivevlm", None, n_envs=1, delta=10, threaded=False)
    buffer.attach(venv, annotator)
    try:
        _fill(buffer, venv, annotator, _actions(150))
    finally:
        venv.close()
    ends = [i for i in range(150) if buffer.dones[i, 0]]
    assert ends, "the drive crosses an episode's end"
    r, done = buffer.rewards[:, 0], buffer.dones[:, 0]
    for i in (0, 17, *[e - k for e in ends for k in (0, 1, 2)]):
        total, m = 0.0, 0
        for k in range(n):  # a plain loop: the window up to the first episode end
            total += gamma**k * float(r[i + k])
            m = k
            if done[i + k]:
                break
        got = buffer._get_samples(np.array([i]), np.array([0]))
        assert float(got.rewards[0, 0]) == pytest.approx(total, rel=1e-5)
        assert float(got.discounts[0, 0]) == pytest.approx(gamma ** (m + 1))
        # a time limit is no terminal state: SAC bootstraps from the terminal observation
        cut = buffer.timeouts[i + m, 0]
        assert float(got.dones[0, 0]) == float(done[i + m]) * (1.0 - cut)
        nxt = buffer.terminal.get((i + m, 0))
        want = nxt["bev"] if nxt is not None else buffer.observations["bev"][i + m + 1, 0]
        np.testing.assert_array_equal(got.next_observations["bev"].numpy()[0], want)
    # a window with an unannotated reward is not sampled, nor one that reaches the write head
    ready = set(buffer.ready_indices().tolist())
    assert {0, 17} <= ready and 149 not in ready and 148 not in ready
    with buffer._lock:
        buffer.ready[40, 0] = False
    ready = set(buffer.ready_indices().tolist())
    assert not ({38, 39, 40} & ready) and 41 in ready


def test_n_step_returns_need_the_annotated_buffer():
    with pytest.raises(ConfigError, match="n_steps=3 needs the annotated replay buffer"):
        TrainConfig(annotation="sync", algo_kwargs={"n_steps": 3})
    with pytest.raises(ConfigError, match="n_steps=0"):
        TrainConfig(algo_kwargs={"n_steps": 0})


def test_a_sac_run_learns_from_n_step_samples(tmp_path):
    cfg = TrainConfig(
        profile="cpu",
        density="regular",
        total_steps=120,
        checkpoint_every=120,
        max_episode_steps=50,
        algo_kwargs={
            "n_steps": 3,
            "learning_starts": 40,
            "batch_size": 8,
            "buffer_size": 500,
            "train_freq": 4,
            "net_arch": [16, 16],
        },
    )
    model = train(cfg, tmp_path / "run", progress=False)
    buffer = model.replay_buffer
    assert buffer.n_steps == 3 and buffer.gamma == pytest.approx(0.98)
    assert model._n_updates > 0
    sample = buffer.sample(8)
    assert sample.discounts is not None and (sample.discounts <= 0.98**1 + 1e-6).all()
