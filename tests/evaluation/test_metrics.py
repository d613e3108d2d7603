"""Episode metrics on hand-made step logs, values worked out by hand."""

from __future__ import annotations

import math

import pandas as pd
import pytest

from drivevlm_sumo.evaluation.metrics import (
    collision_intervals,
    episode_metrics,
    format_table,
    rolling_training_metrics,
    run_metrics,
    summarize,
    training_metrics,
)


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
    # the paper's (reference code's): the collision episode counted once
    assert m["TCF"] == pytest.approx(1000 / 8) and m["DCF"] == pytest.approx(1000 / 2000)
    assert m["TCF_pooled"] == pytest.approx(1000 * 3 / 8)
    assert m["DCF_pooled"] == pytest.approx(3 / 2.0)  # per km
    assert math.isnan(m["ICT"])  # needs the log of episodes (with_collision_intervals)
    assert m["ExtCol"] == 2 and m["VehCol"] == 1  # the pedestrian and the bicycle; the car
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
    assert math.isnan(m["TCF"]) and math.isnan(m["DCF"])  # no collision episode
    assert m["TCF_pooled"] == 0.0 and m["DCF_pooled"] == 0.0 and m["AS"] == 27.0


def test_metrics_of_an_empty_log():
    m = episode_metrics(log([]))
    assert m["steps"] == 0 and m["AC"] == 0 and math.isnan(m["AS"])


# ----------------------------------------------------------------------- run level
def episodes(rows):
    """Hand-made episode rows: (seed, AS, TD m, RC, CS, AC, SR, ExtCol, steps)."""
    cols = ["seed", "AS", "TD", "RC", "CS", "AC", "SR", "ExtCol", "steps"]
    df = pd.DataFrame(rows, columns=cols)
    df["collided"] = df["AC"] > 0
    df["policy"] = "p"
    return df


def test_run_metrics_with_zero_one_and_several_collisions():
    nan = math.nan
    eps = episodes(
        [
            (0, 20.0, 500.0, 1.0, nan, 0, True, 0, 400),  # clean arrival
            (0, 10.0, 250.0, 0.5, 12.0, 1, False, 1, 100),  # one, with a pedestrian
            (0, 30.0, 250.0, 0.5, 6.0, 3, False, 0, 500),  # three, mean impact 6 km/h
        ]
    )
    m = run_metrics(eps)
    assert m["AS"] == pytest.approx(20.0) and m["TD"] == pytest.approx(1000 / 3)
    assert m["RC"] == pytest.approx(2 / 3) and m["SR"] == pytest.approx(1 / 3)
    assert m["AC"] == pytest.approx(4 / 3)
    assert m["CS"] == pytest.approx((12.0 + 3 * 6.0) / 4)  # over the 4 collision events
    # the reference's eval_plots.py: per episode, 0 without a collision, then over episodes
    assert m["CS_zero_filled"] == pytest.approx((0.0 + 12.0 + 6.0) / 3)
    assert m["CR"] == pytest.approx(2 / 3) and m["ExtCR"] == pytest.approx(1 / 3)
    assert m["ExtCol"] == 1 and m["CR_vehicle"] == pytest.approx(1 / 3)
    # the paper's: means over the two collision episodes of 1000/steps, 1000/m, interval
    assert m["TCF"] == pytest.approx((1000 / 100 + 1000 / 500) / 2)
    assert m["DCF"] == pytest.approx((1000 / 250 + 1000 / 250) / 2)
    assert m["ICT"] == pytest.approx((500 + 500) / 2)  # ends at steps 500 and 1000
    assert m["TCF_pooled"] == pytest.approx(1000 * 4 / 1000)  # 4 collisions in 1000 steps
    assert m["DCF_pooled"] == pytest.approx(4 / 1.0)  # per km
    assert m["ICT_pooled"] == pytest.approx(1000 / 4)
    clean = run_metrics(eps.iloc[:1])
    assert clean["CS"] == 0.0 and math.isnan(clean["ICT"]) and clean["CR"] == 0.0
    assert clean["CS_zero_filled"] == 0.0
    assert clean["TCF"] == 0.0 and clean["DCF"] == 0.0


def test_training_metrics_roll_over_the_last_100_episodes():
    # 50 early episodes with one 10 km/h collision each, then 100 clean ones
    early = [(0, 5.0, 100.0, 0.1, 10.0, 1, False, 1, 100)] * 50
    late = [(0, 25.0, 1000.0, 2.0, math.nan, 0, False, 0, 1000)] * 100
    log = episodes(early + late)
    m = training_metrics(log)
    assert m["CR"] == 0.0 and m["AS"] == 25.0 and m["TD"] == 1000.0 and m["RC"] == 2.0
    assert math.isnan(m["ICT"]) and m["CS"] == 0.0 and m["TCF"] == 0.0
    assert math.isnan(m["CS_events"])  # no collision event in the window
    assert m["ExtCol"] == 50  # over the whole log, not the window
    # a window straddling both: the last 100 = 0 + ... use window 150 to see everything
    w = training_metrics(log, window=150)
    steps = 50 * 100 + 100 * 1000
    assert w["CR"] == pytest.approx(50 / 150)
    assert w["CS"] == pytest.approx(50 * 10.0 / steps)  # training CS: over all steps
    assert w["CS_events"] == pytest.approx(10.0)  # the reference's: over collision events
    assert w["ICT"] == pytest.approx(100)  # one collision episode every 100 steps
    assert w["DCF"] == pytest.approx(1000 / 100.0)  # every collision episode: 100 m
    assert w["TCF"] == pytest.approx(1000 / 100)
    assert w["ICT_pooled"] == pytest.approx(steps / 50)
    assert w["DCF_pooled"] == pytest.approx(50 / ((50 * 100 + 100 * 1000) / 1000))
    assert w["TCF_pooled"] == pytest.approx(1000 * 50 / steps)
    curve = rolling_training_metrics(log.assign(total_steps=range(1, 151)))
    assert len(curve) == 150 and curve["CR"].iloc[49] == 1.0
    assert curve["CR"].iloc[99] == pytest.approx(0.5)  # 50 of the last 100
    assert curve["CR"].iloc[149] == 0.0 and curve["total_steps"].iloc[-1] == 150
    # at 4 evenly spaced episode ends (1, 51, 100, 150): the full curve's values there
    few = rolling_training_metrics(log.assign(total_steps=range(1, 151)), points=4)
    assert list(few["total_steps"]) == [1.0, 51.0, 100.0, 150.0]
    pd.testing.assert_frame_equal(few, curve.iloc[[0, 50, 99, 149]].reset_index(drop=True))


def test_ict_counts_steps_since_the_previous_collision_across_the_log():
    # a training log: env steps at each episode's end, collisions in episodes 2, 3 and 5
    log = pd.DataFrame(
        {
            "total_steps": [100, 250, 300, 700, 1000],
            "collided": [False, True, True, False, True],
            "steps": [100, 150, 50, 400, 300],
        }
    )
    ict = collision_intervals(log)
    assert ict.isna().tolist() == [True, False, False, True, False]
    assert ict.dropna().tolist() == [250, 50, 700]  # from 0, 250 and 300
    # without total_steps (an evaluation's episodes) the running sum of steps is the clock
    assert collision_intervals(log.drop(columns="total_steps")).dropna().tolist() == [250, 50, 700]


def test_no_reward_after_collision_tables_count_vehicle_collisions_in_cr():
    # three episodes: a pedestrian hit, a car hit, a pedestrian and a car hit
    eps = episodes(
        [
            (0, 20.0, 100.0, 0.5, 10.0, 1, False, 1, 100),
            (0, 20.0, 100.0, 0.5, 10.0, 1, False, 0, 100),
            (0, 20.0, 100.0, 0.5, 10.0, 2, False, 1, 100),
        ]
    )
    m = run_metrics(eps)
    assert m["CR_vehicle"] == pytest.approx(2 / 3) and m["ExtCR"] == pytest.approx(2 / 3)
    t = training_metrics(eps.iloc[:1])
    assert t["CR_vehicle"] == 0.0 and t["ExtCR"] == 1.0 and t["CR"] == 1.0


def test_summary_is_mean_and_std_over_seeds():
    nan = math.nan
    eps = episodes(
        [
            (0, 10.0, 100.0, 1.0, nan, 0, True, 0, 100),
            (0, 20.0, 300.0, 1.0, nan, 0, True, 0, 100),
            (1, 30.0, 100.0, 0.0, 8.0, 1, False, 0, 100),
            (1, 40.0, 100.0, 0.0, nan, 0, False, 0, 100),
        ]
    )
    table = summarize(eps, by=("policy",))
    row = table.iloc[0]
    # seed 0: AS 15, TD 200, SR 1, AC 0, CS 0; seed 1: AS 35, TD 100, SR 0, AC 0.5, CS 8
    assert row["AS"] == pytest.approx(25.0) and row["AS_std"] == pytest.approx(math.sqrt(200))
    assert row["TD"] == pytest.approx(150.0) and row["SR"] == pytest.approx(0.5)
    assert row["CS"] == pytest.approx(4.0) and row["AC"] == pytest.approx(0.25)
    assert row["seeds"] == 2
    md = format_table(table, ("policy",), ("AS", "SR"))
    assert md.splitlines()[2] == "| p | 25.00 ± 14.14 | 0.50 ± 0.71 |"
