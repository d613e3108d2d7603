"""Test-time evaluation (§4.4-§4.6): a policy on the 10 fixed test routes of a town at a
density, over several seeds, in the deployment form (no reward machinery).

One *cell* is one model on one town at one density with one seed: its 10 test routes in
turn. ``evaluate_cell`` runs it; ``evaluate`` runs the cells of several seeds and writes
``steps.parquet`` and ``episodes.parquet`` with run, policy, reward, algo, town, density,
seed and protocol columns.
"""

from __future__ import annotations

import json
from dataclasses import asdict, dataclass
from pathlib import Path
from typing import Any

import pandas as pd

from drivevlm_sumo.atomic import write_text
from drivevlm_sumo.config import density_label
from drivevlm_sumo.errors import ConfigError, unknown_choice
from drivevlm_sumo.evaluation.metrics import TEST_COLUMNS, format_table, summarize
from drivevlm_sumo.evaluation.runner import DriveJob, run_job, write_parquet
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

    def key(self) -> str:
        """A file-name-safe id for the cell."""
        density = density_label(self.density)
        return f"{model_label(self.model)}__{self.town}__{density}__s{self.seed}"

    def to_dict(self) -> dict[str, Any]:
        return asdict(self)


def model_label(model: str) -> str:
    """The run name of a model: a reference policy's name or a run folder's name."""
    return model if model in POLICIES else Path(model).name


def run_model_name(cfg: dict[str, Any]) -> str:
    """A training run's table row: its ``name`` if it has one, else ``<reward>-<algo>``,
    ``-nrac`` when it was trained with no reward after collision (§4.5), so its seeds pool
    and the variants stay apart."""
    if cfg.get("name"):
        return str(cfg["name"])
    nrac = (cfg.get("reward_config") or {}).get("no_reward_after_collision", False)
    return f"{cfg.get('reward')}-{cfg.get('algo')}" + ("-nrac" if nrac else "")


def model_stamp(model: str) -> list[int] | None:
    """Size and mtime of a trained run's model.zip (None for a reference policy or a run
    not trained yet): kept results of a run whose model changed are redone."""
    path = Path(model) / "model.zip"
    if model in POLICIES or not path.is_file():
        return None
    st = path.stat()
    return [st.st_size, st.st_mtime_ns]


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
    run = Path(model)
    if not (run / "model.zip").is_file():
        raise unknown_choice("model", model, [*POLICIES, "a trained run's folder (model.zip)"])
    cfg = json.loads((run / "run.json").read_text()) if (run / "run.json").is_file() else {}
    return {
        "run": run.name,
        "model": run_model_name(cfg),
        "policy": "trained",
        "reward": cfg.get("reward"),
        "algo": cfg.get("algo"),
        "env_kwargs": {
            k: v for k, v in (cfg.get("env_kwargs") or {}).items() if k != "termination"
        },
    }


def evaluate_cell(cell: EvalCell, progress: bool = True) -> tuple[pd.DataFrame, pd.DataFrame]:
    """The steps and episodes of one cell (env reset seeds ``seed * 1000 + route``)."""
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
    job = DriveJob(
        policy=cell.model,
        town=cell.town,
        density=cell.density,
        episodes=cell.episodes,
        seed=cell.seed * 1000,
        routes="test",
        max_steps=cell.max_steps,
        env_kwargs=info["env_kwargs"],
        labels=labels,
    )
    steps, episodes = run_job(job, progress=progress)
    for key in ("run", "seed", "town", "density", "protocol"):
        steps[key] = episodes[key].iloc[0] if len(episodes) else labels.get(key)
    return steps, episodes


def evaluate(
    model: str,
    town: str = "town02",
    density: Any = "regular",
    seeds: tuple[int, ...] = (0, 1, 2),
    out: Path | None = None,
    episodes: int = TEST_ROUTES,
    max_steps: int | None = 3000,
    progress: bool = True,
) -> tuple[pd.DataFrame, pd.DataFrame]:
    """Every seed's cell in turn; returns (steps, episodes).

    With ``out``, each seed's results are kept under ``out/cells/<cell>/`` as soon as it is
    done (parquet files, then ``cell.json``, atomically), so a re-run after an
    interruption skips the seeds already evaluated with the same settings; the combined
    ``steps.parquet`` and ``episodes.parquet`` are written at the end.
    """
    if not seeds:
        raise ConfigError("evaluate needs at least one seed")
    model_info(model)  # a bad model name fails before anything runs
    parts = []
    for s in seeds:
        cell = EvalCell(model, town, density, s, episodes, max_steps)
        parts.append(_cached_cell(cell, out, progress))
    steps = pd.concat([p[0] for p in parts], ignore_index=True)
    eps = pd.concat([p[1] for p in parts], ignore_index=True)
    if out is not None:
        write_parquet(steps, out / "steps.parquet")
        write_parquet(eps, out / "episodes.parquet")
    return steps, eps


def _cached_cell(
    cell: EvalCell, out: Path | None, progress: bool
) -> tuple[pd.DataFrame, pd.DataFrame]:
    if out is None:
        return evaluate_cell(cell, progress)
    folder = out / "cells" / cell.key()
    marker = folder / "cell.json"
    stamp = {**cell.to_dict(), "model_zip": model_stamp(cell.model)}
    settings = json.dumps(stamp, sort_keys=True, default=str)
    if marker.is_file() and marker.read_text() == settings:
        return pd.read_parquet(folder / "steps.parquet"), pd.read_parquet(
            folder / "episodes.parquet"
        )
    steps, eps = evaluate_cell(cell, progress)
    write_parquet(steps, folder / "steps.parquet")
    write_parquet(eps, folder / "episodes.parquet")
    write_text(marker, settings)
    return steps, eps


def summary_markdown(episodes: pd.DataFrame, by: tuple[str, ...] = ("model",)) -> str:
    """The paper's test-table layout (AS, RC, TD, CS, SR, AC; mean ± std over seeds)."""
    table = summarize(episodes, by=by, columns=TEST_COLUMNS, replicate=("run", "seed"))
    return format_table(table, by, TEST_COLUMNS)
