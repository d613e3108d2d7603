"""The deployment form of a trained policy (§3.5.3): the policy network's weights alone, in
a format that carries no code, beside a JSON description of the network and the run.

A policy folder holds

- ``policy.safetensors``: the actor's tensors (SAC: ``actor.*``; PPO: the policy's
  features extractor, its MLP and action head, never the value network), read by
  safetensors, which parses tensors and nothing else;
- ``policy.json``: ``format``, ``version``, the algorithm, the observation and action
  spaces, the network's settings and the training run's ``run.json``.

Loading builds the network from the description with this package's own classes and
fills it with the tensors: nothing in the folder is executed. SB3's ``model.zip`` pickles
Python objects (schedules, spaces, classes) whose loading can run any code, so a folder
that holds only a ``model.zip`` is read only when the caller trusts it (``--trust``);
``convert`` turns such a folder into this form reading nothing but the zip's tensors
(``policy.pth``, through ``torch.load(weights_only=True)``) and the run's ``run.json``.
"""

from __future__ import annotations

import json
import os
import zipfile
from pathlib import Path
from typing import Any

import numpy as np
import torch
from gymnasium import spaces

from drivevlm_sumo.atomic import replacing, write_json
from drivevlm_sumo.errors import ConfigError

FORMAT = "drivevlm-sumo-policy"
VERSION = 1
WEIGHTS = "policy.safetensors"
DESCRIPTION = "policy.json"
# what a committed policy may weigh at the 64 px BEV of the CPU profile
MAX_COMMITTED_BYTES = 2 * 1024 * 1024
# PPO's value function: a critic, not part of the deployment policy
_VALUE_PREFIXES = ("value_net.", "mlp_extractor.value_net.", "vf_features_extractor.")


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
def network_settings(run: dict[str, Any]) -> dict[str, Any]:
    """What builds the run's policy network: algorithm, features extractor, MLP sizes."""
    from drivevlm_sumo.training.config import TrainConfig

    cfg = TrainConfig.from_record(run)
    settings = cfg.algo_settings()
    out = {
        "algo": cfg.algo,
        "features": json.loads(json.dumps(cfg.features.kwargs())),
        "net_arch": list(settings["net_arch"]),
        "use_sde": bool(settings.get("use_sde", False)),
        "action_repeat": cfg.action_repeat,
    }
    if out["use_sde"]:
        out["log_std_init"] = float(settings.get("log_std_init", -3.0))
    return out


def sb3_view(space: spaces.Dict) -> spaces.Dict:
    """The env's Dict space as SB3's policies see it: image keys channel-first."""
    from stable_baselines3.common.preprocessing import is_image_space, is_image_space_channels_first
    from stable_baselines3.common.vec_env import VecTransposeImage

    return spaces.Dict(
        {
            k: VecTransposeImage.transpose_space(s)
            if is_image_space(s) and not is_image_space_channels_first(s)
            else s
            for k, s in space.spaces.items()
        }
    )


def build_network(description: dict[str, Any]):
    """An SB3 policy of the described algorithm and sizes, its weights untrained."""
    from stable_baselines3.common.policies import MultiInputActorCriticPolicy

    from drivevlm_sumo.training.policy import DriveFeatures, DriveSACPolicy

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
        state = {k: v for k, v in policy.state_dict().items() if not k.startswith(_VALUE_PREFIXES)}
    # PPO's shared extractor appears under two names: each gets its own copy on disk
    return {k: v.detach().cpu().clone().contiguous() for k, v in state.items()}


def _fill(policy: Any, algo: str, state: dict[str, torch.Tensor], where: str) -> None:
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
    missing = [k for k in missing if not k.startswith(_VALUE_PREFIXES)]
    if missing or unexpected:
        raise ConfigError(
            f"{where}: the weights do not fit the described network "
            f"(missing {missing[:3]}, unexpected {unexpected[:3]})"
        )


# ------------------------------------------------------------------ save and load
def save_policy(
    folder: Path,
    policy: Any,
    run: dict[str, Any],
    observation_space: spaces.Space,
    action_space: spaces.Space,
) -> Path:
    """Write ``folder``'s deployment policy from a live SB3 policy (both files atomic);
    ``observation_space`` is the env's (images channel-last)."""
    from safetensors.torch import save_file

    network = network_settings(run)
    description = {
        "format": FORMAT,
        "version": VERSION,
        "network": network,
        "observation_space": space_to_json(observation_space),
        "action_space": space_to_json(action_space),
        "run": run,
    }
    folder.mkdir(parents=True, exist_ok=True)
    with replacing(folder / WEIGHTS) as tmp:
        save_file(actor_state(policy, network["algo"]), str(tmp), metadata={"format": FORMAT})
        os.chmod(tmp, 0o644)  # safetensors writes 0600; a policy is a file to share
    write_json(folder / DESCRIPTION, description)
    return folder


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
    _fill(policy, description["network"]["algo"], state, str(folder / WEIGHTS))
    return policy, description


def zip_actor_state(model_zip: Path, algo: str) -> dict[str, torch.Tensor]:
    """The acting tensors of an SB3 ``model.zip``, read from its ``policy.pth`` alone with
    ``torch.load(weights_only=True)`` (tensors and plain containers, no objects)."""
    try:
        with zipfile.ZipFile(model_zip) as archive, archive.open("policy.pth") as f:
            state = torch.load(f, map_location="cpu", weights_only=True)
    except (OSError, KeyError, zipfile.BadZipFile, RuntimeError, EOFError) as exc:
        raise ConfigError(
            f"{str(model_zip)!r} cannot be loaded as an SB3 model ({type(exc).__name__}: {exc}); "
            "retrain or restore it"
        ) from None
    if algo == "sac":
        return {k: v for k, v in state.items() if k.startswith("actor.")}
    return {k: v for k, v in state.items() if not k.startswith(_VALUE_PREFIXES)}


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


def convert(model_zip: Path, run: dict[str, Any], out: Path) -> Path:
    """The deployment form of an SB3 ``model.zip`` into ``out``: its tensors (module
    docstring) in the network ``run`` describes, checked to fit before anything is written."""
    from drivevlm_sumo.observations import observation_space_of

    network = network_settings(run)
    obs_space = observation_space_of(run.get("env_kwargs") or {})
    act_space = spaces.Box(-1.0, 1.0, shape=(2,), dtype=np.float32)
    description = {
        "format": FORMAT,
        "version": VERSION,
        "network": network,
        "observation_space": space_to_json(obs_space),
        "action_space": space_to_json(act_space),
    }
    policy = build_network(description)
    _fill(policy, network["algo"], zip_actor_state(model_zip, network["algo"]), str(model_zip))
    return save_policy(out, policy, run, obs_space, act_space)
