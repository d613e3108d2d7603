"""The interaction report: its geometry by hand, its events on scripted scenes, the CLI."""

from __future__ import annotations

import json
import math

import numpy as np
import pytest
from typer.testing import CliRunner

from drivevlm_sumo.cli import app
from drivevlm_sumo.config import EgoConfig
from drivevlm_sumo.evaluation.interactions import InteractionCounter, along_path
from drivevlm_sumo.sim.ego import EgoState
from drivevlm_sumo.sim.snapshot import BICYCLE, MOTORCYCLE, PEDESTRIAN, VEHICLE, Snapshot


def test_along_path_projects_onto_the_polyline():
    # an L-shaped path: 10 m east, then 10 m north
    path = np.array([[0.0, 0.0], [10.0, 0.0], [10.0, 10.0]])
    pts = np.array([[5.0, 1.0], [11.0, 4.0], [-2.0, -1.0], [10.0, 13.0]])
    s, d = along_path(path, pts)
    # (5, 1): 5 m along, 1 m off; (11, 4): 10 + 4 m along, 1 m off; behind the start and
    # beyond the end the end segments' lines extend
    np.testing.assert_allclose(s, [5.0, 14.0, -2.0, 23.0], atol=1e-9)
    np.testing.assert_allclose(d, [1.0, 1.0, 1.0, 0.0], atol=1e-9)


EGO = EgoState(0.0, 0.0, 0.0, 10.0)  # at the origin, heading east at 10 m/s
ROUTE = np.column_stack([np.arange(2.0, 31.0, 2.0), np.zeros(15)])  # straight east


def _snap(*actors) -> Snapshot:
    """A snapshot of (id, class, x, y, yaw, speed) actors."""
    ids = [a[0] for a in actors]
    data = np.array([a[1:] for a in actors], dtype=float).reshape(-1, 5)
    return Snapshot(
        0.0,
        ids,
        data[:, 0].astype(np.int8),
        data[:, 1:3],
        np.zeros(len(ids)),
        data[:, 3],
        data[:, 4],
        {},
    )


def _count(frames) -> InteractionCounter:
    """Run a counter over hand-made frames of actor tuples around a fixed ego."""
    counter = InteractionCounter()
    first = _snap(*frames[0])
    counter.start_scene(set(first.ids), first, EGO)
    for actors in frames[1:]:
        snap = _snap(*actors)
        counter.observe_scene(set(snap.ids), snap, EGO, ROUTE, EgoConfig(), {})
    return counter


def test_a_walker_crossing_the_path_enters_it_once_and_one_on_the_kerb_never():
    south = -math.pi / 2
    frames = [
        [("p1", PEDESTRIAN, 15.0, y, south, 1.4), ("p2", PEDESTRIAN, 12.0, 4.0, 0.0, 1.4)]
        for y in (5.0, 3.0, 1.0, 0.0, -1.0, -3.0, -5.0)
    ]
    # the corridor: half the ego's width + half the walker's + 0.5 m from the path
    assert _count(frames).counts["pedestrians_entering_path"] == 1


def test_a_motorcycle_moving_in_from_beside_is_a_cut_in_one_met_in_lane_is_not():
    frames = [
        [("m1", MOTORCYCLE, 10.0, 3.0, 0.0, 8.0), ("m2", MOTORCYCLE, 30.0, 0.0, 0.0, 2.0)],
        [("m1", MOTORCYCLE, 10.0, 2.2, 0.0, 8.0), ("m2", MOTORCYCLE, 24.0, 0.0, 0.0, 2.0)],
        [("m1", MOTORCYCLE, 10.0, 1.0, 0.0, 8.0), ("m2", MOTORCYCLE, 18.0, 0.0, 0.0, 2.0)],
        [("m1", MOTORCYCLE, 10.0, 0.0, 0.0, 8.0), ("m2", MOTORCYCLE, 15.0, 0.0, 0.0, 2.0)],
    ]
    assert _count(frames).counts["motorcycle_cut_ins"] == 1


def test_passing_a_cyclist_is_an_overtake_and_a_closing_gap_a_conflict():
    frames = [
        [("b1", BICYCLE, x, -1.6, 0.0, 4.0), ("c1", VEHICLE, 20.0, 0.0, 0.0, 0.0)]
        for x in (3.0, 1.0, -1.0, -3.0)
    ]
    c = _count(frames)
    assert c.counts["bicycle_overtakes"] == 1
    # the parked car: gap 20 - 2.3 - 2.25 = 15.45 m closed at 10 m/s, TTC 1.5 s: one
    # conflict however many steps it lasts; the cyclist beside the ego never conflicts
    assert c.counts["ttc_conflicts"] == 1


def test_insertions_and_removals_in_view_count_and_leaving_the_range_does_not():
    before = _snap(("c1", VEHICLE, 20.0, 0.0, 0.0, 0.0), ("c2", VEHICLE, 58.0, 5.0, 0.0, 5.0))
    # c1 removed from the simulation, c2 drives out of the 60 m range (still simulated),
    # c3 inserted 30 m away, c4 drives in from beyond the range
    after = _snap(("c3", VEHICLE, -30.0, 0.0, 0.0, 0.0), ("c4", VEHICLE, 59.0, 0.0, 0.0, 0.0))
    counter = InteractionCounter()
    counter.start_scene({"c1", "c2", "c4"}, before, EGO)
    counter.observe_scene({"c2", "c3", "c4"}, after, EGO, ROUTE, EgoConfig(), {})
    assert counter.counts["appeared_in_view"] == 1  # c3
    assert counter.counts["vanished_in_view"] == 1  # c1


def test_traffic_stats_cli_prints_and_writes_the_figures(tmp_path):
    out = tmp_path / "stats.json"
    args = ["traffic-stats", "--town", "town02", "--density", "regular", "--episodes", "2"]
    res = CliRunner().invoke(app, [*args, "--max-steps", "300", "--out", str(out), "--no-progress"])
    assert res.exit_code == 0, res.output
    assert "motorcycle cut-ins" in res.output and "gate open" in res.output
    figures = json.loads(out.read_text())
    assert figures["km"] > 0.1 and figures["steps"] > 300
    assert figures["appeared_in_view"] == 0 and figures["vanished_in_view"] == 0
    assert figures["sumo_on_route_share"] >= 0.99
    assert 0.0 < figures["gate_open_share"] < 1.0
    per_km = figures["ttc_conflicts"] / figures["km"]
    assert figures["ttc_conflicts_per_km"] == pytest.approx(per_km)


def test_traffic_stats_names_a_bad_density_or_count(tmp_path):
    res = CliRunner().invoke(app, ["traffic-stats", "--density", "foggy", "--no-progress"])
    assert res.exit_code == 2 and "foggy" in res.output
    res = CliRunner().invoke(app, ["traffic-stats", "--episodes", "0", "--no-progress"])
    assert res.exit_code == 2 and "episodes=0" in res.output
