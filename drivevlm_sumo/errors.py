"""Exceptions with messages that name the bad value and what is allowed."""

from collections.abc import Iterable
from pathlib import Path
from typing import Any

import yaml


class ConfigError(ValueError):
    """A bad configuration value, scenario file, town or network."""


class SemanticBackendError(ConfigError):
    """A semantic back end (an LVLM or CLIP server) that cannot give honest answers: the
    run stops with one line naming the server, as for a bad setting."""


class SimulationError(RuntimeError):
    """SUMO failed inside an env step; ``reset()`` starts a new simulation."""


def unknown_choice(kind: str, value: object, allowed: Iterable[object]) -> ConfigError:
    """The standard error for a name that is not in a registry."""
    return ConfigError(f"unknown {kind} {value!r}; allowed: {', '.join(map(str, allowed))}")


def read_yaml(path: str | Path, what: str) -> Any:
    """A YAML file's contents ({} when empty), or a ConfigError naming ``what`` is wrong."""
    path = Path(path)
    try:
        return yaml.safe_load(path.read_text()) or {}
    except FileNotFoundError:
        raise ConfigError(f"{what} file {str(path)!r} does not exist") from None
    except yaml.YAMLError as exc:
        raise ConfigError(f"{what} file {str(path)!r} is not valid YAML: {exc}") from None


def check_keys(values: Iterable[str], allowed: Iterable[str], what: str, where: str = "") -> None:
    """The one check for a mapping's keys: a ConfigError naming the unknown ones and what
    is allowed, e.g. ``unknown reward option(s) ['alpa']; allowed: [...]``."""
    allowed = sorted(allowed)
    bad = sorted(set(values) - set(allowed))
    if bad:
        prefix = f"{where}: " if where else ""
        raise ConfigError(f"{prefix}unknown {what}(s) {bad}; allowed: {allowed}")
