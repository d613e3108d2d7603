"""Ego dynamics, action validation, and traffic reacting to the ego."""

from __future__ import annotations

import math

import libsumo
import numpy as np
import pytest

from drivevlm_sumo.config import EgoConfig
from drivevlm_sumo.errors import ConfigError
from drivevlm_sumo.sim.ego import EgoState, bicycle_step, validate_action

CFG = EgoConfig()


def test_full_throttle_from_rest_follows_the_longitudinal_model():
    # v' = a_max - rolling - drag * v^2, integrated by hand with the same trapezoid rule
    st, v = EgoState(0.0, 0.0, 0.0, 0.0), 0.0
    for _ in range(10):
        st = bicycle_step(st, 0.0, 1.0, 0.1, CFG)
        resist = CFG.rolling + CFG.drag * v * v if v > 0 else 0.0
        v = v + (CFG.max_accel - resist) * 0.1
    assert st.speed == pytest.approx(v, rel=1e-9)
    assert st.speed == pytest.approx(3.0 - 0.05 * 0.9, abs=0.01)  # ~ 1 s at 3 m/s^2
    assert st.y == 0.0 and st.yaw == 0.0 and st.x > 0


def test_full_brake_stops_without_reversing():
    st = EgoState(0.0, 0.0, 0.0, 8.0)
    for _ in range(20):
        st = bicycle_step(st, 0.0, -1.0, 0.1, CFG)
    assert st.speed == 0.0
    assert st.x == pytest.approx(8.0**2 / (2 * 8.0), abs=0.15)  # v^2 / 2a at 8 m/s^2


def test_constant_steer_drives_a_circle_of_the_bicycle_radius():
    # steady state: R = lr / sin(beta), beta = atan(lr / L * tan(delta)), lr = L / 2
    steer = 0.5  # half right
    delta = -steer * math.radians(CFG.max_steer_deg)
    beta = math.atan(0.5 * math.tan(delta))
    radius = abs(0.5 * CFG.wheelbase_m / math.sin(beta))
    st = EgoState(0.0, 0.0, 0.0, 5.0)
    yaw_rates = []
    for _ in range(50):
        nxt = bicycle_step(st, steer, 0.0, 0.01, EgoConfig(drag=0.0, rolling=1e-12))
        yaw_rates.append((nxt.yaw - st.yaw) / 0.01)
        st = nxt
    assert np.mean(yaw_rates) == pytest.approx(-5.0 / radius, rel=1e-3)  # right: clockwise


@pytest.mark.parametrize(
    "bad, match",
    [
        ([float("nan"), 0.0], "NaN"),
        ([0.0, float("inf")], "NaN or inf"),
        ([1.5, 0.0], "out of range.*\\[-1, 1\\]"),
        ([0.0, -1.01], "out of range"),
        ([0.0], "2 numbers"),
        ("go", "2 numbers"),
    ],
)
def test_bad_actions_are_named(bad, match):
    with pytest.raises(ConfigError, match=match):
        validate_action(bad)


def test_actions_on_the_boundary_are_accepted():
    assert validate_action(np.array([-1.0, 1.0], np.float32)) == (-1.0, 1.0)


def roomy_start(make_env):
    """An empty town02 on a test route whose start leaves over 60 m of lane behind the ego."""
    from drivevlm_sumo.nets.registry import town_files

    files = town_files("town02")
    points = files.load_points()
    route = next(i for i, r in enumerate(files.load_routes()) if points[r.start].pos > 60)
    env = make_env(town="town02", density="empty", route=route)
    env.reset(seed=0)
    return env


def test_a_follower_stops_behind_a_stopped_ego_without_colliding(make_env):
    env = roomy_start(make_env)
    inner = env.unwrapped
    ego_lane = libsumo.vehicle.getLaneID("ego")
    ego_pos = libsumo.vehicle.getLanePosition("ego")
    assert ego_pos > 40, "the route's start leaves room behind the ego"
    libsumo.route.add("follow", [libsumo.lane.getEdgeID(ego_lane)])
    libsumo.vehicle.add(
        "c_follower",
        "follow",
        typeID="car",
        departLane=ego_lane[-1],
        departPos=str(ego_pos - 40),
        departSpeed="8",
    )
    gaps = []
    for _ in range(300):
        _, _, terminated, _, info = env.step(np.array([0.0, -1.0]))
        assert info["collision"] is None
        assert not terminated
        if "c_follower" in libsumo.vehicle.getIDList():
            gaps.append(
                libsumo.vehicle.getLanePosition("ego")
                - libsumo.vehicle.getLanePosition("c_follower")
            )
    assert libsumo.vehicle.getSpeed("c_follower") < 0.1  # it stopped ...
    assert min(gaps) > inner.cfg.ego.length_m  # ... behind the ego, bumpers apart


def test_two_wheelers_do_not_ride_into_an_ego_stopped_at_an_angle(make_env):
    """SUMO places other vehicles by lane and lateral offset only: the ego's extent across
    its lane, turned 15 degrees, is what SUMO must keep clear."""
    from drivevlm_sumo.sim.ego import EgoState

    env = roomy_start(make_env)
    inner = env.unwrapped
    st = inner.ego.state
    inner.ego.state = EgoState(st.x, st.y, st.yaw + math.radians(15), 0.0)
    env.step(np.array([0.0, -1.0]))
    ego_lane = libsumo.vehicle.getLaneID("ego")
    ego_pos = libsumo.vehicle.getLanePosition("ego")
    libsumo.route.add("behind", [libsumo.lane.getEdgeID(ego_lane)])
    for k, (vtype, back) in enumerate((("bicycle", 30), ("motorcycle", 45), ("bicycle", 60))):
        libsumo.vehicle.add(
            f"{vtype[0]}_behind{k}",
            "behind",
            typeID=vtype,
            departLane=ego_lane[-1],
            departPos=str(ego_pos - back),
            departSpeed="4",
        )
    for _ in range(300):
        _, _, terminated, _, info = env.step(np.array([0.0, -1.0]))
        assert info["collision"] is None, info["collision"]
        assert not terminated
