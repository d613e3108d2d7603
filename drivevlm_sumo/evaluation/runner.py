"""Run a policy for episodes and keep every step: the engine behind ``drive``,
``evaluate`` and the sweeps. A configuration error stops the job at once; an episode that
fails at run time is recorded with termination reason ``error`` and its message, not
dropped. With an output folder, episodes are written as they finish (atomically), and a
re-run with the same inputs resumes after them, redoing the failed ones."""

from __future__ import annotations

import hashlib
import json
import os
import traceback
from dataclasses import asdict, dataclass, field
from pathlib import Path
from typing import Any

import gymnasium as gym
import pandas as pd

from drivevlm_sumo.atomic import replacing, write_json
from drivevlm_sumo.config import TrainEnv, density_label, typed
from drivevlm_sumo.errors import ConfigError, unknown_choice
from drivevlm_sumo.evaluation.metrics import (
    STEP_COLUMNS,
    episode_metrics,
    step_row,
    with_collision_intervals,
)
from drivevlm_sumo.policies import TrainedPolicy, make_policy
from drivevlm_sumo.progress import progress_bar
from drivevlm_sumo.render.bev import bev_rgb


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
    # read a policy folder that holds only an SB3 model.zip (unpickled: it can run code)
    trust: bool = False
    # the public VLM-RL reference's evaluation cut-off (eval.py: 150 steps): an episode
    # ends as "not_started" at this step when the ego is still before its route's first
    # waypoint, here when it has driven less than START_M (None: no cut-off;
    # docs/evaluation.md#the-reference-start-cut-off)
    start_cutoff_steps: int | None = None


# the reference's route waypoints lie 1 m apart: before the first = less than 1 m driven
START_M = 1.0


def job_inputs(job: DriveJob) -> dict[str, Any]:
    """Everything a job's results depend on: its settings, the town's files, the trained
    model's file and the package version. Kept results are reused only when all match."""
    from drivevlm_sumo import __version__
    from drivevlm_sumo.nets.registry import town_files

    files = town_files(job.town)
    digest = hashlib.sha1()
    for path in (files.net, files.spawn_points, files.routes):
        digest.update(path.read_bytes() if path.is_file() else b"-")
    model_stamp = None
    for name in ("policy.safetensors", "model.zip"):  # the file the policy is read from
        model = Path(job.policy) / name
        if model.is_file():
            st = model.stat()
            model_stamp = [name, st.st_size, st.st_mtime_ns]
            break
    settings = {k: v for k, v in asdict(job).items() if k != "trust"}
    if settings.get("start_cutoff_steps") is None:  # unset: results kept from before match
        settings.pop("start_cutoff_steps", None)
    return {
        "job": json.loads(json.dumps(settings, sort_keys=True, default=str)),
        "town_files": digest.hexdigest(),
        "model": model_stamp,
        "version": __version__,
    }


def _kept(out: Path, inputs: dict[str, Any]) -> tuple[list[dict], list[dict]]:
    """The steps and episodes a previous run with the same inputs left in ``out`` (failed
    episodes dropped: they are redone); anything else there is removed, so that no earlier
    run's files look current."""
    marker, steps_file, eps_file = out / "job.json", out / "steps.parquet", out / "episodes.parquet"
    same = False
    if marker.is_file():
        try:
            same = json.loads(marker.read_text()) == inputs
        except json.JSONDecodeError:
            same = False
    if same and eps_file.is_file() and steps_file.is_file():
        eps = pd.read_parquet(eps_file)
        eps = eps[eps["termination_reason"] != "error"]
        steps = pd.read_parquet(steps_file)
        steps = steps[steps["episode"].isin(eps["episode"])]
        return steps.to_dict("records"), eps.to_dict("records")
    for path in (steps_file, eps_file, marker):
        path.unlink(missing_ok=True)
    out.mkdir(parents=True, exist_ok=True)
    write_json(marker, inputs)
    return [], []


def _frames(rows: list[dict], episodes: list[dict]) -> tuple[pd.DataFrame, pd.DataFrame]:
    steps_df = pd.DataFrame(
        rows, columns=list(STEP_COLUMNS) + sorted({k for r in rows for k in r} - set(STEP_COLUMNS))
    )
    eps = pd.DataFrame(episodes)
    if len(eps):
        eps = eps.sort_values("episode", kind="stable").reset_index(drop=True)
        steps_df = steps_df.sort_values(["episode", "step"], kind="stable").reset_index(drop=True)
        eps = with_collision_intervals(eps)
    return steps_df, eps


# reset seeds are C longs in the parquet tables and in SUMO's seeding: the first seed of a
# job and every seed it derives stay within 0 .. MAX_RESET_SEED
MAX_RESET_SEED = 2**31 - 1


def check_reset_seeds(first: Any, count: int, what: str = "seed") -> None:
    """``first`` .. ``first + count - 1`` are reset seeds (0 .. MAX_RESET_SEED)."""
    if isinstance(first, bool) or not isinstance(first, int) or first < 0:
        raise ConfigError(f"{what} {first!r} must be an integer >= 0")
    if first + count - 1 > MAX_RESET_SEED:
        raise ConfigError(
            f"{what} {first} is too large: its {count} episodes' reset seeds must stay "
            f"within 0..{MAX_RESET_SEED}"
        )


def check_out(out: Path) -> None:
    """An output folder that can be made: not a file, names within the file system's
    limits, below a folder that exists (checked before anything is written)."""
    out = Path(out)
    if len(os.fsencode(str(out.absolute()))) > 4000 or any(
        len(os.fsencode(part)) > 255 for part in out.parts
    ):
        raise ConfigError(
            f"--out {str(out)[:80]!r}... is too long: names of at most 255 bytes, a path "
            "of at most 4000"
        )
    if out.exists() and not out.is_dir():
        raise ConfigError(f"--out {str(out)!r} is a file, not a folder")
    parent = out
    while not parent.exists():
        parent = parent.parent
    if not parent.is_dir():
        raise ConfigError(f"--out {str(out)!r} lies below {str(parent)!r}, which is a file")


def validate_job(job: DriveJob) -> TrainedPolicy | None:
    """Every input of a job checked before anything is written (a refused job changes
    nothing on disk); returns the trained policy it drives, loaded once, if any."""
    from drivevlm_sumo.config import resolve_density
    from drivevlm_sumo.nets.registry import town_files
    from drivevlm_sumo.policies import POLICIES
    from drivevlm_sumo.rewards import names, reward_config

    files = town_files(job.town)
    resolve_density(job.density)
    if job.routes not in ("random", "test"):
        raise unknown_choice("routes", job.routes, ("random", "test"))
    if isinstance(job.episodes, bool) or not isinstance(job.episodes, int) or job.episodes < 1:
        raise ConfigError(f"episodes {job.episodes!r} must be an integer >= 1")
    if job.routes == "test":
        n = len(files.load_routes())
        if job.episodes > n:
            raise ConfigError(
                f"episodes {job.episodes} is more than {files.name}'s {n} test routes "
                f"(one episode per route: at most {n})"
            )
    if job.max_steps is not None and (
        isinstance(job.max_steps, bool) or not isinstance(job.max_steps, int) or job.max_steps < 1
    ):
        raise ConfigError(f"max steps {job.max_steps!r} must be an integer >= 1")
    check_reset_seeds(job.seed, job.episodes)
    cut = job.start_cutoff_steps
    if cut is not None and (isinstance(cut, bool) or not isinstance(cut, int) or cut < 1):
        raise ConfigError(f"start cut-off {cut!r} must be an integer >= 1 (steps) or None")
    if job.reward not in names():
        raise unknown_choice("reward", job.reward, names())
    settings = dict(job.env_kwargs)
    constants = settings.pop("reward_config", None)  # select passes the run's reward's
    if constants is not None:
        reward_config(constants)
    typed(TrainEnv, settings, "env_kwargs")
    if job.policy in POLICIES:
        return None
    return TrainedPolicy(Path(job.policy), trust=job.trust)


def not_started(job: DriveJob, info: dict[str, Any]) -> bool:
    """The reference's evaluation cut-off (eval.py: ``step_count >= 150 and
    current_waypoint_index == 0``): at ``start_cutoff_steps`` steps or later, the ego is
    still before its route's first waypoint (has driven less than START_M)."""
    cut = job.start_cutoff_steps
    return cut is not None and info["step"] >= cut and info["distance_m"] < START_M


def run_job(
    job: DriveJob,
    frames: list | None = None,
    progress: bool = True,
    out: Path | None = None,
) -> tuple[pd.DataFrame, pd.DataFrame]:
    """Drive ``job.episodes`` episodes; returns (steps, episodes) DataFrames.

    ``frames``, if given, collects (episode, step, BEV image) every 25 steps. ``out``: the
    folder where ``steps.parquet`` and ``episodes.parquet`` grow episode by episode
    (``job.json`` holds the inputs they belong to); episodes already there with the same
    inputs are not driven again.
    """
    trained = validate_job(job)  # before anything in ``out`` is touched
    if out is not None:
        check_out(out)
    rows: list[dict] = []
    episodes: list[dict] = []
    if out is not None:
        rows, episodes = _kept(out, job_inputs(job))
    done = {int(e["episode"]) for e in episodes}
    route_for = (lambda k: "random") if job.routes == "random" else (lambda k: k % 10)
    bar = progress_bar(progress, "{task.fields[rate]:>7.0f} steps/s")
    with bar:
        name = job.labels.get("run", job.policy)
        task = bar.add_task(f"{name} on {job.town}", total=job.episodes, rate=0.0)
        bar.update(task, advance=len(done))
        steps_done, t_start = 0, _now()
        policy: Any = trained
        for ep in range(job.episodes):
            if ep in done:
                continue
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
                    policy = make_policy(job.policy, env, seed=job.seed + ep, trust=job.trust)
                obs, info = env.reset(seed=job.seed + ep)
                while True:
                    obs, reward, terminated, truncated, info = env.step(policy(env))
                    ep_rows.append(
                        step_row(ep, info, float(reward) if job.reward != "none" else None)
                    )
                    if frames is not None and info["step"] % 25 == 0 and "bev" in obs:
                        frames.append((ep, info["step"], bev_rgb(obs["bev"])))
                    if terminated or truncated:
                        break
                    if not_started(job, info):
                        ep_rows[-1]["termination_reason"] = "not_started"
                        break
                meta.update(episode_metrics(pd.DataFrame(ep_rows)), error=None)
            except ConfigError:  # a bad setting fails every episode alike: stop now
                raise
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
            if out is not None:  # the finished episode is on disk before the next begins
                steps_df, eps_df = _frames(rows, episodes)
                write_parquet(steps_df, out / "steps.parquet")
                write_parquet(eps_df, out / "episodes.parquet")
            bar.update(task, advance=1, rate=steps_done / max(_now() - t_start, 1e-9))
    return _frames(rows, episodes)


def failures(episodes: pd.DataFrame) -> list[str]:
    """One line per failed episode: its number and the first line of its error."""
    if "termination_reason" not in episodes or "error" not in episodes:
        return []
    bad = episodes[episodes["termination_reason"] == "error"]
    return [
        f"episode {int(r['episode'])}: {str(r['error']).splitlines()[0]}" for _, r in bad.iterrows()
    ]


def _now() -> float:
    import time

    return time.perf_counter()


def write_parquet(df: pd.DataFrame, path: Path) -> None:
    """Write atomically: a temporary sibling, then a rename."""
    with replacing(path) as tmp:
        df.to_parquet(tmp, index=False)
