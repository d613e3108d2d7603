"""Files the package opens at run time: the built towns (``sumo_nets/``), the scenario files
(``scenarios/``) and the committed reference policy (``reference/``).

In a source checkout (and an editable install) ``sumo_nets/`` and ``scenarios/`` sit at the
repository root beside the package; a wheel or an sdist install carries them inside the
package (``pyproject.toml`` maps them there), so each is looked up there first."""

from __future__ import annotations

from pathlib import Path

from drivevlm_sumo.errors import ConfigError

PACKAGE_DIR = Path(__file__).resolve().parent


def shipped(name: str) -> Path:
    """A data folder of the project: inside the installed package, else at the root of the
    source checkout the package was imported from."""
    inside = PACKAGE_DIR / name
    return inside if inside.is_dir() else PACKAGE_DIR.parent / name


def packaged(*parts: str) -> Path:
    """The path of a file or folder shipped in the package (a real path: SUMO and torch
    open files by name)."""
    return PACKAGE_DIR.joinpath(*parts)


TOWNS_DIR = shipped("sumo_nets")
SCENARIOS_DIR = shipped("scenarios")
REFERENCE_RUN = packaged("reference", "drivevlm_sac_cpu")


def scenario_path(path: str | Path) -> Path:
    """A scenario or sweep file: ``path`` itself when it exists, else the shipped file of
    that name, so ``scenarios/train/drivevlm_sac.yaml`` (or ``train/drivevlm_sac.yaml``)
    works from any folder and from an installed wheel."""
    given = Path(path)
    if given.exists():
        return given
    parts = given.parts[1:] if given.parts[:1] == ("scenarios",) else given.parts
    found = SCENARIOS_DIR.joinpath(*parts) if parts else SCENARIOS_DIR
    if not given.is_absolute() and ".." not in parts and found.is_file():
        return found
    known = sorted(str(p.relative_to(SCENARIOS_DIR)) for p in SCENARIOS_DIR.rglob("*.yaml"))
    raise ConfigError(
        f"scenario file {str(path)!r} does not exist, here or among the shipped scenarios "
        f"({', '.join(known)})"
    )
