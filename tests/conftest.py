"""Shared fixtures: every env a test makes is closed afterwards, and the one before it is
closed when it makes the next (libsumo: one open simulation per process)."""

from __future__ import annotations

import sys
from pathlib import Path

import gymnasium as gym
import pytest

sys.path.insert(0, str(Path(__file__).parent))  # tests/helpers.py for every test folder

import drivevlm_sumo  # noqa: F401  (registers DriveVLMSumo-v0)


@pytest.fixture
def make_env():
    made = []

    def _make(**kwargs):
        for earlier in made:
            earlier.close()
        env = gym.make("DriveVLMSumo-v0", **kwargs)
        made.append(env)
        return env

    yield _make
    for env in made:
        env.close()
