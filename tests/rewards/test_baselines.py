"""Baseline rewards against their formulas, computed by hand."""

from __future__ import annotations

import math

import numpy as np
import pytest

from drivevlm_sumo.rewards import make_reward
from drivevlm_sumo.rewards.context import RewardContext


def ctx(
    speed=20.0,
    lateral=0.0,
    heading=0.0,
    collision=None,
    action=(0.0, 0.0),
    prev_action=(0.0, 0.0),
    prev_speed=None,
    yaw_rate=0.0,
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
        prev_action=prev_action,
        speed_kmh=speed,
        prev_speed_kmh=speed if prev_speed is None else prev_speed,
        yaw_rate=yaw_rate,
        env=None,
    )


def test_tirl_is_minus_one_on_collision_only():
    r = make_reward("tirl")
    assert r(ctx())[0] == 0.0
    assert r(ctx(collision={"other_class": "static"}))[0] == -1.0


def test_chen_weighted_sum():
    r = make_reward("chen")
    # 36 km/h straight, in lane, steer 0.2, yaw rate 0.1 rad/s: a_lat = 10 * 0.1 = 1
    value, terms = r(ctx(speed=36.0, action=(0.2, 0.5), yaw_rate=0.1))
    assert value == pytest.approx(10.0 - 5 * 0.04 + 0.2 * -1.0 - 0.1 - 10.0)  # too fast
    assert terms["r_fast"] == -10.0
    value, _ = r(ctx(speed=18.0, lateral=2.0, collision={"other_class": "vehicle"}))
    assert value == pytest.approx(-200 + 5.0 - 1.0 - 0.1)


def test_chatscene_smoothness():
    r = make_reward("chatscene")
    # a_lon = (28.8 - 36) / 3.6 / 0.1 = -20 m/s^2; steer change 0.3
    value, _ = r(ctx(speed=28.8, prev_speed=36.0, action=(0.4, 0.0), prev_action=(0.1, 0.0)))
    assert value == pytest.approx(1 - 0.1 * 20 - 0.3)


def test_revolve_and_revolve_auto():
    value, _ = make_reward("revolve")(ctx(speed=25.0, lateral=0.0, heading=0.0))
    assert value == pytest.approx(0.4 + 0.3 + 0.2 + 0.1)
    value, _ = make_reward("revolve_auto")(ctx(speed=12.5, lateral=1.0, heading=math.pi / 3))
    assert value == pytest.approx(0.25 + 0.15 + 0.1)


class Sims:
    """A test fixture for the semantic back end: fixed similarities."""

    needs_images = False

    def __init__(self, s_pos, s_neg, gb=0.5):
        self.s, self.gb = [s_pos, s_neg], gb

    def similarity(self, view, ctx, texts):
        return self.s

    def text_similarity(self, a, b):
        return self.gb


def test_vlm_rm_expansion_matches_the_vector_formula():
    rng = np.random.default_rng(1)
    for _ in range(20):
        s, g, b = (v / np.linalg.norm(v) for v in rng.normal(size=(3, 8)))
        reward = make_reward("vlm_rm")
        reward.semantics = Sims(float(s @ g), float(s @ b), float(g @ b))
        d = g - b
        proj = np.outer(d, d) / (d @ d)
        m = 0.5 * proj + 0.5 * np.eye(8)
        expected = 1 - 0.5 * np.linalg.norm(m @ (s - g)) ** 2
        assert reward(ctx())[0] == pytest.approx(expected, abs=1e-9)


def test_lord_vlm_sr_and_roboclip():
    lord = make_reward("lord")
    lord.semantics = Sims(0.3, 0.2)
    assert lord(ctx())[0] == pytest.approx(-0.2)
    sr = make_reward("vlm_sr")
    sr.semantics = Sims(0.30, 0.20)
    assert sr(ctx())[0] == 1.0
    sr.semantics = Sims(0.20, 0.30)
    assert sr(ctx())[0] == 0.0
    clip = make_reward("roboclip")
    clip.reset()
    clip.semantics = Sims(0.2, 0.0)
    assert clip(ctx(termination_reason=None))[0] == 0.0
    clip.semantics = Sims(0.4, 0.0)
    assert clip(ctx(termination_reason="arrived"))[0] == pytest.approx(0.3)  # mean of frames


@pytest.mark.parametrize("name", ["tirl", "chen", "chatscene", "revolve", "revolve_auto"])
def test_no_reward_after_collision_drops_every_collision_penalty(name):
    hit = {"other_class": "pedestrian"}
    normal = make_reward(name)
    extreme = make_reward(name, {"no_reward_after_collision": True})
    assert normal(ctx(collision=hit))[0] < extreme(ctx(collision=hit))[0]
    assert extreme(ctx(collision=hit))[0] == pytest.approx(extreme(ctx())[0])
