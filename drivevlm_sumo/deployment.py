"""The deployment form of a trained policy (§3.5.3): the policy network's weights alone, in
a format that carries no code, beside a JSON description of the network and the run
(docs/reliability.md#what-is-trusted).

A policy folder holds

- ``policy.safetensors``: the actor's tensors (SAC: ``actor.*``; PPO: the policy's
  features extractor, its MLP and action head, never the value network), read by
  safetensors, which parses tensors and nothing else;
- ``policy.json``: ``format``, ``version``, the algorithm, the observation and action
  spaces, the network's settings and the training run's ``run.json``.

Loading builds the network from the description with this package's own classes
(``networks.py``) and fills it with the tensors: nothing in the folder is executed.
Writing and converting are the training side's (``training/deploy.py``).
"""

from __future__ import annotations

import json
from pathlib import Path
from typing import Any

import numpy as np
import torch
from gymnasium import spaces

from drivevlm_sumo.errors import ConfigError

FORMAT = "drivevlm-sumo-policy"
VERSION = 1
WEIGHTS = "policy.safetensors"
DESCRIPTION = "policy.json"
# PPO's value function: a critic, not part of the deployment policy
VALUE_PREFIXES = ("value_net.", "mlp_extractor.value_net.", "vf_features_extractor.")


def has_policy(folder: Path) -> bool:
    """Whether ``folder`` holds a policy in the deployment form."""
    return (folder / WEIGHTS).is_file() and (folder / DESCRIPTION).is_file()


def is_policy_folder(folder: Path) -> bool:
    """A folder with a deployment policy, or an SB3 ``model.zip`` (read only if trusted)."""
    return has_policy(folder) or (folder / "model.zip").is_file()


# ------------------------------------------------------------------ spaces as JSON
def _bound(values: np.ndarray) -> Any:
    flat = np.unique(values)
    return flat[0].item() if len(flat) == 1 else values.tolist()


def space_to_json(space: spaces.Space) -> dict[str, Any]:
    """A Dict of Boxes or a Box as plain JSON (a uniform bound as one number)."""
    if isinstance(space, spaces.Dict):
        return {"type": "Dict", "spaces": {k: space_to_json(v) for k, v in space.spaces.items()}}
    if isinstance(space, spaces.Box):
        return {
            "type": "Box",
            "shape": list(space.shape),
            "dtype": str(space.dtype),
            "low": _bound(space.low),
            "high": _bound(space.high),
        }
    raise ConfigError(f"a policy's spaces must be Dicts of Boxes, not {space}")


def space_from_json(data: Any, where: str) -> spaces.Space:
    """The space ``space_to_json`` wrote; anything else is refused naming ``where``."""
    try:
        if data["type"] == "Dict":
            return spaces.Dict({k: space_from_json(v, where) for k, v in data["spaces"].items()})
        if data["type"] == "Box":
            dtype = np.dtype(data["dtype"])
            if dtype.kind not in "uif":
                raise ValueError(f"dtype {dtype}")
            shape = tuple(int(n) for n in data["shape"])
            low = np.broadcast_to(np.asarray(data["low"], dtype), shape)
            high = np.broadcast_to(np.asarray(data["high"], dtype), shape)
            return spaces.Box(low, high, shape=shape, dtype=dtype)
    except (KeyError, TypeError, ValueError) as exc:
        raise ConfigError(f"{where}: not a space description ({exc})") from None
    raise ConfigError(f"{where}: unknown space type {data.get('type')!r}")


# ------------------------------------------------------------------ build and fill
def sb3_view(space: Any) -> spaces.Dict:
    """The env's Dict space as SB3's policies see it: image keys channel-first."""
    from stable_baselines3.common.preprocessing import is_image_space, is_image_space_channels_first
    from stable_baselines3.common.vec_env import VecTransposeImage

    return spaces.Dict(
        {
            k: VecTransposeImage.transpose_space(s)
            if is_image_space(s) and not is_image_space_channels_first(s)
            else s
            for k, s in dict(space.spaces).items()
        }
    )


def build_network(description: dict[str, Any]):
    """An SB3 policy of the described algorithm and sizes, its weights untrained."""
    from stable_baselines3.common.policies import MultiInputActorCriticPolicy

    from drivevlm_sumo.networks import DriveFeatures, DriveSACPolicy

    net = description["network"]
    obs = sb3_view(space_from_json(description["observation_space"], "observation_space"))
    act = space_from_json(description["action_space"], "action_space")
    kwargs: dict[str, Any] = {
        "net_arch": list(net["net_arch"]),
        "features_extractor_class": DriveFeatures,
        "features_extractor_kwargs": dict(net["features"]),
        "use_sde": bool(net.get("use_sde", False)),
    }
    if "log_std_init" in net:
        kwargs["log_std_init"] = float(net["log_std_init"])
    cls = {"sac": DriveSACPolicy, "ppo": MultiInputActorCriticPolicy}.get(net["algo"])
    if cls is None:
        raise ConfigError(f"policy.json: unknown algorithm {net['algo']!r} (sac or ppo)")
    policy = cls(obs, act, lambda _progress: 0.0, **kwargs)
    policy.set_training_mode(False)
    return policy


def actor_state(policy: Any, algo: str) -> dict[str, torch.Tensor]:
    """The tensors of the acting part of an SB3 policy (module docstring)."""
    if algo == "sac":
        state = {f"actor.{k}": v for k, v in policy.actor.state_dict().items()}
    else:
        state = {k: v for k, v in policy.state_dict().items() if not k.startswith(VALUE_PREFIXES)}
    # PPO's shared extractor appears under two names: each gets its own copy on disk
    return {k: v.detach().cpu().clone().contiguous() for k, v in state.items()}


def fill(policy: Any, algo: str, state: dict[str, torch.Tensor], where: str) -> None:
    """Load the actor's tensors; every one must fit, and every actor weight be given."""
    if algo == "sac":
        own = {k.removeprefix("actor."): v for k, v in state.items() if k.startswith("actor.")}
        if len(own) != len(state):
            raise ConfigError(f"{where}: tensors outside the actor ({sorted(state)[:3]}...)")
        target, strict_state = policy.actor, own
    else:
        target, strict_state = policy, state
    try:
        missing, unexpected = target.load_state_dict(strict_state, strict=False)
    except RuntimeError as exc:
        raise ConfigError(
            f"{where}: the weights do not fit the described network ({exc})"
        ) from None
    missing = [k for k in missing if not k.startswith(VALUE_PREFIXES)]
    if missing or unexpected:
        raise ConfigError(
            f"{where}: the weights do not fit the described network "
            f"(missing {missing[:3]}, unexpected {unexpected[:3]})"
        )


def read_description(folder: Path) -> dict[str, Any]:
    """``policy.json``, checked to be this package's format."""
    path = folder / DESCRIPTION
    try:
        description = json.loads(path.read_text())
    except (OSError, UnicodeDecodeError, json.JSONDecodeError) as exc:
        raise ConfigError(f"{str(path)!r} is not a readable policy description ({exc})") from None
    if not isinstance(description, dict) or description.get("format") != FORMAT:
        raise ConfigError(f"{str(path)!r} is not a {FORMAT} description")
    if description.get("version") != VERSION:
        raise ConfigError(
            f"{str(path)!r} is version {description.get('version')!r}; this package reads "
            f"version {VERSION}"
        )
    return description


def load_policy(folder: Path):
    """The SB3 policy of a deployment folder, in evaluation mode, and its description."""
    from safetensors import SafetensorError
    from safetensors.torch import load_file

    description = read_description(folder)
    try:
        policy = build_network(description)
    except (KeyError, TypeError, ValueError) as exc:
        raise ConfigError(
            f"{str(folder / DESCRIPTION)!r}: cannot build its network ({exc})"
        ) from None
    try:
        state = load_file(str(folder / WEIGHTS), device="cpu")
    except (OSError, SafetensorError) as exc:
        raise ConfigError(f"{str(folder / WEIGHTS)!r} cannot be read ({exc})") from None
    fill(policy, description["network"]["algo"], state, str(folder / WEIGHTS))
    return policy, description


def read_run(folder: Path) -> dict[str, Any]:
    """A run folder's ``run.json`` (one ``error:`` line when it is missing or malformed)."""
    path = folder / "run.json"
    if not path.is_file():
        raise ConfigError(
            f"{str(folder)!r} has no run.json (a run folder of `drivevlm-sumo train`)"
        )
    try:
        run = json.loads(path.read_text())
    except (OSError, UnicodeDecodeError, json.JSONDecodeError) as exc:
        raise ConfigError(f"{str(path)!r} is not valid JSON ({exc})") from None
    if not isinstance(run, dict):
        raise ConfigError(f"{str(path)!r} must hold a JSON object")
    return run
