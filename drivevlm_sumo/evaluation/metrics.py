"""Per-episode metrics of the paper's §4.2 computed from a per-step log.

``steps`` is a DataFrame with one row per env step (the columns of ``steps.parquet``).
"""

from __future__ import annotations

import math
from typing import Any

import numpy as np
import pandas as pd

from drivevlm_sumo.schema import METRIC_COLUMNS, STEP_COLUMNS

EXTERNAL_CLASSES = ("pedestrian", "bicycle", "motorcycle", "animal")  # ExtCol counts these
__all__ = ["METRIC_COLUMNS", "STEP_COLUMNS"]  # declared in drivevlm_sumo/schema.py


def step_row(episode: int, info: dict, reward: float | None) -> dict:
    """One row of the step log (``STEP_COLUMNS``, then the reward and its terms) from an
    env step's info: what ``drive`` and ``evaluate`` write and training summarises."""
    c = info["collision"]
    row = {
        "episode": episode,
        "step": info["step"],
        "time_s": info["time_s"],
        "speed_kmh": info["speed_kmh"],
        "distance_m": info["distance_m"],
        "routes_completed": info["routes_completed"],
        "lateral_deviation_m": info["lateral_deviation_m"],
        "heading_error_rad": info["heading_error_rad"],
        "collision": c is not None,
        "collision_class": c["other_class"] if c else None,
        "collision_speed_kmh": c["ego_speed_kmh"] if c else np.nan,
        "termination_reason": info["termination_reason"],
        "red_light": bool(info.get("red_light", False)),
        "background_collisions": int(info.get("background_collisions", 0)),
        "sumo_on_route": bool(info.get("sumo_on_route", True)),
    }
    if reward is not None:
        row["reward"] = reward
        row.update(info.get("reward_terms") or {})
    return row


def episode_metrics(steps: pd.DataFrame) -> dict[str, Any]:
    """The §4.2 metrics of one episode from its steps.

    - AS: mean speed (km/h); TD: metres driven; RC: routes completed (fractional)
    - CS: mean ego speed at impact over the collision events (km/h; NaN without any)
    - AC: collisions in the episode; SR: the destination was reached (``arrived``)
    - TCF, DCF: the paper's definitions, which follow the public VLM-RL reference code:
      for an episode with a collision 1000 / steps and 1000 / metres (per 1000 steps and
      per km, counting the episode's collision once); NaN for an episode without one
    - TCF_pooled, DCF_pooled: this episode's collisions per 1000 steps and per km
    - ICT: NaN here; ``with_collision_intervals`` fills it from a log of episodes in order
    - ExtCol: collisions with pedestrians, bicycles, motorcycles and animals; VehCol: the others
      (vehicles and static infrastructure)
    - red_lights: red lights the ego passed; RLV: per km
    - BgCol: collisions SUMO reported between background actors (not the ego)
    - OnRoute: share of steps SUMO mapped the ego onto its planned route
    Step-based figures (TCF, ICT) count env steps of ``sim.step_length_s`` (0.1 s by
    default; the reference ran at 15 Hz, so its per-step figures are 1.5x ours per second).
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
            "TCF_pooled": math.nan,
            "DCF_pooled": math.nan,
            "ICT": math.nan,
            "SR": False,
            "collided": False,
            "ExtCol": 0,
            "VehCol": 0,
            "red_lights": 0,
            "RLV": math.nan,
            "BgCol": 0,
            "OnRoute": math.nan,
            "steps": 0,
            "termination_reason": None,
        }
    hits = steps[steps["collision"].astype(bool)]
    ac = len(hits)
    td = float(steps["distance_m"].iloc[-1])
    reason = steps["termination_reason"].iloc[-1]
    ext = int(hits["collision_class"].isin(EXTERNAL_CLASSES).sum())
    red = int(steps["red_light"].astype(bool).sum()) if "red_light" in steps else 0
    background = (
        int(steps["background_collisions"].sum()) if "background_collisions" in steps else 0
    )
    on_route = (
        float(steps["sumo_on_route"].astype(bool).mean()) if "sumo_on_route" in steps else math.nan
    )
    return {
        "AS": float(steps["speed_kmh"].mean()),
        "TD": td,
        "RC": float(steps["routes_completed"].iloc[-1]),
        "CS": float(hits["collision_speed_kmh"].mean()) if ac else math.nan,
        "AC": ac,
        "TCF": 1000.0 / n if ac else math.nan,
        "DCF": 1000.0 / td if ac and td > 0 else math.nan,
        "TCF_pooled": 1000.0 * ac / n,
        "DCF_pooled": ac / (td / 1000.0) if td > 0 else math.nan,
        "ICT": math.nan,
        "SR": reason == "arrived",
        "collided": ac > 0,
        "ExtCol": ext,
        "VehCol": ac - ext,
        "red_lights": red,
        "RLV": red / (td / 1000.0) if td > 0 else math.nan,
        "BgCol": background,
        "OnRoute": on_route,
        "steps": n,
        "termination_reason": None if pd.isna(reason) else str(reason),
    }


def collision_intervals(episodes: pd.DataFrame) -> pd.Series:
    """ICT as the reference code counts it: for each episode with a collision, the env steps
    since the end of the previous episode with one (the first: since the log began); NaN
    for the others. Episodes in the order they were driven; a training log's
    ``total_steps`` (env steps at each episode's end) is used when present, else the
    running sum of ``steps``."""
    if "total_steps" in episodes:
        clock = episodes["total_steps"].astype(float).to_numpy()
    else:
        clock = episodes["steps"].astype(float).cumsum().to_numpy()
    out = np.full(len(episodes), np.nan)
    last = 0.0
    for i, hit in enumerate(episodes["collided"].astype(bool).to_numpy()):
        if hit:
            out[i] = clock[i] - last
            last = clock[i]
    return pd.Series(out, index=episodes.index, name="ICT")


def with_collision_intervals(episodes: pd.DataFrame) -> pd.DataFrame:
    """``episodes`` (in driven order) with its ICT column filled."""
    return episodes.assign(ICT=collision_intervals(episodes))


# ----------------------------------------------------------------------------- run level
TEST_COLUMNS = ("AS", "RC", "TD", "CS", "SR", "AC")  # the paper's test tables (Tables 3, 5-7)
TRAIN_COLUMNS = ("AS", "RC", "TD", "CS", "CR", "ICT", "DCF", "TCF")  # its training table
# the training table as reported: Table 2's columns and the collision speed over collision
# events beside its per-step CS (docs/fidelity.md#metrics)
TRAIN_REPORT_COLUMNS = (*TRAIN_COLUMNS, "CS_events")
# Table 4 (no reward after collision): CR counts vehicle collisions, ExtCR/ExtCol the rest
NRAC_TRAIN_COLUMNS = ("AS", "RC", "TD", "CR", "ICT", "ExtCR", "ExtCol")
ROLLING_EPISODES = 100


def _mean(values: pd.Series) -> float:
    values = values.astype(float).dropna()
    return float(values.mean()) if len(values) else math.nan


def _collision_figures(episodes: pd.DataFrame, intervals: pd.Series) -> dict[str, float]:
    """TCF, DCF, ICT (the paper's: means over the collision episodes) and their pooled
    variants over ``episodes``."""
    collided = episodes["collided"].astype(bool)
    hits = int(episodes["AC"].sum())
    steps = int(episodes["steps"].sum())
    km = float(episodes["TD"].sum()) / 1000.0
    ep_tcf = 1000.0 / episodes["steps"].where(collided & (episodes["steps"] > 0))
    ep_dcf = 1000.0 / episodes["TD"].where(collided & (episodes["TD"] > 0))
    none = not collided.any()
    return {
        "TCF": 0.0 if none else _mean(ep_tcf),
        "DCF": 0.0 if none else _mean(ep_dcf),
        "ICT": _mean(intervals[collided]),
        "TCF_pooled": 1000.0 * hits / steps if steps else math.nan,
        "DCF_pooled": hits / km if km > 0 else math.nan,
        "ICT_pooled": steps / hits if hits else math.nan,
    }


def _vehicle_collisions(episodes: pd.DataFrame) -> pd.Series:
    if "VehCol" in episodes:
        return episodes["VehCol"]
    return episodes["AC"] - episodes["ExtCol"]


def run_metrics(episodes: pd.DataFrame) -> dict[str, float]:
    """Test-time figures of one run (one policy, town, density and seed) from its
    episodes (rows of ``episodes.parquet``, in the order they were driven):

    - AS, RC, TD, AC: means over the episodes (km/h, routes, metres, collisions)
    - SR: share of episodes that reached their destination
    - CS: mean ego speed at impact over the collision events (km/h; 0 without any);
      CS_zero_filled: the mean over episodes of each one's impact speed, 0 for an episode
      without a collision (the reference's ``eval_plots.py`` averages the last row's
      ``collision_speed`` over episodes)
    - CR: share of episodes with a collision; ExtCR: with one against a pedestrian,
      bicycle or motorcycle; CR_vehicle: with one against a vehicle or the kerb (the CR of
      the no-reward-after-collision tables); ExtCol: external collisions in all
    - TCF, DCF, ICT as the paper (and the VLM-RL reference code) compute them: the mean
      over collision episodes of 1000 / steps and 1000 / metres, and of the steps since the
      previous collision episode (TCF and DCF 0 without any collision, ICT NaN);
      TCF_pooled, DCF_pooled, ICT_pooled: collisions per 1000 steps, per km, and steps
      per collision over all episodes
    - RLV: red lights passed per km
    """
    if len(episodes) == 0:
        raise ValueError("run_metrics needs at least one episode")
    hits = int(episodes["AC"].sum())
    impact = float((episodes["CS"].fillna(0.0) * episodes["AC"]).sum())
    km = float(episodes["TD"].sum()) / 1000.0
    red = float(episodes["red_lights"].sum()) if "red_lights" in episodes else 0.0
    return {
        "AS": float(episodes["AS"].mean()),
        "RC": float(episodes["RC"].mean()),
        "TD": float(episodes["TD"].mean()),
        "CS": impact / hits if hits else 0.0,
        "CS_zero_filled": float(episodes["CS"].fillna(0.0).mean()),
        "SR": float(episodes["SR"].astype(float).mean()),
        "AC": float(episodes["AC"].mean()),
        "CR": float(episodes["collided"].astype(float).mean()),
        "CR_vehicle": float((_vehicle_collisions(episodes) > 0).mean()),
        "ExtCR": float((episodes["ExtCol"] > 0).mean()),
        "ExtCol": float(episodes["ExtCol"].sum()),
        **_collision_figures(episodes, collision_intervals(episodes)),
        "RLV": red / km if km > 0 else math.nan,
        "episodes": float(len(episodes)),
    }


def training_metrics(episodes: pd.DataFrame, window: int = ROLLING_EPISODES) -> dict[str, float]:
    """Training-time figures (the paper's Tables 2 and 4) over the last ``window``
    episodes of a training log (rows with the columns of ``episode_metrics`` and, in a
    run's log, ``total_steps``):

    - CR, ExtCR, CR_vehicle: share of those episodes with a collision (with an external
      road user; with a vehicle or the kerb)
    - AS, RC, TD: per-episode means
    - CS: impact speed averaged over all their steps (km/h; steps without a collision
      count 0), Table 2's caption's definition; CS_events: averaged over their collision
      events (NaN without any), what the public VLM-RL reference code logs during training.
      Table 2's own rows fit neither alone (docs/fidelity.md#metrics)
    - TCF, DCF, ICT: the paper's (see ``run_metrics``), ICT counted across the whole log
      (the reference's steps since the previous collision, across training); and the
      pooled variants
    - ExtCol: collisions with pedestrians, bicycles and motorcycles over the whole log
    """
    if len(episodes) == 0:
        raise ValueError("training_metrics needs at least one episode")
    intervals = collision_intervals(episodes)
    last = episodes.tail(window)
    steps = int(last["steps"].sum())
    impact = float((last["CS"].fillna(0.0) * last["AC"]).sum())
    return {
        "CR": float(last["collided"].astype(float).mean()),
        "CR_vehicle": float((_vehicle_collisions(last) > 0).mean()),
        "ExtCR": float((last["ExtCol"] > 0).mean()),
        "ExtCol": float(episodes["ExtCol"].sum()),
        "AS": float(last["AS"].mean()),
        "RC": float(last["RC"].mean()),
        "TD": float(last["TD"].mean()),
        "CS": impact / steps if steps else math.nan,
        "CS_events": impact / hits if (hits := int(last["AC"].sum())) else math.nan,
        **_collision_figures(last, intervals.loc[last.index]),
        "episodes": float(len(last)),
    }


def rolling_training_metrics(
    episodes: pd.DataFrame, window: int = ROLLING_EPISODES, points: int | None = None
) -> pd.DataFrame:
    """``training_metrics`` after every episode of a training log: the training curves.
    Keeps the log's ``total_steps`` column (env steps at the episode's end) when present.
    ``points``: after that many episodes at most, evenly spaced, the last one included (a
    figure's resolution; each point reads the whole log up to it)."""
    ends = range(1, len(episodes) + 1)
    if points is not None and len(episodes) > points:
        ends = sorted({int(round(x)) for x in np.linspace(1, len(episodes), points)})
    rows = []
    for end in ends:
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
    """A Markdown table in the paper's layout: ``mean ± std`` per column (the mean alone
    for a row over one seed, which has no spread)."""
    head = [*by, *columns]
    lines = ["| " + " | ".join(head) + " |", "|" + "---|" * len(head)]
    for _, row in summary.iterrows():
        cells = [str(row[b]) for b in by]
        single = row.get("seeds", 2) == 1
        cells += [
            mean_pm(row[c], math.nan if single else row.get(f"{c}_std", math.nan)) for c in columns
        ]
        lines.append("| " + " | ".join(cells) + " |")
    return "\n".join(lines)


def mean_pm(mean: float, std: float, missing: str = "n/a") -> str:
    """``mean ± std`` as the paper's tables print it (the mean alone without a spread)."""
    if pd.isna(mean):
        return missing
    digits = 0 if abs(mean) >= 1000 else 2
    text = f"{mean:.{digits}f}"
    return text if pd.isna(std) else f"{text} ± {std:.{digits}f}"
