"""The DriveVLM-RL reward on the real env with the ground-truth back end."""

from __future__ import annotations

import libsumo
import numpy as np
import pytest
from helpers import person_ahead, snapshot, standing_person, straight_start

from drivevlm_sumo.evaluation.runner import DriveJob, run_job
from drivevlm_sumo.rewards import make_reward
from drivevlm_sumo.rewards.semantics.groundtruth import S_HI, S_LO
from drivevlm_sumo.rewards.vocabulary import CLEAR_ROAD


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
    # the detector finds a pedestrian this size (about 20 px tall) on most frames, each
    # frame a draw of its own: the gate is open on those, shut (r_dynamic 0) on the others
    gated = [t for t in terms if t["gate"] == 1.0]
    assert len(gated) >= len(terms) // 2
    assert all(t["r_dynamic"] == 0.0 for t in terms if t["gate"] == 0.0)
    t = gated[-1]
    assert t["goal_dyn"] == "A pedestrian is directly ahead on the road"
    assert t["r_dynamic"] < 0 and t["r_static"] < 0.5 * S_HI
    assert terms[-1]["r_norm"] < terms[0]["r_norm"] <= 1.0  # the closer, the lower
    assert all(b["r_dynamic"] <= a["r_dynamic"] for a, b in zip(gated, gated[1:], strict=False))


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


@pytest.mark.parametrize(
    "gap, speed, static, dynamic",
    [
        (20.0, 0.0, 0.0, 0.0),  # standing, far: no risk
        (8.0, 0.0, 0.2, 0.2),  # proximity (10 - 8) / 10, now and at every time ahead
        (5.0, 0.0, 0.5, 0.5),
        (2.0, 0.0, 0.8, 0.8),
        # 12 m at 6 m/s: no static risk (the frame has no speed); the ego reaches the
        # pedestrian at t = 2 s: (10 - 0) / 10 weighted 1 - 0.5 x 2 / 3
        (12.0, 6.0, 0.0, 2 / 3),
        # 6 m at 10 m/s: static (10 - 6) / 10; contact at t = 0.75 s, weighted 0.875
        (6.0, 10.0, 0.4, 0.875),
    ],
)
def test_the_dynamic_pathway_is_a_penalty_growing_with_the_predicted_risk(
    gap, speed, static, dynamic
):
    """A pedestrian standing in the lane ahead of the ego (the dynamic risk,
    docs/rewards.md#the-dynamic-pathways-ground-truth): the static pathway reads where it
    is now, the dynamic one where the ego will be over the next 3 s."""
    reward = make_reward("drivevlm", {"semantics": {"detector": "oracle"}})
    _, terms = reward(person_ahead(gap, speed))
    assert terms["gate"] == 1.0
    assert terms["goal_dyn"] == (
        "A pedestrian is directly ahead on the road" if dynamic else CLEAR_ROAD
    )
    # Eq. 6: 0.5 (S_HI - 0.45 r) - 0.5 S_HI = -0.225 r; 0 on a risk-free road
    assert terms["r_dynamic"] == pytest.approx(-0.5 * (S_HI - S_LO) * dynamic, abs=1e-12)
    # Eq. 2 on the BEV: 0.5 (S_HI - 0.45 r) - 0.5 (0.45 r)
    assert terms["r_static"] == pytest.approx(0.5 * S_HI - 0.45 * static, abs=1e-12)
    r_comb = terms["r_static"] + terms["r_dynamic"]
    assert terms["r_norm"] == pytest.approx((min(max(r_comb, -0.1), 0.2) + 0.1) / 0.3)


@pytest.mark.parametrize(
    "gap, speed, risk",
    [
        (20.0, 0.0, 0.0),
        (8.0, 0.0, 0.2),
        (12.0, 6.0, 1 / 3),  # ttc 2 s: urgency (3 - 2) / 3 beats proximity 0
        (6.0, 10.0, 0.8),  # ttc 0.6 s: (3 - 0.6) / 3
    ],
)
def test_the_motion_risk_and_frame_describer_count_one_risk_twice(gap, speed, risk):
    """``static_risk: motion`` with ``dynamic_view: frame`` (runs trained before
    2026-12-22): the described actor's risk is the static pathway's, with its time to
    collision, so the dynamic pathway repeats the static one."""
    semantics = {"detector": "oracle", "static_risk": "motion", "dynamic_view": "frame"}
    reward = make_reward("drivevlm", {"semantics": semantics})
    _, terms = reward(person_ahead(gap, speed))
    assert terms["goal_dyn"] == "A pedestrian is directly ahead on the road"
    assert terms["r_dynamic"] == pytest.approx(-0.5 * (S_HI - S_LO) * risk, abs=1e-12)
    assert terms["r_static"] == pytest.approx(0.5 * S_HI - 0.45 * risk, abs=1e-12)


def test_a_shut_gate_gives_zero_and_the_detector_misses_small_and_hidden_boxes():
    from drivevlm_sumo.rewards.semantics.groundtruth import detector_recall

    reward = make_reward("drivevlm", {"semantics": {"detector": "oracle"}})
    c = person_ahead(5.0, 0.0, seen=False)
    _, terms = reward(c)
    assert terms["gate"] == 0.0 and terms["r_dynamic"] == 0.0
    assert detector_recall(18.0, 1.0) == pytest.approx(0.45)  # H50: half of R_MAX
    assert detector_recall(60.0, 1.0) == pytest.approx(0.9, abs=1e-4)
    assert detector_recall(6.0, 1.0) < 0.05
    assert detector_recall(60.0, 0.5) == pytest.approx(0.45, abs=1e-4)  # half occluded
    assert detector_recall(60.0, 0.2) == 0.0
    # the realistic detector's draws are reproducible: same scene, same gate
    real = make_reward("drivevlm")
    gates = {real(person_ahead(5.0, 0.0))[1]["gate"] for _ in range(5)}
    assert len(gates) == 1


def test_a_context_without_a_scene_is_refused_by_name():
    from dataclasses import replace

    from drivevlm_sumo.rewards.semantics.groundtruth import GroundTruthSemantics

    ctx = replace(person_ahead(5.0, 5.0), scene=None)
    with pytest.raises(ValueError, match="reads the scene, and the context has none"):
        GroundTruthSemantics().detect(ctx)


def _scene_with(rows, ego_speed: float, route_ahead):
    """A recorded scene: the ego at the origin heading east at ``ego_speed`` m/s, the
    actors ``rows`` of the snapshot, and the route ahead in the ego frame."""
    from drivevlm_sumo.config import EgoConfig
    from drivevlm_sumo.rewards.context import RewardContext, Scene
    from drivevlm_sumo.sim.ego import EgoState

    snap = snapshot(rows, [f"a{i}" for i in range(len(rows))], time_s=3.0)
    info = {"lateral_deviation_m": 0.0, "heading_error_rad": 0.0, "collision": None}
    scene = Scene(
        snap,
        EgoState(0.0, 0.0, 0.0, ego_speed),
        EgoConfig().length_m,
        EgoConfig().width_m,
        detections=[],
        route_ahead=route_ahead,
    )
    return RewardContext(1, 0.1, info, (0.0, 0.0), (0.0, 0.0), 0.0, 0.0, 0.0, scene)


def _right_turn(radius: float = 10.0) -> np.ndarray:
    """15 waypoints 2 m apart along a right turn of ``radius`` from the ego's centre."""
    phi = np.arange(1, 16) * 2.0 / radius
    return np.column_stack([radius * np.sin(phi), -radius + radius * np.cos(phi)])


def test_the_route_risk_sees_the_road_user_on_the_turn_the_heading_risk_misses():
    """A pedestrian standing on the ego's right turn, 45 degrees round a 10 m arc: 2.93 m
    right of the ego's axis, so outside the straight 2.5 m corridor (risk 0), but on the
    route. Along the route's chords it is 7.83 m ahead, the gap 7.83 - 2.3 - 0.15 = 5.38 m
    and the risk (10 - 5.38) / 10 = 0.46 (standing ego: no urgency)."""
    from drivevlm_sumo.rewards.semantics.groundtruth import GroundTruthSemantics
    from drivevlm_sumo.sim.snapshot import PEDESTRIAN

    phi = np.pi / 4
    person = (10 * np.sin(phi), -10 + 10 * np.cos(phi), 0.0, 0.0, 0.0, PEDESTRIAN)
    ctx = _scene_with([person], 0.0, _right_turn())
    assert GroundTruthSemantics(risk_path="heading").view_risk(ctx, "bev") == 0.0
    # arc length along the chords: 3 full chords of 2 m arcs, then part of the 4th
    chord = 2 * 10 * np.sin(0.1)
    arc_to_person = 10 * phi  # 7.854 m of arc: 3 chords and 0.927 of the 4th
    s = 3 * chord + (arc_to_person - 6.0) / 2.0 * chord
    gap = s - 2.3 - 0.15
    risk = GroundTruthSemantics(risk_path="route").view_risk(ctx, "bev")
    assert risk == pytest.approx((10 - gap) / 10, abs=0.01)
    assert 0.4 < risk < 0.5


def test_on_a_straight_route_the_route_risk_is_the_heading_risk():
    """Actors ahead, beside, closing in from the side and behind, the ego at 8 m/s: with
    the route straight along the heading both paths give every actor the same risk."""
    from drivevlm_sumo.rewards.semantics.groundtruth import GroundTruthSemantics
    from drivevlm_sumo.sim.snapshot import BICYCLE, PEDESTRIAN, VEHICLE

    rows = [
        (12.0, 0.5, 0.0, 0.0, 2.0, VEHICLE),  # ahead, slower: urgency
        (6.0, -2.0, 0.0, 0.0, 0.0, PEDESTRIAN),  # in the corridor, standing
        (9.0, 4.5, 0.0, -np.pi / 2, 1.5, PEDESTRIAN),  # 4.5 m left, walking towards it
        (9.0, -4.5, 0.0, -np.pi / 2, 1.5, BICYCLE),  # 4.5 m right, riding away
        (-8.0, 0.0, 0.0, 0.0, 9.0, VEHICLE),  # behind
    ]
    straight = np.column_stack([np.arange(1, 16) * 2.0, np.zeros(15)])
    ctx = _scene_with(rows, 8.0, straight)
    for static_risk in ("frame", "motion"):
        heading = GroundTruthSemantics(risk_path="heading", static_risk=static_risk)._risks(ctx)
        route = GroundTruthSemantics(risk_path="route", static_risk=static_risk)._risks(ctx)
        assert route == pytest.approx(heading, abs=1e-9)
    # the frame risk: the distance terms of the car ahead (gap 12 - 2.3 - 2.25 = 7.45 m)
    # and the standing pedestrian (6 - 2.3 - 0.15 = 3.55 m); the walker closing in from
    # the side is outside the corridor, so no risk without its velocity
    frame = GroundTruthSemantics(static_risk="frame")._risks(ctx)
    assert frame == pytest.approx([(10 - 7.45) / 10, (10 - 3.55) / 10, 0.0, 0.0, 0.0])
    assert heading[0] > 0 and heading[1] > 0 and heading[2] > 0
    assert heading[3] == 0.0 and heading[4] == 0.0


@pytest.mark.parametrize("risk_path", ["heading", "route"])
def test_the_closing_proximity_drops_the_distance_term_of_a_gap_that_does_not_close(risk_path):
    """A car standing ahead of the ego, its centre 9.55 m from the ego's (gap 9.55 - 2.3 -
    2.25 = 5.0 m): the distance term gives (10 - 5) / 10 = 0.5 whether or not
    the ego moves; with ``risk_proximity="closing"`` a standing ego gets 0 (the gap does
    not close), and one at 2 m/s gets max(0.5, (3 - 5 / 2) / 3) = 0.5 again."""
    from drivevlm_sumo.rewards.semantics.groundtruth import GroundTruthSemantics
    from drivevlm_sumo.sim.snapshot import VEHICLE

    car = [(9.55, 0.0, 0.0, 0.0, 0.0, VEHICLE)]
    straight = np.column_stack([np.arange(1, 16) * 2.0, np.zeros(15)])
    for speed, always, closing in ((0.0, 0.5, 0.0), (2.0, 0.5, 0.5)):
        ctx = _scene_with(car, speed, straight)
        kept = GroundTruthSemantics(risk_path=risk_path, static_risk="motion")._risks(ctx)
        dropped = GroundTruthSemantics(
            risk_path=risk_path, risk_proximity="closing", static_risk="motion"
        )._risks(ctx)
        assert kept == pytest.approx([always]) and dropped == pytest.approx([closing])
    # a car backing towards a standing ego closes the gap: its distance term counts
    ctx = _scene_with([(9.55, 0.0, 0.0, np.pi, 0.5, VEHICLE)], 0.0, straight)
    closing_car = GroundTruthSemantics(
        risk_path=risk_path, risk_proximity="closing", static_risk="motion"
    )
    assert closing_car._risks(ctx) == pytest.approx([0.5])


@pytest.mark.parametrize("risk_path", ["heading", "route"])
def test_the_footprint_corridor_leaves_room_to_pass_beside(risk_path):
    """A standing ego (1.9 m wide) and standing road users on a straight route. The fixed
    corridor (2.5 m either side) takes all but the last; the footprint one is half the
    ego's width + half the road user's + 0.5 m: 1.85 m for a motorcycle, 2.35 m for a
    car, 1.7 m for a pedestrian, and 6 m for anyone closing in from the side."""
    from drivevlm_sumo.rewards.semantics.groundtruth import GroundTruthSemantics
    from drivevlm_sumo.sim.snapshot import MOTORCYCLE, PEDESTRIAN, VEHICLE

    rows = [
        (5.0, 2.2, 0.0, np.pi, 0.0, MOTORCYCLE),  # an oncoming left-turner, 2.2 m left
        (5.0, 1.5, 0.0, np.pi, 0.0, MOTORCYCLE),  # 1.5 m left: in either corridor
        (9.55, -2.2, 0.0, 0.0, 0.0, VEHICLE),  # a car 2.2 m right
        (6.0, 1.8, 0.0, 0.0, 0.0, PEDESTRIAN),  # a pedestrian 1.8 m left, standing
        (6.0, -3.0, 0.0, np.pi / 2, 1.5, PEDESTRIAN),  # 3 m right, walking towards the path
        (6.0, 2.6, 0.0, 0.0, 0.0, PEDESTRIAN),  # 2.6 m left, standing: in neither
    ]
    straight = np.column_stack([np.arange(1, 16) * 2.0, np.zeros(15)])
    ctx = _scene_with(rows, 0.0, straight)
    # gaps: 5 - 2.3 - 1.1 = 1.6 m; 9.55 - 2.3 - 2.25 = 5.0 m; 6 - 2.3 - 0.15 = 3.55 m
    moto, car, walker = (10 - 1.6) / 10, (10 - 5.0) / 10, (10 - 3.55) / 10
    fixed = GroundTruthSemantics(risk_path=risk_path, static_risk="motion")._risks(ctx)
    assert fixed == pytest.approx([moto, moto, car, walker, walker, 0.0])
    footprint = GroundTruthSemantics(
        risk_path=risk_path, risk_corridor="footprint", static_risk="motion"
    )
    assert footprint._risks(ctx) == pytest.approx([0.0, moto, car, 0.0, walker, 0.0])
    # the frame risk has no "closing in from the side": the walker 3 m right is outside
    frame = GroundTruthSemantics(risk_path=risk_path, risk_corridor="footprint")
    assert frame._risks(ctx) == pytest.approx([0.0, moto, car, 0.0, 0.0, 0.0])


def test_the_risk_corridor_reaches_the_reward_and_a_bad_one_is_named():
    from drivevlm_sumo.errors import ConfigError

    reward = make_reward("drivevlm", {"semantics": {"risk_corridor": "footprint"}})
    assert reward.semantics.similarity_backend.footprint is True
    assert make_reward("drivevlm").semantics.similarity_backend.footprint is False
    with pytest.raises(ConfigError, match="risk_corridor.*'wide'.*fixed.*footprint"):
        make_reward("drivevlm", {"semantics": {"risk_corridor": "wide"}})


def test_an_unknown_risk_path_is_named():
    from drivevlm_sumo.errors import ConfigError

    with pytest.raises(ConfigError, match="risk_path.*'sideways'.*heading.*route"):
        make_reward("drivevlm", {"semantics": {"risk_path": "sideways"}})
    with pytest.raises(ConfigError, match="risk_proximity.*'never'.*always.*closing"):
        make_reward("drivevlm", {"semantics": {"risk_proximity": "never"}})


def test_the_live_env_hands_its_route_to_the_route_risk(make_env):
    """On the real env the scene carries the observation's waypoints, and a drive with the
    route risk gives rewards and terms like the heading risk's."""
    env = make_env(
        town="town02",
        density="regular",
        reward="drivevlm",
        reward_config={"semantics": {"risk_path": "route"}},
        route=1,
    )
    env.reset(seed=1)
    inner = env.unwrapped
    for _ in range(5):
        _, r, _, _, info = env.step(np.array([0.0, 0.5]))
    scene = inner.scene()
    assert scene.route_ahead is not None and scene.route_ahead.shape == (15, 2)
    assert np.array_equal(scene.route_ahead, inner.waypoints)
    assert 0.0 <= info["reward_terms"]["r_norm"] <= 1.0


def test_the_detectors_draws_for_one_actor_are_independent_over_time():
    """The recall model's draw for an actor at each 0.1 s step: over 200 motorcycles and
    twelve 5 s windows each, at recall 0.29 every window finds its actor (independent
    draws miss all 50 frames with probability 0.71^50, about 4e-8) and the windows' hit
    rates spread as a binomial's, sqrt(0.29 x 0.71 / 50) = 0.064."""
    from drivevlm_sumo.rewards.semantics.groundtruth import _uniform

    rates = []
    for i in range(200):
        draws = np.array([_uniform(0, f"m{i}", k * 0.1) for k in range(600)])
        rates += list((draws.reshape(12, 50) < 0.29).mean(axis=1))
    rates_arr = np.array(rates)
    assert rates_arr.min() > 0.0
    assert abs(rates_arr.mean() - 0.29) < 0.01
    assert rates_arr.std() < 0.08
