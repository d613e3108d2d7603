"""SAC and PPO training on the real env: short runs, checkpoints, resume after a kill."""

from __future__ import annotations

import copy
import os
import signal
import subprocess
import sys
import time

import gymnasium as gym
import numpy as np
import pandas as pd
import pytest
import torch
from helpers import alive, cmdline, descendants
from stable_baselines3 import PPO, SAC

from drivevlm_sumo.errors import ConfigError
from drivevlm_sumo.evaluation.evaluate import run_model_name
from drivevlm_sumo.networks import DriveFeatures
from drivevlm_sumo.resources import SCENARIOS_DIR
from drivevlm_sumo.training.config import TrainConfig, load_scenario
from drivevlm_sumo.training.train import latest_checkpoint, train

pytestmark = pytest.mark.slow  # training runs (pytest -m 'not slow' skips them)

SCENARIOS = SCENARIOS_DIR / "train"
SMALL_SAC = {
    "learning_starts": 64,
    "batch_size": 16,
    "buffer_size": 2000,
    "train_freq": 16,
    "gradient_steps": 2,
    "net_arch": [32, 32],
}
SMALL_PPO = {"n_steps": 64, "batch_size": 32, "n_epochs": 1, "net_arch": [32, 32]}


def test_features_extractor_shapes(make_env):
    env = make_env(town="town02", density="empty")
    space = env.observation_space
    chw = gym.spaces.Dict({**space.spaces, "bev": gym.spaces.Box(0, 255, (3, 224, 224), np.uint8)})
    features = DriveFeatures(chw)
    convs = [m for m in features.cnn.modules() if isinstance(m, torch.nn.Conv2d)]
    assert [c.out_channels for c in convs] == [8, 16, 32, 64, 128, 256]
    assert [c.kernel_size[0] for c in convs] == [5, 5, 5, 3, 3, 3]
    assert [c.stride[0] for c in convs] == [2, 2, 2, 2, 2, 1]
    batch = {
        "bev": torch.rand(2, 3, 224, 224),
        "ego_state": torch.rand(2, 3),
        "waypoints": torch.rand(2, 15, 2),
    }
    assert features(batch).shape == (2, 256 + 64 + 64) == (2, features.features_dim)


def test_a_short_sac_run_checkpoints_and_its_model_acts(tmp_path, make_env):
    cfg = TrainConfig(
        algo="sac",
        reward="drivevlm",
        density="regular",
        total_steps=240,
        checkpoint_every=80,
        algo_kwargs=SMALL_SAC,
        max_episode_steps=100,
    )
    model = train(cfg, tmp_path, progress=False)
    assert model.num_timesteps == 240
    assert latest_checkpoint(tmp_path)[1] == 240
    ckpt = tmp_path / "checkpoints"
    # every model is kept; the replay buffers of the newest two checkpoints only
    assert sorted(p.name for p in ckpt.glob("model_*_steps.zip")) == [
        "model_160_steps.zip",
        "model_240_steps.zip",
        "model_80_steps.zip",
    ]
    assert sorted(p.name for p in ckpt.glob("model_replay_buffer_*")) == [
        "model_replay_buffer_160_steps.npz",
        "model_replay_buffer_240_steps.npz",
    ]
    assert (tmp_path / "progress.csv").exists()
    assert list(tmp_path.glob("events.out.tfevents.*"))
    # plain progress lines in the run's train.log: done of total, rate, elapsed, ETA
    last = (tmp_path / "train.log").read_text().splitlines()[-1]
    assert last.startswith("training: 240/240, ") and "env steps/s" in last and "ETA" in last
    loaded = SAC.load(tmp_path / "model.zip", device="cpu")
    env = make_env(town="town02", density="regular")
    obs, _ = env.reset(seed=0)
    action, _ = loaded.predict(obs, deterministic=True)
    assert env.action_space.contains(action.astype(np.float32))
    buffer_rewards = model.replay_buffer.rewards[: model.replay_buffer.pos]
    assert np.isfinite(buffer_rewards).all()


def test_a_short_ppo_run_finishes(tmp_path):
    cfg = TrainConfig(
        algo="ppo",
        reward="chatscene",
        density="empty",
        total_steps=128,
        checkpoint_every=64,
        algo_kwargs=SMALL_PPO,
        max_episode_steps=50,
    )
    model = train(cfg, tmp_path, progress=False)
    assert model.num_timesteps == 128 and isinstance(PPO.load(tmp_path / "model.zip"), PPO)
    header = (tmp_path / "progress.csv").read_text().splitlines()[0]
    assert "reward/r_speed" in header


def _train_command(out, checkpoint_every: int, max_episode_steps: int) -> list[str]:
    """A small SAC run (TIRL reward, empty town) through the CLI, to be killed."""
    args = [sys.executable, "-m", "drivevlm_sumo.cli", "train", "--algo", "sac", "--reward",
            "tirl", "--density", "empty", "--total-steps", "100000", "--checkpoint-every",
            str(checkpoint_every), "--max-episode-steps", str(max_episode_steps),
            "--no-progress", "--out", str(out)]  # fmt: skip
    for k, v in SMALL_SAC.items():
        args += ["--set", f"{k}={v}".replace(" ", "")]
    return args


def test_a_killed_run_resumes_from_its_checkpoint(tmp_path):
    out = tmp_path / "run"
    args = _train_command(out, checkpoint_every=60, max_episode_steps=80)
    proc = subprocess.Popen(args, start_new_session=True)
    try:
        deadline = time.time() + 240
        while latest_checkpoint(out) is None or latest_checkpoint(out)[1] < 120:
            assert time.time() < deadline, "no checkpoint within the deadline"
            assert proc.poll() is None, "training stopped early"
            time.sleep(0.5)
    finally:
        os.killpg(proc.pid, signal.SIGKILL)
        proc.wait()
    _, reached = latest_checkpoint(out)
    before = {p.name: p.stat().st_mtime_ns for p in (out / "checkpoints").glob("model_*.zip")}
    logged = pd.read_csv(out / "progress.csv")
    logged = logged[logged["time/total_timesteps"] <= reached]
    episodes = pd.read_csv(out / "training_episodes.csv", on_bad_lines="skip")
    episodes = episodes[episodes["total_steps"] <= reached]
    # start it again, asking for 60 steps more than the checkpoint holds
    cfg = load_scenario(
        SCENARIOS / "tirl_sac.yaml",
        profile="paper",  # the command's (no scenario file: TrainConfig's default)
        density="empty",
        total_steps=reached + 60,
        checkpoint_every=60,
        max_episode_steps=80,
    )
    from dataclasses import replace

    cfg = replace(cfg, algo_kwargs=SMALL_SAC)
    model = train(cfg, out, progress=False)
    # SAC collects train_freq steps at a time, so it stops at the first multiple past +60
    assert reached + 60 <= model.num_timesteps < reached + 60 + SMALL_SAC["train_freq"]
    after = {p.name: p.stat().st_mtime_ns for p in (out / "checkpoints").glob("model_*.zip")}
    # continued: the old checkpoints are untouched (a restart from 0 would rewrite them) and
    # the new ones lie past the old newest
    assert all(after[name] == mtime for name, mtime in before.items())
    new_steps = {int(n.split("_")[1]) for n in set(after) - set(before)}
    assert new_steps and min(new_steps) > reached and max(new_steps) == model.num_timesteps
    # the logs continue: every row up to the checkpoint kept, nothing after it twice
    progress = pd.read_csv(out / "progress.csv")
    steps = progress["time/total_timesteps"]
    assert steps.is_monotonic_increasing and steps.iloc[-1] >= reached + 60
    kept = progress[steps <= reached]
    assert list(kept["time/total_timesteps"]) == list(logged["time/total_timesteps"])
    log = pd.read_csv(out / "training_episodes.csv")
    assert log["total_steps"].is_monotonic_increasing
    assert list(log[log["total_steps"] <= reached]["total_steps"]) == list(episodes["total_steps"])


def _small_sac_cfg(total, checkpoint_every=60, max_episode_steps=80) -> TrainConfig:
    """The TIRL scenario as a small SAC run on the empty town."""
    from dataclasses import replace

    cfg = load_scenario(
        SCENARIOS / "tirl_sac.yaml",
        density="empty",
        total_steps=total,
        checkpoint_every=checkpoint_every,
        max_episode_steps=max_episode_steps,
    )
    return replace(cfg, algo_kwargs=SMALL_SAC)


def _small_sac_run(tmp_path, total):
    return train(_small_sac_cfg(total), tmp_path, progress=False)


def test_a_corrupt_or_incomplete_newest_checkpoint_falls_back_to_the_one_before(tmp_path):
    _small_sac_run(tmp_path, 180)
    ckpt = tmp_path / "checkpoints"
    assert latest_checkpoint(tmp_path)[1] == 192  # SAC collects 16 steps at a time
    (ckpt / "model_192_steps.zip").write_bytes(b"PK\x03\x04 torn")
    with pytest.warns(UserWarning, match="model_192_steps.zip cannot be loaded"):
        model = _small_sac_run(tmp_path, 240)
    assert 240 <= model.num_timesteps < 240 + 16  # from the 128-step checkpoint on
    newest = latest_checkpoint(tmp_path)[1]
    (ckpt / f"model_replay_buffer_{newest}_steps.npz").unlink()
    with pytest.warns(UserWarning, match=f"buffer of .*model_{newest}_steps.zip is missing"):
        model = _small_sac_run(tmp_path, 300)
    assert model.num_timesteps >= 300


def test_a_resumed_buffer_allocates_only_its_filled_rows():
    import pickle

    import psutil
    from gymnasium import spaces

    from drivevlm_sumo.training.annotation import AnnotatedReplayBuffer

    obs = spaces.Dict({"bev": spaces.Box(0, 255, (64, 64, 3), np.uint8)})
    act = spaces.Box(-1.0, 1.0, (2,), np.float32)
    buf = AnnotatedReplayBuffer(40_000, obs, act, "cpu")  # 490 MB of BEVs when full
    buf.observations["bev"][:500] = 7
    buf.pos = 499
    blob = pickle.dumps(buf)
    del buf
    proc = psutil.Process()
    rss0 = proc.memory_info().rss
    back = pickle.loads(blob)
    grown = proc.memory_info().rss - rss0
    assert back.observations["bev"].shape[0] == 40_000
    assert (back.observations["bev"][:500] == 7).all() and (
        back.observations["bev"][500:] == 0
    ).all()
    assert grown < 60e6, f"resume touched {grown / 1e6:.0f} MB"


def test_every_scenario_file_loads():
    files = sorted(SCENARIOS.glob("*.yaml"))
    assert len(files) >= 16
    algos = {
        load_scenario(f).reward: load_scenario(f).algo
        for f in files
        if "nrac" not in f.name and "ppo" not in f.name or f.name == "asap_ppo.yaml"
    }
    assert algos["drivevlm"] == "sac" and algos["asap"] == "ppo" and algos["tirl"] == "sac"
    nrac = load_scenario(SCENARIOS / "drivevlm_sac_nrac.yaml")
    assert nrac.reward_config.no_reward_after_collision is True


def test_bad_training_settings_are_named(tmp_path):
    with pytest.raises(ConfigError, match="unknown algorithm 'dqn'.*sac, ppo"):
        TrainConfig(algo="dqn")
    with pytest.raises(ConfigError, match="unknown sac option.*'n_epochs'"):
        TrainConfig(algo="sac", algo_kwargs={"n_epochs": 5})  # a PPO option
    with pytest.raises(ConfigError, match="unknown reward 'fun'"):
        TrainConfig(reward="fun")
    bad = tmp_path / "x.yaml"
    bad.write_text("train: {algo: sac, epochs: 3}\n")
    with pytest.raises(ConfigError, match="scenario file .*unknown train option.*'epochs'"):
        load_scenario(bad)


def test_drive_runs_a_trained_policy_without_reward_machinery(tmp_path):
    from typer.testing import CliRunner

    from drivevlm_sumo.cli import app

    cfg = TrainConfig(
        algo="ppo",
        reward="drivevlm",
        density="empty",
        total_steps=64,
        checkpoint_every=64,
        algo_kwargs=SMALL_PPO,
        max_episode_steps=30,
    )
    train(cfg, tmp_path / "run", progress=False)
    res = CliRunner().invoke(
        app,
        [
            "drive",
            "--policy",
            str(tmp_path / "run"),
            "--density",
            "empty",
            "--episodes",
            "1",
            "--max-steps",
            "20",
            "--out",
            str(tmp_path / "drive"),
        ],
    )
    assert res.exit_code == 0, res.output
    import pandas as pd

    steps = pd.read_parquet(tmp_path / "drive" / "steps.parquet")
    assert len(steps) == 20 and "reward" not in steps.columns


def test_the_cpu_profile_fills_defaults_under_the_runs_own_settings():
    from drivevlm_sumo.training.config import CPU_PROFILE

    cfg = TrainConfig(profile="cpu", algo_kwargs={"batch_size": 32}, env_kwargs={"max_steps": 9})
    assert cfg.algo_settings()["batch_size"] == 32  # the run's own value wins
    assert cfg.algo_settings()["train_freq"] == CPU_PROFILE["sac"]["train_freq"]
    assert cfg.env_kwargs.max_steps == 9
    assert cfg.env_kwargs.as_dict()["bev"].items() >= CPU_PROFILE["env_kwargs"]["bev"].items()
    assert list(cfg.features.conv_strides) == CPU_PROFILE["features"]["conv_strides"]
    assert TrainConfig(profile="paper").algo_settings()["batch_size"] == 256
    ppo = TrainConfig(algo="ppo", profile="cpu")
    assert ppo.algo_settings()["n_epochs"] == CPU_PROFILE["ppo"]["n_epochs"]
    assert (cfg.total_steps, cfg.checkpoint_every, cfg.device) == (500_000, 20_000, "cpu")
    paper = TrainConfig(profile="paper")
    assert (paper.total_steps, paper.checkpoint_every, paper.device) == (1_000_000, 10_000, "auto")
    assert TrainConfig(profile="cpu", total_steps=7).total_steps == 7  # set: kept


def test_each_training_scenario_runs_at_either_profile():
    """One file per experiment (scenarios/train/): the CPU profile by default, §4.4's
    settings with profile="paper", the file's own keys kept at both."""
    names = sorted(p.name for p in (SCENARIOS_DIR / "train").glob("*.yaml"))
    assert len(names) == 19
    for name in names:
        cpu = load_scenario(SCENARIOS_DIR / "train" / name)
        paper = load_scenario(SCENARIOS_DIR / "train" / name, profile="paper")
        assert cpu.profile == "cpu" and cpu.device == "cpu" and cpu.total_steps == 500_000
        assert paper.profile == "paper" and paper.total_steps == 1_000_000
        assert paper.algo_settings()["batch_size"] == 256
        assert (cpu.reward, cpu.algo, cpu.reward_config) == (
            paper.reward,
            paper.algo,
            paper.reward_config,
        )


def test_the_table6_ablations_change_one_thing_each_and_it_reaches_the_reward():
    """scenarios/train/drivevlm_sac_no_*.yaml: DriveVLM-RL's file with one switch each."""
    from dataclasses import asdict

    from drivevlm_sumo.rewards import make_reward

    full = asdict(load_scenario(SCENARIOS_DIR / "train" / "drivevlm_sac.yaml").reward_config)
    changed = {
        "no_first_view": ("semantics", "dynamic_view", "frame"),
        "no_gating": ("gate", None, "always"),
        "no_synthesis": ("synthesis", None, False),
    }
    for name, (key, sub, value) in changed.items():
        cfg = load_scenario(SCENARIOS_DIR / "train" / f"drivevlm_sac_{name}.yaml")
        got = asdict(cfg.reward_config)
        full_rest = copy.deepcopy(full)
        if sub is None:
            assert got.pop(key) == value
            full_rest.pop(key)
        else:
            assert got[key].pop(sub) == value
            full_rest[key].pop(sub)
        if name == "no_gating":  # with the imperfection model's spurious rate
            assert got["semantics"]["noise"].pop("spurious_description_rate") == 0.05
            full_rest["semantics"]["noise"].pop("spurious_description_rate")
        assert got == full_rest
        reward = make_reward(cfg.reward, cfg.reward_config)
        assert (reward.cfg.gate, reward.cfg.synthesis) == (
            "always" if name == "no_gating" else "detector",
            name != "no_synthesis",
        )
        assert reward.needs_intents is (name != "no_first_view")
        assert run_model_name(cfg.to_dict()) == "drivevlm-sac-" + name.replace("_", "-")
    assert run_model_name(
        load_scenario(SCENARIOS_DIR / "train" / "drivevlm_sac.yaml").to_dict()
    ) == ("drivevlm-sac")


def test_the_footprint_recipe_is_the_reference_with_the_narrow_corridor():
    """scenarios/reference/drivevlm_sac_cpu_footprint.yaml changes the committed recipe in
    its name and the risk corridor only, and the corridor reaches the reward it builds."""
    from dataclasses import asdict

    from drivevlm_sumo.rewards import make_reward

    ref = asdict(load_scenario(SCENARIOS_DIR / "reference" / "drivevlm_sac_cpu.yaml"))
    new = asdict(load_scenario(SCENARIOS_DIR / "reference" / "drivevlm_sac_cpu_footprint.yaml"))
    assert new["reward_config"]["semantics"].pop("risk_corridor") == "footprint"
    assert ref["reward_config"]["semantics"].get("risk_corridor") in (None, "fixed")
    ref["reward_config"]["semantics"].pop("risk_corridor", None)
    assert new.pop("name") != ref.pop("name")
    assert new == ref
    cfg = load_scenario(SCENARIOS_DIR / "reference" / "drivevlm_sac_cpu_footprint.yaml")
    reward = make_reward(cfg.reward, cfg.reward_config)
    assert reward.semantics.similarity_backend.footprint


def test_a_bev_too_small_for_the_cnn_and_bad_devices_are_refused_at_construction():
    with pytest.raises(ConfigError, match="bev.size=96 is too small.*at least 141 px"):
        TrainConfig(env_kwargs={"bev": {"size": 96}})
    with pytest.raises(ConfigError, match="bev.size=40 is too small.*at least 64 px"):
        TrainConfig(profile="cpu", env_kwargs={"bev": {"size": 40}})
    with pytest.raises(ConfigError, match="unknown device 'tpu'"):
        TrainConfig(device="tpu")
    with pytest.raises(ConfigError, match="unknown features option.*'bev_size'"):
        TrainConfig(features={"bev_size": 3})


def test_torch_threads_are_set_for_the_run_refused_when_bad_and_free_on_resume(tmp_path):
    for bad in (-2, True, "two", 1.5):
        with pytest.raises(ConfigError, match="torch_threads"):
            TrainConfig(torch_threads=bad)
    # the profiles' defaults: one thread at the cpu profile, torch's own at the paper's
    assert TrainConfig(profile="cpu").torch_threads == 1
    assert TrainConfig(profile="cpu", torch_threads=0).torch_threads == 0
    assert TrainConfig(profile="paper").torch_threads is None
    before = torch.get_num_threads()
    cfg = TrainConfig(
        profile="cpu",
        density="empty",
        total_steps=40,
        checkpoint_every=20,
        max_episode_steps=30,
        annotation="sync",
        torch_threads=1,
        algo_kwargs={"learning_starts": 10, "batch_size": 4, "buffer_size": 100},
    )
    try:
        torch.set_num_threads(2)
        train(cfg, tmp_path / "run", progress=False)
        assert torch.get_num_threads() == 1
        # where it runs, not what it learns: resuming on other threads is allowed
        model = train(
            TrainConfig(**{**cfg.to_dict(), "total_steps": 60, "torch_threads": 2}),
            tmp_path / "run",
            progress=False,
        )
        assert torch.get_num_threads() == 2 and model.num_timesteps >= 60  # resumed at 40
    finally:
        torch.set_num_threads(before)


def test_the_features_extractor_scales_vector_inputs_to_their_bounds(make_env):
    env = make_env(town="town02", density="empty", bev={"size": 64, "pixels_per_m": 1.6})
    ext = DriveFeatures(
        env.observation_space, conv_kernels=(4, 3, 3, 3, 3, 3), conv_strides=(2, 2, 2, 1, 1, 1)
    )
    # ego_state (steer, throttle, speed km/h up to 120); waypoints (metres up to 60)
    assert ext.scale_ego_state.tolist()[0] == pytest.approx([1.0, 1.0, 1 / 120])
    assert ext.scale_waypoints.flatten().tolist() == pytest.approx([1 / 60] * 30)
    # the CPU profile's scales: 30 km/h and 20 m reach the networks as 1
    scaled = DriveFeatures(
        env.observation_space,
        conv_kernels=(4, 3, 3, 3, 3, 3),
        conv_strides=(2, 2, 2, 1, 1, 1),
        vector_dim=0,
        speed_scale_kmh=30.0,
        waypoint_scale_m=20.0,
    )
    obs = {
        "bev": torch.zeros(1, 3, 64, 64),
        "ego_state": torch.tensor([[0.5, -0.25, 15.0]]),
        "waypoints": torch.full((1, 15, 2), 10.0),
    }
    vectors = scaled(obs)[0, -33:].tolist()
    assert vectors == pytest.approx([0.5, -0.25, 0.5] + [0.5] * 30)
    # the standing clock (an opt-in observation): 90 s as 1 by its bound, or its own scale
    standing_env = make_env(
        town="town02",
        density="empty",
        bev={"size": 64, "pixels_per_m": 1.6},
        observations=("bev", "ego_state", "waypoints", "standing"),
    )
    for scale, expect in ((None, 15.0 / 90.0), (30.0, 0.5)):
        ext = DriveFeatures(
            standing_env.observation_space,
            conv_kernels=(4, 3, 3, 3, 3, 3),
            conv_strides=(2, 2, 2, 1, 1, 1),
            vector_dim=0,
            standing_scale_s=scale,
        )
        assert ext.vector_keys == ["ego_state", "waypoints", "standing"]
        out = ext({**obs, "standing": torch.tensor([[15.0]])})
        assert out.shape[1] == 256 + 34 and out[0, -1].item() == pytest.approx(expect)
    with pytest.raises(ConfigError, match="speed_scale_kmh=0"):
        DriveFeatures(
            env.observation_space,
            conv_kernels=(4, 3, 3, 3, 3, 3),
            conv_strides=(2, 2, 2, 1, 1, 1),
            speed_scale_kmh=0,
        )


def test_the_drive_critic_gives_sb3s_sac_updates_with_one_cnn_backward_less(make_env):
    """Same init, same batches: SAC with DriveSACPolicy and with SB3's MultiInputPolicy
    end ten gradient steps with the same weights, and the actor loss no longer leaves
    gradients on the critic's CNN."""
    from drivevlm_sumo.networks import DriveSACPolicy
    from drivevlm_sumo.training.config import CPU_PROFILE

    env = make_env(town="town02", density="empty", bev=CPU_PROFILE["env_kwargs"]["bev"])
    kwargs = {
        "features_extractor_class": DriveFeatures,
        "features_extractor_kwargs": dict(CPU_PROFILE["features"]),
        "net_arch": [32, 32],
    }
    models = []
    for policy in (DriveSACPolicy, "MultiInputPolicy"):
        torch.manual_seed(0)
        models.append(
            SAC(
                policy,
                env,
                batch_size=8,
                buffer_size=64,
                learning_starts=0,
                seed=0,
                policy_kwargs=kwargs,
                device="cpu",
            )
        )
    ours, sb3 = models
    sb3.policy.load_state_dict(ours.policy.state_dict())
    rng, space = np.random.default_rng(0), ours.observation_space
    space.seed(0)
    batch = [
        ({k: s.sample()[None] for k, s in space.spaces.items()}, rng.uniform(-1, 1, (1, 2)))
        for _ in range(32)
    ]
    for model in models:
        for obs, action in batch:
            model.replay_buffer.add(obs, obs, action, action[:, :1], np.zeros(1), [{}])
        model._setup_learn(100, None)
    for model in models:
        np.random.seed(1)
        torch.manual_seed(1)
        model.train(gradient_steps=10, batch_size=8)
    pairs = zip(ours.policy.state_dict().items(), sb3.policy.state_dict().values(), strict=True)
    for (name, a), b in pairs:
        assert torch.allclose(a, b, atol=1e-5), name
    # after an actor loss alone, the critic's CNN has no gradient in ours, some in SB3's
    for model in models:
        model.critic.optimizer.zero_grad(set_to_none=True)
        data = model.replay_buffer.sample(8)
        actions, log_prob = model.actor.action_log_prob(data.observations)
        torch.cat(model.critic(data.observations, actions), dim=1).mean().backward()
    cnn_grads = [[p.grad for p in m.critic.features_extractor.parameters()] for m in (ours, sb3)]
    assert all(g is None for g in cnn_grads[0])
    assert any(g is not None and g.abs().sum() > 0 for g in cnn_grads[1])


def test_training_episode_rows_are_the_evaluation_metrics_of_their_steps(tmp_path):
    from drivevlm_sumo.training.train import TrainingMetrics

    def info(step, speed, dist, hit=None, reason=None):
        return {
            "step": step,
            "time_s": step * 0.1,
            "speed_kmh": speed,
            "distance_m": dist,
            "routes_completed": dist / 400.0,
            "lateral_deviation_m": 0.0,
            "heading_error_rad": 0.0,
            "termination_reason": reason,
            "collision": {"other_class": hit, "ego_speed_kmh": speed} if hit else None,
        }

    log = tmp_path / "training_episodes.csv"
    cb = TrainingMetrics(1, log=log)
    episode = [
        info(1, 10.0, 1.0),
        info(2, 20.0, 3.0, hit="pedestrian"),
        info(3, 30.0, 6.0, hit="vehicle", reason="collision"),
    ]
    for k, i in enumerate(episode):
        cb.locals = {"infos": [i], "dones": [k == len(episode) - 1]}
        cb.num_timesteps = 100 + k
        cb._on_step()
    row = pd.read_csv(log).iloc[0]
    assert row["total_steps"] == 102 and row["steps"] == 3
    assert row["AS"] == pytest.approx(20.0) and row["TD"] == 6.0
    assert row["RC"] == pytest.approx(6.0 / 400.0)
    assert row["AC"] == 2 and row["ExtCol"] == 1 and bool(row["collided"])
    assert row["CS"] == pytest.approx(25.0)  # mean ego speed over the two impacts
    assert row["termination_reason"] == "collision"
    assert cb.summary()["CR"] == 1.0 and cb.ext_total == 1


def test_env_kwargs_and_reward_constants_are_checked_when_the_run_is_configured():
    with pytest.raises(ConfigError, match=r"unknown env_kwargs option\(s\) \['bevv'\]"):
        TrainConfig(env_kwargs={"bevv": {}})
    with pytest.raises(ConfigError, match=r"unknown env_kwargs option\(s\) \['town'\]"):
        TrainConfig(env_kwargs={"town": "town01"})  # TrainConfig.town sets it
    with pytest.raises(ConfigError, match=r"unknown termination option\(s\) \['stuck_s'\]"):
        TrainConfig(profile="cpu", env_kwargs={"termination": {"stuck_s": 60}})
    with pytest.raises(ConfigError, match=r"unknown reward option\(s\) \['alpa'\]"):
        TrainConfig(reward_config={"alpa": 1.0})
    ok = TrainConfig(profile="cpu", env_kwargs={"termination": {"stuck_time_s": 60.0}})
    assert ok.env_kwargs.termination.stuck_time_s == 60.0 and ok.env_kwargs.bev is not None


def test_a_run_that_fails_before_training_leaves_nothing_behind(tmp_path):
    import shutil

    from drivevlm_sumo.nets.registry import town_files

    files = town_files("town02")
    net = tmp_path / "net" / "town02.net.xml"
    net.parent.mkdir()
    shutil.copy(files.net, net)
    shutil.copy(files.routes, net.parent / "routes.json")
    (net.parent / "spawn_points.json").write_text("[]")
    cfg = TrainConfig(town=str(net), density="empty", total_steps=100, algo_kwargs=SMALL_SAC)
    with pytest.raises(ConfigError, match="holds no spawn points"):
        train(cfg, tmp_path / "run", progress=False)
    assert not (tmp_path / "run").exists()  # no run.json to refuse the corrected command


def test_a_run_killed_before_its_first_checkpoint_starts_over_with_clean_logs(tmp_path):
    out = tmp_path / "run"
    args = _train_command(out, checkpoint_every=100000, max_episode_steps=20)
    proc = subprocess.Popen(args, start_new_session=True)
    try:
        deadline = time.time() + 240
        log = out / "training_episodes.csv"
        while not (log.exists() and len(log.read_text().splitlines()) >= 3):
            assert time.time() < deadline and proc.poll() is None
            time.sleep(0.1)
    finally:
        os.killpg(proc.pid, signal.SIGKILL)
        proc.wait()
    assert latest_checkpoint(out) is None and (out / "run.json").is_file()
    from dataclasses import replace

    cfg = load_scenario(
        SCENARIOS / "tirl_sac.yaml",
        profile="paper",  # the command's (no scenario file: TrainConfig's default)
        density="empty",
        total_steps=100,
        checkpoint_every=100000,
        max_episode_steps=20,
    )
    cfg = replace(cfg, total_steps=112, algo_kwargs=SMALL_SAC)  # the same run, shorter
    model = train(cfg, out, progress=False)
    assert model.num_timesteps == 112  # from step 0: nothing was kept
    log = pd.read_csv(out / "training_episodes.csv")
    assert log["total_steps"].is_monotonic_increasing and log["total_steps"].max() <= 112


def test_features_refuse_a_vector_observation_that_is_not_a_box():
    space = gym.spaces.Dict(
        {"bev": gym.spaces.Box(0, 255, (3, 64, 64), np.uint8), "ego_state": gym.spaces.Discrete(3)}
    )
    with pytest.raises(ValueError, match="'ego_state' as a Box"):
        DriveFeatures(space, conv_channels=[8, 16], conv_kernels=[4, 3], conv_strides=[2, 2])


def test_the_autopilot_drives_sacs_warmup_when_asked_and_random_actions_otherwise(tmp_path):
    from drivevlm_sumo.training.train import build_model, make_vec_env

    small = {**SMALL_SAC, "learning_starts": 400}
    cfg = TrainConfig(
        density="empty", total_steps=400, warmup_policy="autopilot", algo_kwargs=small
    )
    venv = make_vec_env(cfg)
    try:
        model = build_model(cfg, venv, tmp_path)
        model.warmup_policy = "autopilot"
        model._setup_learn(400)
        for _ in range(60):  # each warmup action is what the autopilot says at that state
            expected = np.asarray(venv.env_method("autopilot_action"), dtype=np.float32)
            action, buffer_action = model._sample_action(400, None, 1)
            np.testing.assert_array_equal(action, expected)
            np.testing.assert_allclose(buffer_action, expected, atol=1e-6)  # scaled to [-1, 1]
            venv.step(action)
        model.num_timesteps = 400  # past the warmup: the actor acts
        assert not np.array_equal(
            model._sample_action(400, None, 1)[0], venv.env_method("autopilot_action")
        )
    finally:
        venv.close()
    # in training, the warmup's first episode drives along its route under the autopilot
    # and barely moves under SB3's uniform random actions (throttle and brake cancel out)
    driven = {}
    for policy in ("autopilot", "random"):
        run = TrainConfig(
            density="empty",
            total_steps=400,
            checkpoint_every=400,
            max_episode_steps=300,
            warmup_policy=policy,
            algo_kwargs=small,
        )
        train(run, tmp_path / policy, progress=False)
        first = pd.read_csv(tmp_path / policy / "training_episodes.csv").iloc[0]
        driven[policy] = (first["TD"], first["termination_reason"])
    assert driven["autopilot"][0] > 40.0 and driven["autopilot"][1] not in ("off_lane", "collision")
    assert driven["random"][0] < 10.0


def test_a_bad_warmup_policy_is_named():
    with pytest.raises(ConfigError, match="'expert'.*random, autopilot"):
        TrainConfig(warmup_policy="expert")
    with pytest.raises(ConfigError, match="warmup_policy='autopilot' is SAC's"):
        TrainConfig(algo="ppo", warmup_policy="autopilot")


def _train_killing_after_first_checkpoint(cfg, out, killed: list[int], pick) -> int:
    """``train_restarting`` with one restart, while a thread sends SIGSEGV to
    ``pick(training child's pid)`` (None: not yet) once the run has checkpointed at 60
    steps or later; the checkpoint's step goes into ``killed``."""
    import multiprocessing
    import threading

    from drivevlm_sumo.training.restart import train_restarting

    def kill_after_first_checkpoint():
        deadline = time.time() + 240
        while time.time() < deadline:
            found = latest_checkpoint(out) if out.exists() else None
            children = multiprocessing.active_children()
            if found is not None and found[1] >= 60 and children:
                pid = pick(children[0].pid)
                if pid is not None:
                    killed.append(found[1])
                    os.kill(pid, signal.SIGSEGV)
                    return
            time.sleep(0.2)

    killer = threading.Thread(target=kill_after_first_checkpoint)
    killer.start()
    steps = train_restarting(cfg, out, progress=False, restarts=1)
    killer.join()
    return steps


def test_a_run_killed_by_a_signal_restarts_from_its_checkpoint_and_records_it(tmp_path):
    """A crash inside SUMO kills the process; train_restarting's child is killed here with
    SIGSEGV once it has checkpointed, and the run must finish from that checkpoint."""
    from dataclasses import replace

    from drivevlm_sumo.training.restart import crashes, train_restarting

    out = tmp_path / "run"
    cfg = _small_sac_cfg(240)
    killed: list[int] = []

    steps = _train_killing_after_first_checkpoint(cfg, out, killed, lambda child: child)
    assert killed, "the child never checkpointed"
    assert 240 <= steps < 240 + SMALL_SAC["train_freq"]
    (crash,) = crashes(out)
    assert crash["how"] == "SIGSEGV" and crash["exitcode"] == -signal.SIGSEGV
    assert crash["resumes_from_step"] >= killed[0]
    progress = pd.read_csv(out / "progress.csv")["time/total_timesteps"]
    assert progress.is_monotonic_increasing and progress.is_unique
    # an exception in the child is the caller's, as it was, and not retried
    other = replace(cfg, reward="drivevlm")
    with pytest.raises(ConfigError, match="other settings"):
        train_restarting(other, out, progress=False, restarts=1)
    assert len(crashes(out)) == 1
    with pytest.raises(ValueError, match="restarts=-1"):
        train_restarting(cfg, out, restarts=-1)


def test_a_crash_in_the_actor_process_restarts_the_run_from_its_checkpoint(tmp_path):
    """With the actor process (the CPU profile's default) SUMO runs in a grandchild: its
    crash must restart the run as a crash of the training child does."""
    from drivevlm_sumo.training.restart import crashes

    out = tmp_path / "run"
    cfg = _small_sac_cfg(240)
    assert cfg.actor == "process"
    killed: list[int] = []

    def the_actor(child: int) -> int | None:  # forked by the forkserver, a leaf
        found = [
            p for p in descendants(child) if not descendants(p) and b"forkserver" in cmdline(p)
        ]
        return found[-1] if found else None

    steps = _train_killing_after_first_checkpoint(cfg, out, killed, the_actor)
    assert killed, "the run never checkpointed"
    assert 240 <= steps < 240 + SMALL_SAC["train_freq"]
    (crash,) = crashes(out)
    assert crash["how"] == "the actor process: SIGSEGV"
    assert crash["exitcode"] == -signal.SIGSEGV and crash["resumes_from_step"] >= killed[0]


def test_the_training_child_ends_with_the_command_that_started_it(tmp_path):
    """`train` trains in a child process; when the command is killed outright (SIGKILL, no
    chance to clean up) its child must end too, not train on beside the next command."""
    out = tmp_path / "run"
    proc = subprocess.Popen(
        _train_command(out, checkpoint_every=60, max_episode_steps=80), start_new_session=True
    )
    try:
        deadline = time.time() + 240
        while latest_checkpoint(out) is None:
            assert time.time() < deadline, "no checkpoint within the deadline"
            assert proc.poll() is None, "training stopped early"
            time.sleep(0.5)
        with open(f"/proc/{proc.pid}/task/{proc.pid}/children") as f:
            children = [int(pid) for pid in f.read().split()]
        assert children and all(alive(pid) for pid in children)
        os.kill(proc.pid, signal.SIGKILL)  # the command only, not its process group
        proc.wait()
        deadline = time.time() + 30
        while any(alive(pid) for pid in children):
            assert time.time() < deadline, "the training child outlived its command"
            time.sleep(0.2)
    finally:
        try:
            os.killpg(proc.pid, signal.SIGKILL)
        except ProcessLookupError:
            pass
        proc.wait()
