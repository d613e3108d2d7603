"""Who acts in SAC's warmup: SB3 takes uniform random actions for its first
``learning_starts`` steps; ``warmup_policy: autopilot`` lets the autopilot drive them
instead (policies.Autopilot through the env's ``autopilot_action``), so that the replay
buffer opens with lane keeping, turns and stops, rewarded by the run's own reward
(docs/training.md#autopilot-warmup). Gradient steps, the actor and its exploration are
SAC's as before."""

from __future__ import annotations

from typing import Any

import numpy as np
from stable_baselines3 import SAC

from drivevlm_sumo.training.shared_encoder import SharedEncoderUpdates

WARMUP_POLICIES = ("random", "autopilot")


class GuidedWarmup:
    """Mix-in for SAC: the warmup's actions from ``warmup_policy``."""

    warmup_policy = "random"
    num_timesteps: int
    env: Any
    policy: Any

    def _sample_action(self, learning_starts: int, action_noise=None, n_envs: int = 1):
        if self.warmup_policy == "autopilot" and self.num_timesteps < learning_starts:
            action = np.asarray(self.env.env_method("autopilot_action"), dtype=np.float32)
            return action, self.policy.scale_action(action)
        return super()._sample_action(learning_starts, action_noise, n_envs)  # type: ignore[misc]


class WarmupSAC(GuidedWarmup, SharedEncoderUpdates, SAC):
    """SB3's SAC with the warmup policy chosen (and the shared encoder's updates)."""
