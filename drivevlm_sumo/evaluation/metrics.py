"""Per-episode metrics of §4.2 (SPEC §8) computed from a per-step log.

``steps`` is a DataFrame with one row per env step (the columns of ``steps.parquet``).
"""

from __future__ import annotations

import math

import numpy as np
import pandas as pd

EXTERNAL_CLASSES = ("pedestrian", "bicycle", "motorcycle")  # ExtCol counts these
METRIC_COLUMNS = (
    "AS",
    "TD",
    "RC",
    "CS",
    "AC",
    "TCF",
    "DCF",
    "ICT",
    "SR",
    "collided",
    "ExtCol",
    "steps",
    "termination_reason",
)


def episode_metrics(steps: pd.DataFrame) -> dict[str, object]:
    """AS, TD, RC, CS, AC, TCF, DCF, ICT, SR, collided, ExtCol for one episode's steps.

    - AS: mean speed (km/h); TD: metres driven; RC: routes completed (fractional)
    - CS: mean ego speed at impact over the collision events (km/h; NaN without any)
    - AC: collisions in the episode; TCF: per 1000 steps; DCF: per km driven (NaN if 0 m)
    - ICT: mean steps between consecutive collisions (NaN with fewer than two)
    - SR: the destination was reached (termination reason ``arrived``)
    - ExtCol: collisions with pedestrians, bicycles and motorcycles
    """
    n = len(steps)
    if n == 0:
        return {
            "AS": math.nan,
            "TD": 0.0,
            "RC": 0.0,
            "CS": math.nan,
            "AC": 0,
            "TCF": math.nan,
            "DCF": math.nan,
            "ICT": math.nan,
            "SR": False,
            "collided": False,
            "ExtCol": 0,
            "steps": 0,
            "termination_reason": None,
        }
    hits = steps[steps["collision"].astype(bool)]
    ac = len(hits)
    td = float(steps["distance_m"].iloc[-1])
    reason = steps["termination_reason"].iloc[-1]
    ict = float(np.diff(hits["step"].to_numpy()).mean()) if ac >= 2 else math.nan
    return {
        "AS": float(steps["speed_kmh"].mean()),
        "TD": td,
        "RC": float(steps["routes_completed"].iloc[-1]),
        "CS": float(hits["collision_speed_kmh"].mean()) if ac else math.nan,
        "AC": ac,
        "TCF": 1000.0 * ac / n,
        "DCF": ac / (td / 1000.0) if td > 0 else math.nan,
        "ICT": ict,
        "SR": reason == "arrived",
        "collided": ac > 0,
        "ExtCol": int(hits["collision_class"].isin(EXTERNAL_CLASSES).sum()),
        "steps": n,
        "termination_reason": None if pd.isna(reason) else str(reason),
    }


# ----------------------------------------------------------------------------- run level
TEST_COLUMNS = ("AS", "RC", "TD", "CS", "SR", "AC")  # the paper's test tables (Tables 3-6)
TRAIN_COLUMNS = ("AS", "RC", "TD", "CS", "CR", "ICT", "DCF", "TCF")  # its training table
ROLLING_EPISODES = 100


def _totals(episodes: pd.DataFrame) -> tuple[int, int, float, float]:
    """(collisions, steps, km driven, summed impact speed) over ``episodes``."""
    hits = int(episodes["AC"].sum())
    steps = int(episodes["steps"].sum())
    km = float(episodes["TD"].sum()) / 1000.0
    impact = float((episodes["CS"].fillna(0.0) * episodes["AC"]).sum())
    return hits, steps, km, impact


def run_metrics(episodes: pd.DataFrame) -> dict[str, float]:
    """Test-time figures of one run (one policy, town, density and seed) from its
    episodes (rows of ``episodes.parquet``):

    - AS, RC, TD, AC: means over the episodes (km/h, routes, metres, collisions)
    - SR: share of episodes that reached their destination
    - CS: mean ego speed at impact over the collision events (km/h; 0 without any)
    - CR: share of episodes with a collision; ExtCR: with one against a pedestrian,
      bicycle or motorcycle; ExtCol: those collisions in all
    - TCF: collisions per 1000 steps; DCF: per km (NaN if nothing was driven); ICT: steps
      per collision, the mean interval between consecutive collisions (NaN without any)
    """
    if len(episodes) == 0:
        raise ValueError("run_metrics needs at least one episode")
    hits, steps, km, impact = _totals(episodes)
    return {
        "AS": float(episodes["AS"].mean()),
        "RC": float(episodes["RC"].mean()),
        "TD": float(episodes["TD"].mean()),
        "CS": impact / hits if hits else 0.0,
        "SR": float(episodes["SR"].astype(float).mean()),
        "AC": float(episodes["AC"].mean()),
        "CR": float(episodes["collided"].astype(float).mean()),
        "ExtCR": float((episodes["ExtCol"] > 0).mean()),
        "ExtCol": float(episodes["ExtCol"].sum()),
        "TCF": 1000.0 * hits / steps if steps else math.nan,
        "DCF": hits / km if km > 0 else math.nan,
        "ICT": steps / hits if hits else math.nan,
        "episodes": float(len(episodes)),
    }


def training_metrics(episodes: pd.DataFrame, window: int = ROLLING_EPISODES) -> dict[str, float]:
    """Training-time figures (SPEC §8, the paper's Table 2) over the last ``window``
    episodes of a training log (rows with the columns of ``episode_metrics``):

    - CR, ExtCR: share of those episodes with a collision (with an external road user)
    - AS, RC, TD: per-episode means
    - CS: impact speed averaged over all their steps (km/h; steps without a collision
      count 0), the training-time definition
    - ICT: steps per collision; DCF: collisions per km; TCF: per 1000 steps
    - ExtCol: collisions with pedestrians, bicycles and motorcycles over the whole log
    """
    if len(episodes) == 0:
        raise ValueError("training_metrics needs at least one episode")
    last = episodes.tail(window)
    hits, steps, km, impact = _totals(last)
    return {
        "CR": float(last["collided"].astype(float).mean()),
        "ExtCR": float((last["ExtCol"] > 0).mean()),
        "ExtCol": float(episodes["ExtCol"].sum()),
        "AS": float(last["AS"].mean()),
        "RC": float(last["RC"].mean()),
        "TD": float(last["TD"].mean()),
        "CS": impact / steps if steps else math.nan,
        "ICT": steps / hits if hits else math.nan,
        "DCF": hits / km if km > 0 else math.nan,
        "TCF": 1000.0 * hits / steps if steps else math.nan,
        "episodes": float(len(last)),
    }


def rolling_training_metrics(
    episodes: pd.DataFrame, window: int = ROLLING_EPISODES
) -> pd.DataFrame:
    """``training_metrics`` after every episode of a training log: the training curves.
    Keeps the log's ``total_steps`` column (env steps at the episode's end) when present."""
    rows = []
    for end in range(1, len(episodes) + 1):
        part = episodes.iloc[:end]
        row = training_metrics(part, window)
        if "total_steps" in episodes:
            row["total_steps"] = float(episodes["total_steps"].iloc[end - 1])
        rows.append(row)
    return pd.DataFrame(rows)


def summarize(
    episodes: pd.DataFrame,
    by: tuple[str, ...] = ("policy",),
    columns: tuple[str, ...] = TEST_COLUMNS,
    replicate: tuple[str, ...] = ("seed",),
) -> pd.DataFrame:
    """Mean and standard deviation over seeds: ``run_metrics`` per replicate (``by`` +
    ``replicate``, e.g. a trained run and an evaluation seed), then per ``by`` group the
    mean and the sample standard deviation (0 for a single replicate) of each column.
    Returns one row per group with ``<col>`` and ``<col>_std`` columns and ``seeds``
    (the number of replicates)."""
    keys = [*by, *[r for r in replicate if r not in by]]
    missing = [c for c in keys if c not in episodes.columns]
    if missing:
        raise ValueError(f"episodes lack column(s) {missing}")
    per_seed = [
        {**dict(zip(keys, key, strict=True)), **run_metrics(group)}
        for key, group in episodes.groupby(keys, dropna=False, sort=True)
    ]
    table = pd.DataFrame(per_seed)
    rows = []
    for key, group in table.groupby(list(by), dropna=False, sort=True):
        key = key if isinstance(key, tuple) else (key,)
        row: dict[str, object] = dict(zip(by, key, strict=True))
        for c in columns:
            values = group[c].astype(float)
            row[c] = float(values.mean())
            row[f"{c}_std"] = float(values.std(ddof=1)) if len(values) > 1 else 0.0
        row["seeds"] = len(group)
        rows.append(row)
    return pd.DataFrame(rows)


def format_table(summary: pd.DataFrame, by: tuple[str, ...], columns: tuple[str, ...]) -> str:
    """A Markdown table in the paper's layout: ``mean ± std`` per column."""
    head = [*by, *columns]
    lines = ["| " + " | ".join(head) + " |", "|" + "---|" * len(head)]
    for _, row in summary.iterrows():
        cells = [str(row[b]) for b in by]
        cells += [_pm(row[c], row.get(f"{c}_std", math.nan)) for c in columns]
        lines.append("| " + " | ".join(cells) + " |")
    return "\n".join(lines)


def _pm(mean: float, std: float) -> str:
    if pd.isna(mean):
        return "n/a"
    digits = 0 if abs(mean) >= 1000 else 2
    text = f"{mean:.{digits}f}"
    return text if pd.isna(std) else f"{text} ± {std:.{digits}f}"
