"""The built-in towns and where their files live; `make_town` builds one from its spec."""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

import yaml

from drivevlm_sumo.errors import ConfigError, unknown_choice
from drivevlm_sumo.nets.geometry import RoadNetwork
from drivevlm_sumo.nets.points import (
    evaluation_routes,
    load_points,
    load_routes,
    save_points,
    save_routes,
    spawn_points,
)
from drivevlm_sumo.nets.spec import TownSpec, build_net, load_spec
from drivevlm_sumo.resources import TOWNS_DIR

TOWNS = ("town01", "town02", "town03", "town04", "town05")
NETS_DIR = TOWNS_DIR  # the built towns, shipped in the package


@dataclass(frozen=True)
class TownFiles:
    """Paths of one town: its network, spawn points and evaluation routes."""

    name: str
    net: Path
    spawn_points: Path
    routes: Path

    def load_points(self):
        return load_points(self.spawn_points)

    def load_routes(self):
        return load_routes(self.routes)


def town_files(town: str | Path) -> TownFiles:
    """Resolve a town name (town01 … town05) or a path to a ``.net.xml`` made by make-nets."""
    text = str(town)
    if text in TOWNS:
        d = NETS_DIR / text
        return TownFiles(text, d / f"{text}.net.xml", d / "spawn_points.json", d / "routes.json")
    if text.endswith(".net.xml"):
        p = Path(text)
        if not p.is_file():
            raise ConfigError(f"network file {text!r} does not exist")
        name = p.name[: -len(".net.xml")]
        return TownFiles(name, p, p.parent / "spawn_points.json", p.parent / "routes.json")
    raise unknown_choice("town", town, [*TOWNS, "a path to a .net.xml made by make-nets"])


def make_town(spec: TownSpec, out_dir: Path) -> TownFiles:
    """Build network, spawn points and evaluation routes for ``spec`` into ``out_dir``."""
    out_dir.mkdir(parents=True, exist_ok=True)
    files = TownFiles(
        spec.name,
        out_dir / f"{spec.name}.net.xml",
        out_dir / "spawn_points.json",
        out_dir / "routes.json",
    )
    build_net(spec, files.net)
    network = RoadNetwork(files.net)
    points = spawn_points(network, spec.spawn_points)
    save_points(files.spawn_points, points)
    routes = evaluation_routes(
        network, points, spec.routes, spec.seed, spec.route_min_m, spec.route_max_m
    )
    save_routes(files.routes, routes)
    return files


def make_builtin(town: str) -> TownFiles:
    if town not in TOWNS:
        raise unknown_choice("town", town, TOWNS)
    return make_town(load_spec(NETS_DIR / town / "town.yaml"), NETS_DIR / town)


def write_spec(spec_dict: dict, path: Path) -> None:
    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_text(yaml.safe_dump(spec_dict, sort_keys=False))
