"""The env-reward contract: every reward reads the same ``Scene`` live and detached, so it
gives the same numbers inline and annotated later from a pickled capture."""

from __future__ import annotations

import math
import pickle

import pytest

from drivevlm_sumo.env import DriveVLMSumoEnv, make_env
from drivevlm_sumo.errors import ConfigError
from drivevlm_sumo.policies import Autopilot
from drivevlm_sumo.rewards import make_reward, names

STEPS = 30


def _drive(name: str, deferred: bool) -> list:
    env = make_env(town="town02", density="regular", reward=name, deferred_reward=deferred)
    policy = Autopilot()
    env.reset(seed=5)
    out = []
    for _ in range(STEPS):
        _, reward, terminated, truncated, info = env.step(policy(env))
        out.append(info["reward_pending"] if deferred else (reward, info["reward_terms"]))
        if terminated or truncated:
            break
    env.close()
    return out


@pytest.mark.parametrize("name", [n for n in names() if n != "none"])
def test_every_reward_gives_the_same_numbers_inline_and_from_a_pickled_capture(name):
    inline = _drive(name, deferred=False)
    captured = _drive(name, deferred=True)
    assert len(captured) == len(inline) > 10
    annotator = make_reward(name, None)  # a worker's own copy of the reward
    for (reward, terms), pending in zip(inline, captured, strict=True):
        if pending.ctx is not None:
            assert pending.ctx.scene is not None
            pending = pickle.loads(pickle.dumps(pending))  # what crosses to the worker
        again, again_terms = annotator.annotate(pending)
        assert math.isfinite(again)
        assert again == pytest.approx(reward, abs=1e-9)
        for key, value in terms.items():
            if isinstance(value, float):
                assert again_terms[key] == pytest.approx(value, abs=1e-9), key


def test_a_live_scene_is_not_pickled_and_a_detached_one_keeps_what_was_asked():
    env = make_env(town="town02", density="regular")
    env.reset(seed=1)
    env.step([0.0, 0.5])
    scene = env.scene()
    with pytest.raises(TypeError, match="detached"):
        pickle.dumps(scene)
    kept = pickle.loads(pickle.dumps(scene.detached(detections=True, images=True)))
    assert kept.detect() == scene.detect() and kept.bev.shape == scene.bev.shape
    assert kept.snapshot.ids == scene.snapshot.ids and kept.ego == scene.ego
    bare = scene.detached(detections=False, images=False)
    assert bare.bev is None
    with pytest.raises(RuntimeError, match="without detections"):
        bare.detect()
    with pytest.raises(RuntimeError, match="camera frames captured"):
        bare.camera()
    env.close()


def test_the_bare_env_refuses_a_reward_it_would_not_compute():
    with pytest.raises(ConfigError, match=r"computes no reward itself.*gym.make"):
        DriveVLMSumoEnv(town="town02", reward="drivevlm")
