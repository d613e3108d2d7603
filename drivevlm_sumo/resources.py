"""Files that ship inside the package, located through ``importlib.resources`` so that an
editable install, a wheel and an sdist build find them the same way: the built towns
(``towns/``), the scenario files (``scenarios/``) and the committed reference policy
(``reference/``)."""

from __future__ import annotations

from importlib.resources import files
from pathlib import Path

from drivevlm_sumo.errors import ConfigError


def packaged(*parts: str) -> Path:
    """The path of a file or folder shipped in the package (a real path: SUMO and
    stable-baselines3 open files by name)."""
    return Path(str(files("drivevlm_sumo").joinpath(*parts)))


TOWNS_DIR = packaged("towns")
SCENARIOS_DIR = packaged("scenarios")
REFERENCE_RUN = packaged("reference", "drivevlm_sac_cpu")


def scenario_path(path: str | Path) -> Path:
    """A scenario or sweep file: ``path`` itself when it exists, else the packaged file of
    that name, so ``scenarios/train/drivevlm_sac.yaml`` (or ``train/drivevlm_sac.yaml``)
    works from any folder and from an installed wheel."""
    given = Path(path)
    if given.exists():
        return given
    parts = given.parts[1:] if given.parts[:1] == ("scenarios",) else given.parts
    shipped = SCENARIOS_DIR.joinpath(*parts) if parts else SCENARIOS_DIR
    if not given.is_absolute() and shipped.is_file():
        return shipped
    known = sorted(str(p.relative_to(SCENARIOS_DIR)) for p in SCENARIOS_DIR.rglob("*.yaml"))
    raise ConfigError(
        f"scenario file {str(path)!r} does not exist, here or among the packaged scenarios "
        f"({', '.join(known)})"
    )
