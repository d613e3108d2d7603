"""Environment steps per second of SAC training, with 1 and 2 subprocess envs.

    python benchmarks/training.py [--steps 1500] [--learning-starts 500]

The paper's SAC settings (batch 256, train_freq 64 with 64 gradient steps, the 6-layer CNN)
with reward="drivevlm" on the ground-truth back end, synchronous annotation. Time is split
into gradient steps (``model.train``), the reward (n_envs = 1 only: it runs in the env's
process) and the rest (env steps and SB3's collection).
"""

from __future__ import annotations

import argparse
import platform
import tempfile
import time
from pathlib import Path

from drivevlm_sumo.training.config import TrainConfig
from drivevlm_sumo.training.train import build_model, make_vec_env


def run(n_envs: int, steps: int, learning_starts: int) -> dict:
    cfg = TrainConfig(
        algo="sac",
        reward="drivevlm",
        density="regular",
        total_steps=steps,
        n_envs=n_envs,
        algo_kwargs={"learning_starts": learning_starts},
    )
    env = make_vec_env(cfg)
    with tempfile.TemporaryDirectory() as tmp:
        model = build_model(cfg, env, Path(tmp))
        spent = {"train": 0.0}
        original = model.train

        def timed_train(*args, **kwargs):
            t0 = time.perf_counter()
            original(*args, **kwargs)
            spent["train"] += time.perf_counter() - t0

        model.train = timed_train
        t0 = time.perf_counter()
        model.learn(steps)
        total = time.perf_counter() - t0
    reward_s = 0.0
    if n_envs == 1:
        wrapper = env.envs[0]
        while not hasattr(wrapper, "time_in_reward") and hasattr(wrapper, "env"):
            wrapper = wrapper.env
        reward_s = getattr(wrapper, "time_in_reward", 0.0)
    env.close()
    return {
        "steps_per_s": steps / total,
        "train_share": spent["train"] / total,
        "reward_share": reward_s / total if n_envs == 1 else float("nan"),
        "env_share": (total - spent["train"] - reward_s) / total,
    }


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--steps", type=int, default=1500)
    ap.add_argument("--learning-starts", type=int, default=500)
    args = ap.parse_args()
    print(
        f"machine: {platform.processor() or platform.machine()}, python "
        f"{platform.python_version()}; SAC, reward=drivevlm (ground truth), town02 regular, "
        f"{args.steps} steps, learning starts at {args.learning_starts}"
    )
    for n in (1, 2):
        r = run(n, args.steps, args.learning_starts)
        reward = f"{r['reward_share']:.0%}" if n == 1 else "n/a (in subprocesses)"
        print(
            f"n_envs={n}: {r['steps_per_s']:7.1f} env steps/s; gradient steps "
            f"{r['train_share']:.0%}, reward {reward}, env and collection "
            f"{r['env_share']:.0%} of the time"
        )


if __name__ == "__main__":
    main()
