"""Episode metrics on hand-made step logs, values worked out by hand."""

from __future__ import annotations

import math

import pandas as pd
import pytest

from drivevlm_sumo.evaluation.metrics import episode_metrics


def log(rows):
    cols = [
        "step",
        "speed_kmh",
        "distance_m",
        "routes_completed",
        "collision",
        "collision_class",
        "collision_speed_kmh",
        "termination_reason",
    ]
    return pd.DataFrame(rows, columns=cols)


def test_metrics_of_an_episode_with_three_collisions():
    nan = math.nan
    steps = log(
        [
            (1, 10.0, 1.0, 0.1, False, None, nan, None),
            (2, 20.0, 2.0, 0.2, True, "pedestrian", 20.0, None),
            (3, 30.0, 3.0, 0.3, False, None, nan, None),
            (4, 40.0, 4.0, 0.4, False, None, nan, None),
            (5, 30.0, 500.0, 0.5, True, "vehicle", 30.0, None),
            (6, 20.0, 1000.0, 0.6, False, None, nan, None),
            (7, 10.0, 1500.0, 0.7, False, None, nan, None),
            (8, 0.0, 2000.0, 0.8, True, "bicycle", 10.0, "collision"),
        ]
    )
    m = episode_metrics(steps)
    assert m["AS"] == pytest.approx(160 / 8)
    assert m["TD"] == 2000.0
    assert m["RC"] == 0.8
    assert m["AC"] == 3
    assert m["CS"] == pytest.approx(20.0)  # mean of 20, 30, 10 at impact
    assert m["TCF"] == pytest.approx(1000 * 3 / 8)
    assert m["DCF"] == pytest.approx(3 / 2.0)  # per km
    assert m["ICT"] == pytest.approx(3.0)  # steps 2 -> 5 -> 8
    assert m["ExtCol"] == 2  # the pedestrian and the bicycle
    assert m["collided"] and not m["SR"]
    assert m["steps"] == 8 and m["termination_reason"] == "collision"


def test_metrics_of_a_clean_arrival():
    steps = log(
        [
            (1, 18.0, 0.5, 0.5, False, None, math.nan, None),
            (2, 36.0, 1.5, 1.0, False, None, math.nan, "arrived"),
        ]
    )
    m = episode_metrics(steps)
    assert m["SR"] and not m["collided"] and m["AC"] == 0
    assert math.isnan(m["CS"]) and math.isnan(m["ICT"])
    assert m["TCF"] == 0.0 and m["DCF"] == 0.0 and m["AS"] == 27.0


def test_metrics_of_an_empty_log():
    m = episode_metrics(log([]))
    assert m["steps"] == 0 and m["AC"] == 0 and math.isnan(m["AS"])
