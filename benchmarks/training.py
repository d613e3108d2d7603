"""Environment steps per second of SAC training, with 1 and 2 subprocess envs.

    python benchmarks/training.py [--steps 1200] [--learning-starts 600] [--gradient-steps 64]

The paper's SAC settings (batch 256, train_freq 64, the 6-layer CNN, [500, 300]) with
reward="drivevlm" on the ground-truth back end and asynchronous annotation (the reward
worker thread, Delta = 10). Time is split into env steps (``PendingRewards.step_wait``:
the envs and their reward capture), reward annotation (the worker's busy time, which
overlaps the rest) and gradient steps (``model.train``). ``--gradient-steps`` below 64
trades the paper's update ratio for a run that ends in minutes on a CPU; the time of one
gradient step is printed so the paper's ratio can be worked out.
"""

from __future__ import annotations

import argparse
import platform
import tempfile
import time
from pathlib import Path

import torch

from drivevlm_sumo.training.config import TrainConfig
from drivevlm_sumo.training.train import attach_annotator, build_model, make_vec_env


def run(n_envs: int, steps: int, learning_starts: int, gradient_steps: int) -> dict:
    cfg = TrainConfig(
        algo="sac",
        reward="drivevlm",
        density="regular",
        total_steps=steps,
        n_envs=n_envs,
        algo_kwargs={"learning_starts": learning_starts, "gradient_steps": gradient_steps},
    )
    env = make_vec_env(cfg)
    with tempfile.TemporaryDirectory() as tmp:
        model = build_model(cfg, env, Path(tmp))
        annotator = attach_annotator(model, cfg, env)
        assert annotator is not None
        t0 = time.perf_counter()
        model.learn(steps)
        total = time.perf_counter() - t0
        annotator.close()
    env_s = env.time_in_env  # type: ignore[attr-defined]
    env.close()
    return {
        "steps_per_s": steps / total,
        "env_share": env_s / total,
        "annotation_share": annotator.time_annotating / total,
        "train_share": model.time_training / total,
        "s_per_gradient_step": model.time_training / max(model._n_updates, 1),
    }


def main() -> None:
    ap = argparse.ArgumentParser(description=(__doc__ or "").splitlines()[0])
    ap.add_argument("--steps", type=int, default=1200)
    ap.add_argument("--learning-starts", type=int, default=600)
    ap.add_argument("--gradient-steps", type=int, default=64)
    args = ap.parse_args()
    print(
        f"machine: {platform.processor() or platform.machine()}, python "
        f"{platform.python_version()}, torch {torch.get_num_threads()} threads; SAC, "
        f"reward=drivevlm (ground truth, async annotation), town02 regular, {args.steps} "
        f"steps, learning starts at {args.learning_starts}, train_freq 64, "
        f"{args.gradient_steps} gradient steps"
    )
    for n in (1, 2):
        r = run(n, args.steps, args.learning_starts, args.gradient_steps)
        print(
            f"n_envs={n}: {r['steps_per_s']:7.1f} env steps/s; env {r['env_share']:.0%}, "
            f"reward annotation {r['annotation_share']:.0%} (worker thread), gradient steps "
            f"{r['train_share']:.0%}; {r['s_per_gradient_step']:.2f} s per gradient step"
        )


if __name__ == "__main__":
    main()
