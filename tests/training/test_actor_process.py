"""The actor process (training/actor_process.py): SAC's env and acting policy in a
subprocess beside the learner, in lockstep. Real SUMO runs on town02."""

from __future__ import annotations

import numpy as np
import pandas as pd
import pytest
import torch

from drivevlm_sumo.errors import ConfigError
from drivevlm_sumo.training.actor_process import RemoteActor, act, actor_state
from drivevlm_sumo.training.config import TrainConfig
from drivevlm_sumo.training.train import train

pytestmark = pytest.mark.slow  # training runs (pytest -m 'not slow' skips them)


def small(actor: str, **kw) -> TrainConfig:
    options = {"learning_starts": 60, "batch_size": 16, "buffer_size": 1000, "train_freq": 4}
    return TrainConfig(
        profile="cpu",
        density="regular",
        total_steps=kw.pop("total_steps", 180),
        checkpoint_every=10_000,
        max_episode_steps=kw.pop("max_episode_steps", 50),
        annotation_thread=False,
        actor=actor,
        torch_threads=1,
        algo_kwargs={**options, **kw.pop("algo_kwargs", {})},
        **kw,
    )


def run(cfg: TrainConfig, folder):
    model = train(cfg, folder, progress=False)
    buffer = model.replay_buffer
    n = buffer.pos
    weights = {k: v.clone() for k, v in model.policy.state_dict().items()}
    return buffer, n, weights, pd.read_csv(folder / "training_episodes.csv")


def test_one_seed_gives_one_run_with_the_actor_process(tmp_path):
    cfg = small("process")
    a_buf, a_n, a_w, a_log = run(cfg, tmp_path / "a")
    b_buf, b_n, b_w, b_log = run(cfg, tmp_path / "b")
    assert a_n == b_n == 180
    np.testing.assert_array_equal(a_buf.actions[:a_n], b_buf.actions[:b_n])
    np.testing.assert_array_equal(a_buf.rewards[:a_n], b_buf.rewards[:b_n])
    np.testing.assert_array_equal(a_buf.observations["bev"][:a_n], b_buf.observations["bev"][:b_n])
    for k in a_w:
        assert torch.equal(a_w[k], b_w[k]), k
    pd.testing.assert_frame_equal(a_log, b_log)
    # the policy acted after the warmup: its actions are not the warmup's uniform ones
    assert np.abs(a_buf.actions[60:a_n]).std() != pytest.approx(np.abs(a_buf.actions[:60]).std())


def test_the_actor_process_hands_over_what_the_inline_loop_stores(tmp_path):
    # the autopilot drives every step (no policy acts): the same env trajectory either way,
    # so the buffer, the rewards and the episode log must match to the bit
    cfg = dict(warmup_policy="autopilot", total_steps=152, algo_kwargs={"learning_starts": 1000})
    i_buf, i_n, _, i_log = run(small("inline", **cfg), tmp_path / "inline")
    p_buf, p_n, _, p_log = run(small("process", **cfg), tmp_path / "process")
    assert (i_n, p_n) == (152, 152)
    for key in i_buf.observations:
        np.testing.assert_array_equal(i_buf.observations[key][:153], p_buf.observations[key][:153])
    np.testing.assert_array_equal(i_buf.actions[:152], p_buf.actions[:152])
    np.testing.assert_array_equal(i_buf.rewards[:152], p_buf.rewards[:152])
    np.testing.assert_array_equal(i_buf.dones[:152], p_buf.dones[:152])
    pd.testing.assert_frame_equal(i_log, p_log)


def test_the_actor_process_acts_with_the_weights_it_was_handed():
    from drivevlm_sumo.training.envs import policy_spec

    cfg = small("process")
    remote = RemoteActor(cfg)
    try:
        obs = remote.reset()
        policy_class, kwargs = policy_spec(cfg)
        from stable_baselines3.common.vec_env import VecTransposeImage

        view = VecTransposeImage(remote)
        policy = policy_class(view.observation_space, remote.action_space, lambda _: 0.0, **kwargs)
        with torch.no_grad():  # a near-deterministic policy: std e^-20
            policy.actor.log_std.weight.zero_()
            policy.actor.log_std.bias.fill_(-20.0)
        remote.start(0, 5, 0, actor_state(policy))
        handed = remote.finish()
        for actions, _ in handed:
            expected = act_mean(policy, view.transpose_observations(obs))
            np.testing.assert_allclose(actions, expected, atol=1e-5)
            obs = remote.step_wait()[0]
        # and the lean path is SB3's predict, to the bit, on the transposed (strided) BEV
        for seed in range(20):
            seen = view.transpose_observations(obs)
            torch.manual_seed(seed)
            lean = act(policy, seen)
            torch.manual_seed(seed)
            sb3, _ = policy.predict(seen, deterministic=False)
            np.testing.assert_array_equal(lean, sb3)
            obs = remote.step(sb3)[0]
    finally:
        remote.close()


def act_mean(policy, obs):
    tensors, _ = policy.obs_to_tensor(obs)
    with torch.no_grad():
        return policy.actor(tensors, deterministic=True).numpy()


def test_an_actor_process_is_refused_where_it_cannot_run():
    with pytest.raises(ConfigError, match="unknown actor 'remote'; allowed: inline, process"):
        TrainConfig(actor="remote")
    with pytest.raises(ConfigError, match="actor='process' runs SAC with one env"):
        TrainConfig(actor="process", algo="ppo")
    with pytest.raises(ConfigError, match="n_envs 2"):
        TrainConfig(actor="process", n_envs=2)


def test_the_commands_that_act_use_one_torch_thread(tmp_path):
    from typer.testing import CliRunner

    from drivevlm_sumo.cli import app

    before = torch.get_num_threads()
    try:
        torch.set_num_threads(2)
        args = ["evaluate", "--model", "stationary", "--seeds", "0", "--episodes", "1"]
        res = CliRunner().invoke(app, [*args, "--max-steps", "5", "--out", str(tmp_path / "e")])
        assert res.exit_code == 0, res.output
        assert torch.get_num_threads() == 1  # docs/training.md#torch-threads
    finally:
        torch.set_num_threads(before)
