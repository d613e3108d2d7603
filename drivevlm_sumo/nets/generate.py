"""Town-like networks for generalization studies: grid, radial and random layouts.

Each generator returns a town spec dictionary (the same YAML layout as the built-in towns),
so a generated town is built, stored and reproduced exactly like town01 … town05.
"""

from __future__ import annotations

import inspect
import math

import numpy as np

from drivevlm_sumo.errors import ConfigError, check_keys, unknown_choice

GENERATORS = ("grid", "radial", "random")


def _base(name: str, kind: str, seed: int, lanes: int, speed_kmh: float) -> dict:
    return {
        "name": name,
        "description": f"generated {kind} town (seed {seed})",
        "defaults": {"lanes": lanes, "speed_kmh": speed_kmh, "sidewalk": True},
        "spawn_points": 60,
        "routes": 10,
        "seed": seed,
        "nodes": {},
        "traffic_lights": [],
        "roads": [],
    }


def grid_spec(
    name: str,
    rows: int = 4,
    cols: int = 4,
    block_m: float = 100.0,
    lanes: int = 1,
    seed: int = 0,
    speed_kmh: float = 30.0,
) -> dict:
    """A rows x cols grid of cross junctions, signalised where four roads meet."""
    if rows < 2 or cols < 2:
        raise ConfigError(f"grid needs at least 2 x 2 nodes, got {rows} x {cols}")
    spec = _base(name, "grid", seed, lanes, speed_kmh)
    for i in range(cols):
        for j in range(rows):
            nid = f"n{i}_{j}"
            spec["nodes"][nid] = [i * block_m, j * block_m]
            if 0 < i < cols - 1 and 0 < j < rows - 1:
                spec["traffic_lights"].append(nid)
            if i + 1 < cols:
                spec["roads"].append({"from": nid, "to": f"n{i + 1}_{j}"})
            if j + 1 < rows:
                spec["roads"].append({"from": nid, "to": f"n{i}_{j + 1}"})
    return spec


def radial_spec(
    name: str,
    arms: int = 6,
    rings: int = 2,
    ring_m: float = 90.0,
    lanes: int = 1,
    seed: int = 0,
    speed_kmh: float = 30.0,
) -> dict:
    """A centre junction with ``arms`` spokes crossed by ``rings`` ring roads."""
    if not 3 <= arms <= 8 or rings < 1:
        raise ConfigError(f"radial needs 3..8 arms and >= 1 ring, got {arms} arms, {rings} rings")
    spec = _base(name, "radial", seed, lanes, speed_kmh)
    spec["nodes"]["c"] = [0.0, 0.0]
    spec["traffic_lights"].append("c")
    for r in range(1, rings + 1):
        for a in range(arms):
            ang = 2 * math.pi * a / arms
            nid = f"r{r}_{a}"
            spec["nodes"][nid] = [
                round(r * ring_m * math.cos(ang), 2),
                round(r * ring_m * math.sin(ang), 2),
            ]
            inner = "c" if r == 1 else f"r{r - 1}_{a}"
            spec["roads"].append({"from": inner, "to": nid})
            spec["roads"].append({"from": nid, "to": f"r{r}_{(a + 1) % arms}"})
    return spec


def random_spec(
    name: str,
    rows: int = 4,
    cols: int = 4,
    block_m: float = 100.0,
    lanes: int = 1,
    seed: int = 0,
    speed_kmh: float = 30.0,
    drop: float = 0.2,
) -> dict:
    """A jittered grid with a share ``drop`` of its roads removed (kept connected)."""
    rng = np.random.default_rng(seed)
    spec = grid_spec(name, rows, cols, block_m, lanes, seed, speed_kmh)
    spec["description"] = f"generated random town (seed {seed})"
    for nid, (x, y) in spec["nodes"].items():
        jx, jy = rng.uniform(-0.2, 0.2, size=2) * block_m
        spec["nodes"][nid] = [round(float(x + jx), 2), round(float(y + jy), 2)]
    roads = list(spec["roads"])
    for k in rng.permutation(len(roads)):
        if len(roads) <= len(spec["nodes"]) or rng.random() > drop * 2:
            continue
        trial = [r for r in roads if r is not spec["roads"][k]]
        if _connected(spec["nodes"], trial) and _min_degree(spec["nodes"], trial) >= 2:
            roads = trial
    spec["roads"] = roads
    degree = _degrees(spec["nodes"], roads)
    spec["traffic_lights"] = [n for n in spec["traffic_lights"] if degree[n] >= 4]
    return spec


def _degrees(nodes: dict, roads: list) -> dict[str, int]:
    deg = dict.fromkeys(nodes, 0)
    for r in roads:
        deg[r["from"]] += 1
        deg[r["to"]] += 1
    return deg


def _min_degree(nodes: dict, roads: list) -> int:
    return min(_degrees(nodes, roads).values())


def _connected(nodes: dict, roads: list) -> bool:
    adj: dict[str, set[str]] = {n: set() for n in nodes}
    for r in roads:
        adj[r["from"]].add(r["to"])
        adj[r["to"]].add(r["from"])
    start = next(iter(nodes))
    seen, stack = {start}, [start]
    while stack:
        for m in adj[stack.pop()] - seen:
            seen.add(m)
            stack.append(m)
    return len(seen) == len(nodes)


def generate_spec(kind: str, name: str, seed: int = 0, **params) -> dict:
    """A spec dict from the generator ``kind`` (grid | radial | random). ``params`` that are
    None take the generator's defaults; one the generator does not take is refused."""
    makers = {"grid": grid_spec, "radial": radial_spec, "random": random_spec}
    if kind not in makers:
        raise unknown_choice("generator", kind, GENERATORS)
    params = {k: v for k, v in params.items() if v is not None}
    taken = set(inspect.signature(makers[kind]).parameters) - {"name", "seed"}
    check_keys(params, taken, f"{kind} generator option")
    return makers[kind](name, seed=seed, **params)
