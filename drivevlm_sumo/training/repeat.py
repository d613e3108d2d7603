"""Action repeat: the agent decides every ``k`` env steps and each action is held for the
``k`` steps between (docs/training.md#action-repeat).

The env keeps its 0.1 s step, its rewards and its metrics: the wrapper's reward is the
sum of the ``k`` step rewards (in asynchronous mode the ``k`` captured steps travel
together as one ``RepeatedPending`` and the annotator sums them), and every step's info
travels in ``info["repeat_infos"]`` so that training metrics count env steps. A trained
policy is driven the same way at test time (``policies.TrainedPolicy`` decides on the
steps ``0, k, 2k, ...`` of an episode).
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

import gymnasium as gym

from drivevlm_sumo.rewards.base import Pending


@dataclass(frozen=True)
class RepeatedPending:
    """The captured steps of one held action, annotated step by step and summed."""

    steps: tuple[Pending, ...]


def pending_steps(pending: Pending | RepeatedPending) -> tuple[Pending, ...]:
    """The env steps behind one stored transition."""
    return pending.steps if isinstance(pending, RepeatedPending) else (pending,)


def check_action_repeat(k: Any) -> int:
    if not isinstance(k, int) or isinstance(k, bool) or k < 1:
        raise ValueError(f"action_repeat={k!r} must be an integer >= 1 (1: no repeat)")
    return k


class ActionRepeat(gym.Wrapper):
    """Holds each action for ``k`` env steps, or until the episode ends."""

    def __init__(self, env: gym.Env, k: int):
        super().__init__(env)
        self.k = check_action_repeat(k)

    def step(self, action):
        total = 0.0
        infos: list[dict[str, Any]] = []
        for _ in range(self.k):
            obs, reward, terminated, truncated, info = self.env.step(action)
            total += float(reward)  # NaN when deferred: the annotator sums the steps
            infos.append(info)
            if terminated or truncated:
                break
        info = dict(infos[-1])
        info["repeat_infos"] = infos
        if "reward_pending" in info:
            info["reward_pending"] = RepeatedPending(
                tuple(step.pop("reward_pending") for step in infos)
            )
        return obs, total, terminated, truncated, info
