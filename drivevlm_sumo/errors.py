"""Exceptions with messages that name the bad value and what is allowed."""

from collections.abc import Iterable


class ConfigError(ValueError):
    """A bad configuration value, scenario file, town or network."""


def unknown_choice(kind: str, value: object, allowed: Iterable[object]) -> ConfigError:
    """The standard error for a name that is not in a registry."""
    return ConfigError(f"unknown {kind} {value!r}; allowed: {', '.join(map(str, allowed))}")
