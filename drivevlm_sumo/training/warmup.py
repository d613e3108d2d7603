"""Who acts in SAC's warmup: SB3 takes uniform random actions for its first
``learning_starts`` steps; ``warmup_policy: autopilot`` lets the autopilot drive them
instead (policies.Autopilot through the env's ``autopilot_action``), so that the replay
buffer opens with lane keeping, turns and stops, rewarded by the run's own reward
(docs/training.md#autopilot-warmup). Gradient steps, the actor and its exploration are
SAC's as before. After the warmup the policy acts through the lean path
(``actor_process.act``: SB3's ``predict`` without its per-step checks, the same draws)."""

from __future__ import annotations

from typing import Any

import numpy as np
from stable_baselines3 import SAC

from drivevlm_sumo.training.actor_process import RemoteCollection, act
from drivevlm_sumo.training.config import WARMUP_POLICIES
from drivevlm_sumo.training.shared_encoder import SharedEncoderUpdates

__all__ = ["WARMUP_POLICIES", "GuidedWarmup", "WarmupSAC"]


class GuidedWarmup:
    """Mix-in for SAC: the warmup's actions from ``warmup_policy``, the policy's after it
    through the lean path."""

    warmup_policy = "random"
    num_timesteps: int
    env: Any
    policy: Any
    _last_obs: Any

    def _sample_action(self, learning_starts: int, action_noise=None, n_envs: int = 1):
        if self.num_timesteps < learning_starts:
            if self.warmup_policy == "autopilot":
                action = np.asarray(self.env.env_method("autopilot_action"), dtype=np.float32)
                return action, self.policy.scale_action(action)
        elif action_noise is None and self._last_obs is not None:
            # SB3's _sample_action with act() for predict(): Box actions, squashed by SAC
            scaled = self.policy.scale_action(act(self.policy, self._last_obs))
            return self.policy.unscale_action(scaled), scaled
        return super()._sample_action(learning_starts, action_noise, n_envs)  # type: ignore[misc]


class WarmupSAC(RemoteCollection, GuidedWarmup, SharedEncoderUpdates, SAC):
    """SB3's SAC with the warmup policy chosen (and the actor process's collection, the
    shared encoder's updates)."""
