"""Background actors brake for an ego standing in their path (sim/yielding.py)."""

from __future__ import annotations

import math

import libsumo
import numpy as np
import pytest

from drivevlm_sumo.config import SimConfig
from drivevlm_sumo.errors import ConfigError
from drivevlm_sumo.nets.registry import town_files
from drivevlm_sumo.policies import Autopilot
from drivevlm_sumo.sim.ego import EgoState
from drivevlm_sumo.sim.geometry2d import corners
from drivevlm_sumo.sim.snapshot import PEDESTRIAN, VEHICLE
from drivevlm_sumo.sim.yielding import EgoYielding, blocked_actors
from tests.helpers import snapshot

CFG = SimConfig()  # headway 1 s, gap 1 m, margin 0.3 m


def ego_at(x: float, y: float, yaw_deg: float = 0.0) -> tuple[list[tuple], tuple[float, float]]:
    return corners(x, y, math.radians(yaw_deg), 4.6, 1.9), (x, y)


def test_a_car_heading_for_the_ego_is_capped_to_stop_short_of_it():
    """Car at the origin, east at 10 m/s: reach 10 * 1 + 10^2 / (2 * 4.5) + 1 = 22.11 m past
    its front (2.25 m), corridor half-width 0.9 + 0.3 = 1.2 m. The ego 20 m ahead, 2 m to
    the side, spans y 1.05..2.95 (inside the corridor) and its rear is at x 17.7: d = 15.45
    m, cap sqrt(2 * 4.5 * (15.45 - 1)) = 11.40 m/s."""
    snap = snapshot([(0.0, 0.0, 0.0, 0.0, 10.0, VEHICLE)])
    blocked = blocked_actors(snap, *ego_at(20.0, 2.0), CFG)
    assert blocked == pytest.approx({"a0": math.sqrt(2 * 4.5 * 14.45)})


@pytest.mark.parametrize(
    "ego, why",
    [
        ((20.0, 2.3), "beside its path: the ego spans y 1.35..3.25, the corridor ends at 1.2"),
        ((30.0, 0.0), "beyond its stopping reach: the ego's rear at 27.7 m, it ends at 24.4"),
        ((-10.0, 0.0), "behind it"),
    ],
)
def test_an_ego_out_of_the_path_leaves_the_actor_alone(ego, why):
    snap = snapshot([(0.0, 0.0, 0.0, 0.0, 10.0, VEHICLE)])
    assert blocked_actors(snap, *ego_at(*ego), CFG) == {}, why


def test_an_ego_inside_the_gap_stops_the_actor_and_a_turned_ego_is_seen_by_its_corner():
    # a standing pedestrian facing north, the ego's rear 0.7 m ahead of it: d < gap, cap 0
    walker = snapshot([(0.0, 0.0, 0.0, math.pi / 2, 0.0, PEDESTRIAN)])
    assert blocked_actors(walker, *ego_at(0.0, 3.0, 90.0), CFG) == {"a0": 0.0}
    # the ego 4 m to the side of a car's path, turned 60 degrees: its corner reaches
    # 4 - 2.3 sin 60 - 0.95 cos 60 = 1.53 m from the axis: outside; turned 90: 1.7 m,
    # still outside; 3 m to the side and turned 60: 0.53 m, inside
    car = snapshot([(0.0, 0.0, 0.0, 0.0, 8.0, VEHICLE)])
    assert blocked_actors(car, *ego_at(15.0, 4.0, 60.0), CFG) == {}
    assert blocked_actors(car, *ego_at(15.0, 4.0, 90.0), CFG) == {}
    assert "a0" in blocked_actors(car, *ego_at(15.0, 3.0, 60.0), CFG)


def stop_in_a_junction(make_env, seed: int, turn_deg: float, yield_to_ego: bool):
    """Drive a dense-traffic test route with the autopilot until the ego is inside a
    junction, turn it by ``turn_deg`` there and stand still for 60 s (collisions do not end
    the episode); returns the collisions and the number of actors that were capped."""
    env = make_env(
        town="town02",
        density="dense",
        route=seed % 10,
        termination={"terminate_on_collision": False, "stuck_time_s": 1000, "max_lateral_m": 50},
        sim={"yield_to_ego": yield_to_ego},
    )
    inner = env.unwrapped
    env.reset(seed=seed)
    pilot, stopped, hits = Autopilot(), None, []
    for t in range(600):
        if stopped is None and t > 30 and libsumo.vehicle.getRoadID("ego").startswith(":"):
            stopped, st = t, inner.ego.state
            inner.ego.state = EgoState(st.x, st.y, st.yaw + math.radians(turn_deg), 0.0)
        action = pilot(env) if stopped is None else np.array([0.0, -1.0], np.float32)
        _, _, _, _, info = env.step(action)
        if info["collision"]:
            hits.append((info["collision"]["other_class"], info["speed_kmh"]))
    assert stopped is not None, "the autopilot never reached a junction"
    return hits, inner.yielding.events, inner.yielding.let_pass


@pytest.mark.parametrize(
    "seed, turn_deg, runs_in",
    [(1, 0.0, "pedestrian"), (8, 40.0, "pedestrian"), (43, 40.0, "motorcycle")],
)
def test_road_users_do_not_run_into_an_ego_standing_in_a_junction(
    make_env, seed, turn_deg, runs_in
):
    """Without the yielding stage SUMO's actors run into the standing ego (the scene is a
    real conflict); with it nobody does, and actors were held back."""
    hits, _, _ = stop_in_a_junction(make_env, seed, turn_deg, yield_to_ego=False)
    assert (runs_in, 0.0) in hits
    hits, capped, _ = stop_in_a_junction(make_env, seed, turn_deg, yield_to_ego=True)
    assert hits == []
    assert capped >= 1


@pytest.mark.parametrize("seed", [15, 48])
def test_a_motorcycle_following_a_corner_stops_for_an_ego_standing_on_it(
    make_env, monkeypatch, seed
):
    """Dense traffic, the ego standing at 40 degrees on a corner's internal lane: a
    motorcycle following the corner in the next lane, off its lane's centre (sublane
    model), heads into the ego's corner while its straight corridor points past it. With the
    straight corridor alone it runs into the standing ego; checked along its lane path, it
    stops and nobody hits the ego."""
    with monkeypatch.context() as m:
        m.setattr(EgoYielding, "lane_path_blocked", lambda self, *args: {})
        hits, _, _ = stop_in_a_junction(make_env, seed, 40.0, yield_to_ego=True)
    assert ("motorcycle", 0.0) in hits
    hits, _, _ = stop_in_a_junction(make_env, seed, 40.0, yield_to_ego=True)
    assert hits == []


@pytest.mark.parametrize("seed", [27, 34])
def test_a_vehicle_whose_lane_path_clears_a_standing_ego_is_let_go(make_env, seed):
    """Dense traffic, the ego standing at 40 degrees inside a junction: vehicles held by
    its straight corridor, whose own lane path turns clear of it, drive on after 3 s
    instead of waiting for an ego that waits for them, and nobody hits the ego."""
    hits, _, let_pass = stop_in_a_junction(make_env, seed, 40.0, yield_to_ego=True)
    assert let_pass >= 1 and hits == []


@pytest.mark.parametrize(
    "bad", [{"yield_margin_m": -0.1}, {"yield_gap_m": 0}, {"yield_headway_s": "1"}]
)
def test_bad_yielding_settings_are_named(bad):
    with pytest.raises(ConfigError, match=next(iter(bad))):
        SimConfig(**bad)


SOUTH_THROUGH = ["t130_v130_240", "v130_240_v130_165"]  # straight through v130_240


def _south_route() -> int:
    """The first town01 test route that drives straight south through the priority
    junction v130_240 (found by its edges, so a rebuilt town keeps the scene)."""
    for i, route in enumerate(town_files("town01").load_routes()):
        edges = list(route.edges)
        for k in range(len(edges) - 1):
            if edges[k : k + 2] == SOUTH_THROUGH:
                return i
    raise AssertionError(f"no town01 test route drives {SOUTH_THROUGH}")


def _south_until(make_env, edge: str, until, yield_to_ego: bool = True, **kwargs):
    """A town01 test route straight south through the priority junction v130_240 in an
    empty town with the autopilot, stopped once the ego is on ``edge`` and ``until``
    holds; returns env, inner env, autopilot and the junction centre."""
    env = make_env(
        town="town01",
        density="empty",
        route=_south_route(),
        termination={"terminate_on_collision": False},
        sim={"yield_to_ego": yield_to_ego},
        **kwargs,
    )
    inner = env.unwrapped
    env.reset(seed=0)
    pilot = Autopilot()
    centre = np.array(libsumo.junction.getPosition("v130_240"))
    for _ in range(900):
        if libsumo.vehicle.getRoadID("ego") == edge and until(inner, centre):
            return env, inner, pilot, centre
        env.step(pilot(env))
    raise AssertionError(f"the ego never reached {edge}")


def _ego_centre_distance(inner, centre) -> float:
    return float(np.hypot(*(inner.ego.state.xy - centre)))


@pytest.mark.parametrize(
    "trigger_m, yield_to_ego", [(35.0, True), (80.0, True), (35.0, False), (80.0, False)]
)
def test_a_minor_road_car_waits_for_the_approaching_ego(make_env, trigger_m, yield_to_ego):
    """A car on the minor road turns left across the ego's lane at a priority junction: it
    stops at its line and enters only once the ego has left the junction. SUMO alone lets
    it pull out as soon as the ego is on the junction's internal lane."""
    env, inner, pilot, centre = _south_until(
        make_env,
        "t130_v130_240",
        lambda i, c: _ego_centre_distance(i, c) < trigger_m,
        yield_to_ego=yield_to_ego,
    )
    libsumo.route.add("r_minor", ["v270_240_v130_240", "v130_240_v130_165"])
    length = libsumo.lane.getLength("v270_240_v130_240_1")
    libsumo.vehicle.add(
        "c_minor", "r_minor", typeID="car", departPos=str(length - 25.0), departSpeed="8"
    )
    slowest, entered_with_ego_at = math.inf, None
    for _ in range(300):
        _, _, _, _, info = env.step(pilot(env))
        assert info["collision"] is None
        road = libsumo.vehicle.getRoadID("c_minor")
        if road == "v270_240_v130_240":
            slowest = min(slowest, libsumo.vehicle.getSpeed("c_minor"))
        elif road.startswith(":v130_240") and entered_with_ego_at is None:
            entered_with_ego_at = libsumo.vehicle.getRoadID("ego")
    assert entered_with_ego_at is not None
    if yield_to_ego:
        assert slowest < 0.5  # it waited at the line
    assert entered_with_ego_at.startswith(":v130_240") != yield_to_ego


def test_a_walker_at_an_unsignalised_crossing_waits_for_the_ego(make_env):
    """A pedestrian heading over the crossing the ego is about to pass (the crossing gives
    way to vehicles) stands on the walking area until the ego has passed it."""
    env, inner, pilot, centre = _south_until(
        make_env, "t130_v130_240", lambda i, c: _ego_centre_distance(i, c) < 30.0
    )
    to = "v130_165_v130_240"
    stages = libsumo.simulation.findIntermodalRoute(
        "v130_240_v130_165", to, departPos=1.0, arrivalPos=libsumo.lane.getLength(to + "_0") - 3
    )
    libsumo.person.add("p_cross", "v130_240_v130_165", 1.0, typeID="pedestrian")
    for stage in stages:
        libsumo.person.appendStage("p_cross", stage)
    crossing = np.array(libsumo.lane.getShape(":v130_240_c2_0")).mean(axis=0)
    waited, ego_past_when_entered = False, None
    for _ in range(300):
        _, _, _, _, info = env.step(pilot(env))
        assert info["collision"] is None
        road = libsumo.person.getRoadID("p_cross")
        if road == ":v130_240_w0" and libsumo.person.getSpeed("p_cross") == 0.0:
            waited = True
        if road == ":v130_240_c2" and ego_past_when_entered is None:
            st = inner.ego.state
            ahead = (crossing - st.xy) @ np.array([math.cos(st.yaw), math.sin(st.yaw)])
            ego_past_when_entered = ahead < -0.5 * inner.cfg.ego.length_m - 2.0
    assert waited and ego_past_when_entered


@pytest.mark.parametrize("gap_m", [15.0, 20.0, 30.0])
def test_a_follower_never_rear_ends_an_ego_braking_hard(make_env, gap_m):
    """A car following at the ego's speed stops behind it when the ego brakes in full
    from about 30 km/h (SUMO inserts a car at that speed no closer than about 14 m)."""
    env, inner, pilot, _ = _south_until(
        make_env,
        "v130_240_v130_165",
        lambda i, c: i.ego.state.speed > 7.0 and libsumo.vehicle.getLanePosition("ego") > 35.0,
    )
    lane = libsumo.vehicle.getLaneID("ego")
    back = libsumo.vehicle.getLanePosition("ego") - inner.cfg.ego.length_m - gap_m
    libsumo.route.add("r_follow", ["v130_240_v130_165", "v130_165_v130_110"])
    speed = inner.ego.state.speed
    libsumo.vehicle.add(
        "c_follow",
        "r_follow",
        typeID="car",
        departLane=lane.rsplit("_", 1)[1],
        departPos=str(back),
        departSpeed=str(speed),
    )
    for _ in range(60):
        _, _, _, _, info = env.step(np.array([0.0, -1.0], np.float32))
        assert info["collision"] is None, info["collision"]
    assert inner.ego.state.speed == 0.0
    assert libsumo.vehicle.getLaneID("c_follow") == lane
    assert libsumo.vehicle.getSpeed("c_follow") < 0.1
    assert libsumo.vehicle.getLanePosition("c_follow") < libsumo.vehicle.getLanePosition("ego")


def test_the_kept_next_links_are_what_sumo_says(make_env):
    """The junction stage keeps each vehicle's next link per (vehicle, lane): over 600
    autopilot steps of town02 dense (routes extended by roaming, vehicles inserted and
    leaving), every kept link is still SUMO's first next link from that lane."""
    env = make_env(town="town02", density="dense", observations=("ego_state",))
    env.reset(seed=5)
    inner, policy = env.unwrapped, Autopilot()
    checked = 0
    for _ in range(600):
        env.step(policy(env))
        for (vid, lane), (via, priority) in inner.yielding._link_cache.items():
            if vid not in libsumo.vehicle.getIDList() or libsumo.vehicle.getLaneID(vid) != lane:
                continue
            links = libsumo.vehicle.getNextLinks(vid)
            assert links and (links[0][4], bool(links[0][1])) == (via, priority), vid
            checked += 1
    assert checked > 100
