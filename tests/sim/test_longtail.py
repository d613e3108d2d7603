"""Long-tail events: off by default; walkers stepping out, motorcycle cut-ins and dogs, each
played by an actor that was already in the simulation or came from out of view."""

from __future__ import annotations

import math

import gymnasium as gym
import libsumo
import numpy as np
import pytest

from drivevlm_sumo.config import LONGTAIL_PRESET, LongTailConfig
from drivevlm_sumo.errors import ConfigError
from drivevlm_sumo.evaluation.interactions import InteractionCounter
from drivevlm_sumo.policies import Autopilot
from drivevlm_sumo.rewards.drivevlm import attentional_gate
from drivevlm_sumo.rewards.vocabulary import CRITICAL_CLASSES
from drivevlm_sumo.sim.ego import EgoState
from drivevlm_sumo.sim.longtail import _ego_frame

RATES = {"step_out_per_km": 40.0, "cut_in_per_km": 40.0, "animal_per_km": 20.0}


LONGTAIL_SEED = 3  # a reset whose 2 500 steps play every kind of event
PRESET_SEED = 5  # a reset whose 3 000 steps at the preset rates fire step-outs and cut-ins


@pytest.fixture(scope="module")
def longtail_run():
    return drive_with_events(LONGTAIL_SEED)


def drive_with_events(seed: int):
    """The autopilot on random town02 routes, regular traffic, every event frequent."""
    env = gym.make(
        "DriveVLMSumo-v0",
        town="town02",
        density="regular",
        longtail=RATES,
        max_steps=2500,
        termination={"terminate_on_collision": False, "stuck_time_s": 1000.0},
    )
    inner = env.unwrapped
    env.reset(seed=seed)
    counter = InteractionCounter()
    counter.start(inner)
    pilot, lt = Autopilot(), inner.longtail
    crossings, cut_ends, dog_labels, gate_on_dog = [], [], 0, 0
    darting: dict[str, tuple] = {}  # walker -> (ego pose, its side) when it stepped out
    cutting: set[str] = set()
    for _ in range(2500):
        _, _, term, trunc, info = env.step(pilot(env))
        counter.observe(inner, info)
        st = inner.ego.state
        for aid in list(darting):  # its side of the ego's axis then, and now (same frame)
            if aid not in lt.darts:
                pose, side = darting.pop(aid)
                crossings.append((side, _ego_frame(pose, *libsumo.person.getPosition(aid))[1]))
        for aid in lt.darts:
            if aid not in darting:
                pose = EgoState(st.x, st.y, st.yaw, st.speed)
                darting[aid] = (pose, _ego_frame(pose, *libsumo.person.getPosition(aid))[1])
        for aid in cutting - set(lt.cut_ins):
            x, y = libsumo.vehicle.getPosition(aid)  # the front bumper
            cut_ends.append(_ego_frame(st, x, y))
        cutting = set(lt.cut_ins)
        dets = inner.detect()
        dogs = [d for d in dets if d["cls"] == "dog"]
        dog_labels += bool(dogs)
        gate_on_dog += bool(dogs) and attentional_gate(dogs, CRITICAL_CLASSES)
        if term or trunc:
            break
    env.close()
    return lt, counter, crossings, cut_ends, dog_labels, gate_on_dog


def test_events_are_off_by_default_and_the_longtail_density_turns_them_on():
    assert not LongTailConfig().enabled
    env = gym.make("DriveVLMSumo-v0", town="town02", density="regular")
    env.reset(seed=0)
    assert env.unwrapped.longtail is None
    env.close()
    env = gym.make("DriveVLMSumo-v0", town="town02", density="longtail")
    env.reset(seed=0)
    assert env.unwrapped.cfg.longtail == LONGTAIL_PRESET and env.unwrapped.longtail is not None
    env.close()


def test_walkers_step_out_across_the_egos_path(longtail_run):
    lt, _, crossings, *_ = longtail_run
    assert lt.started["step_out"] >= 1 and crossings
    # each walker ended on the other side of the ego's axis from where it started
    assert all(a * b < 0 for a, b in crossings), crossings


def test_motorcycles_cut_into_the_gap_ahead(longtail_run):
    lt, _, _, cut_ends, *_ = longtail_run
    assert lt.started["cut_in"] >= 1 and cut_ends
    for ahead, side in cut_ends:
        # the front bumper a car-length-and-gap ahead (2.3 + 4 + 2.2 m, within a step's
        # travel) and in the ego's lane (3.5 m wide)
        assert 6.0 < ahead < 11.0 and abs(side) < 1.75, (ahead, side)


def test_dogs_come_from_out_of_view_run_across_and_open_the_gate(longtail_run):
    lt, counter, _, _, dog_labels, gate_on_dog = longtail_run
    assert lt.started["animal"] >= 1 and lt.dog_runs >= 1
    assert dog_labels >= 10 and gate_on_dog == dog_labels  # "dog" is an animal gate class
    # nothing was inserted in view, dogs included
    assert counter.counts["appeared_in_view"] == 0 and counter.counts["vanished_in_view"] == 0


@pytest.mark.slow
def test_events_at_the_preset_rate_take_over_actors_from_out_of_view():
    """At the longtail preset (5 per km each) few walkers are on the kerb ahead and few
    motorcycles beside the ego when an event fires: a walker and a motorcycle from out of
    view are put on the kerb ahead and on the route behind, out of view, and play some of
    the fired events; the class counts stay at their targets and nothing appears in view."""
    env = gym.make(
        "DriveVLMSumo-v0",
        town="town02",
        density="longtail",
        max_steps=3000,
        termination={"terminate_on_collision": False, "stuck_time_s": 1000.0},
    )
    inner = env.unwrapped
    env.reset(seed=PRESET_SEED)
    counter = InteractionCounter()
    counter.start(inner)
    pilot, lt, counts = Autopilot(), inner.longtail, inner.traffic.counts
    most = {"p": 0, "m": 0}
    for _ in range(3000):
        _, _, term, trunc, info = env.step(pilot(env))
        counter.observe(inner, info)
        ids = [*libsumo.person.getIDList(), *libsumo.vehicle.getIDList()]
        for prefix in most:
            most[prefix] = max(most[prefix], sum(1 for i in ids if i[0] == prefix))
        if term or trunc:
            break
    env.close()
    # without the walkers put on the kerb none of the step-outs found a walker
    # (docs/simulation.md#long-tail-events)
    assert lt.fired["step_out"] >= 2 and lt.started["step_out"] >= 0.5 * lt.fired["step_out"]
    assert lt.recruited >= 1 and lt.rider_cut_ins >= 1
    assert most["p"] <= counts.pedestrian and most["m"] <= counts.motorcycle
    assert counter.counts["appeared_in_view"] == 0 and counter.counts["vanished_in_view"] == 0


def test_the_same_seed_plays_the_same_events():
    def run():
        env = gym.make("DriveVLMSumo-v0", town="town02", density="regular", longtail=RATES)
        env.reset(seed=9)
        pilot, trace = Autopilot(), []
        for _ in range(300):
            env.step(pilot(env))
            trace.append(tuple(sorted(env.unwrapped.longtail.darts)))
        started = dict(env.unwrapped.longtail.started)
        pose = env.unwrapped.ego.state
        env.close()
        return trace, started, (pose.x, pose.y)

    assert run() == run()


@pytest.mark.parametrize(
    "bad, match",
    [
        ({"cut_in_per_km": -1.0}, "cut_in_per_km"),
        ({"animal_per_km": math.nan}, "animal_per_km"),
        ({"ahead_m": (30.0, 10.0)}, "ahead_m"),
        ({"cut_in_gap_m": 0.0}, "cut_in_gap_m"),
    ],
)
def test_bad_longtail_settings_are_named(bad, match):
    with pytest.raises(ConfigError, match=match):
        LongTailConfig(**bad)
    with pytest.raises(ConfigError, match="unknown longtail option"):
        gym.make("DriveVLMSumo-v0", town="town02", longtail={"dogs": 1})


def test_longtail_density_counts_are_regular():
    from drivevlm_sumo.config import resolve_density

    assert resolve_density("longtail") == resolve_density("regular")
    assert np.isfinite(LONGTAIL_PRESET.step_out_per_km)
