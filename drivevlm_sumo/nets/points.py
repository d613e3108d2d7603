"""Spawn points and fixed evaluation routes of a town (docs/towns.md#files-of-a-town)."""

from __future__ import annotations

import json
import math
from dataclasses import asdict, dataclass
from pathlib import Path

import numpy as np
import sumolib

from drivevlm_sumo.atomic import write_text
from drivevlm_sumo.errors import ConfigError
from drivevlm_sumo.nets.geometry import PASSENGER, RoadNetwork

END_MARGIN_M = 12.0  # keep spawn points clear of junctions
MIN_SPACING_M = 6.0


@dataclass(frozen=True)
class SpawnPoint:
    lane: str
    edge: str
    pos: float
    x: float
    y: float
    angle: float  # SUMO convention: degrees clockwise from north


@dataclass(frozen=True)
class EvalRoute:
    start: int  # spawn-point index
    end: int
    edges: tuple[str, ...]
    length_m: float


def strongly_connected_drivable(network: RoadNetwork) -> set[str]:
    """Edge ids of the largest strongly connected passenger-car component."""
    edges = {e.getID(): e for e in network.drivable_edges()}

    def reach(start, forward: bool) -> set[str]:
        seen, stack = {start.getID()}, [start]
        while stack:
            e = stack.pop()
            nbrs = e.getOutgoing() if forward else e.getIncoming()
            for n in nbrs:
                if n.getID() in edges and n.getID() not in seen and n.allows(PASSENGER):
                    seen.add(n.getID())
                    stack.append(n)
        return seen

    best: set[str] = set()
    remaining = set(edges)
    while remaining:
        seed = edges[min(remaining)]
        comp = reach(seed, True) & reach(seed, False)
        comp.add(seed.getID())
        remaining -= comp
        if len(comp) > len(best):
            best = comp
    return best


def spawn_points(network: RoadNetwork, count: int) -> list[SpawnPoint]:
    """Exactly ``count`` spawn points spread evenly over the town's driving lanes."""
    scc = strongly_connected_drivable(network)
    cands: list[SpawnPoint] = []
    for eid in sorted(scc):
        edge = network.net.getEdge(eid)
        for lane in edge.getLanes():
            if not lane.allows(PASSENGER):
                continue
            length = lane.getLength()
            if length < 2 * END_MARGIN_M:
                continue
            shape = lane.getShape()
            # lane positions are in lane-length units; the drawn shape may be a bit shorter
            scale = sumolib.geomhelper.polyLength(shape) / length
            for pos in np.arange(END_MARGIN_M, length - END_MARGIN_M + 1e-6, 1.0):
                x, y = sumolib.geomhelper.positionAtShapeOffset(shape, float(pos) * scale)
                ang = sumolib.geomhelper.rotationAtShapeOffset(shape, float(pos) * scale)
                cands.append(
                    SpawnPoint(
                        lane.getID(),
                        eid,
                        round(float(pos), 2),
                        round(x, 2),
                        round(y, 2),
                        round(90.0 - math.degrees(ang), 2) % 360,
                    )
                )
    # spread evenly, then keep points at least MIN_SPACING_M apart on the same lane
    if len(cands) < count:
        raise ConfigError(
            f"network {network.path.name!r} has room for only {len(cands)} spawn "
            f"points; {count} were asked for"
        )
    idx = np.unique(np.linspace(0, len(cands) - 1, count).round().astype(int))
    chosen = [cands[i] for i in idx]
    for a, b in zip(chosen, chosen[1:], strict=False):
        if a.lane == b.lane and b.pos - a.pos < MIN_SPACING_M:
            raise ConfigError(
                f"network {network.path.name!r} is too small for {count} spawn "
                f"points {MIN_SPACING_M} m apart"
            )
    return chosen


def evaluation_routes(
    network: RoadNetwork,
    points: list[SpawnPoint],
    count: int,
    seed: int,
    min_m: float,
    max_m: float,
) -> list[EvalRoute]:
    """``count`` spawn-point pairs whose route length lies in [min_m, max_m]."""
    rng = np.random.default_rng(seed)
    routes: list[EvalRoute] = []
    used: set[tuple[int, int]] = set()
    for _ in range(20000):
        if len(routes) == count:
            break
        i, j = (int(v) for v in rng.choice(len(points), size=2, replace=False))
        a, b = points[i], points[j]
        if a.edge == b.edge or (i, j) in used:
            continue
        used.add((i, j))
        edges = network.shortest_path(a.edge, b.edge)
        if not edges:
            continue
        line = network.route_centerline(edges, a.lane, a.pos, b.lane, b.pos)
        if min_m <= line.length <= max_m:
            routes.append(EvalRoute(i, j, tuple(edges), round(line.length, 2)))
    if len(routes) < count:
        raise ConfigError(
            f"network {network.path.name!r}: found only {len(routes)} routes of "
            f"{min_m}-{max_m} m; {count} were asked for"
        )
    return routes


def write_json(path: Path, payload: object) -> None:
    """Write JSON atomically (write a sibling file, then rename)."""
    write_text(path, json.dumps(payload, indent=1) + "\n")


def save_points(path: Path, points: list[SpawnPoint]) -> None:
    write_json(path, [asdict(p) for p in points])


def save_routes(path: Path, routes: list[EvalRoute]) -> None:
    write_json(path, [asdict(r) for r in routes])


def load_points(path: Path) -> list[SpawnPoint]:
    try:
        return [SpawnPoint(**p) for p in json.loads(Path(path).read_text())]
    except FileNotFoundError:
        raise ConfigError(
            f"spawn-point file {str(path)!r} does not exist; "
            "run `drivevlm-sumo make-nets` to build it"
        ) from None
    except (TypeError, json.JSONDecodeError) as exc:
        raise ConfigError(f"spawn-point file {str(path)!r} is malformed: {exc}") from None


def check_points(path: Path, points: list[SpawnPoint], routes: list[EvalRoute], network) -> None:
    """Spawn points and routes that fit the network, or a ConfigError naming the file and
    the first point or route that does not (an empty file, a lane or edge the net lacks)."""
    if not points:
        raise ConfigError(
            f"spawn-point file {str(path)!r} holds no spawn points; "
            "run `drivevlm-sumo make-nets` to rebuild it"
        )
    net = network.net
    for i, p in enumerate(points):
        lanes = {ln.getID() for ln in net.getEdge(p.edge).getLanes()} if net.hasEdge(p.edge) else ()
        if p.lane not in lanes:
            raise ConfigError(
                f"spawn-point file {str(path)!r}: point {i} is on lane {p.lane!r}, which "
                f"{network.path.name} lacks; rebuild it with `drivevlm-sumo make-nets`"
            )
    for i, r in enumerate(routes):
        bad = [e for e in r.edges if not net.hasEdge(e)]
        if bad or not 0 <= r.start < len(points) or not 0 <= r.end < len(points):
            raise ConfigError(
                f"route {i} does not fit the network and its spawn points "
                f"(unknown edges {bad[:3]}, start {r.start}, end {r.end}); rebuild with make-nets"
            )


def load_routes(path: Path) -> list[EvalRoute]:
    try:
        raw = json.loads(Path(path).read_text())
        return [EvalRoute(r["start"], r["end"], tuple(r["edges"]), r["length_m"]) for r in raw]
    except FileNotFoundError:
        raise ConfigError(
            f"route file {str(path)!r} does not exist; run `drivevlm-sumo make-nets` to build it"
        ) from None
    except (KeyError, TypeError, json.JSONDecodeError) as exc:
        raise ConfigError(f"route file {str(path)!r} is malformed: {exc}") from None
