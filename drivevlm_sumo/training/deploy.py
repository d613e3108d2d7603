"""Writing the deployment form of a policy (``drivevlm_sumo/deployment.py`` reads it):
from a live SB3 model at the end of training and for a chosen checkpoint, or converted
from an SB3 ``model.zip``, reading nothing of the zip but its tensors (``policy.pth``,
through ``torch.load(weights_only=True)``) and the run's ``run.json``: SB3's archive pickles
Python objects (schedules, spaces, classes) whose loading can run any code.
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
from drivevlm_sumo.deployment import (
    DESCRIPTION,
    FORMAT,
    VALUE_PREFIXES,
    VERSION,
    WEIGHTS,
    actor_state,
    build_network,
    fill,
    space_to_json,
)
from drivevlm_sumo.errors import ConfigError

# what a committed policy may weigh at the 64 px BEV of the CPU profile
MAX_COMMITTED_BYTES = 2 * 1024 * 1024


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


# ------------------------------------------------------------------ save and convert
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
    return {k: v for k, v in state.items() if not k.startswith(VALUE_PREFIXES)}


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
    fill(policy, network["algo"], zip_actor_state(model_zip, network["algo"]), str(model_zip))
    return save_policy(out, policy, run, obs_space, act_space)
