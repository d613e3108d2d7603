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
    st = EgoState(0.0, 0.0, 0.0, 5.0, steer=steer)  # the wheels already turned
    yaw_rates = []
    for _ in range(50):
        nxt = bicycle_step(st, steer, 0.0, 0.01, EgoConfig(drag=0.0, rolling=1e-12))
        yaw_rates.append((nxt.yaw - st.yaw) / 0.01)
        st = nxt
    assert np.mean(yaw_rates) == pytest.approx(-5.0 / radius, rel=1e-3)  # right: clockwise


def test_the_wheels_turn_at_the_steering_rate_limit():
    # 45 deg/s of a 35-degree lock: 0.1286 of full lock per 0.1 s, full lock after 0.78 s
    st, applied = EgoState(0.0, 0.0, 0.0, 5.0), []
    for _ in range(10):
        st = bicycle_step(st, 1.0, 0.0, 0.1, CFG)
        applied.append(st.steer)
    rate = CFG.max_steer_rate_deg_s / CFG.max_steer_deg * 0.1
    np.testing.assert_allclose(applied[:7], rate * np.arange(1, 8), rtol=1e-9)
    assert applied[7:] == [1.0, 1.0, 1.0]
    st = bicycle_step(st, -1.0, 0.0, 0.1, CFG)  # and back the same way
    assert st.steer == pytest.approx(1.0 - rate)


@pytest.mark.parametrize("kmh", [20.0, 50.0])
def test_full_lock_corners_within_the_tyres_grip(kmh):
    """At 50 km/h full lock would be 50 m/s^2 of lateral acceleration; the car corners at
    mu g = 8.8 m/s^2 on a wider arc. At 20 km/h the geometric lock needs 8.0 m/s^2 and
    is driven as such."""
    cfg = EgoConfig(drag=0.0, rolling=1e-12)
    st = EgoState(0.0, 0.0, 0.0, kmh / 3.6, steer=1.0)
    lateral = []
    for _ in range(20):
        nxt = bicycle_step(st, 1.0, 0.0, 0.01, cfg)
        yaw_rate = (nxt.yaw - st.yaw + math.pi) % (2 * math.pi) - math.pi
        lateral.append(abs(0.5 * (st.speed + nxt.speed) * yaw_rate / 0.01))
        st = nxt
    delta = math.radians(cfg.max_steer_deg)
    geometric = (kmh / 3.6) ** 2 * math.sin(math.atan(0.5 * math.tan(delta))) / 1.35
    expected = min(geometric, cfg.friction_coefficient * 9.81)
    assert np.mean(lateral) == pytest.approx(expected, rel=1e-3)
    assert (kmh == 50.0) == (geometric > expected)


def test_hard_braking_leaves_little_grip_for_cornering():
    # 8 m/s^2 of braking leaves sqrt(8.83^2 - 8^2) = 3.7 m/s^2 to the side
    cfg = EgoConfig(drag=0.0, rolling=1e-12)
    st = EgoState(0.0, 0.0, 0.0, 15.0, steer=1.0)
    nxt = bicycle_step(st, 1.0, -1.0, 0.01, cfg)
    lateral = 0.5 * (st.speed + nxt.speed) * abs(nxt.yaw - st.yaw) / 0.01
    assert lateral == pytest.approx(math.sqrt((0.9 * 9.81) ** 2 - 8.0**2), rel=1e-3)


def test_full_throttle_falls_off_above_the_power_limit():
    cfg = EgoConfig(drag=0.0, rolling=1e-12)
    for v, expected in ((10.0, 3.0), (25.0, 60.0 / 25.0), (30.0, 2.0)):
        nxt = bicycle_step(EgoState(0.0, 0.0, 0.0, v), 0.0, 1.0, 0.01, cfg)
        assert (nxt.speed - v) / 0.01 == pytest.approx(expected, rel=1e-6)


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
