"""Training configuration: one typed dataclass, loadable from a scenario YAML file."""

from __future__ import annotations

from dataclasses import dataclass, field, fields, replace
from pathlib import Path
from typing import Any

from drivevlm_sumo.errors import ConfigError, read_yaml, unknown_choice

ALGOS = ("sac", "ppo")
ANNOTATION_MODES = ("async", "sync")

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
    "net_arch": [500, 300],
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
    "net_arch": [500, 300],
}


@dataclass(frozen=True)
class TrainConfig:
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
    n_warmup: int | None = None  # SAC learns once this many are annotated (None: learning_starts)

    def __post_init__(self) -> None:
        if self.algo not in ALGOS:
            raise unknown_choice("algorithm", self.algo, ALGOS)
        from drivevlm_sumo.rewards import names

        if self.reward not in names():
            raise unknown_choice("reward", self.reward, names())
        if self.annotation not in ANNOTATION_MODES:
            raise unknown_choice("annotation mode", self.annotation, ANNOTATION_MODES)
        if self.n_warmup is not None and (not isinstance(self.n_warmup, int) or self.n_warmup < 0):
            raise ConfigError(f"TrainConfig.n_warmup={self.n_warmup!r} must be an integer >= 0")
        for name in ("total_steps", "n_envs", "checkpoint_every", "log_every", "annotation_delta"):
            v = getattr(self, name)
            if not isinstance(v, int) or v < 1:
                raise ConfigError(f"TrainConfig.{name}={v!r} must be a positive integer")
        allowed = set(SAC_DEFAULTS if self.algo == "sac" else PPO_DEFAULTS)
        bad = sorted(set(self.algo_kwargs) - allowed)
        if bad:
            raise ConfigError(f"unknown {self.algo} option(s) {bad}; allowed: {sorted(allowed)}")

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
    """A TrainConfig from a scenario YAML file (its ``train:`` mapping), then overrides."""
    path = Path(path)
    data = read_yaml(path, "scenario")
    if not isinstance(data, dict):
        raise ConfigError(f"scenario file {str(path)!r} must hold a mapping")
    values = data.get("train", data)
    if not isinstance(values, dict):
        raise ConfigError(f"scenario file {str(path)!r}: 'train' must be a mapping")
    known = {f.name for f in fields(TrainConfig)}
    bad = sorted(set(values) - known - {"description", "paper"})
    if bad:
        raise ConfigError(
            f"scenario file {str(path)!r}: unknown key(s) {bad}; allowed: {sorted(known)}"
        )
    cfg = TrainConfig(**{k: v for k, v in values.items() if k in known})
    return replace(cfg, **{k: v for k, v in overrides.items() if v is not None})
