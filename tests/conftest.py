"""Shared fixtures: every env a test makes is closed afterwards, and the one before it is
closed when it makes the next (libsumo: one open simulation per process)."""

from __future__ import annotations

import os
import sys
from pathlib import Path

import gymnasium as gym
import pytest

# The committed episodes that tests replay to the digit (the reference policy's) were
# recorded with oneDNN's AVX2 convolutions; on a CPU with AVX-512 oneDNN would pick other
# kernels, which round differently (930 steps instead of 931 on the reference's first test
# route). Capping oneDNN at AVX2 before the first convolution keeps those tests
# machine-independent on x86; docs/reliability.md#the-same-run-on-another-cpu.
os.environ.setdefault("ONEDNN_MAX_CPU_ISA", "AVX2")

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
