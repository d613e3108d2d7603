"""Environment steps per second of SAC training with learning on: the CPU profile and the
paper profile side by side, in one run.

    python benchmarks/training.py [--steps 3000] [--paper-gradient-steps 8] [--sb3-critic]
                                  [--threads 1,2,1,2] [--encoders separate,shared]
                                  [--train-freq 8] [--bev-modes rgb,masks]

Both with reward="drivevlm" (ground-truth back end, asynchronous annotation: the reward
worker thread, Delta = 10) on town02 at regular density, one env. Each profile first
collects its ``learning_starts`` transitions, then the timed window runs with learning on;
time is split into env steps (``PendingRewards.step_wait``: the envs and their reward
capture), gradient steps (``model.train``) and reward annotation (the worker's busy time,
which overlaps the rest). The same run measures the env's own step rate with each
profile's BEV (random actions, no learning), so the ratio of training to env rate
survives the machine's changing speed.

The paper profile (batch 256, 224 px BEV, the 6-layer CNN, [500, 300], 64 gradient steps
per 64 env steps) is too slow on a CPU to run its ratio for long: it is timed over
``--paper-gradient-steps`` gradient steps and its rate at the paper's ratio is worked out
from the measured env-step and gradient-step times.

``--threads 1,2,1,2`` times the CPU profile at each torch thread count given, in turn, in
one run (``TrainConfig.torch_threads``, ``train --torch-threads``). ``--encoders
separate,shared`` times the CPU profile with SB3's two encoders and with one shared
(``sac.encoder``, training/shared_encoder.py), side by side; ``--train-freq 4`` times it at
the quick start's one update per 4 env steps. ``--bev-modes rgb,masks`` times it with the
RGB BEV and the 12-channel masks BEV (``bev.mode``), in turn.
"""

from __future__ import annotations

import argparse
import platform
import tempfile
import time
from dataclasses import replace
from pathlib import Path

import gymnasium as gym
import numpy as np
import torch
from stable_baselines3.common.logger import configure

import drivevlm_sumo  # noqa: F401
from drivevlm_sumo.training.actor_process import remote_actor
from drivevlm_sumo.training.config import TrainConfig
from drivevlm_sumo.training.train import attach_annotator, build_model, make_vec_env


def env_rate(cfg: TrainConfig, steps: int = 2000) -> float:
    """The env's own steps per second with this profile's observations, random actions."""
    env = gym.make("DriveVLMSumo-v0", town=cfg.town, density=cfg.density, **cfg.env_kwargs.kwargs())
    env.reset(seed=0)
    rng = np.random.default_rng(0)
    t0 = time.perf_counter()
    for _ in range(steps):
        _, _, terminated, truncated, _ = env.step(rng.uniform(-1, 1, 2).astype(np.float32))
        if terminated or truncated:
            env.reset()
    rate = steps / (time.perf_counter() - t0)
    env.close()
    return rate


def train_rate(cfg: TrainConfig, steps: int, policy=None) -> dict[str, float]:
    """Steady-state training figures over ``steps`` env steps after learning starts."""
    settings = cfg.algo_settings()
    env = make_vec_env(cfg)
    with tempfile.TemporaryDirectory() as tmp:
        model = build_model(cfg, env, Path(tmp), policy)
        annotator = attach_annotator(model, cfg, env)
        assert annotator is not None
        model.set_logger(configure(None, []))
        model.learn(settings["learning_starts"])  # collection only
        annotator.flush()
        remote = remote_actor(env)
        timer = remote if remote is not None else env  # where the env's time is counted
        env_0, train_0, ann_0, upd_0 = (
            timer.time_in_env,  # type: ignore[attr-defined]
            model.time_training,
            annotator.time_annotating,
            model._n_updates,
        )
        t0 = time.perf_counter()
        wait_0 = remote.time_waiting if remote is not None else 0.0
        model.learn(steps, reset_num_timesteps=False)
        total = time.perf_counter() - t0
        annotator.close()
        wait_s = remote.time_waiting - wait_0 if remote is not None else 0.0
    env_s = timer.time_in_env - env_0  # type: ignore[attr-defined]
    train_s = model.time_training - train_0
    env.close()
    updates = model._n_updates - upd_0
    return {
        "steps_per_s": steps / total,
        "env_share": env_s / total,
        "train_share": train_s / total,
        "annotation_share": (annotator.time_annotating - ann_0) / total,
        "s_per_env_step": env_s / steps,
        "s_per_gradient_step": train_s / max(updates, 1),
        "updates": float(updates),
        "wait_share": wait_s / total,  # the learner waiting for the actor process's steps
    }


def main() -> None:
    ap = argparse.ArgumentParser(description=(__doc__ or "").splitlines()[0])
    ap.add_argument("--steps", type=int, default=3000, help="timed env steps (CPU profile)")
    ap.add_argument("--paper-gradient-steps", type=int, default=8)
    ap.add_argument("--profiles", default="cpu,paper", help="cpu,paper | cpu | paper")
    ap.add_argument(
        "--sb3-critic",
        action="store_true",
        help="also time the CPU profile with SB3's own critic (before ours), side by side",
    )
    ap.add_argument(
        "--threads",
        default="",
        help="comma-separated torch thread counts to time the CPU profile at, in turn "
        "(default: torch's own, one per core)",
    )
    ap.add_argument(
        "--encoders", default="", help="e.g. separate,shared,separate,shared: each in turn"
    )
    ap.add_argument("--train-freq", type=int, default=None, help="env steps per update")
    ap.add_argument("--bev-modes", default="", help="e.g. rgb,masks,rgb,masks: each in turn")
    ap.add_argument(
        "--acting",
        action="store_true",
        help="only time acting on one observation: SB3's predict against the lean path",
    )
    ap.add_argument(
        "--actors",
        default="",
        help="e.g. inline,process,inline,process: the CPU profile with each actor in turn "
        "(with --threads: every actor at every thread count)",
    )
    args = ap.parse_args()
    profiles = args.profiles.split(",")
    threads = [int(t) for t in args.threads.split(",") if t.strip()]
    print(
        f"machine: {platform.processor() or platform.machine()}, python "
        f"{platform.python_version()}, torch {torch.__version__} on "
        f"{torch.get_num_threads()} threads; SAC, reward=drivevlm (ground truth, async), "
        "town02 regular, 1 env"
    )
    if args.acting:
        acting_times()
        return
    if args.actors:
        runs = []
        for n in threads or [torch.get_num_threads()]:
            for a in args.actors.split(","):
                torch.set_num_threads(n)
                print(f"actor {a}, learner on {n} torch thread(s):")
                runs.append(
                    (f"{a}/{n}", cpu_profile(args.steps, train_freq=args.train_freq, actor=a))
                )
        print(
            "env steps/s with learning by actor/threads, in turn: "
            + ", ".join(
                f"{k}: {v['steps_per_s']:.1f} ({1000 * v['s_per_gradient_step']:.1f} ms per "
                f"gradient step, waiting {v['wait_share']:.0%})"
                for k, v in runs
            )
        )
        return
    if args.bev_modes:
        ab = [(m, cpu_profile(args.steps, train_freq=args.train_freq, bev_mode=m))
              for m in args.bev_modes.split(",")]  # fmt: skip
        print(
            "env steps/s with learning by BEV mode, in turn: "
            + ", ".join(
                f"{m}: {v['steps_per_s']:.1f} ({1000 * v['s_per_gradient_step']:.1f} ms per "
                "gradient step)"
                for m, v in ab
            )
        )
        return
    if args.encoders:
        ab = [(e, cpu_profile(args.steps, encoder=e, train_freq=args.train_freq))
              for e in args.encoders.split(",")]  # fmt: skip
        print(
            "env steps/s with learning by encoder, in turn: "
            + ", ".join(
                f"{e}: {v['steps_per_s']:.1f} ({1000 * v['s_per_gradient_step']:.1f} ms per "
                "gradient step)"
                for e, v in ab
            )
        )
        return
    if "cpu" in profiles:
        if args.sb3_critic:
            sb3 = cpu_profile(args.steps, policy="MultiInputPolicy")
        rates = []
        for n in threads:  # in turn, as given (1,2,1,2 alternates)
            torch.set_num_threads(n)
            print(f"torch on {n} thread(s):")
            rates.append((n, cpu_profile(args.steps)))
        if len(rates) > 1:
            print(
                "env steps/s with learning by torch threads, in turn: "
                + ", ".join(f"{n}: {v['steps_per_s']:.1f}" for n, v in rates)
            )
        r = rates[-1][1] if rates else cpu_profile(args.steps)
        if args.sb3_critic:
            print(
                f"DriveSACPolicy / SB3's MultiInputPolicy: "
                f"{sb3['s_per_gradient_step'] / r['s_per_gradient_step']:.2f}x faster gradient "
                f"steps, {r['steps_per_s'] / sb3['steps_per_s']:.2f}x the env steps per second"
            )
    if "paper" in profiles:
        implied = paper_profile(args.paper_gradient_steps)
    if len(profiles) == 2:
        print(
            f"cpu profile / paper profile: {r['steps_per_s'] / implied:.0f}x the env steps "
            "per second with learning"
        )


def cpu_profile(
    steps: int,
    policy: str | None = None,
    encoder: str = "separate",
    train_freq: int | None = None,
    actor: str = "inline",
    bev_mode: str = "rgb",
) -> dict[str, float]:
    options: dict = {"encoder": encoder}
    if train_freq:
        options["train_freq"] = train_freq
    cpu = TrainConfig(
        profile="cpu",
        device="cpu",
        total_steps=10**7,
        algo_kwargs=options,
        actor=actor,
        env_kwargs={"bev": {"mode": bev_mode}},
    )
    s = cpu.algo_settings()
    r = train_rate(cpu, steps, policy)
    own = env_rate(cpu)
    print(
        f"cpu profile{' with SB3s critic' if policy else ''}, {encoder} encoder, {actor} actor "
        f"(batch {s['batch_size']}, "
        f"{s['gradient_steps']} gradient step per "
        f"{s['train_freq']} env steps, BEV {cpu.env_kwargs.bev.size} px {bev_mode}): "
        f"{r['steps_per_s']:6.1f} env steps/s with learning; env {r['env_share']:.0%}, "
        f"gradient steps {r['train_share']:.0%}, annotation {r['annotation_share']:.0%} "
        f"(worker thread); {1000 * r['s_per_gradient_step']:.1f} ms per gradient step; "
        f"the env alone {own:.0f} steps/s: training at {r['steps_per_s'] / own:.1%} of it"
    )
    return r


def acting_times(n: int = 1000) -> None:
    """Acting on one observation, alternating blocks of 100: SB3's ``predict`` against the
    actor process's lean path (training/actor_process.py ``act``), same weights, same seed."""
    from stable_baselines3.common.vec_env import DummyVecEnv, VecTransposeImage

    from drivevlm_sumo.training.actor_process import act
    from drivevlm_sumo.training.envs import make_env, policy_spec

    cfg = TrainConfig(profile="cpu", annotation="sync")
    venv = VecTransposeImage(DummyVecEnv([lambda: make_env(cfg, 0)]))
    obs = venv.reset()
    policy_class, kwargs = policy_spec(cfg)
    policy = policy_class(venv.observation_space, venv.action_space, lambda _: 0.0, **kwargs)
    policy.set_training_mode(False)
    ways = {
        "predict": lambda: policy.predict(obs, deterministic=False)[0],
        "lean": lambda: act(policy, obs),
    }
    spent = dict.fromkeys(ways, 0.0)
    for _ in range(n // 100):
        for name, way in ways.items():
            t0 = time.perf_counter()
            for _ in range(100):
                way()
            spent[name] += time.perf_counter() - t0
    venv.close()
    print(
        f"acting on one observation (torch on {torch.get_num_threads()} threads): "
        + ", ".join(f"{k} {1000 * v / n:.3f} ms" for k, v in spent.items())
        + f"; the lean path {spent['predict'] / spent['lean']:.2f}x faster"
    )


def paper_profile(n: int) -> float:
    paper = TrainConfig(
        profile="paper",
        device="cpu",
        total_steps=10**7,
        algo_kwargs={"learning_starts": 256, "train_freq": n, "gradient_steps": n},
    )
    p = train_rate(paper, 2 * n)
    own_p = env_rate(replace(paper), 1000)
    implied = 1.0 / (p["s_per_env_step"] + p["s_per_gradient_step"])  # 64 per 64
    print(
        f"paper profile (batch 256, 64 gradient steps per 64 env steps, BEV 224 px): "
        f"{1000 * p['s_per_gradient_step']:.0f} ms per gradient step, "
        f"{1000 * p['s_per_env_step']:.1f} ms per env step: {implied:.2f} env steps/s at the "
        f"paper's ratio; the env alone {own_p:.0f} steps/s: {implied / own_p:.2%} of it"
    )
    return implied


if __name__ == "__main__":  # the actor process's forkserver imports this file
    main()
