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
