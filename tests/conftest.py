"""Shared fixtures: every env a test makes is closed afterwards (one SUMO per process)."""

from __future__ import annotations

import gymnasium as gym
import pytest

import drivevlm_sumo  # noqa: F401  (registers DriveVLMSumo-v0)


@pytest.fixture
def make_env():
    made = []

    def _make(**kwargs):
        env = gym.make("DriveVLMSumo-v0", **kwargs)
        made.append(env)
        return env

    yield _make
    for env in made:
        env.close()
