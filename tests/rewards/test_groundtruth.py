"""The DriveVLM-RL reward on the real env with the ground-truth back end."""

from __future__ import annotations

import libsumo
import numpy as np
import pytest
from helpers import standing_person, straight_start

from drivevlm_sumo.evaluation.runner import DriveJob, run_job
from drivevlm_sumo.rewards.semantics.groundtruth import S_HI, S_LO


def test_a_clear_road_gets_the_full_static_score_and_a_shut_gate(make_env):
    env = make_env(town="town02", density="empty", reward="drivevlm", route=0)
    env.reset(seed=0)
    _, r, _, _, info = env.step(np.array([0.0, 0.0]))
    t = info["reward_terms"]
    assert t["r_static"] == pytest.approx(0.5 * S_HI - 0.5 * S_LO)
    assert t["gate"] == 0.0 and t["r_dynamic"] == 0.0 and t["r_norm"] == 1.0
    # standing still where 25 km/h is wanted: f_speed = 1 - 25/25 = 0
    assert t["f_speed"] == 0.0 and r == 0.0


def test_a_pedestrian_ahead_opens_the_gate_and_lowers_the_reward(make_env):
    env = make_env(town="town02", density="empty", reward="drivevlm", route=straight_start())
    env.reset(seed=0)
    target, angle = standing_person(env, "p_ahead", 9.0)
    env.step(np.array([0.0, 0.0]))
    terms = []
    for _ in range(25):
        libsumo.person.moveToXY("p_ahead", "", *target, angle, keepRoute=2)
        _, _, terminated, _, info = env.step(np.array([0.0, 0.5]))
        terms.append(info["reward_terms"])
        assert not terminated
    t = terms[-1]
    assert t["gate"] == 1.0
    assert t["goal_dyn"] == "A pedestrian is directly ahead on the road"
    assert t["r_dynamic"] < 0 and t["r_static"] < 0.5 * S_HI
    assert t["r_norm"] < terms[0]["r_norm"] <= 1.0  # the closer, the lower
    assert all(b["r_dynamic"] <= a["r_dynamic"] for a, b in zip(terms, terms[1:], strict=False))


def test_a_collision_step_gets_the_penalty(make_env):
    env = make_env(town="town02", density="empty", reward="drivevlm", route=straight_start())
    env.reset(seed=3)
    lane = libsumo.vehicle.getLaneID("ego")
    libsumo.route.add("block", [libsumo.lane.getEdgeID(lane)])
    libsumo.vehicle.add(
        "c_block",
        "block",
        typeID="car",
        departLane=lane.rsplit("_", 1)[1],
        departPos=str(libsumo.vehicle.getLanePosition("ego") + 15),
        departSpeed="0",
    )
    libsumo.vehicle.setSpeed("c_block", 0.0)
    for _ in range(200):
        _, r, terminated, truncated, info = env.step(np.array([0.0, 1.0]))
        if terminated or truncated:
            break
    assert info["termination_reason"] == "collision"
    assert r == -10.0 and info["reward_terms"]["r_final"] == -10.0


def test_no_reward_after_collision_mode_drives_on_after_a_pedestrian(make_env):
    env = make_env(
        town="town02",
        density="empty",
        reward="drivevlm",
        route=straight_start(),
        reward_config={"no_reward_after_collision": True},
    )
    env.reset(seed=3)
    assert env.unwrapped.cfg.termination.collision_ends_episode == ("vehicle", "static")
    target, angle = standing_person(env, "p_ahead", 10.0)
    env.step(np.array([0.0, 0.0]))
    rewards_at_hit = []
    for _ in range(60):
        libsumo.person.moveToXY("p_ahead", "", *target, angle, keepRoute=2)
        _, r, terminated, _, info = env.step(np.array([0.0, 0.5]))
        assert not terminated
        if info["collision"]:
            rewards_at_hit.append(r)
    assert rewards_at_hit == [0.0]


def test_autopilot_earns_more_drivevlm_reward_than_stationary_and_random():
    means = {}
    for policy in ("autopilot", "stationary", "random"):
        steps, _ = run_job(
            DriveJob(
                policy=policy,
                town="town02",
                density="regular",
                episodes=3,
                routes="test",
                seed=10,
                max_steps=300,
                reward="drivevlm",
            ),
            progress=False,
        )
        means[policy] = steps["reward"].mean()
        assert {"r_static", "r_dynamic", "gate", "goal_dyn", "r_norm", "f_speed", "r_final"} <= set(
            steps.columns
        )
    assert means["autopilot"] > means["stationary"]
    assert means["autopilot"] > means["random"]
