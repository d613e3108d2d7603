"""Rewards by name: DriveVLM-RL, VLM-RL and the baselines of §4.3, as gymnasium wrappers.

gym.make("DriveVLMSumo-v0", reward="drivevlm", reward_config={...})
"""

from __future__ import annotations

from typing import Any

from drivevlm_sumo.errors import unknown_choice
from drivevlm_sumo.rewards.base import Reward, RewardConfig, reward_config
from drivevlm_sumo.rewards.baselines import BASELINES
from drivevlm_sumo.rewards.drivevlm import DriveVLMReward, VLMRLReward

REWARDS: dict[str, type[Reward]] = {
    "drivevlm": DriveVLMReward,
    "vlm_rl": VLMRLReward,
    **BASELINES,
}


def names() -> tuple[str, ...]:
    """Every reward name (``"none"``, the env's own zero reward, included)."""
    return ("none", *REWARDS)


def make_reward(name: str, config: dict[str, Any] | RewardConfig | None = None) -> Reward:
    if name not in REWARDS:
        raise unknown_choice("reward", name, names())
    return REWARDS[name](reward_config(config))


__all__ = ["REWARDS", "Reward", "RewardConfig", "make_reward", "names", "reward_config"]
