"""A run's checkpoint chosen on validation routes, never on the test routes.

Every checkpoint of a run (``checkpoints/model_<N>_steps.zip``, and its final
``model.zip`` when no checkpoint has its step count) drives the same episodes on
random routes of its training town and density (reset seeds from ``VALIDATION_SEED``,
far from any training run's seeds; the test protocol drives the town's fixed routes
instead), with deterministic actions and the run's own reward and reward settings logged.
The checkpoint with the best mean score over those episodes is the run's ``best/`` (as
Stable-Baselines3's ``EvalCallback`` keeps a best model, here after training: one SUMO
per process). A short run's policy passes through phases
(docs/reports/2026-12-quickstart-recipe.md#recipes-on-validation-routes:
it drives off, collides, learns to stop and stands for a while before it drives again),
and its last checkpoint may fall in any of them. Two criteria:

- ``driving_score`` (default): the CARLA leaderboard's driving score, route completion
  times a factor per infraction: 0.50 for a pedestrian (and an animal) hit, 0.60 for a
  vehicle, motorcycle or bicycle, 0.65 for static infrastructure, 0.70 per red light
  passed. It asks what a test asks, how far a policy gets and what it hits on the way.
- ``return``: the mean return of the run's training reward. With the DriveVLM-RL reward
  a policy that stands among traffic earns nearly full reward per step (R_norm near 0
  sets v_desired near 0, Eq. 10), so a standing checkpoint can win it
  (docs/reports/2026-12-standing-reward.md#the-reward-pays-for-standing-among-traffic).

Writes, inside the run folder: ``selection/<N>/`` (each candidate in the deployment form
and its episodes, resumed like any drive), ``selection/selection.csv`` (one row per
checkpoint) and ``best/`` (the chosen policy in the deployment form, training/deploy.py,
and ``run.json`` with the choice recorded under ``selected``).
"""

from __future__ import annotations

import json
import os
import shutil
import zipfile
from dataclasses import dataclass
from pathlib import Path

import pandas as pd

from drivevlm_sumo.atomic import replacing, write_json
from drivevlm_sumo.checked import Checked
from drivevlm_sumo.deployment import DESCRIPTION, WEIGHTS, has_policy, read_run
from drivevlm_sumo.errors import ConfigError, unknown_choice
from drivevlm_sumo.training.deploy import convert

VALIDATION_SEED = 900_000
CRITERIA = ("driving_score", "return")
# the CARLA leaderboard's infraction factors, by this env's collision classes
INFRACTION_FACTOR = {
    "pedestrian": 0.50,
    "animal": 0.50,
    "vehicle": 0.60,
    "motorcycle": 0.60,
    "bicycle": 0.60,
    "static": 0.65,
}
RED_LIGHT_FACTOR = 0.70


def candidates(run: Path) -> list[tuple[int, Path]]:
    """(env steps, model file) of a run's checkpoints and its final model, oldest first."""
    from drivevlm_sumo.training.train import checkpoint_files

    found = {steps: path for path, steps in checkpoint_files(run)}
    final = run / "model.zip"
    if final.is_file():
        with zipfile.ZipFile(final) as z:  # SB3's archive: its counters in "data"
            steps = int(json.loads(z.read("data"))["num_timesteps"])
        found.setdefault(steps, final)
    return sorted(found.items())


def deployment_form(checkpoint: Path, run: dict, folder: Path) -> None:
    """A checkpoint's policy in the deployment form in ``folder`` (training/deploy.py),
    read from its tensors alone, with the checkpoint's time stamp: the same checkpoint gives
    the same stamp, so a candidate's kept validation episodes are reused."""
    folder.mkdir(parents=True, exist_ok=True)
    write_json(folder / "run.json", run)
    weights = folder / WEIGHTS
    stamp = checkpoint.stat().st_mtime_ns
    if has_policy(folder) and weights.stat().st_mtime_ns == stamp:
        return
    convert(checkpoint, run, folder)
    os.utime(weights, ns=(stamp, stamp))
    (folder / "model.zip").unlink(missing_ok=True)  # an older selection's SB3 copy


def driving_scores(steps: pd.DataFrame, episodes: pd.DataFrame) -> pd.Series:
    """Each episode's driving score (module docstring), indexed by episode."""
    score = episodes.set_index("episode")["RC"].astype(float).copy()
    hits = steps.loc[steps["collision"].astype(bool), ["episode", "collision_class"]]
    for ep, kls in hits.itertuples(index=False):
        score[ep] *= INFRACTION_FACTOR[kls]
    reds = episodes.set_index("episode")["red_lights"].astype(int)
    return score * RED_LIGHT_FACTOR**reds


def select_checkpoint(
    run_dir: str | Path,
    episodes: int = 5,
    max_steps: int = 600,
    seed: int = VALIDATION_SEED,
    criterion: str = "driving_score",
    progress: bool = True,
    min_steps: int = 0,
) -> pd.DataFrame:
    """Drive every checkpoint of ``run_dir`` (of at least ``min_steps`` env steps) on
    ``episodes`` validation routes of at most ``max_steps`` steps; write the table and
    ``best/`` (module docstring) and return the table (steps, driving_score, return, AS,
    TD, RC, collisions, endings; ``best`` marks the choice)."""
    from drivevlm_sumo.evaluation.evaluate import model_info
    from drivevlm_sumo.evaluation.runner import DriveJob, failures, run_job

    run = Path(run_dir)
    if criterion not in CRITERIA:
        raise unknown_choice("selection criterion", criterion, CRITERIA)
    if not (run / "run.json").is_file():
        raise ConfigError(f"{str(run)!r} is not a training run's folder (no run.json)")
    if not isinstance(episodes, int) or episodes < 1:
        raise ConfigError(f"select: episodes={episodes!r} must be an integer >= 1")
    if not isinstance(max_steps, int) or max_steps < 1:
        raise ConfigError(f"select: max_steps={max_steps!r} must be an integer >= 1")
    if not isinstance(min_steps, int) or min_steps < 0:
        raise ConfigError(f"select: min_steps={min_steps!r} must be an integer >= 0")
    cfg = read_run(run)
    found = candidates(run)
    if not found:
        raise ConfigError(f"{str(run)!r} has no model.zip and no checkpoints to choose from")
    later = [(steps, path) for steps, path in found if steps >= min_steps]
    if not later:
        raise ConfigError(
            f"select: min_steps={min_steps} leaves no candidate; {str(run)!r} has "
            f"{', '.join(str(s) for s, _ in found)} steps"
        )
    found = later
    if cfg.get("reward", "none") == "none":
        raise ConfigError(f"{str(run)!r} was trained without a reward: nothing to select on")
    rows = []
    for steps, path in found:
        candidate = run / "selection" / str(steps)
        deployment_form(path, cfg, candidate)
        env_kwargs = dict(model_info(str(candidate))["env_kwargs"])
        env_kwargs["reward_config"] = cfg.get("reward_config") or None
        job = DriveJob(
            policy=str(candidate),
            town=cfg["town"],
            density=cfg["density"],
            episodes=episodes,
            seed=seed,
            routes="random",
            max_steps=max_steps,
            reward=cfg["reward"],
            env_kwargs=env_kwargs,
            labels={"run": f"{run.name} at {steps}", "protocol": "validation"},
        )
        steps_df, eps = run_job(job, progress=progress, out=candidate)
        failed = failures(eps)
        if failed:
            raise ConfigError(f"select: checkpoint {steps} failed to drive: {failed[0]}")
        returns = steps_df.groupby("episode")["reward"].sum()
        rows.append(
            {
                "steps": steps,
                "driving_score": float(driving_scores(steps_df, eps).mean()),
                "return": float(returns.mean()),
                "AS": float(eps["AS"].mean()),
                "TD": float(eps["TD"].mean()),
                "RC": float(eps["RC"].mean()),
                "collisions": int(eps["collided"].sum()),
                "endings": ", ".join(
                    f"{k} {v}" for k, v in eps["termination_reason"].value_counts().items()
                ),
            }
        )
    table = pd.DataFrame(rows)
    best = int(table[criterion].idxmax())  # the earliest of equal scores
    table["best"] = table.index == best
    with replacing(run / "selection" / "selection.csv") as tmp:
        table.to_csv(tmp, index=False)
    chosen = table.loc[best]
    out = run / "best"
    out.mkdir(exist_ok=True)
    chosen_dir = run / "selection" / str(int(chosen["steps"]))
    for name in (WEIGHTS, DESCRIPTION):
        with replacing(out / name) as tmp:
            shutil.copyfile(chosen_dir / name, tmp)
    (out / "model.zip").unlink(missing_ok=True)  # an older selection's SB3 copy
    cfg["selected"] = {
        "steps": int(chosen["steps"]),
        "criterion": criterion,
        "driving_score": float(chosen["driving_score"]),
        "return": float(chosen["return"]),
        "validation": {
            "routes": "random",
            "episodes": episodes,
            "max_steps": max_steps,
            "seed": seed,
            "min_steps": min_steps,
        },
    }
    write_json(out / "run.json", cfg)
    return table


@dataclass(frozen=True)
class SelectSettings(Checked):
    """A scenario file's ``select:`` section: how its run's checkpoint is chosen."""

    episodes: int = 5
    max_steps: int = 600
    criterion: str = "driving_score"
    min_steps: int = 0

    def __post_init__(self) -> None:
        super().__post_init__()
        if self.criterion not in CRITERIA:
            raise unknown_choice("selection criterion", self.criterion, CRITERIA)
        for name in ("episodes", "max_steps"):
            if getattr(self, name) < 1:
                raise ConfigError(f"select: {name}={getattr(self, name)!r} must be >= 1")
        if self.min_steps < 0:
            raise ConfigError(f"select: min_steps={self.min_steps!r} must be >= 0")


def select_as(
    run: Path, settings: SelectSettings | None, progress: bool = True
) -> tuple[Path, pd.DataFrame | None]:
    """A scenario file's ``select:`` section applied to ``run``: the folder to evaluate
    (``run/best``, or ``run`` itself when the section is absent) and the table."""
    if settings is None:
        return run, None
    table = select_checkpoint(
        run,
        settings.episodes,
        settings.max_steps,
        criterion=settings.criterion,
        progress=progress,
        min_steps=settings.min_steps,
    )
    return run / "best", table
