"""The check every typed configuration runs when it is built: each field's value against
its annotation (numbers finite and not bool, integers whole, strings, booleans, tuples
and nested configs), naming the class, the field, the value and what it must be. The
classes' own ``__post_init__`` then check ranges and relations."""

from __future__ import annotations

import math
import types
import typing
from dataclasses import fields, is_dataclass
from typing import Any, get_args, get_origin, get_type_hints

from drivevlm_sumo.errors import ConfigError

_HINTS: dict[type, dict[str, Any]] = {}


def _hints(cls: type) -> dict[str, Any]:
    """A class's resolved annotations, once per class."""
    if cls not in _HINTS:
        _HINTS[cls] = get_type_hints(cls)
    return _HINTS[cls]


def _fits(value: Any, hint: Any) -> bool:
    if hint is Any or hint is typing.Any:
        return True
    origin = get_origin(hint)
    if origin in (typing.Union, types.UnionType):
        return any(_fits(value, arg) for arg in get_args(hint))
    if hint is type(None):
        return value is None
    if hint is bool:
        return isinstance(value, bool)
    if hint is int:
        return isinstance(value, int) and not isinstance(value, bool)
    if hint is float:
        return (
            isinstance(value, int | float) and not isinstance(value, bool) and math.isfinite(value)
        )
    if hint is str:
        return isinstance(value, str)
    if origin is tuple:
        if not isinstance(value, tuple | list):
            return False
        args = get_args(hint)
        if len(args) == 2 and args[1] is Ellipsis:
            return all(_fits(v, args[0]) for v in value)
        return len(args) == len(value) and all(
            _fits(v, a) for v, a in zip(value, args, strict=True)
        )
    if origin in (dict, list) or hint in (dict, list):
        return isinstance(value, origin or hint)
    if isinstance(hint, type) and is_dataclass(hint):
        return isinstance(value, hint)
    return True  # other annotations are the class's own to check


def _describe(hint: Any) -> str:
    names = {bool: "true or false", int: "an integer", float: "a finite number", str: "a string"}
    if get_origin(hint) in (typing.Union, types.UnionType):
        return " or ".join(_describe(a) for a in get_args(hint))
    if hint is type(None):
        return "None"
    if get_origin(hint) is tuple:
        parts = [_describe(a) for a in get_args(hint) if a is not Ellipsis]
        return (
            f"a list of {parts[0]}s"
            if Ellipsis in get_args(hint)
            else f"a list ({', '.join(parts)})"
        )
    return names.get(hint, getattr(hint, "__name__", str(hint)))


# a field's metadata marking a section its class types itself in __post_init__ (from a
# mapping, over its defaults): neither ``check_fields`` nor ``config.typed`` types it first
TYPED_BY_CLASS = {"typed_by_class": True}


def check_fields(obj: Any) -> None:
    """Every field of the dataclass ``obj`` against its annotation."""
    cls = type(obj)
    hints = _hints(cls)
    for f in fields(obj):
        if f.metadata.get("typed_by_class"):
            continue
        value = getattr(obj, f.name)
        if not _fits(value, hints[f.name]):
            raise ConfigError(
                f"{cls.__name__}.{f.name}={value!r} must be {_describe(hints[f.name])}"
            )


class Checked:
    """Base of the typed configurations: ``check_fields`` on construction."""

    def __post_init__(self) -> None:
        check_fields(self)
