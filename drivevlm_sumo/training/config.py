"""Training configuration: one typed dataclass, loadable from a scenario YAML file."""

from __future__ import annotations

import math
from dataclasses import dataclass, field, fields, replace
from pathlib import Path
from typing import Any

from drivevlm_sumo.checked import Checked
from drivevlm_sumo.config import typed
from drivevlm_sumo.errors import ConfigError, check_keys, read_yaml, unknown_choice
from drivevlm_sumo.resources import scenario_path

ALGOS = ("sac", "ppo")
ANNOTATION_MODES = ("async", "sync")
DEVICES = ("auto", "cpu", "cuda")
PROFILES = ("paper", "cpu")
FEATURE_KEYS = (
    "bev_dim",
    "vector_dim",
    "conv_channels",
    "conv_kernels",
    "conv_strides",
    "speed_scale_kmh",
    "waypoint_scale_m",
    "standing_scale_s",
)

# §4.4 and the public VLM-RL reference code
SAC_DEFAULTS: dict[str, Any] = {
    "learning_rate": 1e-4,  # decays linearly to 0 over the run
    "buffer_size": 100_000,
    "learning_starts": 10_000,
    "batch_size": 256,
    "tau": 0.02,
    "gamma": 0.98,
    "train_freq": 64,
    "gradient_steps": 64,
    "use_sde": True,
    "log_std_init": -3.0,  # gSDE's initial exploration (the reference's SAC setting)
    "ent_coef": "auto",
    "target_entropy": "auto",
    "lr_schedule": "linear",  # linear decay to 0 over the run | constant
    "net_arch": [500, 300],
    # n-step returns (1: SAC's one-step target); through the annotated replay buffer
    "n_steps": 1,
}
PPO_DEFAULTS: dict[str, Any] = {
    "learning_rate": 1e-4,
    "n_steps": 1024,
    "batch_size": 256,
    "n_epochs": 10,
    "gamma": 0.98,
    "gae_lambda": 0.95,
    "clip_range": 0.2,
    "ent_coef": 0.05,
    "lr_schedule": "linear",
    "net_arch": [500, 300],
}
POLICY_KEYS = ("net_arch", "log_std_init")  # policy_kwargs, not algorithm arguments

# The CPU profile (scenarios/train_cpu/): the same architecture family at a size that
# trains on 2 cores. docs/learning.md gives the reasons for each value.
CPU_PROFILE: dict[str, dict[str, Any]] = {
    # 64 px at 1.6 px/m: 40 m x 40 m, 30 m of it ahead of the ego
    "env_kwargs": {"bev": {"size": 64, "pixels_per_m": 1.6, "forward_view": 0.75}},
    "features": {
        "bev_dim": 128,
        "vector_dim": 0,  # ego state and waypoints go straight to the [256, 256] MLPs
        "conv_channels": [8, 16, 32, 32, 64, 64],
        "conv_kernels": [4, 3, 3, 3, 3, 3],
        "conv_strides": [2, 2, 2, 1, 1, 1],
    },
    "sac": {
        "learning_rate": 3e-4,
        "lr_schedule": "constant",
        "buffer_size": 100_000,
        "learning_starts": 2_000,
        "batch_size": 64,
        "tau": 0.02,
        "gamma": 0.98,
        "train_freq": 8,
        "gradient_steps": 1,
        "use_sde": False,
        # auto-tuned from 0.1, not 1: at one update per 8 env steps an entropy bonus
        # starting at 1 outweighs a reward of at most 1 per step for tens of thousands of
        # steps, and the agent creeps (docs/learning.md)
        "ent_coef": "auto_0.1",
        "net_arch": [256, 256],
    },
    "ppo": {
        "learning_rate": 3e-4,
        "lr_schedule": "constant",
        "n_steps": 1024,
        "batch_size": 128,
        "n_epochs": 5,
        "ent_coef": 0.01,
        "net_arch": [256, 256],
    },
}


def _merge(base: dict[str, Any], over: dict[str, Any]) -> dict[str, Any]:
    """``over`` on top of ``base``, nested mappings merged key by key."""
    out = dict(base)
    for k, v in over.items():
        out[k] = _merge(out[k], v) if isinstance(v, dict) and isinstance(out.get(k), dict) else v
    return out


def _check_like(name: str, value: Any, default: Any) -> None:
    """An algorithm option against the type of its default (a string default, such as
    SAC's ``ent_coef="auto"``, also takes numbers)."""
    number = isinstance(value, int | float) and not isinstance(value, bool)
    if isinstance(default, bool):
        ok = isinstance(value, bool)
    elif isinstance(default, int):
        ok = number and float(value).is_integer() and value >= 0
    elif isinstance(default, float):
        ok = number and math.isfinite(value)
    elif isinstance(default, list):
        ok = isinstance(value, list)
    else:
        ok = isinstance(value, str) or (number and math.isfinite(value))
    if not ok:
        kinds = {bool: "true or false", int: "an integer >= 0", float: "a finite number"}
        kind = kinds.get(
            type(default), "a list" if isinstance(default, list) else "a string or a number"
        )
        raise ConfigError(f"{name}={value!r} must be {kind}, like its default {default!r}")


def _check_features(features: dict[str, Any]) -> None:
    for key in ("bev_dim", "vector_dim"):
        v = features.get(key)
        if v is not None and (not isinstance(v, int) or isinstance(v, bool) or v < 0):
            raise ConfigError(f"features option {key}={v!r} must be an integer >= 0")
    for key in ("conv_channels", "conv_kernels", "conv_strides"):
        v = features.get(key)
        if v is not None and (
            not isinstance(v, list | tuple)
            or not v
            or not all(isinstance(x, int) and not isinstance(x, bool) and x > 0 for x in v)
        ):
            raise ConfigError(f"features option {key}={v!r} must be a list of positive integers")
    for key in ("speed_scale_kmh", "waypoint_scale_m", "standing_scale_s"):
        v = features.get(key)
        if v is not None and (
            not isinstance(v, int | float) or isinstance(v, bool) or not math.isfinite(v) or v <= 0
        ):
            raise ConfigError(f"features option {key}={v!r} must be a positive number or None")


# what TrainConfig itself sets on the env, refused in env_kwargs
ENV_SET_BY_TRAINING = ("town", "density", "reward", "reward_config", "deferred_reward")


def check_env_kwargs(env_kwargs: dict[str, Any]) -> None:
    """A run's ``env_kwargs`` checked when the configuration is built: keys of the env,
    each config section loaded (config.typed), so a typo fails here and not in an env
    subprocess."""
    import inspect

    from drivevlm_sumo.config import EnvConfig
    from drivevlm_sumo.env import DriveVLMSumoEnv

    if not isinstance(env_kwargs, dict):
        raise ConfigError(f"TrainConfig.env_kwargs must be a mapping, got {env_kwargs!r}")
    allowed = set(inspect.signature(DriveVLMSumoEnv.__init__).parameters) - {"self"}
    allowed -= set(ENV_SET_BY_TRAINING)
    check_keys(env_kwargs, allowed, "env_kwargs key")
    sections = {f.name: f for f in fields(EnvConfig)}
    for key, value in env_kwargs.items():
        if key in sections and value is not None:
            section = sections[key].default_factory  # each section's class
            assert isinstance(section, type)
            typed(section, value, key)


@dataclass(frozen=True)
class TrainConfig(Checked):
    """Everything one training run needs; ``algo_kwargs`` override the algorithm defaults."""

    algo: str = "sac"
    reward: str = "drivevlm"
    reward_config: dict[str, Any] = field(default_factory=dict)
    town: str = "town02"
    density: Any = "regular"
    total_steps: int = 1_000_000
    n_envs: int = 1
    seed: int = 0
    checkpoint_every: int = 10_000
    log_every: int = 1_000
    max_episode_steps: int | None = None
    algo_kwargs: dict[str, Any] = field(default_factory=dict)
    features: dict[str, Any] = field(default_factory=dict)  # bev_dim, vector_dim
    env_kwargs: dict[str, Any] = field(default_factory=dict)
    # §3.5.2: "async" = reward worker beside the env loop, "sync" = rewards in the env loop
    annotation: str = "async"
    annotation_delta: int = 10  # the worker annotates every Delta env-loop steps
    # False: each batch is annotated in the env loop at the step the worker would be woken
    # (the same ready set every run: one seed, one result; the quick start)
    annotation_thread: bool = True
    n_warmup: int | None = None  # SAC learns once this many are annotated (None: learning_starts)
    # who drives SAC's first learning_starts steps: "random" (SB3's uniform actions, the
    # paper's) or "autopilot" (training/warmup.py; docs/learning.md 22)
    warmup_policy: str = "random"
    # each action held for this many 0.1 s env steps (training/repeat.py; 1: none). SB3's
    # steps (total_steps, checkpoint_every, learning_starts, train_freq, buffer_size) are
    # then the agent's decisions, action_repeat env steps each
    action_repeat: int = 1
    # "paper": §4.4's settings (for GPU machines); "cpu": the CPU profile's defaults
    # (CPU_PROFILE) under this config's own env_kwargs, features and algo_kwargs
    profile: str = "paper"
    device: str = "auto"  # where torch runs: auto | cpu | cuda
    # torch's intra-op threads for this run (None: torch's default, one per core). Alone on
    # 2 cores the CPU profile updates about 1.2x faster on 2 than on 1; two runs side by
    # side train best on 1 each (README, Training throughput). The count also changes the
    # floating-point sums: one seed gives one run per thread count
    torch_threads: int | None = None
    name: str | None = None  # its row in the tables (None: <reward>-<algo>[-nrac])

    def __post_init__(self) -> None:
        super().__post_init__()
        if self.profile not in PROFILES:
            raise unknown_choice("training profile", self.profile, PROFILES)
        if self.device not in DEVICES:
            raise unknown_choice("device", self.device, DEVICES)
        if self.algo not in ALGOS:
            raise unknown_choice("algorithm", self.algo, ALGOS)
        from drivevlm_sumo.rewards import names

        if self.reward not in names():
            raise unknown_choice("reward", self.reward, names())
        if self.annotation not in ANNOTATION_MODES:
            raise unknown_choice("annotation mode", self.annotation, ANNOTATION_MODES)
        if not isinstance(self.annotation_thread, bool):
            raise ConfigError(
                f"TrainConfig.annotation_thread={self.annotation_thread!r} must be true or false"
            )
        if self.torch_threads is not None and (
            isinstance(self.torch_threads, bool)
            or not isinstance(self.torch_threads, int)
            or self.torch_threads < 1
        ):
            raise ConfigError(
                f"TrainConfig.torch_threads={self.torch_threads!r} must be a positive integer "
                "or null (torch's default)"
            )
        from drivevlm_sumo.training.warmup import WARMUP_POLICIES

        if self.warmup_policy not in WARMUP_POLICIES:
            raise unknown_choice("warmup policy", self.warmup_policy, WARMUP_POLICIES)
        if self.warmup_policy != "random" and self.algo != "sac":
            raise ConfigError(
                f"TrainConfig.warmup_policy={self.warmup_policy!r} is SAC's (its learning_starts "
                f"steps); {self.algo} has no warmup: use warmup_policy random"
            )
        if self.n_warmup is not None and (not isinstance(self.n_warmup, int) or self.n_warmup < 0):
            raise ConfigError(f"TrainConfig.n_warmup={self.n_warmup!r} must be an integer >= 0")
        for name in (
            "total_steps",
            "n_envs",
            "checkpoint_every",
            "log_every",
            "annotation_delta",
            "action_repeat",
        ):
            v = getattr(self, name)
            if not isinstance(v, int) or v < 1:
                raise ConfigError(f"TrainConfig.{name}={v!r} must be a positive integer")
        allowed = SAC_DEFAULTS if self.algo == "sac" else PPO_DEFAULTS
        check_keys(self.algo_kwargs, allowed, f"{self.algo} option")
        for key, value in self.algo_kwargs.items():
            _check_like(f"{self.algo} option {key}", value, allowed[key])
        if self.profile == "cpu":
            for name, defaults in (
                ("env_kwargs", CPU_PROFILE["env_kwargs"]),
                ("features", CPU_PROFILE["features"]),
                ("algo_kwargs", CPU_PROFILE[self.algo]),
            ):
                object.__setattr__(self, name, _merge(defaults, getattr(self, name)))
        check_keys(self.features, FEATURE_KEYS, "features option")
        _check_features(self.features)
        check_env_kwargs(self.env_kwargs)
        from drivevlm_sumo.rewards.base import reward_config

        reward_config(self.reward_config)  # a bad constant fails here, not in a worker
        n_steps = self.algo_settings().get("n_steps", 1)
        if self.algo == "sac" and (not isinstance(n_steps, int) or n_steps < 1):
            raise ConfigError(f"sac option n_steps={n_steps!r} must be an integer >= 1")
        if self.algo == "sac" and n_steps > 1 and not self.asynchronous:
            raise ConfigError(
                f"sac option n_steps={n_steps} needs the annotated replay buffer: "
                "annotation async and a reward other than none"
            )
        schedule = self.algo_settings()["lr_schedule"]
        if schedule not in ("linear", "constant"):
            raise unknown_choice("lr_schedule", schedule, ("linear", "constant"))
        self._check_cnn()

    def _check_cnn(self) -> None:
        """The BEV must be large enough for the policy's CNN (refused here, not in torch)."""
        from drivevlm_sumo.training.policy import (
            CONV_CHANNELS,
            CONV_KERNELS,
            CONV_STRIDES,
            check_cnn,
        )

        bev = self.env_kwargs.get("bev") or {}
        size = bev.get("size", 224) if isinstance(bev, dict) else getattr(bev, "size", 224)
        f = self.features
        check_cnn(
            size,
            f.get("conv_channels", CONV_CHANNELS),
            f.get("conv_kernels", CONV_KERNELS),
            f.get("conv_strides", CONV_STRIDES),
        )

    def algo_settings(self) -> dict[str, Any]:
        base = SAC_DEFAULTS if self.algo == "sac" else PPO_DEFAULTS
        return {**base, **self.algo_kwargs}

    @property
    def asynchronous(self) -> bool:
        """Rewards annotated by the worker (a reward other than "none" in "async" mode)."""
        return self.annotation == "async" and self.reward != "none"

    def to_dict(self) -> dict[str, Any]:
        return {f.name: getattr(self, f.name) for f in fields(self)}


def load_scenario(path: str | Path, **overrides: Any) -> TrainConfig:
    """A TrainConfig from a scenario YAML file (its ``train:`` mapping), then overrides.
    ``path`` may name a packaged scenario (``scenarios/train/drivevlm_sac.yaml``)."""
    path = scenario_path(path)
    data = read_yaml(path, "scenario")
    if data == {}:
        raise ConfigError(f"scenario file {str(path)!r} is empty: it needs a 'train:' mapping")
    if not isinstance(data, dict):
        raise ConfigError(f"scenario file {str(path)!r} must hold a mapping")
    values = data.get("train", data)
    if not isinstance(values, dict):
        raise ConfigError(f"scenario file {str(path)!r}: 'train' must be a mapping")
    values = {k: v for k, v in values.items() if k not in ("description", "paper")}
    try:
        cfg = typed(TrainConfig, values, "train")
    except ConfigError as exc:
        raise ConfigError(f"scenario file {str(path)!r}: {exc}") from None
    return replace(cfg, **{k: v for k, v in overrides.items() if v is not None})
