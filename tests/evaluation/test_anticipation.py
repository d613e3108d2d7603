"""The anticipation measurement: its figures on a hand-made log, and the command end to
end on real SUMO."""

from __future__ import annotations

import json
from collections import Counter

import pytest
from typer.testing import CliRunner

from drivevlm_sumo.cli import app
from drivevlm_sumo.evaluation.anticipation import ActorTrack, _events, miss_cause, summarise
from drivevlm_sumo.rewards.semantics.groundtruth import detector_recall
from drivevlm_sumo.sim.snapshot import BICYCLE, MOTORCYCLE, PEDESTRIAN


def test_recall_lead_and_precision_on_a_hand_made_log():
    """Three actors, 0.1 s steps, a 5 s lookback (50 steps):
    - p1: static risk 0.1 + 0.05 (t - 30) from step 30, above 0.5 at 39; described at
      10-20 and seen from 5: anticipated, lead (30 - 10) x 0.1 = 2 s;
    - m1: static risk from step 100, above 0.5 at 103, never described: missed;
    - b1: described at 200, never in conflict: a false alarm.
    Recall 1/2, median lead 2 s; m1 was never detected, so the one detected conflict was
    anticipated (recall when detected 1); precision: p1 came into conflict 30 steps after its first
    description (within 50), b1 never: 1/2."""
    p1 = ActorTrack(
        PEDESTRIAN,
        {t: 0.1 + 0.05 * (t - 30) for t in range(30, 45)},
        list(range(10, 21)),
        list(range(5, 45)),
    )
    m1 = ActorTrack(MOTORCYCLE, {100: 0.2, 101: 0.3, 102: 0.45, 103: 0.6})
    m1.in_camera = {t: (30.0, 0.2) for t in range(90, 104)}  # in view, 20 % visible
    b1 = ActorTrack(BICYCLE, {}, [200], [199, 200])
    conflicts, described = _events({"p1": p1, "m1": m1, "b1": b1}, 0.1, episode=3)
    by_actor = {c["actor"]: c for c in conflicts}
    assert set(by_actor) == {"p1", "m1"}
    assert by_actor["p1"]["rise_step"] == 30 and by_actor["p1"]["conflict_step"] == 39
    assert by_actor["p1"]["lead_s"] == pytest.approx(2.0)
    assert by_actor["p1"]["detected_before"] is True
    assert by_actor["m1"]["lead_s"] is None and by_actor["m1"]["detected_before"] is False
    # m1 was in the camera for the 10 steps before its rise, never more than 20 % visible:
    # the recall model gives it 0, so the detector's miss is an occlusion
    assert by_actor["m1"]["in_camera_steps"] == 10
    assert by_actor["m1"]["best_detector_recall"] == 0.0
    assert by_actor["m1"]["miss_cause"] == "occluded" and by_actor["p1"]["miss_cause"] is None
    assert {d["actor"]: d["came_into_conflict"] for d in described} == {"p1": True, "b1": False}
    items = Counter(
        {
            "A pedestrian is crossing the road ahead": 11,
            "A cyclist is crossing the road ahead": 1,
            "The road ahead is clear with no obstacles": 8,
        }
    )
    figures = summarise(conflicts, described, gate_steps=20, steps=400, items=items)
    assert figures["recall"] == 0.5 and figures["median_lead_s"] == pytest.approx(2.0)
    assert figures["precision"] == 0.5 and figures["gate_open_share"] == 0.05
    assert figures["undetected_conflicts"] == 1 and figures["recall_when_detected"] == 1.0
    assert figures["undetected_causes"] == {"occluded": 1}
    assert figures["description_shares"]["A pedestrian is crossing the road ahead"] == 11 / 20


def test_the_anticipation_command_writes_its_figures_and_records(tmp_path):
    out = tmp_path / "a.json"
    result = CliRunner().invoke(
        app,
        [
            "anticipation",
            "--episodes",
            "1",
            "--max-steps",
            "300",
            "--density",
            "dense",
            "--out",
            str(out),
            "--no-progress",
        ],
    )
    assert result.exit_code == 0, result.output
    data = json.loads(out.read_text())
    assert 0 < data["steps"] <= 300
    assert data["conflicts"] == len(data["conflict_records"])
    for c in data["conflict_records"]:  # a miss has a cause, a detection none
        assert (c["miss_cause"] is None) == c["detected_before"]
        assert c["in_camera_steps"] > 0 or c["miss_cause"] == "not_in_camera"
    assert data["anticipated"] == sum(c["lead_s"] is not None for c in data["conflict_records"])
    assert 0.0 < data["gate_open_share"] <= 1.0
    gated = sum(data["descriptions"].values())
    assert gated == round(data["gate_open_share"] * data["steps"])
    assert "recall" in result.output


def test_a_detector_miss_is_put_down_to_the_camera_occlusion_or_the_draws():
    """Boxes as (height px, visible fraction): none, all at most 25 % visible (the recall
    model's V0: recall 0), one 60 px box fully visible (recall 0.9, missed by the draws)."""
    assert miss_cause([]) == "not_in_camera"
    assert miss_cause([(40.0, 0.1), (40.0, 0.25)]) == "occluded"
    assert miss_cause([(40.0, 0.1), (60.0, 1.0)]) == "in_camera_not_found"
    assert detector_recall(60.0, 1.0) == pytest.approx(0.9, abs=1e-4)


def test_a_bad_episode_count_is_refused_by_name(tmp_path):
    result = CliRunner().invoke(app, ["anticipation", "--episodes", "0", "--no-progress"])
    assert result.exit_code != 0
    assert "episodes=0 must be a positive integer" in result.output


def test_the_oracle_detector_opens_the_gate_at_least_as_often_on_the_same_drive(tmp_path):
    """The autopilot drives the same episode whatever the reward; the oracle detector finds
    every visible actor, a superset of the ground-truth detector's, so its gate is open on
    at least the same steps and it misses no more conflicts before their rise."""
    figures = {}
    for detector in ("groundtruth", "oracle"):
        out = tmp_path / f"{detector}.json"
        args = ["anticipation", "--episodes", "1", "--max-steps", "300", "--density", "dense"]
        result = CliRunner().invoke(
            app, [*args, "--detector", detector, "--out", str(out), "--no-progress"]
        )
        assert result.exit_code == 0, result.output
        figures[detector] = json.loads(out.read_text())
        assert figures[detector]["detector"] == detector
    gt, oracle = figures["groundtruth"], figures["oracle"]
    assert gt["steps"] == oracle["steps"]
    assert oracle["gate_open_share"] >= gt["gate_open_share"] > 0.0
    assert oracle["undetected_conflicts"] <= gt["undetected_conflicts"]


def test_an_unknown_detector_is_refused_by_name_and_nothing_is_written(tmp_path):
    out = tmp_path / "a.json"
    result = CliRunner().invoke(
        app, ["anticipation", "--detector", "radar", "--out", str(out), "--no-progress"]
    )
    assert result.exit_code != 0
    assert "radar" in result.output and "oracle" in result.output
    assert not out.exists()
