"""Writes that never leave a half-written file: into a temporary file beside the target,
then renamed over it."""

from __future__ import annotations

import os
from pathlib import Path


def temporary_beside(path: Path) -> Path:
    """The temporary name a file is written under before it replaces ``path``."""
    return path.with_name(f".{path.name}.tmp")


def write_text(path: Path, text: str) -> Path:
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    tmp = temporary_beside(path)
    tmp.write_text(text)
    os.replace(tmp, path)
    return path
