"""A soak run: many env steps with the DriveVLM-RL reward and many resets in one process,
the process's resident memory sampled throughout; reports how much it grew.

    python benchmarks/soak.py [--steps 100000] [--resets 1000] [--town town02]
                              [--density regular] [--out benchmarks/results/soak.json]

The autopilot drives; an episode is reset after ``steps / resets`` steps (or when it
ends), with seeds 0, 1, 2, ..., until both counts are reached; every reset reloads SUMO,
refills the traffic and rebuilds the reward's per-episode state. The first 2 % of the
resets are a warm-up (caches, allocator pools); growth is measured from there to the end,
and as a least-squares slope per 1 000 resets over the rest of the run.
"""

from __future__ import annotations

import argparse
import json
import platform
import time
from pathlib import Path

import gymnasium as gym
import numpy as np
import psutil

import drivevlm_sumo  # noqa: F401  (registers DriveVLMSumo-v0)
from drivevlm_sumo.atomic import write_text
from drivevlm_sumo.policies import Autopilot
from drivevlm_sumo.progress import progress_bar


def soak(steps: int, resets: int, town: str, density: str, progress: bool = True) -> dict:
    per_episode = max(steps // resets, 1)
    env = gym.make("DriveVLMSumo-v0", town=town, density=density, reward="drivevlm")
    proc = psutil.Process()
    warm = max(resets // 50, 1)
    samples: list[tuple[int, float]] = []  # (resets done, RSS in MB)
    done_steps, t0 = 0, time.perf_counter()
    bar = progress_bar(progress, "{task.fields[rss]:>6.0f} MB")
    policy = Autopilot()
    with bar:
        task = bar.add_task(f"soak {town} {density}", total=steps, rss=0.0)
        ep = 0
        while done_steps < steps or ep < resets:
            env.reset(seed=ep)
            for _ in range(per_episode):
                _, reward, terminated, truncated, _ = env.step(policy(env))
                assert np.isfinite(reward)
                done_steps += 1
                if terminated or truncated:
                    break
            ep += 1
            rss = proc.memory_info().rss / 2**20
            samples.append((ep, rss))
            bar.update(task, completed=min(done_steps, steps), rss=rss)
    resets = ep
    env.close()
    seconds = time.perf_counter() - t0
    after_warm = [(r, m) for r, m in samples if r >= warm]
    x = np.array([r for r, _ in after_warm], float)
    y = np.array([m for _, m in after_warm], float)
    slope = float(np.polyfit(x, y, 1)[0]) * 1000 if len(x) > 2 else float("nan")
    return {
        "town": town,
        "density": density,
        "reward": "drivevlm",
        "steps": done_steps,
        "resets": resets,
        "seconds": round(seconds, 1),
        "steps_per_s": round(done_steps / seconds, 1),
        "rss_start_mb": round(samples[0][1], 1),
        "rss_after_warmup_mb": round(after_warm[0][1], 1),
        "rss_end_mb": round(samples[-1][1], 1),
        "rss_max_mb": round(max(m for _, m in samples), 1),
        "growth_after_warmup_mb": round(samples[-1][1] - after_warm[0][1], 1),
        "slope_mb_per_1000_resets": round(slope, 2),
        "samples": [[r, round(m, 1)] for r, m in samples[:: max(len(samples) // 100, 1)]],
        "machine": f"{platform.processor() or platform.machine()}, {psutil.cpu_count()} CPUs",
    }


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--steps", type=int, default=100_000)
    ap.add_argument("--resets", type=int, default=1_000)
    ap.add_argument("--town", default="town02")
    ap.add_argument("--density", default="regular")
    ap.add_argument("--out", type=Path, default=Path("benchmarks/results/soak.json"))
    ap.add_argument("--no-progress", action="store_true")
    a = ap.parse_args()
    if a.steps < 1 or a.resets < 1:
        raise SystemExit(f"--steps and --resets must be >= 1, got {a.steps} and {a.resets}")
    result = soak(a.steps, a.resets, a.town, a.density, not a.no_progress)
    write_text(a.out, json.dumps(result, indent=1) + "\n")
    print(
        f"{result['steps']} steps, {result['resets']} resets in {result['seconds']} s "
        f"({result['steps_per_s']} steps/s): RSS {result['rss_after_warmup_mb']} MB after "
        f"warm-up -> {result['rss_end_mb']} MB at the end (max {result['rss_max_mb']} MB), "
        f"{result['slope_mb_per_1000_resets']} MB per 1000 resets; wrote {a.out}"
    )


if __name__ == "__main__":
    main()
