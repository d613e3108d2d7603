"""Where a run's results came from: the project's commit and version, the versions of
SUMO, torch and Stable-Baselines3, a hash of the run's resolved configuration and hashes of
the env's and the rewards' source code, so two runs in one table can be checked to share
their code and settings (``drivevlm-sumo report`` marks those that do not)."""

from __future__ import annotations

import hashlib
import json
import os
import platform
import subprocess
from importlib import metadata
from pathlib import Path
from typing import Any

from drivevlm_sumo.resources import PACKAGE_DIR


def _version(dist: str) -> str | None:
    try:
        return metadata.version(dist)
    except metadata.PackageNotFoundError:
        return None


def commit() -> str | None:
    """The git commit of the source checkout the package runs from (``+dirty`` when its
    tracked files differ), or None for an installed wheel or without git."""
    root = PACKAGE_DIR.parent
    if not (root / ".git").exists():
        return None
    try:
        head = subprocess.run(
            ["git", "-C", str(root), "rev-parse", "HEAD"],
            capture_output=True,
            text=True,
            timeout=10,
            check=True,
        ).stdout.strip()
        dirty = subprocess.run(
            ["git", "-C", str(root), "status", "--porcelain", "--untracked-files=no"],
            capture_output=True,
            text=True,
            timeout=10,
            check=True,
        ).stdout.strip()
    except (OSError, subprocess.SubprocessError):
        return None
    return head + ("+dirty" if dirty else "")


def config_hash(config: dict[str, Any]) -> str:
    """SHA-256 of the resolved configuration as canonical JSON."""
    text = json.dumps(config, sort_keys=True, default=str, separators=(",", ":"))
    return hashlib.sha256(text.encode()).hexdigest()


# the source a run's env and rewards are made of (package-relative; folders: every file)
ENV_CODE = (
    "env.py",
    "observations.py",
    "actors.py",
    "config.py",
    "sim",
    "render",
    "nets",
)
REWARD_CODE = ("rewards",)


def code_hash(parts: tuple[str, ...]) -> str:
    """SHA-256 over the package's ``parts`` (files, and folders' ``.py`` and ``.xml``
    files), each as its relative path and its bytes, in path order."""
    digest = hashlib.sha256()
    files: list[Path] = []
    for part in parts:
        path = PACKAGE_DIR / part
        if path.is_dir():
            files += [p for p in path.rglob("*") if p.suffix in (".py", ".xml")]
        elif path.is_file():
            files.append(path)
    for path in sorted(files):
        digest.update(path.relative_to(PACKAGE_DIR).as_posix().encode() + b"\0")
        digest.update(path.read_bytes())
    return digest.hexdigest()


def cpu() -> str:
    """The processor's model name (Linux's /proc/cpuinfo; else the platform's) and the
    number of CPUs the process may use, e.g. ``AMD EPYC 7B13, 2 CPUs``."""
    name = platform.processor()
    try:
        for line in Path("/proc/cpuinfo").read_text().splitlines():
            if line.startswith("model name"):
                name = line.split(":", 1)[1].strip()
                break
    except OSError:
        pass
    count = len(os.sched_getaffinity(0)) if hasattr(os, "sched_getaffinity") else os.cpu_count()
    return f"{name or 'unknown processor'}, {count} CPUs"


def kernels() -> dict[str, str | None]:
    """The instruction set torch's CPU kernels use (``AVX2``, ``AVX512``...) and the cap on
    oneDNN's (``ONEDNN_MAX_CPU_ISA``, None when unset): a run replays to the digit only
    with the kernels it was made with (docs/reliability.md#the-same-run-on-another-cpu)."""
    import torch

    return {
        "cpu_capability": torch.backends.cpu.get_cpu_capability(),
        "onednn_max_cpu_isa": os.environ.get("ONEDNN_MAX_CPU_ISA"),
    }


def provenance(config: dict[str, Any]) -> dict[str, Any]:
    """The ``provenance`` record of a run's ``run.json``."""
    from drivevlm_sumo import __version__

    return {
        "commit": commit(),
        "version": __version__,
        "sumo": _version("eclipse-sumo") or _version("libsumo"),
        "torch": _version("torch"),
        "stable_baselines3": _version("stable-baselines3"),
        "python": platform.python_version(),
        "machine": f"{platform.machine()}, {platform.processor() or platform.system()}",
        "cpu": cpu(),
        **kernels(),
        "config_sha256": config_hash(config),
        "code_sha256": {"env": code_hash(ENV_CODE), "reward": code_hash(REWARD_CODE)},
    }


def read_provenance(run_dir: Path) -> dict[str, Any] | None:
    """A run folder's provenance record, or None for a run written before it existed."""
    try:
        run = json.loads((run_dir / "run.json").read_text())
    except (OSError, json.JSONDecodeError):
        return None
    return run.get("provenance") if isinstance(run, dict) else None
