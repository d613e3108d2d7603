"""The DriveVLM-RL reward on the real env with the ground-truth back end."""

from __future__ import annotations

import libsumo
import numpy as np
import pytest
from helpers import snapshot, standing_person, straight_start

from drivevlm_sumo.evaluation.runner import DriveJob, run_job
from drivevlm_sumo.rewards import make_reward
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


def _person_ahead(gap_m: float, ego_speed: float, seen: bool = True):
    """A recorded scene: the ego (4.6 m long) heading east at ``ego_speed`` m/s and a
    pedestrian standing in its lane ``gap_m`` beyond its front bumper, detected."""
    from drivevlm_sumo.config import EgoConfig
    from drivevlm_sumo.rewards.context import RewardContext, Scene
    from drivevlm_sumo.sim.ego import EgoState
    from drivevlm_sumo.sim.snapshot import PEDESTRIAN

    x = 2.3 + 0.15 + gap_m  # ego half length + pedestrian half length (0.3 m deep)
    rows = [(x, 0.0, 0.0, 0.0, 0.0, PEDESTRIAN)]
    snap = snapshot(rows, ["p0"], time_s=12.5)
    det = {
        "cls": "person",
        "bbox": (100, 60, 120, 160),
        "distance_m": x,
        "actor_id": "p0",
        "visible_fraction": 1.0,
    }
    info = {"lateral_deviation_m": 0.0, "heading_error_rad": 0.0, "collision": None}
    return RewardContext(
        1,
        0.1,
        info,
        (0.0, 0.0),
        (0.0, 0.0),
        ego_speed * 3.6,
        ego_speed * 3.6,
        0.0,
        Scene(
            snap,
            EgoState(0.0, 0.0, 0.0, ego_speed),
            EgoConfig().length_m,
            EgoConfig().width_m,
            detections=[det] if seen else [],
        ),
    )


@pytest.mark.parametrize(
    "gap, speed, risk",
    [
        (20.0, 0.0, 0.0),  # standing, far: no risk
        (8.0, 0.0, 0.2),  # proximity (10 - 8) / 10
        (5.0, 0.0, 0.5),
        (2.0, 0.0, 0.8),
        (12.0, 6.0, 1 / 3),  # ttc 2 s: urgency (3 - 2) / 3 beats proximity 0
        (6.0, 10.0, 0.8),  # ttc 0.6 s: (3 - 0.6) / 3
    ],
)
def test_the_dynamic_pathway_is_a_penalty_growing_with_the_described_risk(gap, speed, risk):
    reward = make_reward("drivevlm", {"semantics": {"detector": "oracle"}})
    _, terms = reward(_person_ahead(gap, speed))
    assert terms["gate"] == 1.0
    assert terms["goal_dyn"] == "A pedestrian is directly ahead on the road"
    # Eq. 6: 0.5 (S_HI - 0.45 r) - 0.5 S_HI = -0.225 r; 0 on a risk-free road
    assert terms["r_dynamic"] == pytest.approx(-0.5 * (S_HI - S_LO) * risk, abs=1e-12)
    # the static pathway sees the same actor on the BEV: 0.5 (S_HI - 0.45 r) - 0.5 (0.45 r)
    assert terms["r_static"] == pytest.approx(0.5 * S_HI - 0.45 * risk, abs=1e-12)
    r_comb = terms["r_static"] + terms["r_dynamic"]
    assert terms["r_norm"] == pytest.approx((min(max(r_comb, -0.1), 0.2) + 0.1) / 0.3)


def test_a_shut_gate_gives_zero_and_the_detector_misses_small_and_hidden_boxes():
    from drivevlm_sumo.rewards.semantics.groundtruth import detector_recall

    reward = make_reward("drivevlm", {"semantics": {"detector": "oracle"}})
    c = _person_ahead(5.0, 0.0, seen=False)
    _, terms = reward(c)
    assert terms["gate"] == 0.0 and terms["r_dynamic"] == 0.0
    assert detector_recall(18.0, 1.0) == pytest.approx(0.45)  # H50: half of R_MAX
    assert detector_recall(60.0, 1.0) == pytest.approx(0.9, abs=1e-4)
    assert detector_recall(6.0, 1.0) < 0.05
    assert detector_recall(60.0, 0.5) == pytest.approx(0.45, abs=1e-4)  # half occluded
    assert detector_recall(60.0, 0.2) == 0.0
    # the realistic detector's draws are reproducible: same scene, same gate
    real = make_reward("drivevlm")
    gates = {real(_person_ahead(5.0, 0.0))[1]["gate"] for _ in range(5)}
    assert len(gates) == 1


def test_a_context_without_a_scene_is_refused_by_name():
    from dataclasses import replace

    from drivevlm_sumo.rewards.semantics.groundtruth import GroundTruthSemantics

    ctx = replace(_person_ahead(5.0, 5.0), scene=None)
    with pytest.raises(ValueError, match="reads the scene, and the context has none"):
        GroundTruthSemantics().detect(ctx)
