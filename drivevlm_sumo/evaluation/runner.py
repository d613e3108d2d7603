"""Run a policy for episodes and keep every step: the engine behind ``drive`` and
``quickstart``. Results are written atomically; an episode that fails is recorded with
termination reason ``error`` and its message, not dropped."""

from __future__ import annotations

import traceback
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import gymnasium as gym
import pandas as pd

from drivevlm_sumo.atomic import replacing
from drivevlm_sumo.config import density_label
from drivevlm_sumo.evaluation.metrics import (
    STEP_COLUMNS,
    episode_metrics,
    step_row,
    with_collision_intervals,
)
from drivevlm_sumo.policies import TrainedPolicy, make_policy
from drivevlm_sumo.progress import progress_bar


@dataclass
class DriveJob:
    """What to drive: one env configuration, a policy and how many episodes."""

    policy: str = "autopilot"
    town: str = "town02"
    density: Any = "regular"
    episodes: int = 2
    seed: int = 0
    routes: str = "random"  # "random" or "test" (the town's fixed routes in turn)
    max_steps: int | None = 3000
    reward: str = "none"
    env_kwargs: dict = field(default_factory=dict)
    labels: dict = field(default_factory=dict)  # episode columns to set (run, algo, seed, ...)


def run_job(
    job: DriveJob,
    frames: list | None = None,
    progress: bool = True,
) -> tuple[pd.DataFrame, pd.DataFrame]:
    """Drive ``job.episodes`` episodes; returns (steps, episodes) DataFrames.

    ``frames``, if given, collects (episode, step, BEV image) every 25 steps.
    """
    rows: list[dict] = []
    episodes: list[dict] = []
    route_for = (lambda k: "random") if job.routes == "random" else (lambda k: k % 10)
    bar = progress_bar(progress, "{task.fields[rate]:>7.0f} steps/s")
    with bar:
        name = job.labels.get("run", job.policy)
        task = bar.add_task(f"{name} on {job.town}", total=job.episodes, rate=0.0)
        steps_done, t_start = 0, _now()
        policy = None
        for ep in range(job.episodes):
            route = route_for(ep)
            meta = {
                "episode": ep,
                "town": job.town,
                "density": density_label(job.density),
                "policy": job.policy,
                "reward": job.reward,
                "algo": None,
                "seed": job.seed + ep,
                "episode_seed": job.seed + ep,
                "route": None if route == "random" else route,
                **job.labels,
            }
            ep_rows: list[dict] = []
            env = None
            try:
                env = gym.make(
                    "DriveVLMSumo-v0",
                    town=job.town,
                    density=job.density,
                    route=route,
                    max_steps=job.max_steps,
                    reward=job.reward,
                    **job.env_kwargs,
                )
                if not isinstance(policy, TrainedPolicy):  # a trained net loads once
                    policy = make_policy(job.policy, env, seed=job.seed + ep)
                obs, info = env.reset(seed=job.seed + ep)
                while True:
                    obs, reward, terminated, truncated, info = env.step(policy(env))
                    ep_rows.append(
                        step_row(ep, info, float(reward) if job.reward != "none" else None)
                    )
                    if frames is not None and info["step"] % 25 == 0 and "bev" in obs:
                        frames.append((ep, info["step"], obs["bev"]))
                    if terminated or truncated:
                        break
                meta.update(episode_metrics(pd.DataFrame(ep_rows)), error=None)
            except Exception as exc:  # recorded, not dropped: a sweep must see its failures
                meta.update(episode_metrics(pd.DataFrame(ep_rows, columns=STEP_COLUMNS)))
                meta.update(
                    termination_reason="error",
                    error=f"{type(exc).__name__}: {exc}\n{traceback.format_exc(limit=3)}",
                )
            finally:
                if env is not None:
                    env.close()
            rows.extend(ep_rows)
            episodes.append(meta)
            steps_done += len(ep_rows)
            bar.update(task, advance=1, rate=steps_done / max(_now() - t_start, 1e-9))
    steps_df = pd.DataFrame(
        rows, columns=list(STEP_COLUMNS) + sorted({k for r in rows for k in r} - set(STEP_COLUMNS))
    )
    return steps_df, with_collision_intervals(pd.DataFrame(episodes))


def _now() -> float:
    import time

    return time.perf_counter()


def write_parquet(df: pd.DataFrame, path: Path) -> None:
    """Write atomically: a temporary sibling, then a rename."""
    with replacing(path) as tmp:
        df.to_parquet(tmp, index=False)
