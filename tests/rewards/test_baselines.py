"""Baseline rewards against their published formulas, computed by hand (each also on the
collision step)."""

from __future__ import annotations

import math

import numpy as np
import pytest
from helpers import snapshot

from drivevlm_sumo.config import EgoConfig
from drivevlm_sumo.rewards import make_reward
from drivevlm_sumo.rewards.baselines import RunningStd
from drivevlm_sumo.rewards.context import RewardContext, Scene
from drivevlm_sumo.rewards.semantics.groundtruth import S_HI, S_LO, S_MID
from drivevlm_sumo.sim.ego import EgoState

HIT = {"other_class": "vehicle", "other_id": "c1", "ego_speed_kmh": 20.0}


def scene(cars: list[tuple[float, float, float]]) -> Scene:
    """A recorded scene: the ego at the origin heading east, cars at (x, y, speed m/s)."""
    rows = [(x, y, 0.0, 0.0, v, 0) for x, y, v in cars]
    snap = snapshot(rows, [f"c{i}" for i in range(len(rows))])
    ego = EgoConfig()
    return Scene(snap, EgoState(0.0, 0.0, 0.0, 8.0), ego.length_m, ego.width_m)


def ctx(
    speed=20.0,
    lateral=0.0,
    heading=0.0,
    collision=None,
    action=(0.0, 0.0),
    scene=None,
    **info,
):
    return RewardContext(
        step=1,
        dt=0.1,
        info={
            "lateral_deviation_m": lateral,
            "heading_error_rad": heading,
            "collision": collision,
            **info,
        },
        action=action,
        prev_action=(0.0, 0.0),
        speed_kmh=speed,
        prev_speed_kmh=speed,
        yaw_rate=0.0,
        scene=scene,
    )


def test_tirl_is_minus_one_on_collision_only():
    r = make_reward("tirl")
    assert r(ctx())[0] == 0.0
    assert r(ctx(collision={"other_class": "static"}))[0] == -1.0


def test_chen_as_the_reference_code():
    r = make_reward("chen")
    # 10 m/s (> 8: too fast), steer 0.2: 10 - 10 - 5*0.04 - 0.2*0.2*100 - 0.1
    value, terms = r(ctx(speed=36.0, action=(0.2, 0.5)))
    assert value == pytest.approx(10.0 - 10.0 - 0.2 - 4.0 - 0.1)
    assert terms["r_fast"] == -10.0 and terms["r_lat"] == pytest.approx(-4.0)
    # in lane at 2 m (out only beyond 4 m), 5 m/s
    assert r(ctx(speed=18.0, lateral=2.0))[0] == pytest.approx(5.0 - 0.1)
    # collision step, 4.5 m off the centre: -200 + 5 - 1 - 0.1
    assert r(ctx(speed=18.0, lateral=4.5, collision=HIT))[0] == pytest.approx(-196.1)


def test_chatscene_as_the_reference_code():
    r = make_reward("chatscene")
    # 5 m/s along the lane, steer 0.3: 5 - 5*0.09 - 0.2*0.3*25
    assert r(ctx(speed=18.0, action=(0.3, 0.0)))[0] == pytest.approx(5.0 - 0.45 - 1.5)
    # 7.5 m/s along the lane is too fast; at 60 degrees off the lane only 3.75 m/s count
    assert r(ctx(speed=27.0))[0] == pytest.approx(7.5 - 10.0)
    assert r(ctx(speed=27.0, heading=math.pi / 3))[0] == pytest.approx(3.75)
    # standing still earns nothing (the old reconstruction paid +1 per step)
    assert r(ctx(speed=0.0))[0] == 0.0
    assert r(ctx(speed=18.0, collision=HIT))[0] == pytest.approx(-1.0 + 5.0)


def test_asap_progress_arrival_overtake_and_crash():
    r = make_reward("asap")
    r.reset()
    assert r(ctx(distance_m=5.0, routes_completed=0.2))[0] == pytest.approx(0.5)
    assert r(ctx(distance_m=12.0, routes_completed=0.9))[0] == pytest.approx(0.7)
    # reaching the destination: +1 on top of 3 m of progress
    assert r(ctx(distance_m=15.0, routes_completed=1.0))[0] == pytest.approx(0.3 + 1.0)
    assert r(ctx(distance_m=15.0, routes_completed=1.0, collision=HIT))[0] == -5.0
    # a slower car 5 m ahead in the lane, then 5 m behind: one overtake, +0.1
    r.reset()
    r(ctx(distance_m=0.0, routes_completed=0.0, scene=scene([(5.0, 0.5, 4.0)])))
    value, terms = r(ctx(distance_m=0.0, routes_completed=0.0, scene=scene([(-5.0, 0.5, 4.0)])))
    assert terms["r_overtake"] == pytest.approx(0.1) and value == pytest.approx(0.1)


def test_revolve_as_the_reference_code():
    r = make_reward("revolve")
    r.reset()
    r(ctx(speed=10.8, action=(0.0, 0.0)))
    # 3 m/s is outside the 4-6 m/s window: 2 sigmoid(-1 / 0.5); centring exp(-0.3 / 0.1);
    # steering std over the episode (0, 0.2) = 0.1: 0.5 exp(-0.1 / 0.1)
    value, _ = r(ctx(speed=10.8, lateral=0.3, action=(0.2, 0.0)))
    expected = 2 / (1 + math.exp(2.0)) + math.exp(-3.0) + 0.5 * math.exp(-1.0)
    assert value == pytest.approx(expected)
    assert r(ctx(speed=18.0))[0] == 1.0  # inside the window the sum is clipped to 1
    assert r(ctx(speed=3.6))[0] == -1.0  # inactive below 1.5 m/s: -10, clipped
    assert r(ctx(speed=18.0, collision=HIT))[0] == -1.0  # -100, clipped


def test_revolve_auto_as_the_reference_code():
    r = make_reward("revolve_auto")
    r.reset()
    r(ctx(speed=36.0, action=(0.0, 0.0), scene=scene([])))
    # 2 m off, 10 m/s, steering std 0.2, a car 10 m ahead (its rear 7.75 m away)
    car_ahead = scene([(10.0, 0.0, 3.0)])
    value, terms = r(ctx(speed=36.0, lateral=2.0, action=(0.4, 0.0), scene=car_ahead))
    assert terms["r_front"] == pytest.approx(7.75 / 20)
    expected = math.exp(-4.0) + math.exp(-5.0) + math.exp(-2.0) + 7.75 / 20
    assert value == pytest.approx(expected)
    assert r(ctx(speed=3.6, scene=scene([])))[0] == -1.0  # inactivity
    assert r(ctx(speed=36.0, collision=HIT, scene=scene([])))[0] == -1.0


def test_running_std_is_numpys():
    xs = np.random.default_rng(0).uniform(-1, 1, 50)
    s = RunningStd()
    for i, x in enumerate(xs):
        assert s.add(float(x)) == pytest.approx(float(np.std(xs[: i + 1])), abs=1e-12)


class Sims:
    """A test fixture for the semantic back end: fixed similarities."""

    needs_images = False

    def __init__(self, *values, gb=0.5):
        self.values, self.gb = list(values), gb

    def similarity(self, view, ctx, texts):
        return self.values[: len(texts)]

    def text_similarity(self, a, b):
        return self.gb


def test_vlm_rm_expansion_matches_the_vector_formula():
    rng = np.random.default_rng(1)
    for _ in range(20):
        s, g, b = (v / np.linalg.norm(v) for v in rng.normal(size=(3, 8)))
        reward = make_reward("vlm_rm")
        reward.semantics = Sims(float(s @ g), float(s @ b), gb=float(g @ b))
        d = g - b
        proj = np.outer(d, d) / (d @ d)
        m = 0.5 * proj + 0.5 * np.eye(8)
        expected = 1 - 0.5 * np.linalg.norm(m @ (s - g)) ** 2
        assert reward(ctx())[0] == pytest.approx(expected, abs=1e-9)


def test_lord_vlm_sr_and_roboclip():
    lord = make_reward("lord")
    lord.semantics = Sims(0.2)
    assert lord(ctx())[0] == pytest.approx(0.8)  # 1 - sim(neg)
    sr = make_reward("vlm_sr")
    sr.semantics = Sims(0.35)
    assert sr(ctx())[0] == 1.0
    sr.semantics = Sims(0.30)
    assert sr(ctx())[0] == -1.0  # below the 0.32 threshold
    clip = make_reward("roboclip")
    clip.reset()
    clip.semantics = Sims(0.2)
    assert clip(ctx(termination_reason=None))[0] == 0.0
    clip.semantics = Sims(0.4)
    assert clip(ctx(termination_reason="arrived"))[0] == pytest.approx(0.3)  # mean of frames
    per_step = make_reward("roboclip", {"roboclip": {"episodic": False}})
    per_step.semantics = Sims(0.4)
    assert per_step(ctx())[0] == pytest.approx(0.4)


def test_semantic_baselines_on_a_collision_step_with_the_ground_truth_back_end():
    # contact: risk 1, so sim(task) = S_LO, sim(neg) = S_HI; no penalty term (as published)
    hit = ctx(collision=HIT)
    assert make_reward("lord")(hit)[0] == pytest.approx(1.0 - S_HI)
    assert make_reward("vlm_sr")(hit)[0] == -1.0
    g, b, gb = S_LO, S_MID, 0.5
    xd, d2, x2 = g - b - 1 + gb, 2 - 2 * gb, 2 - 2 * g
    expected = 1 - 0.5 * (0.75 * xd * xd / d2 + 0.25 * x2)
    assert make_reward("vlm_rm")(hit)[0] == pytest.approx(expected)


@pytest.mark.parametrize("name", ["tirl", "chen", "asap", "chatscene", "revolve"])
def test_no_reward_after_collision_drops_every_collision_penalty(name):
    normal = make_reward(name)
    extreme = make_reward(name, {"no_reward_after_collision": True})
    for r in (normal, extreme):
        r.reset()
    assert normal(ctx(collision=HIT))[0] < extreme(ctx(collision=HIT))[0]
    extreme.reset()
    assert extreme(ctx(collision=HIT))[0] == pytest.approx(extreme(ctx())[0])


def test_baseline_constants_are_typed_config():
    r = make_reward("chen", {"chen": {"fast_mps": 12.0}})
    assert r(ctx(speed=36.0))[0] == pytest.approx(10.0 - 0.1)  # 10 m/s no longer too fast
    with pytest.raises(Exception, match="unknown chen option.*'fast'"):
        make_reward("chen", {"chen": {"fast": 12.0}})
