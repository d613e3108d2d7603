"""What a training run builds before its algorithm: the env of one rank and the policy's
class and keyword arguments (shared by the learner and the actor process,
training/actor_process.py)."""

from __future__ import annotations

from typing import Any

import gymnasium as gym
from stable_baselines3.common.monitor import Monitor

from drivevlm_sumo.networks import DriveFeatures, DriveSACPolicy
from drivevlm_sumo.training.config import POLICY_KEYS, TrainConfig
from drivevlm_sumo.training.repeat import ActionRepeat
from drivevlm_sumo.training.shared_encoder import SharedEncoderPolicy


def make_env(cfg: TrainConfig, rank: int) -> gym.Env:
    """The training env of ``rank``, reset once with seed ``seed * 1000 + rank``."""
    import drivevlm_sumo  # noqa: F401  (registers the id inside a subprocess)

    kwargs = cfg.env_kwargs.kwargs()  # the env's config sections, as dataclasses
    if cfg.max_episode_steps:
        kwargs["max_steps"] = cfg.max_episode_steps
    if cfg.asynchronous:
        kwargs["deferred_reward"] = True
        kwargs["disable_env_checker"] = True  # it warns on the NaN rewards
    env = gym.make(
        "DriveVLMSumo-v0",
        town=cfg.town,
        density=cfg.density,
        reward=cfg.reward,
        reward_config=cfg.reward_config if cfg.reward != "none" else None,
        **kwargs,
    )
    if cfg.action_repeat > 1:
        env = ActionRepeat(env, cfg.action_repeat)
    env.reset(seed=cfg.seed * 1000 + rank)
    # Monitor sums rewards: NaN until annotated, so only the synchronous mode has it
    return env if cfg.asynchronous else Monitor(env)


def policy_spec(cfg: TrainConfig, policy: Any = None) -> tuple[Any, dict[str, Any]]:
    """The SB3 policy (class or name) of a run and its ``policy_kwargs`` (``policy``:
    another SB3 policy class, for benchmarks)."""
    settings = cfg.algo_settings()
    policy_kwargs = {
        **{k: settings[k] for k in POLICY_KEYS if k in settings},
        "features_extractor_class": DriveFeatures,
        "features_extractor_kwargs": cfg.features.kwargs(),
    }
    if cfg.algo == "sac" and not settings.get("use_sde"):
        policy_kwargs.pop("log_std_init", None)  # gSDE's only
    if policy is None:
        if cfg.algo == "ppo":
            policy = "MultiInputPolicy"
        else:
            shared = settings.get("encoder", "separate") == "shared"
            policy = SharedEncoderPolicy if shared else DriveSACPolicy
    return policy, policy_kwargs
