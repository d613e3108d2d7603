"""The paper's tables and training curves from a results folder (``drivevlm-sumo report``).

A results folder holds any mix of training runs (folders with ``run.json``,
``training_episodes.csv`` and, once training has ended, ``policy.json``, written by
``train``; a run without its ``policy.json`` is named in the report and left out of its
tables) and evaluation results
(``episodes.parquet`` from ``evaluate`` or ``sweep``; per-cell copies under ``cells/`` are
not counted twice). Tables, each as Markdown and CSV:

- training: AS, RC, TD, CS, CR, ICT, DCF, TCF over each run's last 100 training episodes
  (Table 2), mean ± std over the runs of a model (its training seeds); TCF, DCF and ICT
  as the paper computes them (``evaluation.metrics``)
- training_nrac: the no-reward-after-collision runs (Table 4): AS, RC, TD, CR over vehicle
  collisions, ICT, ExtCR, ExtCol
- test, nrac: AS, RC, TD, CS, SR, AC per model (Tables 3 and 5)
- cross_town: the same per town and model (Table 6); density: per density and model
  (Table 7)

Test-table standard deviations are over replicates (a trained run or reference policy x
an evaluation seed), as the paper's "over 3 seeds".

A table compares like with like only if its runs share the env's and the rewards' code:
each run's ``run.json`` records their hashes (``provenance.code_sha256``), and a model
whose runs were trained with other code than most of the table's is marked ``†`` with a
note under the table (runs that predate the record are not judged).
"""

from __future__ import annotations

import json
import math
import warnings
from collections import Counter
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
import pandas as pd  # noqa: E402
from matplotlib.ticker import EngFormatter  # noqa: E402

from drivevlm_sumo.atomic import replacing, write_text  # noqa: E402
from drivevlm_sumo.evaluation.evaluate import run_model_name  # noqa: E402
from drivevlm_sumo.evaluation.metrics import (  # noqa: E402
    NRAC_TRAIN_COLUMNS,
    TEST_COLUMNS,
    TRAIN_REPORT_COLUMNS,
    format_table,
    rolling_training_metrics,
    summarize,
    training_metrics,
)
from drivevlm_sumo.evaluation.paper import (  # noqa: E402
    FIGURES,
    FULL_METHOD,
    NRAC_FIGURE,
    TABLES,
    beside_paper,
    format_beside,
    headline_models,
)
from drivevlm_sumo.progress import clock  # noqa: E402

PROTOCOL_GROUPS: dict[str, tuple[str, ...]] = {
    "test": ("model",),
    "nrac": ("model",),
    "cross_town": ("town", "model"),
    "density": ("density", "model"),
    "ablation": ("model",),
}
CURVE_COLUMNS = ("CR", "ICT", "DCF", "AS", "RC", "TD")
# the no-reward-after-collision figure's panels: vehicle collisions, the extreme collision
# number (cumulative) and rate (pedestrians, bicycles, motorcycles), as the paper's
NRAC_CURVE_COLUMNS = ("CR_vehicle", "ICT", "ExtCol", "ExtCR", "RC", "TD")
REPLICATE = ("run", "seed")


# ------------------------------------------------------------------------- loading
def _started_runs(root: Path) -> list[Path]:
    """Folders under ``root`` with ``run.json`` and ``training_episodes.csv``."""
    return sorted(
        p.parent for p in root.rglob("run.json") if (p.parent / "training_episodes.csv").is_file()
    )


def training_runs(root: Path) -> list[Path]:
    """Finished training run folders under ``root``: ``run.json``,
    ``training_episodes.csv`` and the deployment ``policy.json``, which training writes
    last (training/train.py). A run still training, or stopped before its end, is left out
    of every table (``unfinished_runs``): its last 100 episodes are not the run's."""
    return [run for run in _started_runs(root) if (run / "policy.json").is_file()]


def unfinished_runs(root: Path) -> list[Path]:
    """Training run folders under ``root`` without their final ``policy.json``."""
    return [run for run in _started_runs(root) if not (run / "policy.json").is_file()]


def warmup_env_steps(cfg: dict) -> int:
    """Env steps a run's autopilot drove before the learner (``warmup_policy: autopilot``:
    SAC's ``learning_starts`` decisions of ``action_repeat`` env steps each); 0 otherwise."""
    if cfg.get("warmup_policy", "random") != "autopilot":
        return 0
    from drivevlm_sumo.training.config import CPU_PROFILE, SAC_DEFAULTS

    defaults = CPU_PROFILE["sac"] if cfg.get("profile") == "cpu" else SAC_DEFAULTS
    starts = (cfg.get("algo_kwargs") or {}).get("learning_starts", defaults["learning_starts"])
    return int(starts) * int(cfg.get("action_repeat", 1))


def load_training_log(run: Path) -> tuple[dict, pd.DataFrame]:
    """A run's configuration and its per-episode training log, ``total_steps`` in env
    steps (the log counts SB3's steps: decisions of ``action_repeat`` env steps each).
    Episodes begun in an autopilot warmup are the autopilot's, not the learner's: they are
    left out (``warmup_env_steps``)."""
    cfg = json.loads((run / "run.json").read_text())
    log = pd.read_csv(run / "training_episodes.csv", on_bad_lines="skip")
    if "total_steps" in log:
        repeat = int(cfg.get("action_repeat", 1))
        log["total_steps"] = log["total_steps"] * repeat
        warmup = warmup_env_steps(cfg)
        if warmup and "steps" in log:  # "steps": the episode's env steps, in each env
            began = log["total_steps"] - log["steps"] * int(cfg.get("n_envs", 1))
            log = log[began >= warmup].reset_index(drop=True)
    return cfg, log


def load_episodes(root: Path) -> pd.DataFrame:
    """Every ``episodes.parquet`` under ``root`` except per-cell copies and a run's
    checkpoint selection on validation routes (training/select.py), concatenated."""
    parts = [
        pd.read_parquet(p)
        for p in sorted(root.rglob("episodes.parquet"))
        if not {"cells", "selection"} & set(p.relative_to(root).parts)
    ]
    if not parts:
        return pd.DataFrame()
    eps = pd.concat(parts, ignore_index=True)
    if "model" not in eps:
        eps["model"] = eps.get("run", eps["policy"])
    if "protocol" not in eps:
        eps["protocol"] = "test"
    if "run" not in eps:
        eps["run"] = eps["model"]
    return eps


CODE_MARK = " †"
CODE_NOTE = (
    "† trained with other env or reward code than this table's other runs "
    "(run.json provenance.code_sha256): not a like-for-like comparison"
)


def run_codes(root: Path) -> dict[str, str | None]:
    """Each training run's (folder name's) env and reward code hashes, None where its
    run.json predates them."""
    from drivevlm_sumo.training.provenance import read_provenance

    codes: dict[str, str | None] = {}
    for run in training_runs(root):
        code = (read_provenance(run) or {}).get("code_sha256")
        codes[run.name] = (
            f"{code.get('env')}:{code.get('reward')}" if isinstance(code, dict) else None
        )
    return codes


def odd_code(model_runs: dict[str, set[str]], codes: dict[str, str | None]) -> list[str]:
    """The models whose runs were trained with other code than most of the table's runs."""
    known = [codes[r] for runs in model_runs.values() for r in runs if codes.get(r)]
    if len(set(known)) <= 1:
        return []
    common = Counter(known).most_common(1)[0][0]
    return sorted(
        m for m, runs in model_runs.items() if any(codes.get(r) not in (None, common) for r in runs)
    )


def _marked(table: pd.DataFrame, odd: list[str]) -> pd.DataFrame:
    """The Markdown's rows: ``CODE_MARK`` after the models in ``odd``."""
    if not odd:
        return table
    return table.assign(model=[f"{m}{CODE_MARK}" if m in odd else m for m in table["model"]])


def _training_model_runs(root: Path, nrac: bool) -> dict[str, set[str]]:
    out: dict[str, set[str]] = {}
    for run in training_runs(root):
        cfg = json.loads((run / "run.json").read_text())
        if run_model_name(cfg).endswith("-nrac") == nrac:
            out.setdefault(run_model_name(cfg), set()).add(run.name)
    return out


# ------------------------------------------------------------------------- tables
def training_table(root: Path, nrac: bool = False) -> pd.DataFrame:
    """One row per model (reward-algo): Table 2's columns, mean and std over its runs;
    ``nrac``: the no-reward-after-collision runs with Table 4's columns, where CR counts
    vehicle (and kerb) collisions and ExtCR, ExtCol the vulnerable road users."""
    rows = []
    for run in training_runs(root):
        cfg, log = load_training_log(run)
        if len(log) == 0 or run_model_name(cfg).endswith("-nrac") != nrac:
            continue
        figures = training_metrics(log)
        if nrac:
            figures["CR"] = figures["CR_vehicle"]
        rows.append(
            {
                "model": run_model_name(cfg),
                "run": run.name,
                "seed": cfg.get("seed", 0),
                "steps": int(log["total_steps"].iloc[-1]),
                **figures,
            }
        )
    if not rows:
        return pd.DataFrame()
    per_run = pd.DataFrame(rows)
    out = []
    for model, group in per_run.groupby("model", sort=True):
        row: dict[str, object] = {"model": model, "runs": len(group), "seeds": len(group)}
        for c in NRAC_TRAIN_COLUMNS if nrac else TRAIN_REPORT_COLUMNS:
            values = group[c].astype(float)
            row[c] = float(values.mean())
            row[f"{c}_std"] = float(values.std(ddof=1)) if len(values) > 1 else 0.0
        out.append(row)
    return pd.DataFrame(out)


def test_tables(episodes: pd.DataFrame) -> dict[str, tuple[pd.DataFrame, tuple[str, ...]]]:
    """Per protocol in the episodes: (summary table, its grouping columns)."""
    tables: dict[str, tuple[pd.DataFrame, tuple[str, ...]]] = {}
    if len(episodes) == 0:
        return tables
    for protocol, group in episodes.groupby("protocol", sort=True):
        by = PROTOCOL_GROUPS.get(str(protocol), ("town", "density", "model"))
        table = summarize(group, by=by, columns=TEST_COLUMNS, replicate=REPLICATE)
        tables[str(protocol)] = (table, by)
    return tables


CURVE_POINTS = 200  # episode ends per run at which the curves are computed


_ROLLING: dict[tuple[str, int, int], pd.DataFrame] = {}


def _rolling(run: Path, log: pd.DataFrame) -> pd.DataFrame:
    """A run's rolling training metrics at ``CURVE_POINTS`` episode ends, computed once per
    version of its log (a report draws each run in several figures)."""
    stamps = [(run / name).stat().st_mtime_ns for name in ("training_episodes.csv", "run.json")]
    key = (str(run.resolve()), *stamps)
    if key not in _ROLLING:
        if len(_ROLLING) > 256:
            _ROLLING.clear()
        _ROLLING[key] = rolling_training_metrics(log, points=CURVE_POINTS)
    return _ROLLING[key]


def model_curves(
    runs: list[Path], points: int = 200, columns: tuple[str, ...] = CURVE_COLUMNS
) -> dict[str, pd.DataFrame]:
    """Per model (its runs are its seeds): each curve column's mean and std over the runs
    on a common grid of env steps (up to the shortest run), ``<col>`` and ``<col>_std``."""
    grouped: dict[str, list[pd.DataFrame]] = {}
    for run in runs:
        cfg, log = load_training_log(run)
        if len(log):
            grouped.setdefault(run_model_name(cfg), []).append(_rolling(run, log))
    out = {}
    for model, curves in grouped.items():
        start = max(float(c["total_steps"].iloc[0]) for c in curves)
        end = min(float(c["total_steps"].iloc[-1]) for c in curves)
        grid = np.linspace(start, end, points) if end > start else np.array([end])
        table: dict[str, np.ndarray] = {"total_steps": grid}
        for col in columns:
            ys = np.stack([np.interp(grid, c["total_steps"], c[col].astype(float)) for c in curves])
            with warnings.catch_warnings():  # NaN where no run has a value yet (ICT, DCF
                warnings.simplefilter("ignore", RuntimeWarning)  # before the first collision)
                table[col] = np.nanmean(ys, axis=0) if np.isfinite(ys).any() else ys[0]
                table[f"{col}_std"] = np.nanstd(ys, axis=0) if len(curves) > 1 else 0 * grid
        out[model] = pd.DataFrame(table).assign(runs=len(curves))
    return out


def _model_of(run: Path) -> str:
    return run_model_name(json.loads((run / "run.json").read_text()))


def training_curves(
    root: Path,
    path: Path,
    models: tuple[str, ...] | None = None,
    title: str | None = None,
    columns: tuple[str, ...] = CURVE_COLUMNS,
) -> Path | None:
    """CR, ICT, DCF, AS, RC and TD (or six other ``columns``) against environment steps:
    per model the mean over its runs (seeds) with a band of one standard deviation, as the
    paper's figures; ``models``: those models' runs only (None: every run)."""
    runs = training_runs(root)
    if models is not None:
        runs = [r for r in runs if _model_of(r) in models]
    if not runs:
        return None
    fig, axes = plt.subplots(2, 3, figsize=(13, 6.5))
    warmup = max(warmup_env_steps(json.loads((r / "run.json").read_text())) for r in runs)
    if warmup:  # where the autopilot drove (its episodes are not the learner's: not drawn)
        for ax in axes.flat:
            ax.axvspan(0, warmup, color="0.85", lw=0, label="autopilot warmup")
    for model, curve in sorted(model_curves(runs, columns=columns).items()):
        n = int(curve["runs"].iloc[0])
        for ax, col in zip(axes.flat, columns, strict=True):
            x, y, sd = curve["total_steps"], curve[col], curve[f"{col}_std"]
            (line,) = ax.plot(x, y, lw=1.4, label=f"{model} ({n} run{'s' * (n > 1)})")
            if n > 1:
                ax.fill_between(x, y - sd, y + sd, color=line.get_color(), alpha=0.2, lw=0)
    units = {
        "AS": "km/h",
        "TD": "m",
        "ICT": "steps",
        "DCF": "per km",
        "ExtCol": "vulnerable road users hit, in all",
        "ExtCR": "episodes hitting them",
        "CR_vehicle": "episodes hitting a vehicle",
    }
    for ax, col in zip(axes.flat, columns, strict=True):
        ax.set_title(f"{col} ({units[col]})" if col in units else col)
        ax.set_xlabel("environment steps")
        ax.xaxis.set_major_formatter(EngFormatter(sep=""))  # 100k, not 100000 (they overlap)
        ax.grid(alpha=0.3)
    axes.flat[0].legend(fontsize=8)
    fig.suptitle(
        (f"Training curves, {title}" if title else "Training curves")
        + " (rolling over the last 100 episodes; mean ± std over runs)"
    )
    fig.tight_layout()
    with replacing(path) as tmp:
        fig.savefig(tmp, dpi=110)
    plt.close(fig)
    return path


def _write(path: Path, text: str) -> None:
    write_text(path, text)


def run_training_seeds(root: Path) -> dict[str, int]:
    """Each training run's (folder name's) training seed."""
    return {
        run.name: int(json.loads((run / "run.json").read_text()).get("seed", 0))
        for run in training_runs(root)
    }


def protocol_episodes(episodes: pd.DataFrame, protocol: str, seeds: dict[str, int]) -> pd.DataFrame:
    """A protocol's episodes with the test protocol's where the paper's table holds them:
    town02 in the cross-town table and the regular density in the density table (the test
    routes, for the models the protocol tested), and in the ablation table the full
    method's test episodes from the runs of the ablations' training seeds."""
    rows = episodes[episodes["protocol"] == protocol]
    test = episodes[episodes["protocol"] == "test"]
    if protocol in ("cross_town", "density") and len(rows):
        key = "town" if protocol == "cross_town" else "density"
        test = test[test["model"].isin(set(rows["model"])) & ~test[key].isin(set(rows[key]))]
    elif protocol == "ablation" and len(rows):
        wanted = {seeds.get(str(r)) for r in rows["run"]}
        runs_ok = test["run"].map(lambda r: seeds.get(str(r)) in wanted)
        test = test[(test["model"] == FULL_METHOD) & runs_ok]
    else:
        return rows
    return pd.concat([rows, test.assign(protocol=protocol)], ignore_index=True)


def _sweep_cells(run: Path) -> Path | None:
    """The ``cells/`` folder of the sweep a training run belongs to (RESULTS/train/RUN)."""
    cells = run.parent.parent / "cells"
    return cells if run.parent.name == "train" and cells.is_dir() else None


def cost_table(root: Path) -> pd.DataFrame:
    """Per training run what it cost: env steps, the training's wall time and env steps/s
    (the progress log's last row), the checkpoint selection's seconds as its sweep cell
    timed them (a cell older than that timing: its seconds beyond training, the whole cell
    where its last attempt began after training), its evaluation
    cells' seconds, CPU hours (each cell holds one core), the crashes it survived
    (crashes.json) and the machine (run.json provenance)."""
    rows = []
    for run in training_runs(root):
        cfg = json.loads((run / "run.json").read_text())
        prov = cfg.get("provenance") or {}
        row: dict[str, object] = {"model": run_model_name(cfg), "run": run.name}
        repeat = int(cfg.get("action_repeat", 1))
        try:  # the rate at the last row with a clock (the final row may have none)
            log = pd.read_csv(run / "progress.csv", on_bad_lines="skip")
            steps = float(log["time/total_timesteps"].max()) * repeat
            timed = log.dropna(subset=["time/time_elapsed", "time/total_timesteps"])
            rate = float(timed["time/total_timesteps"].iloc[-1]) * repeat / _elapsed(timed)
        except (
            OSError,
            KeyError,
            IndexError,
            ValueError,
            ZeroDivisionError,
            pd.errors.EmptyDataError,
        ):  # ZeroDivisionError: a run shorter than a second logs time_elapsed 0
            steps, rate = math.nan, math.nan
        train_s = steps / rate if rate > 0 else math.nan
        row.update(env_steps=steps, train_s=train_s, env_steps_per_s=rate)
        select_s = eval_s = math.nan
        cells = _sweep_cells(run)
        if cells is not None:
            statuses = [json.loads(p.read_text()) for p in sorted(cells.glob("*/status.json"))]
            done = [s for s in statuses if s.get("status") == "done" and "seconds" in s]
            own = [s for s in done if s.get("kind") == "train" and s["spec"].get("run") == run.name]
            if own and "select_seconds" in own[0]:  # the cell timed its own selection
                select_s = float(own[0]["select_seconds"])
            elif own:  # an older cell, its whole time only: a cell started again after
                # its training ended (a stopped sweep run again) counts that last attempt
                # only, all of it the selection
                seconds = float(own[0]["seconds"])
                select_s = seconds - train_s if seconds > train_s else seconds
            evals = [
                float(s["seconds"])
                for s in done
                if s.get("kind") == "evaluate"
                and Path(str(s["spec"].get("model", ""))).parts[:2] == ("train", run.name)
            ]
            eval_s = float(sum(evals)) if evals else math.nan
        row.update(select_s=select_s, eval_s=eval_s)
        parts = [v for v in (train_s, select_s, eval_s) if not math.isnan(v)]
        row["cpu_hours"] = sum(parts) / 3600 * int(cfg.get("torch_threads") or 1)
        row["crashes"] = _crash_count(run)
        row["machine"] = (
            ", ".join(str(prov[k]) for k in ("cpu", "machine") if prov.get(k)) or "unknown"
        )
        rows.append(row)
    return pd.DataFrame(rows)


def _elapsed(timed: pd.DataFrame) -> float:
    """The training's seconds from its progress log: a run resumed after a crash or a kill
    starts its clock again at 0, so each stretch counts up to its last row."""
    clock = timed["time/time_elapsed"].astype(float).reset_index(drop=True)
    ends = clock[(clock.shift(-1) < clock) | (clock.index == len(clock) - 1)]
    return float(ends.sum())


def _crash_count(run: Path) -> int:
    """The crashes the run survived (its crashes.json, training/restart.py)."""
    try:
        return len(json.loads((run / "crashes.json").read_text()))
    except (OSError, ValueError, TypeError):
        return 0


def format_cost(cost: pd.DataFrame) -> str:
    """Markdown of ``cost_table`` with a total row."""
    head = [
        "model",
        "run",
        "env steps",
        "training",
        "env steps/s",
        "selection",
        "tests",
        "CPU hours",
        "crashes",
        "machine",
    ]

    lines = ["| " + " | ".join(head) + " |", "|" + "---|" * len(head)]
    for _, r in cost.iterrows():
        lines.append(
            f"| {r['model']} | {r['run']} | {r['env_steps']:.0f} | {clock(r['train_s'])} | "
            f"{r['env_steps_per_s']:.1f} | {clock(r['select_s'])} | {clock(r['eval_s'])} | "
            f"{r['cpu_hours']:.2f} | {r['crashes']} | {r['machine']} |"
        )
    lines.append(
        f"| **all** | {len(cost)} runs | {cost['env_steps'].sum():.0f} | "
        f"{clock(cost['train_s'].sum())} | | {clock(cost['select_s'].sum())} | "
        f"{clock(cost['eval_s'].sum())} | **{cost['cpu_hours'].sum():.2f}** | "
        f"{cost['crashes'].sum()} | |"
    )
    return "\n".join(lines)


def report(root: Path, out: Path | None = None) -> str:
    """Write every table (Markdown + CSV), each beside the paper's numbers where the paper
    has the table (``<table>_vs_paper``), the per-run tables, the runs' cost and the
    training curves (all runs, and grouped as the paper's figures) under ``out`` (default
    ``root/report``); returns the Markdown of all tables."""
    root = Path(root)
    if not root.is_dir():
        raise FileNotFoundError(f"results folder {str(root)!r} does not exist")
    out = out or root / "report"
    sections = []
    codes = run_codes(root)

    def note(odd: list[str]) -> str:
        return f"\n\n{CODE_NOTE}" if odd else ""

    def beside(table: pd.DataFrame, name: str, by: tuple[str, ...], columns: tuple[str, ...]):
        both = beside_paper(table, name, by, columns)
        if len(both):
            _write(out / f"{name}_vs_paper.md", format_beside(both, by, columns) + "\n")
            _write(out / f"{name}_vs_paper.csv", both.to_csv(index=False))

    for nrac, name, columns, title in (
        (
            False,
            "training",
            TRAIN_REPORT_COLUMNS,
            "Training (last 100 episodes; CS: impact speed per step, Table 2's caption; "
            "CS_events: over collision events, as the reference code logs it)",
        ),
        (
            True,
            "training_nrac",
            NRAC_TRAIN_COLUMNS,
            "Training without reward after collision (last 100 episodes; CR: vehicle "
            "collisions, ExtCR and ExtCol: pedestrians, bicycles, motorcycles)",
        ),
    ):
        train = training_table(root, nrac=nrac)
        if not len(train):
            continue
        odd = odd_code(_training_model_runs(root, nrac), codes)
        train = train.assign(code_differs=train["model"].isin(odd))
        md = format_table(_marked(train, odd), ("model",), columns) + note(odd)
        sections.append(f"## {title}\n\n{md}")
        _write(out / f"{name}.md", md + "\n")
        _write(out / f"{name}.csv", train.to_csv(index=False))
        beside(train, name, ("model",), columns)
    if training_runs(root):
        training_curves(root, out / "training_curves.png")
        trained = {_model_of(run) for run in training_runs(root)}
        for figure, (caption, baselines) in (*FIGURES.items(), ("nrac", NRAC_FIGURE)):
            full = "drivevlm-sac-nrac" if figure == "nrac" else FULL_METHOD
            if trained & set(baselines):  # a figure of the paper's, once a baseline has run
                columns = NRAC_CURVE_COLUMNS if figure == "nrac" else CURVE_COLUMNS
                path = out / f"curves_{figure}.png"
                training_curves(root, path, (*baselines, full), caption, columns)
    episodes = load_episodes(root)
    seeds = run_training_seeds(root)
    tables = {
        protocol: protocol_episodes(episodes, protocol, seeds)
        # the test table first: it picks the cross-town and density tables' models
        for protocol in sorted(set(episodes.get("protocol", [])), key=lambda p: (p != "test", p))
    }
    test_summary = pd.DataFrame()
    for protocol, rows in tables.items():
        by = PROTOCOL_GROUPS.get(str(protocol), ("town", "density", "model"))
        table = summarize(rows, by=by, columns=TEST_COLUMNS, replicate=REPLICATE)
        model_runs = {str(m): set(map(str, g["run"])) for m, g in rows.groupby("model")}
        odd = odd_code(model_runs, codes)
        table = table.assign(code_differs=table["model"].isin(odd))
        md = format_table(_marked(table, odd), by, TEST_COLUMNS) + note(odd)
        sections.append(f"## {protocol}\n\n{md}")
        _write(out / f"{protocol}.md", md + "\n")
        _write(out / f"{protocol}.csv", table.to_csv(index=False))
        per_run = summarize(rows, by=(*by, "run"), columns=TEST_COLUMNS, replicate=("seed",))
        _write(
            out / f"{protocol}_per_run.md", format_table(per_run, (*by, "run"), TEST_COLUMNS) + "\n"
        )
        _write(out / f"{protocol}_per_run.csv", per_run.to_csv(index=False))
        if protocol == "test":
            test_summary = table
        if protocol in TABLES:
            shown = table
            if protocol in ("cross_town", "density"):  # the paper's models (headline_models)
                shown = table[table["model"].isin(headline_models(test_summary))]
            beside(shown, protocol, by, TEST_COLUMNS)
    cost = cost_table(root)
    if len(cost):
        md = format_cost(cost)
        sections.append(f"## Cost (wall time per run; CPU hours: one core per cell)\n\n{md}")
        _write(out / "cost.md", md + "\n")
        _write(out / "cost.csv", cost.to_csv(index=False))
    unfinished = unfinished_runs(root)
    if unfinished:
        names = ", ".join(str(run.relative_to(root)) for run in unfinished)
        sections.append(
            "## Left out: runs without their final policy.json\n\n"
            f"Still training or stopped before their end, in no table: {names}"
        )
    if not sections:
        raise FileNotFoundError(
            f"{str(root)!r} holds no training runs and no episodes.parquet to report on"
        )
    text = "\n\n".join(sections) + "\n"
    _write(out / "report.md", text)
    return text
