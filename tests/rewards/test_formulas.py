"""DriveVLM-RL's equations against values worked out by hand."""

from __future__ import annotations

import math
from collections import deque

import numpy as np
import pytest

from drivevlm_sumo.errors import ConfigError
from drivevlm_sumo.rewards import make_reward, names
from drivevlm_sumo.rewards.base import RewardConfig
from drivevlm_sumo.rewards.context import RewardContext
from drivevlm_sumo.rewards.drivevlm import (
    attentional_gate,
    contrasting_goals,
    final_reward,
    reward_synthesis,
)
from drivevlm_sumo.rewards.shaping import f_angle, f_center, f_speed, f_stability, normalise
from drivevlm_sumo.rewards.vocabulary import CRITICAL_CLASSES

CFG = RewardConfig()


class FixedSemantics:
    """A test fixture standing in for a back end: fixed similarities and detections."""

    needs_images = False

    def __init__(self, bev, cam, detections, description="A pedestrian is crossing the road ahead"):
        self.bev, self.cam, self.dets, self.text = bev, cam, detections, description

    def similarity(self, view, ctx, texts):
        return self.bev if view == "bev" else self.cam

    def text_similarity(self, a, b):
        return 0.5

    def detect(self, ctx):
        return self.dets

    def describe(self, ctx, detections):
        return self.text


def ctx(speed=15.0, lateral=0.0, heading=0.0, collision=None, **info):
    return RewardContext(
        step=1,
        dt=0.1,
        info={
            "lateral_deviation_m": lateral,
            "heading_error_rad": heading,
            "collision": collision,
            **info,
        },
        action=(0.0, 0.0),
        prev_action=(0.0, 0.0),
        speed_kmh=speed,
        prev_speed_kmh=speed,
        yaw_rate=0.0,
        scene=None,
    )


def test_eq2_contrasting_goals():
    assert contrasting_goals(0.3, 0.1, 0.5, 0.5) == pytest.approx(0.1)
    assert contrasting_goals(1.0, -1.0, 0.5, 0.5) == 1.0
    assert contrasting_goals(-1.0, 1.0, 0.5, 0.5) == -1.0


def test_eq4_gate_opens_exactly_for_critical_classes():
    assert len(CRITICAL_CLASSES) == 11
    assert attentional_gate([], CRITICAL_CLASSES) == 0
    assert attentional_gate([{"cls": "car"}, {"cls": "traffic light"}], CRITICAL_CLASSES) == 0
    for cls in CRITICAL_CLASSES:
        assert attentional_gate([{"cls": "car"}, {"cls": cls}], CRITICAL_CLASSES) == 1


def test_eq8_eq9_fusion_and_normalisation():
    assert normalise(0.05, -0.1, 0.2) == pytest.approx(0.5)
    assert normalise(-0.5, -0.1, 0.2) == 0.0 and normalise(0.9, -0.1, 0.2) == 1.0
    assert reward_synthesis(0.1, -0.05, CFG) == pytest.approx((0.05, 0.5))


def test_eq10_shaping_factors():
    assert f_speed(15.0, 0.5, 25.0) == pytest.approx(1 - 2.5 / 25)  # v_desired = 12.5
    assert f_speed(40.0, 0.0, 25.0) == 0.0
    assert f_center(1.5, 3.0) == 0.5 and f_center(-4.0, 3.0) == 0.0
    assert f_angle(math.radians(45), 90.0) == pytest.approx(0.5)
    assert f_stability(deque([0.0, 0.4]), 0.4) == pytest.approx(0.5)  # std 0.2
    assert f_stability(deque([1.0] * 30), 0.4) == 1.0


def test_eq11_penalty_on_collision_and_zero_without_reward_after_collision():
    hit = ctx(collision={"other_class": "vehicle"})
    assert final_reward(0.7, hit, CFG) == -10.0
    assert final_reward(0.7, ctx(), CFG) == 0.7
    assert final_reward(0.7, hit, RewardConfig(no_reward_after_collision=True)) == 0.0


def test_the_whole_drivevlm_reward_by_hand():
    reward = make_reward("drivevlm")
    # static: 0.5*0.30 - 0.5*0.10 = 0.10; dynamic: 1 * (0.5*0.20 - 0.5*0.36) = -0.08
    reward.semantics = FixedSemantics([0.30, 0.10], [0.20, 0.36], [{"cls": "person"}])
    r, terms = reward(ctx(speed=10.0, lateral=0.6, heading=math.radians(9)))
    assert terms["r_static"] == pytest.approx(0.10)
    assert terms["r_dynamic"] == pytest.approx(-0.08)
    assert terms["gate"] == 1.0
    assert terms["goal_dyn"] == "A pedestrian is crossing the road ahead"
    assert terms["r_combined"] == pytest.approx(0.02)
    assert terms["r_norm"] == pytest.approx(0.12 / 0.3)  # (0.02 + 0.1) / 0.3 = 0.4
    assert terms["f_speed"] == pytest.approx(1.0)  # v_desired = 0.4 * 25 = 10 km/h
    assert terms["f_center"] == pytest.approx(0.8)
    assert terms["f_angle"] == pytest.approx(0.9)
    assert terms["f_stability"] == 1.0
    assert r == terms["r_final"] == pytest.approx(0.72)
    # no critical object: the gate stays shut and the dynamic pathway is 0
    reward.semantics = FixedSemantics([0.30, 0.10], [0.20, 0.36], [{"cls": "car"}])
    _, terms = reward(ctx(speed=10.0))
    assert terms["gate"] == 0.0 and terms["r_dynamic"] == 0.0 and terms["goal_dyn"] == ""


def test_bounds_on_random_inputs():
    rng = np.random.default_rng(0)
    for no_reward in (False, True):
        reward = make_reward("drivevlm", {"no_reward_after_collision": no_reward})
        for _ in range(300):
            sims = rng.uniform(-1, 1, size=4)
            dets = [{"cls": "person"}] if rng.random() < 0.5 else []
            reward.semantics = FixedSemantics(sims[:2], sims[2:], dets)
            c = ctx(
                speed=rng.uniform(0, 60),
                lateral=rng.uniform(-4, 4),
                heading=rng.uniform(-3, 3),
                collision={"other_class": "vehicle"} if rng.random() < 0.1 else None,
            )
            r, t = reward(c)
            assert -1 <= t["r_static"] <= 1
            assert 0 <= t["r_norm"] <= 1
            for k in ("f_speed", "f_center", "f_angle", "f_stability"):
                assert 0 <= t[k] <= 1
            assert reward.cfg.collision_penalty <= r <= 1


def test_every_name_is_registered_and_bad_names_are_refused():
    expected = {
        "none",
        "drivevlm",
        "vlm_rl",
        "tirl",
        "chen",
        "asap",
        "chatscene",
        "revolve",
        "revolve_auto",
        "vlm_sr",
        "roboclip",
        "vlm_rm",
        "lord",
    }
    assert set(names()) == expected
    with pytest.raises(ConfigError, match="unknown reward 'clip'.*drivevlm"):
        make_reward("clip")
    with pytest.raises(ConfigError, match="unknown reward option.*'alpa'"):
        make_reward("drivevlm", {"alpa": 0.5})
    with pytest.raises(ConfigError, match="alpha=0.7, beta=0.5"):
        make_reward("drivevlm", {"alpha": 0.7})
    with pytest.raises(ConfigError, match="unknown similarity back end 'dino'"):
        make_reward("drivevlm", {"semantics": {"similarity": "dino"}})
