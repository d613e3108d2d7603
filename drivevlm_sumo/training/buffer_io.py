"""A SAC replay buffer on disk in a form that carries no code: its arrays in an ``.npz``
archive (read with ``allow_pickle=False``) and its counters in the archive's ``meta``
entry as JSON. SB3's own ``save_replay_buffer`` pickles the whole object, and loading a
pickle can run any code; a run folder may come from someone else.

Written and read are the buffer's array attributes (dicts of arrays as one entry per key),
its integer, float and boolean counters, and the annotated buffer's ``terminal``
observations; the buffer object itself (spaces, device, locks) is the one the resumed
model builds from its own configuration."""

from __future__ import annotations

import json
from pathlib import Path
from typing import Any

import numpy as np

from drivevlm_sumo.errors import ConfigError

_SCALARS = (bool, int, float)


def save_buffer(buffer: Any, path: Path) -> None:
    """Write ``buffer``'s state to ``path`` (an ``.npz`` file; filled rows only while the
    buffer is not yet full, as its pickled state holds)."""
    state = buffer.__getstate__() if hasattr(buffer, "__getstate__") else dict(vars(buffer))
    arrays: dict[str, np.ndarray] = {}
    meta: dict[str, Any] = {}
    for key, value in state.items():
        if isinstance(value, np.ndarray):
            arrays[f"array/{key}"] = value
        elif (
            isinstance(value, dict)
            and value
            and all(isinstance(v, np.ndarray) for v in value.values())
        ):
            for sub, arr in value.items():
                arrays[f"dict/{key}/{sub}"] = arr
        elif key == "terminal" and isinstance(value, dict):
            for i, ((row, env), obs) in enumerate(sorted(value.items())):
                arrays[f"terminal/{i}/slot"] = np.array([row, env], np.int64)
                for sub, arr in obs.items():
                    arrays[f"terminal/{i}/obs/{sub}"] = arr
        elif isinstance(value, _SCALARS) and not isinstance(value, np.generic):
            meta[key] = value
        elif isinstance(value, np.generic):
            meta[key] = value.item()
    arrays["meta"] = np.frombuffer(json.dumps(meta).encode(), dtype=np.uint8)
    with open(path, "wb") as f:
        np.savez(f, **arrays)  # type: ignore[arg-type]


def load_buffer(buffer: Any, path: Path) -> None:
    """Fill ``buffer`` (built by the resumed model) from ``path``; a file that is not such
    an archive, or whose arrays do not fit the buffer, raises ``ConfigError``."""
    try:
        with np.load(path, allow_pickle=False) as archive:
            entries = {name: archive[name] for name in archive.files}
    except (OSError, ValueError, EOFError) as exc:
        raise ConfigError(f"{str(path)!r} is not a replay-buffer archive ({exc})") from None
    try:
        meta = json.loads(bytes(entries.pop("meta")).decode())
    except (KeyError, ValueError) as exc:
        raise ConfigError(f"{str(path)!r} has no readable meta entry ({exc})") from None
    state: dict[str, Any] = {}
    terminal: dict[int, dict[str, Any]] = {}
    for name, arr in entries.items():
        kind, _, rest = name.partition("/")
        if kind == "array":
            state[rest] = arr
        elif kind == "dict":
            key, _, sub = rest.partition("/")
            state.setdefault(key, {})[sub] = arr
        elif kind == "terminal":
            index, _, field = rest.partition("/")
            entry = terminal.setdefault(int(index), {"obs": {}})
            if field == "slot":
                entry["slot"] = (int(arr[0]), int(arr[1]))
            else:
                entry["obs"][field.removeprefix("obs/")] = arr
    if terminal or hasattr(buffer, "terminal"):
        state["terminal"] = {e["slot"]: e["obs"] for e in terminal.values()}
    own = vars(buffer)
    for key in {**meta, **state}:
        if key not in own:
            raise ConfigError(f"{str(path)!r}: {key!r} is not a field of this run's buffer")
    for key, value in meta.items():
        if type(own[key]) is not type(value) and not (
            isinstance(own[key], int | float) and isinstance(value, int | float)
        ):
            raise ConfigError(f"{str(path)!r}: {key}={value!r} does not fit the buffer")
    full = {**own, **meta, **state}
    if hasattr(buffer, "__setstate__"):
        buffer.__setstate__(full)
    else:
        buffer.__dict__.update(full)
