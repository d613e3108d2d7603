"""Test-time evaluation (§4.4-§4.6): a policy on the 10 fixed test routes of a town at a
density, over several seeds, in the deployment form (no reward machinery).

One *cell* is one model on one town at one density with one seed: its 10 test routes in
turn. ``evaluate_cell`` runs it; ``evaluate`` runs the cells of several seeds and writes
``steps.parquet`` and ``episodes.parquet`` with run, policy, reward, algo, town, density,
seed and protocol columns.
"""

from __future__ import annotations

import hashlib
import re
from dataclasses import asdict, dataclass
from pathlib import Path
from typing import Any

import pandas as pd

from drivevlm_sumo.config import density_label
from drivevlm_sumo.errors import ConfigError, unknown_choice
from drivevlm_sumo.evaluation.metrics import TEST_COLUMNS, format_table, summarize
from drivevlm_sumo.evaluation.runner import (
    DriveJob,
    check_out,
    run_job,
    validate_job,
    write_parquet,
)
from drivevlm_sumo.policies import POLICIES

TEST_ROUTES = 10


@dataclass(frozen=True)
class EvalCell:
    """One model on one town at one density with one seed (its test routes in turn)."""

    model: str  # autopilot | stationary | random | a trained run's folder
    town: str = "town02"
    density: Any = "regular"
    seed: int = 0
    episodes: int = TEST_ROUTES  # test routes 0..episodes-1 (cycling past 10)
    max_steps: int | None = 3000
    protocol: str = "test"
    start_cutoff_steps: int | None = None  # runner.DriveJob's (the reference's eval cut-off)

    def key(self) -> str:
        """A file-name-safe id for the cell: slugs of its inputs, never a raw path."""
        density = density_label(self.density)
        return "__".join(
            (slug(model_label(self.model)), slug(self.town), slug(density), f"s{self.seed}")
        )

    def to_dict(self) -> dict[str, Any]:
        out = asdict(self)
        if out["start_cutoff_steps"] is None:  # unset: cells recorded before it still match
            del out["start_cutoff_steps"]
        return out


def slug(text: str) -> str:
    """``text`` as one safe file-name part: letters, digits, ``-``, ``_`` and inner dots;
    a path or anything changed in the making gets a short hash of the whole text, so two
    inputs never share a slug."""
    part = re.sub(r"[^A-Za-z0-9_.-]+", "-", str(text)).strip(".-") or "x"
    if part != str(text):
        part = f"{part[:60]}-{hashlib.sha1(str(text).encode()).hexdigest()[:8]}"
    return part


def model_label(model: str) -> str:
    """The run name of a model: a reference policy's name, a run folder's name, or for a
    run's chosen checkpoint (RUN/best) the run's name and ``_best``."""
    if model in POLICIES:
        return model
    path = Path(model)
    return f"{path.parent.name}_best" if path.name == "best" and path.parent.name else path.name


def run_model_name(cfg: dict[str, Any]) -> str:
    """A training run's table row: its ``name`` if it has one, else ``<reward>-<algo>``,
    ``-nrac`` when it was trained with no reward after collision (§4.5), so its seeds pool
    and the variants stay apart."""
    if cfg.get("name"):
        return str(cfg["name"])
    nrac = (cfg.get("reward_config") or {}).get("no_reward_after_collision", False)
    return f"{cfg.get('reward')}-{cfg.get('algo')}" + ("-nrac" if nrac else "")


def model_info(model: str) -> dict[str, Any]:
    """Labels and env settings of a model: reference policies have no reward or algo;
    a trained run reports its training reward and algorithm and the env settings it was
    trained with (observation sizes must match), less its ``termination`` settings:
    when a test episode ends is the protocol's (§4.1.4), not the training run's."""
    if model in POLICIES:
        return {
            "run": model,
            "model": model,
            "policy": model,
            "reward": None,
            "algo": None,
            "env_kwargs": {},
        }
    from drivevlm_sumo.deployment import has_policy, read_description, read_run

    run = Path(model)
    if has_policy(run):
        cfg = read_description(run).get("run") or {}
    elif (run / "model.zip").is_file():
        cfg = read_run(run) if (run / "run.json").is_file() else {}
    else:
        raise unknown_choice("model", model, [*POLICIES, "a policy folder (policy.json)"])
    if not isinstance(cfg, dict):
        raise ConfigError(f"{model!r}: its run description must be a JSON object")
    # a run's chosen checkpoint (select's RUN/best) is named after its run, so that the
    # training seeds of a model stay separate replicates
    chosen = run.name == "best" and (run.parent / "run.json").is_file()
    return {
        "run": run.parent.name if chosen else run.name,
        "model": run_model_name(cfg),
        "policy": "trained",
        "reward": cfg.get("reward"),
        "algo": cfg.get("algo"),
        "env_kwargs": {
            k: v for k, v in (cfg.get("env_kwargs") or {}).items() if k != "termination"
        },
    }


def cell_job(cell: EvalCell, trust: bool = False) -> DriveJob:
    """What one cell drives: the test routes in turn, env reset seeds ``seed * 1000 +
    route``, a trained run in the env settings it was trained with."""
    info = model_info(cell.model)
    labels = {
        "run": info["run"],
        "model": info["model"],
        "policy": info["policy"],
        "reward": info["reward"],
        "algo": info["algo"],
        "seed": cell.seed,
        "protocol": cell.protocol,
    }
    return DriveJob(
        policy=cell.model,
        town=cell.town,
        density=cell.density,
        episodes=cell.episodes,
        seed=cell.seed * 1000,
        routes="test",
        max_steps=cell.max_steps,
        env_kwargs=info["env_kwargs"],
        labels=labels,
        trust=trust,
        start_cutoff_steps=cell.start_cutoff_steps,
    )


def evaluate_cell(
    cell: EvalCell, progress: bool = True, out: Path | None = None, trust: bool = False
) -> tuple[pd.DataFrame, pd.DataFrame]:
    """The steps and episodes of one cell. ``out``: the cell's folder, written episode by
    episode and resumed (runner.run_job)."""
    job = cell_job(cell, trust)
    steps, episodes = run_job(job, progress=progress, out=out)
    for key in ("run", "seed", "town", "density", "protocol"):
        steps[key] = episodes[key].iloc[0] if len(episodes) else job.labels.get(key)
    return steps, episodes


# evaluation seeds: test-route episodes reset with seed * 1000 + route (runner's range)
MAX_SEED = 1_000_000


def check_seeds(seeds: Any) -> tuple[int, ...]:
    """Evaluation seeds: at least one, each an integer in 0..MAX_SEED, none twice (a seed
    counted twice would shrink the spread over seeds)."""
    seeds = tuple(seeds)
    if not seeds:
        raise ConfigError("evaluation needs at least one seed")
    for s in seeds:
        if isinstance(s, bool) or not isinstance(s, int) or not 0 <= s <= MAX_SEED:
            raise ConfigError(
                f"seed {s!r} must be an integer in 0..{MAX_SEED} (reset seeds are "
                "seed x 1000 + route)"
            )
    twice = sorted({s for s in seeds if seeds.count(s) > 1})
    if twice:
        raise ConfigError(f"seed(s) {twice} given twice: each evaluation seed counts once")
    return seeds


def evaluate(
    model: str,
    town: str = "town02",
    density: Any = "regular",
    seeds: tuple[int, ...] = (0, 1, 2),
    out: Path | None = None,
    episodes: int = TEST_ROUTES,
    max_steps: int | None = 3000,
    progress: bool = True,
    trust: bool = False,
    start_cutoff_steps: int | None = None,
) -> tuple[pd.DataFrame, pd.DataFrame]:
    """Every seed's cell in turn; returns (steps, episodes). ``trust``: a policy folder
    with only an SB3 ``model.zip`` is read too (unpickled: it can run code).
    ``start_cutoff_steps``: the reference's evaluation cut-off (runner.DriveJob).

    With ``out``, each seed's episodes are kept under ``out/cells/<cell>/`` as each one
    finishes (atomically), so a re-run after an interruption drives only the episodes not
    yet done (or failed) with the same inputs; the combined ``steps.parquet`` and
    ``episodes.parquet`` are written at the end.
    """
    check_seeds(seeds)
    model_info(model)  # a bad model name fails before anything runs
    # every cell's inputs checked before any file is written: a refused command changes
    # nothing in ``out``
    cut = start_cutoff_steps
    cells = [
        EvalCell(model, town, density, s, episodes, max_steps, start_cutoff_steps=cut)
        for s in seeds
    ]
    for cell in cells:
        validate_job(cell_job(cell, trust))
    if out is not None:
        check_out(out)
    parts = []
    for cell in cells:
        parts.append(_cached_cell(cell, out, progress, trust))
    steps = pd.concat([p[0] for p in parts], ignore_index=True)
    eps = pd.concat([p[1] for p in parts], ignore_index=True)
    if out is not None:
        write_parquet(steps, out / "steps.parquet")
        write_parquet(eps, out / "episodes.parquet")
    return steps, eps


def _cached_cell(
    cell: EvalCell, out: Path | None, progress: bool, trust: bool = False
) -> tuple[pd.DataFrame, pd.DataFrame]:
    """A cell run in its own folder: episodes kept from an earlier run with the same
    inputs (settings, town files, model file, package version) are reused, failed ones
    redone."""
    return evaluate_cell(cell, progress, None if out is None else out / "cells" / cell.key(), trust)


def summary_markdown(episodes: pd.DataFrame, by: tuple[str, ...] = ("model",)) -> str:
    """The paper's test-table layout (AS, RC, TD, CS, SR, AC; mean ± std over seeds)."""
    table = summarize(episodes, by=by, columns=TEST_COLUMNS, replicate=("run", "seed"))
    return format_table(table, by, TEST_COLUMNS)
