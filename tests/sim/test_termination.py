"""Collisions and termination: the reasons in info, at the steps they should happen."""

from __future__ import annotations

import math

import libsumo
import numpy as np
import pytest
from helpers import standing_person, straight_start

from drivevlm_sumo.config import EgoConfig
from drivevlm_sumo.errors import ConfigError

CFG = EgoConfig()


def test_ego_driven_at_a_stopped_car_collides_at_the_expected_step_and_speed(make_env):
    env = make_env(town="town02", density="empty", route=straight_start())
    env.reset(seed=3)
    lane = libsumo.vehicle.getLaneID("ego")
    ego_front = libsumo.vehicle.getLanePosition("ego")
    libsumo.route.add("block", [libsumo.lane.getEdgeID(lane)])
    libsumo.vehicle.add(
        "c_block",
        "block",
        typeID="car",
        departLane=lane.rsplit("_", 1)[1],
        departPos=str(ego_front + 24.5),
        departSpeed="0",
    )
    libsumo.vehicle.setSpeed("c_block", 0.0)
    env.step(np.array([0.0, 0.0]))  # the car enters; the ego stays at rest
    # bumper-to-bumper gap in the plane (lane positions are scaled to the lane's length)
    car_rear = np.array(libsumo.vehicle.getPosition("c_block")) - 4.5 * np.array(
        [
            math.sin(math.radians(libsumo.vehicle.getAngle("c_block"))),
            math.cos(math.radians(libsumo.vehicle.getAngle("c_block"))),
        ]
    )
    gap = float(np.linalg.norm(car_rear - np.array(libsumo.vehicle.getPosition("ego"))))
    assert 19.0 < gap < 21.0
    # expected: the first step whose travelled distance closes the gap (model by hand)
    v = travelled = 0.0
    expected_step = None
    for n in range(1, 200):
        resist = CFG.rolling + CFG.drag * v * v if v > 0 else 0.0
        v_new = v + (CFG.max_accel - resist) * 0.1
        travelled += 0.5 * (v + v_new) * 0.1
        v = v_new
        if travelled > gap:
            expected_step, expected_kmh = n + 1, v * 3.6  # +1: the step that let the car in
            break
    for _ in range(200):
        _, _, terminated, truncated, info = env.step(np.array([0.0, 1.0]))
        if terminated or truncated:
            break
    assert info["termination_reason"] == "collision"
    assert info["collision"]["other_id"] == "c_block"
    assert info["collision"]["other_class"] == "vehicle"
    assert info["step"] == expected_step
    assert info["collision"]["ego_speed_kmh"] == pytest.approx(expected_kmh, abs=0.01)


def test_steering_off_the_road_ends_with_a_static_collision_or_off_lane(make_env):
    env = make_env(town="town02", density="empty", route=straight_start())
    env.reset(seed=0)
    for _ in range(300):
        _, _, terminated, truncated, info = env.step(np.array([0.6, 0.4]))
        if terminated or truncated:
            break
    assert terminated
    assert info["termination_reason"] in ("collision", "off_lane")
    if info["termination_reason"] == "collision":
        assert info["collision"]["other_class"] == "static"
        assert info["collision"]["other_id"] == "offroad"


def test_drifting_into_the_oncoming_lane_ends_off_lane_past_three_metres(make_env):
    env = make_env(town="town02", density="empty", route=straight_start())
    env.reset(seed=0)
    lateral = []
    for _ in range(300):
        _, _, terminated, truncated, info = env.step(np.array([-0.08, 0.3]))
        lateral.append(info["lateral_deviation_m"])
        if terminated or truncated:
            break
    assert info["termination_reason"] == "off_lane"
    assert lateral[-1] > 3.0 >= lateral[-2]  # to the left, just past the limit


def test_a_stopped_ego_is_stuck_terminated_after_90_simulated_seconds(make_env):
    env = make_env(town="town02", density="empty", route=0)
    env.reset(seed=0)
    for _ in range(1000):
        _, _, terminated, truncated, info = env.step(np.array([0.0, -1.0]))
        if terminated or truncated:
            break
    assert info["termination_reason"] == "stuck"
    assert info["step"] == 901  # stuck for more than 90 s = 900 steps of 0.1 s
    assert info["time_s"] == pytest.approx(90.1)


def test_the_standing_observation_is_the_stuck_clock_and_restarts_when_the_ego_moves(make_env):
    env = make_env(
        town="town02",
        density="empty",
        route=0,
        observations=("bev", "ego_state", "waypoints", "standing"),
        termination={"stuck_time_s": 30.0},
    )
    obs, _ = env.reset(seed=0)
    assert obs["standing"].tolist() == [0.0] and env.observation_space["standing"].high == 90.0
    seen = []
    for _ in range(301):
        obs, _, terminated, _, info = env.step(np.array([0.0, -1.0]))
        seen.append(float(obs["standing"][0]))
    # 0.1 s per step below 1 km/h: the clock that ends the episode after 30 s
    assert seen[:3] == pytest.approx([0.1, 0.2, 0.3])
    assert seen[299] == pytest.approx(30.0) and seen[300] == pytest.approx(30.1)
    assert terminated and info["termination_reason"] == "stuck"
    env.reset(seed=0)
    speeds = []
    for _ in range(40):  # full throttle: the clock runs until the ego passes 1 km/h
        obs, *_ = env.step(np.array([0.0, 1.0]))
        speeds.append((float(obs["ego_state"][2]), float(obs["standing"][0])))
    moving = [t for v, t in speeds if v >= 1.0]
    assert moving and all(t == 0.0 for t in moving)
    assert all(t > 0.0 for v, t in speeds if v < 1.0)
    # the default observation set does not carry it
    plain = make_env(town="town02", density="empty")
    assert "standing" not in plain.observation_space.spaces


def test_step_limit_and_distance_limit_truncate(make_env):
    env = make_env(town="town02", density="empty", max_steps=25)
    env.reset(seed=0)
    for _ in range(30):
        _, _, terminated, truncated, info = env.step(np.array([0.0, 0.0]))
        if terminated or truncated:
            break
    assert truncated and not terminated and info["termination_reason"] == "time_limit"
    assert info["step"] == 25

    env = make_env(town="town02", density="empty", termination={"max_distance_m": 15.0})
    env.reset(seed=0)
    from drivevlm_sumo.policies import Autopilot

    drive = Autopilot()
    for _ in range(500):
        _, _, terminated, truncated, info = env.step(drive(env))
        if terminated or truncated:
            break
    assert truncated and info["termination_reason"] == "route_distance"
    assert 15.0 <= info["distance_m"] < 15.0 + 1.0


def test_collision_info_is_none_on_a_clear_road(make_env):
    env = make_env(town="town02", density="empty")
    _, info = env.reset(seed=0)
    assert info["collision"] is None and info["termination_reason"] is None
    assert math.isfinite(info["lateral_deviation_m"])


def test_running_into_a_pedestrian_records_its_class_and_the_ego_speed(make_env):
    env = make_env(town="town02", density="empty", route=straight_start())
    env.reset(seed=3)
    target, _ = standing_person(env, "p_standing", 15.0)
    env.step(np.array([0.0, 0.0]))
    for _ in range(100):
        # hold the pedestrian still on the lane 15 m ahead of where the ego started
        libsumo.person.moveToXY("p_standing", "", *target, keepRoute=2)
        _, _, terminated, truncated, info = env.step(np.array([0.0, 0.6]))
        if terminated or truncated:
            break
    assert info["termination_reason"] == "collision"
    assert info["collision"]["other_class"] == "pedestrian"
    assert info["collision"]["other_id"] == "p_standing"
    assert info["collision"]["ego_speed_kmh"] == pytest.approx(info["speed_kmh"])
    # contact when the ego's front reaches the person: 15 m minus half the ego's length
    assert 15.0 - 2.3 - 0.5 < info["distance_m"] < 15.0 - 2.3 + 0.5


def test_random_routes_are_chained_on_arrival(make_env):
    from drivevlm_sumo.policies import Autopilot

    env = make_env(town="town02", density="empty", max_steps=6000)
    env.reset(seed=4)
    inner = env.unwrapped
    first = inner.tracker.route
    drive = Autopilot()
    for _ in range(6000):
        obs, _, terminated, truncated, info = env.step(drive(env))
        if info["routes_completed"] > 1.05 or terminated or truncated:
            break
    assert not terminated, info["termination_reason"]
    assert info["routes_completed"] > 1.05  # past the first destination, still driving
    assert inner.tracker.route is not first
    assert inner.tracker.route.start == first.end  # the new route starts where the old ended
    assert obs["waypoints"][0, 0] > 0  # waypoints lead on along the new route


def test_non_ending_collisions_are_counted_once_per_contact(make_env):
    env = make_env(
        town="town02",
        density="empty",
        route=straight_start(),
        termination={"collision_ends_episode": ("vehicle", "static")},
    )
    env.reset(seed=3)
    target, _ = standing_person(env, "p_standing", 12.0)
    env.step(np.array([0.0, 0.0]))
    events, contact_steps = [], 0
    for _ in range(80):
        libsumo.person.moveToXY("p_standing", "", *target, keepRoute=2)
        _, _, terminated, _, info = env.step(np.array([0.0, 0.4]))
        assert not terminated
        if info["collision"]:
            events.append(info["collision"]["other_class"])
        contact_steps += "p_standing" in env.unwrapped._touching
    assert events == ["pedestrian"]  # one contact, however many steps it lasts
    assert contact_steps > 3


def test_too_fast_ends_a_training_episode_at_the_first_step_above_the_limit(make_env):
    # the reference code's training-only "Too fast" (termination.too_fast_kmh), with Eq.
    # 11's penalty where every failed terminal step is penalised
    env = make_env(
        town="town02",
        density="empty",
        route=straight_start(),
        reward="drivevlm",
        reward_config={"penalty_on": "terminal"},
        termination={"too_fast_kmh": 20.0},
    )
    env.reset(seed=0)
    speeds = []
    for _ in range(300):
        _, r, terminated, truncated, info = env.step(np.array([0.0, 1.0]))
        speeds.append(info["speed_kmh"])
        if terminated or truncated:
            break
    assert terminated and info["termination_reason"] == "too_fast"
    assert speeds[-1] > 20.0 >= speeds[-2]  # the first step above 20 km/h, not later
    assert r == -10.0
    # without the setting the same drive goes on past 20 km/h
    env = make_env(town="town02", density="empty", route=straight_start())
    env.reset(seed=0)
    for _ in range(len(speeds)):
        _, _, terminated, truncated, info = env.step(np.array([0.0, 1.0]))
    assert not (terminated or truncated) and info["speed_kmh"] == pytest.approx(speeds[-1])
    with pytest.raises(ConfigError, match=r"too_fast_kmh=0 must be a positive speed"):
        make_env(town="town02", termination={"too_fast_kmh": 0})
