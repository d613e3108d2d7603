"""Background traffic: constant populations, walking speeds, sublane behaviour, determinism."""

from __future__ import annotations

import libsumo
import numpy as np
import pytest

from drivevlm_sumo.config import ACTOR_CLASSES, DENSITIES, resolve_density
from drivevlm_sumo.errors import ConfigError
from drivevlm_sumo.evaluation.interactions import VIEW_RADIUS_M, InteractionCounter

BRAKE = np.array([0.0, -1.0])


@pytest.fixture(scope="module")
def regular_run():
    """300 s of simulated time at regular density around a stopped ego."""
    import gymnasium as gym

    env = gym.make(
        "DriveVLMSumo-v0",
        town="town02",
        density="regular",
        max_steps=3000,
        termination={"stuck_time_s": 1000.0},
    )
    env.reset(seed=1)
    inner = env.unwrapped
    counter = InteractionCounter()
    counter.start(inner)
    counts, ped_speeds, ped_max, bike_lat, moto_lat = [], [], set(), [], []
    ids: set[str] = set()
    for _ in range(3000):
        _, _, _, _, info = env.step(BRAKE)
        counter.observe(inner, info)
        counts.append(inner.actor_counts())
        ids.update(libsumo.vehicle.getIDList(), libsumo.person.getIDList())
        for p in libsumo.person.getIDList():
            ped_speeds.append(libsumo.person.getSpeed(p))
            ped_max.add(libsumo.person.getMaxSpeed(p))
        for v in libsumo.vehicle.getIDList():
            if v[0] == "b":
                bike_lat.append(libsumo.vehicle.getLateralLanePosition(v))
            elif v[0] == "m":
                moto_lat.append(libsumo.vehicle.getLateralLanePosition(v))
    replaced = inner.traffic.replaced
    env.close()
    return (
        counts,
        np.array(ped_speeds),
        sorted(ped_max),
        np.array(bike_lat),
        np.array(moto_lat),
        (counter, ids, replaced),
    )


@pytest.mark.parametrize("cls", ACTOR_CLASSES)
def test_every_class_is_at_its_target_count_in_95_percent_of_steps(regular_run, cls):
    counts = regular_run[0]
    target = getattr(DENSITIES["regular"], cls)
    at_target = np.mean([c[cls] == target for c in counts])
    assert at_target >= 0.95, f"{cls}: at target in {at_target:.1%} of steps"
    assert max(c[cls] for c in counts) <= target


def test_pedestrians_walk_at_08_to_15_metres_per_second(regular_run):
    speeds, desired = regular_run[1], regular_run[2]
    assert len(desired) >= 20
    assert min(desired) >= 0.8 and max(desired) <= 1.5
    walking = speeds[speeds > 0.5]  # not standing at a crossing or starting off
    assert walking.max() <= 1.5 + 1e-6
    assert np.mean((walking >= 0.8) & (walking <= 1.5)) > 0.9


def test_bicycles_ride_at_the_right_edge_and_motorcycles_use_sublanes(regular_run):
    bike_lat, moto_lat = regular_run[3], regular_run[4]
    assert np.median(bike_lat) < -1.0  # right of the lane centre (lane 3.5 m, bike 0.65 m)
    assert np.std(moto_lat) > 0.2  # motorcycles move across their lane


def test_same_seed_gives_the_same_traffic(make_env):
    def positions():
        env = make_env(town="town02", density="regular")
        env.reset(seed=11)
        for _ in range(50):
            env.step(BRAKE)
        return sorted((v, libsumo.vehicle.getPosition(v)) for v in libsumo.vehicle.getIDList())

    a, b = positions(), positions()
    assert a == b and len(a) == 61  # 60 background vehicles and the ego


def test_density_presets_and_custom_counts():
    assert DENSITIES["dense"].vehicle == 40 and DENSITIES["dense"].pedestrian == 20
    assert resolve_density("empty").as_dict() == dict.fromkeys(
        ("vehicle", "pedestrian", "motorcycle", "bicycle"), 0
    )
    custom = resolve_density({"vehicle": 5, "bicycle": 0})
    assert (custom.vehicle, custom.bicycle, custom.pedestrian) == (5, 0, 20)
    from drivevlm_sumo.config import density_label

    label = "custom-vehicle5-pedestrian20-motorcycle20-bicycle0"
    assert density_label({"vehicle": 5, "bicycle": 0}) == label
    assert density_label({"bicycle": 0, "vehicle": 5}) == label  # one mix, one name
    assert density_label("dense") == "dense"
    with pytest.raises(ConfigError, match="unknown density 'heavy'.*empty, regular, dense"):
        resolve_density("heavy")
    with pytest.raises(ConfigError, match="unknown traffic class.*'trucks'"):
        resolve_density({"trucks": 3})
    with pytest.raises(ConfigError, match="vehicle=-1"):
        resolve_density({"vehicle": -1})


def test_custom_counts_are_kept(make_env):
    env = make_env(
        town="town02", density={"vehicle": 5, "motorcycle": 0, "bicycle": 3, "pedestrian": 4}
    )
    env.reset(seed=0)
    for _ in range(30):
        env.step(BRAKE)
    assert env.unwrapped.actor_counts() == {
        "vehicle": 5,
        "motorcycle": 0,
        "bicycle": 3,
        "pedestrian": 4,
    }


def test_actors_roam_and_none_appears_or_vanishes_in_view(regular_run):
    """300 s around a standing ego: trips are extended instead of ending, so the population
    is the one made at reset, and nothing is inserted or removed within 60 m."""
    counter, ids, replaced = regular_run[5]
    target = DENSITIES["regular"]
    population = target.vehicle + target.motorcycle + target.bicycle + target.pedestrian
    assert counter.counts["appeared_in_view"] == 0
    assert counter.counts["vanished_in_view"] == 0
    # a few cars the initial insertion could not place are added later, far away
    assert len(ids) - 1 <= population + replaced and replaced <= 0.1 * population


def test_replacements_are_inserted_out_of_view(make_env):
    """Actors removed beside the ego are replaced on edges wholly beyond 70 m."""
    env = make_env(density="regular")
    env.reset(seed=3)
    inner = env.unwrapped
    st = inner.ego.state
    snap = inner.snapshot
    near = [i for i, xy in zip(snap.ids, snap.xy, strict=True) if np.hypot(*(xy - st.xy)) < 40]
    removed_vehicles = [i for i in near if i[0] in "cmb"][:4]
    removed_people = [i for i in near if i[0] == "p"][:4]
    assert removed_vehicles and removed_people
    before = {*libsumo.vehicle.getIDList(), *libsumo.person.getIDList()}
    for v in removed_vehicles:
        libsumo.vehicle.remove(v)
    for p in removed_people:
        libsumo.person.remove(p)
    first_seen: dict[str, float] = {}
    for _ in range(60):
        env.step(BRAKE)
        for v in libsumo.vehicle.getIDList():
            if v not in before and v not in first_seen:
                x, y = libsumo.vehicle.getPosition(v)
                first_seen[v] = float(np.hypot(x - st.x, y - st.y))
        for p in libsumo.person.getIDList():
            if p not in before and p not in first_seen:
                x, y = libsumo.person.getPosition(p)
                first_seen[p] = float(np.hypot(x - st.x, y - st.y))
    new_people = [d for k, d in first_seen.items() if k[0] == "p"]
    new_vehicles = [d for k, d in first_seen.items() if k[0] != "p"]
    assert len(new_people) == len(removed_people) and len(new_vehicles) >= 1
    assert min(first_seen.values()) > VIEW_RADIUS_M, first_seen


def test_extending_a_route_at_a_stop_line_does_not_crash_sumo():
    """town02 reset seed 385: a car at its stop line used to get a new route through
    another link of the junction (changeTarget), and SUMO 1.28 segfaulted a step later.
    Run in a subprocess, so that a crash fails this test and not the whole suite."""
    import subprocess
    import sys

    code = (
        "import gymnasium as gym, drivevlm_sumo\n"
        "env = gym.make('DriveVLMSumo-v0', town='town02', density='regular')\n"
        "env.reset(seed=385)\n"
        "for _ in range(100): env.step([0.0, 0.0])\n"
        "print('ok')\n"
    )
    res = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=120)
    assert res.returncode == 0 and res.stdout.strip() == "ok", (res.returncode, res.stderr[-500:])


def test_roaming_routes_grow_only_by_what_is_driven():
    """Extended routes keep the edges already passed (SUMO's setRoute does) and get a new
    tail only when 3 edges are left: after 2 000 steps a route is tens of edges long, not
    hundreds (a wrong count of its length once extended routes at every call)."""
    import libsumo

    from drivevlm_sumo.config import SimConfig
    from drivevlm_sumo.nets.geometry import road_network
    from drivevlm_sumo.nets.registry import town_files
    from drivevlm_sumo.sim.simulation import SumoSimulation
    from drivevlm_sumo.sim.traffic import TrafficManager

    files = town_files("town02")
    simulation = SumoSimulation(files.net, SimConfig())
    simulation.load(7)
    try:
        rng = np.random.default_rng(1)
        tm = TrafficManager(road_network(files.net), resolve_density("regular"), rng, None, 70.0)
        for k in range(2000):
            tm.maintain((100.0, 100.0), anywhere=k == 0)
            tm.roam((100.0, 100.0))
            simulation.step()
        ids = libsumo.vehicle.getIDList()
        lengths = [len(libsumo.vehicle.getRoute(v)) for v in ids]
        left = [n - libsumo.vehicle.getRouteIndex(v) for v, n in zip(ids, lengths, strict=True)]
        assert len(ids) == 60 and max(lengths) < 60
        assert min(left) >= 1 and np.mean(left) > 2  # every trip still goes somewhere
    finally:
        simulation.close()
