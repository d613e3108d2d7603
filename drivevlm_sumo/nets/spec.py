"""Town source specs: a small YAML description of nodes and roads, built into a SUMO network.

A spec lists nodes (``id: [x, y]`` or ``[x, y, z]``), roads between them (two-way unless
``oneway``), optional roundabouts (a centre, a radius and the ring's nodes with their
angles), the signalised nodes, and how many spawn points and evaluation routes the built
town gets. :func:`build_net` writes SUMO plain-XML files and runs ``netconvert`` with a fixed
option set, so the same spec always gives the same network.
"""

from __future__ import annotations

import math
import subprocess
import tempfile
import xml.etree.ElementTree as ET
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from drivevlm_sumo.errors import ConfigError, check_keys, read_yaml


@dataclass(frozen=True)
class RoadSpec:
    """One road between two nodes. Two-way roads become two SUMO edges."""

    src: str
    dst: str
    lanes: int
    speed_kmh: float
    oneway: bool = False
    sidewalk: bool = True
    priority: int = 1
    shape: tuple[tuple[float, ...], ...] = ()
    back_lanes: int | None = None  # lanes of the reverse direction, when they differ
    disallow: str = ""  # SUMO vehicle classes kept off this road


@dataclass(frozen=True)
class RoundaboutSpec:
    center: tuple[float, float]
    radius: float
    nodes: tuple[tuple[str, float], ...]  # (node id, angle in degrees, CCW from east)
    lanes: int = 1
    speed_kmh: float = 25.0


@dataclass(frozen=True)
class TownSpec:
    """A parsed town source spec (see the module docstring for the YAML layout)."""

    name: str
    description: str
    nodes: dict[str, tuple[float, float, float]]
    roads: tuple[RoadSpec, ...]
    traffic_lights: tuple[str, ...] = ()
    roundabouts: tuple[RoundaboutSpec, ...] = ()
    spawn_points: int = 60
    routes: int = 10
    route_min_m: float = 150.0
    route_max_m: float = 500.0
    lane_width_m: float = 3.5
    sidewalk_width_m: float = 2.0
    seed: int = 0
    character: dict[str, Any] = field(default_factory=dict)
    # bends as their own edges with a speed limit SUMO drivers keep (see _bend_speed_kmh);
    # False: the arcs are part of the roads' edges, driven at the roads' limits
    bend_speeds: bool = False


def _num(value: Any, where: str) -> float:
    if isinstance(value, bool) or not isinstance(value, int | float):
        raise ConfigError(f"{where}: expected a number, got {value!r}")
    return float(value)


def parse_spec(data: dict[str, Any], source: str = "<spec>") -> TownSpec:
    """Validate a spec dictionary (as loaded from YAML) into a :class:`TownSpec`."""
    if not isinstance(data, dict):
        raise ConfigError(f"{source}: a town spec must be a mapping, got {type(data).__name__}")
    allowed = {
        "name",
        "description",
        "nodes",
        "roads",
        "traffic_lights",
        "roundabouts",
        "spawn_points",
        "routes",
        "route_min_m",
        "route_max_m",
        "lane_width_m",
        "sidewalk_width_m",
        "seed",
        "defaults",
        "character",
        "bend_speeds",
    }
    check_keys(data, allowed, "key", source)
    for key in ("name", "nodes", "roads"):
        if key not in data:
            raise ConfigError(f"{source}: missing required key {key!r}")
    defaults = {"lanes": 1, "speed_kmh": 30.0, "sidewalk": True, **(data.get("defaults") or {})}

    nodes: dict[str, tuple[float, float, float]] = {}
    for nid, xy in (data["nodes"] or {}).items():
        if not isinstance(xy, list | tuple) or len(xy) not in (2, 3):
            raise ConfigError(f"{source}: node {nid!r} must be [x, y] or [x, y, z], got {xy!r}")
        coords = [_num(v, f"{source}: node {nid!r}") for v in xy]
        nodes[str(nid)] = (coords[0], coords[1], coords[2] if len(coords) == 3 else 0.0)

    roundabouts = []
    for i, rb in enumerate(data.get("roundabouts") or []):
        where = f"{source}: roundabouts[{i}]"
        cx, cy = (_num(v, where) for v in rb["center"])
        radius = _num(rb["radius"], where)
        ring = tuple((str(n), _num(a, where)) for n, a in rb["nodes"])
        for nid, ang in ring:
            nodes[nid] = (
                cx + radius * math.cos(math.radians(ang)),
                cy + radius * math.sin(math.radians(ang)),
                0.0,
            )
        roundabouts.append(
            RoundaboutSpec(
                (cx, cy), radius, ring, int(rb.get("lanes", 1)), float(rb.get("speed_kmh", 25.0))
            )
        )

    roads = []
    for i, road in enumerate(data["roads"] or []):
        where = f"{source}: roads[{i}]"
        if isinstance(road, list | tuple):
            road = {"from": road[0], "to": road[1]}
        for end in ("from", "to"):
            if str(road.get(end)) not in nodes:
                raise ConfigError(
                    f"{where}: unknown node {road.get(end)!r} in {end!r}; "
                    f"known nodes: {sorted(nodes)}"
                )
        lanes = int(road.get("lanes", defaults["lanes"]))
        if lanes < 1:
            raise ConfigError(f"{where}: lanes must be >= 1, got {lanes}")
        shape = tuple(tuple(_num(v, where) for v in p) for p in road.get("shape", ()))
        roads.append(
            RoadSpec(
                src=str(road["from"]),
                dst=str(road["to"]),
                lanes=lanes,
                speed_kmh=_num(road.get("speed_kmh", defaults["speed_kmh"]), where),
                oneway=bool(road.get("oneway", False)),
                sidewalk=bool(road.get("sidewalk", defaults["sidewalk"])),
                priority=int(road.get("priority", 1)),
                shape=shape,
                back_lanes=road.get("back_lanes"),
                disallow=str(road.get("disallow", "")),
            )
        )
    for tl in data.get("traffic_lights") or []:
        if str(tl) not in nodes:
            raise ConfigError(f"{source}: traffic light at unknown node {tl!r}")
    return TownSpec(
        name=str(data["name"]),
        description=str(data.get("description", "")),
        nodes=nodes,
        roads=tuple(roads),
        traffic_lights=tuple(str(t) for t in data.get("traffic_lights") or []),
        roundabouts=tuple(roundabouts),
        spawn_points=int(data.get("spawn_points", 60)),
        routes=int(data.get("routes", 10)),
        route_min_m=float(data.get("route_min_m", 150.0)),
        route_max_m=float(data.get("route_max_m", 500.0)),
        lane_width_m=float(data.get("lane_width_m", 3.5)),
        sidewalk_width_m=float(data.get("sidewalk_width_m", 2.0)),
        seed=int(data.get("seed", 0)),
        character=dict(data.get("character") or {}),
        bend_speeds=bool(data.get("bend_speeds", False)),
    )


def load_spec(path: str | Path) -> TownSpec:
    path = Path(path)
    return parse_spec(read_yaml(path, "town spec"), str(path))


def _arc(center: tuple[float, float], radius: float, a0: float, a1: float) -> list[tuple]:
    """Interior points of a counter-clockwise arc from angle a0 to a1 (degrees)."""
    if a1 <= a0:
        a1 += 360.0
    n = max(2, int((a1 - a0) / 10))
    pts = []
    for k in range(1, n):
        a = math.radians(a0 + (a1 - a0) * k / n)
        pts.append((center[0] + radius * math.cos(a), center[1] + radius * math.sin(a)))
    return pts


BEND_RADIUS_M = 14.0  # corners of two-road nodes are rounded into arcs of this radius


@dataclass(frozen=True)
class Bend:
    """The rounded corner at a node where exactly two roads meet."""

    node: str
    p: str  # the two neighbours, sorted
    q: str
    points: tuple[tuple[float, float], ...]  # the arc from the p side to the q side
    radius: float


def _fillets(
    spec: TownSpec,
) -> tuple[
    dict[str, tuple[float, float, float]], dict[tuple[str, str], list[tuple]], dict[str, Bend]
]:
    """Round the corners where exactly two straight roads meet.

    netconvert would join them at a sharp corner with a tiny turning radius. Instead the
    node moves to the middle of a tangent arc and each road gets its half of the arc as
    shape points. Returns moved nodes and, per (edge end node, other node), arc points
    ordered from the node outwards.
    """
    neighbours: dict[str, set[str]] = {n: set() for n in spec.nodes}
    shaped: set[str] = set()
    for road in spec.roads:
        neighbours[road.src].add(road.dst)
        neighbours[road.dst].add(road.src)
        if road.shape:
            shaped |= {road.src, road.dst}
    ring = {n for rb in spec.roundabouts for n, _ in rb.nodes}
    moved: dict[str, tuple[float, float, float]] = {}
    arcs: dict[tuple[str, str], list[tuple]] = {}
    bends: dict[str, Bend] = {}
    for nid, nbrs in neighbours.items():
        if len(nbrs) != 2 or nid in shaped or nid in ring or nid in spec.traffic_lights:
            continue
        p_id, q_id = sorted(nbrs)
        n = spec.nodes[nid]
        p, q = spec.nodes[p_id], spec.nodes[q_id]
        u1 = ((n[0] - p[0]), (n[1] - p[1]))
        u2 = ((q[0] - n[0]), (q[1] - n[1]))
        l1, l2 = math.hypot(*u1), math.hypot(*u2)
        u1, u2 = (u1[0] / l1, u1[1] / l1), (u2[0] / l2, u2[1] / l2)
        cross = u1[0] * u2[1] - u1[1] * u2[0]
        theta = math.atan2(cross, u1[0] * u2[0] + u1[1] * u2[1])
        if abs(theta) < math.radians(10):
            continue
        t = min(BEND_RADIUS_M * math.tan(abs(theta) / 2), 0.4 * min(l1, l2))
        radius = t / math.tan(abs(theta) / 2)
        t1 = (n[0] - u1[0] * t, n[1] - u1[1] * t)
        side = 1.0 if theta > 0 else -1.0  # centre to the left on a left turn
        c = (t1[0] - u1[1] * radius * side, t1[1] + u1[0] * radius * side)
        a0 = math.atan2(t1[1] - c[1], t1[0] - c[0])
        pts = [
            (
                c[0] + radius * math.cos(a0 + theta * k / 8),
                c[1] + radius * math.sin(a0 + theta * k / 8),
            )
            for k in range(9)
        ]
        moved[nid] = (pts[4][0], pts[4][1], n[2])
        arcs[(nid, p_id)] = list(reversed(pts[:4]))  # from the node back towards p
        arcs[(nid, q_id)] = pts[5:]  # from the node on towards q
        bends[nid] = Bend(nid, p_id, q_id, tuple(pts), radius)
    return moved, arcs, bends


# the lateral acceleration bends are limited to: the value netconvert's
# --junctions.limit-turn-speed applies to turns inside junctions (its default), so that
# bends between junctions and turns through them share one limit
BEND_LATERAL_ACCEL = 5.5


def _bend_speed_kmh(radius_m: float, lanes: int, lane_width_m: float, limit_kmh: float) -> float:
    """The road's limit, or what its tightest lane takes at ``BEND_LATERAL_ACCEL``."""
    tightest = max(radius_m - lanes * lane_width_m, 3.0)
    return min(limit_kmh, 3.6 * math.sqrt(BEND_LATERAL_ACCEL * tightest))


def _min_radius(points: list[tuple]) -> float:
    """The smallest radius along a polyline, each over at least 6 m of it."""
    best = math.inf
    segs = [
        (math.atan2(b[1] - a[1], b[0] - a[0]), math.hypot(b[0] - a[0], b[1] - a[1]))
        for a, b in zip(points, points[1:], strict=False)
        if math.hypot(b[0] - a[0], b[1] - a[1]) > 0.01
    ]
    for i in range(len(segs)):
        turn = dist = 0.0
        for j in range(i + 1, len(segs)):
            turn += (segs[j][0] - segs[j - 1][0] + math.pi) % (2 * math.pi) - math.pi
            dist += 0.5 * (segs[j - 1][1] + segs[j][1])
            if dist >= 6.0:
                if abs(turn) > 1e-3:
                    best = min(best, dist / abs(turn))
                break
    return best


def _add_bend_edges(spec: TownSpec, bends: dict[str, Bend], add_edge) -> None:
    """Per bend and direction an edge ``<node>.<from>.<to>`` along the arc, at the speed its
    tightest lane takes (``_bend_speed_kmh``); the roads it joins keep their ids."""
    roads = {}
    for road in spec.roads:
        roads[(road.src, road.dst)] = (road, road.lanes)
        if not road.oneway:
            roads[(road.dst, road.src)] = (road, road.back_lanes or road.lanes)
    for b in bends.values():
        for a, c, pts in ((b.p, b.q, b.points), (b.q, b.p, tuple(reversed(b.points)))):
            if (a, b.node) not in roads or (b.node, c) not in roads:
                continue  # a one-way corner: no road leads this way
            into, lanes = roads[(a, b.node)]
            out, _ = roads[(b.node, c)]
            limit = min(into.speed_kmh, out.speed_kmh)
            add_edge(
                f"{b.node}.{a}.{c}",
                f"{b.node}.{a}",
                f"{b.node}.{c}",
                lanes,
                _bend_speed_kmh(b.radius, lanes, spec.lane_width_m, limit),
                into.sidewalk and out.sidewalk,
                into.priority,
                list(pts[1:-1]),
                into.disallow,
            )


def write_plain_xml(spec: TownSpec, out_dir: Path) -> tuple[Path, Path]:
    """Write ``.nod.xml`` and ``.edg.xml`` for ``spec`` into ``out_dir``."""
    moved, arcs, bends = _fillets(spec)
    spec_nodes = {**spec.nodes, **moved}
    if spec.bend_speeds:  # each bend its own edge between nodes at the arc's two ends
        arcs = {}
        for b in bends.values():
            del spec_nodes[b.node]
            z = spec.nodes[b.node][2]
            spec_nodes[f"{b.node}.{b.p}"] = (*b.points[0], z)
            spec_nodes[f"{b.node}.{b.q}"] = (*b.points[-1], z)

    def end(node: str, other: str) -> str:
        """The network node where the road from ``node`` towards ``other`` begins."""
        return f"{node}.{other}" if spec.bend_speeds and node in bends else node

    nodes = ET.Element("nodes")
    for nid in sorted(spec_nodes):
        x, y, z = spec_nodes[nid]
        kind = "traffic_light" if nid in spec.traffic_lights else "priority"
        attrs = {
            "id": nid,
            "x": f"{x:.2f}",
            "y": f"{y:.2f}",
            "type": kind,
            "radius": f"{JUNCTION_RADIUS_M:.1f}",
        }
        if z:
            attrs["z"] = f"{z:.2f}"
        ET.SubElement(nodes, "node", attrs)

    edges = ET.Element("edges")

    def add_edge(
        eid: str,
        src: str,
        dst: str,
        lanes: int,
        speed_kmh: float,
        sidewalk: bool,
        priority: int,
        shape: list[tuple] | None,
        disallow: str = "",
    ) -> None:
        attrs = {
            "id": eid,
            "from": src,
            "to": dst,
            "numLanes": str(lanes),
            "speed": f"{speed_kmh / 3.6:.3f}",
            "priority": str(priority),
            "width": f"{spec.lane_width_m:.2f}",
        }
        if disallow:
            attrs["disallow"] = disallow
        if sidewalk:
            attrs["sidewalkWidth"] = f"{spec.sidewalk_width_m:.2f}"
        if spec.bend_speeds and shape:  # a shaped road at what its tightest curve takes
            pts = [spec_nodes[src][:2], *(p[:2] for p in shape), spec_nodes[dst][:2]]
            limit = _bend_speed_kmh(_min_radius(pts), lanes, spec.lane_width_m, speed_kmh)
            attrs["speed"] = f"{limit / 3.6:.3f}"
        head = arcs.get((src, dst), [])
        tail = list(reversed(arcs.get((dst, src), [])))
        if shape or head or tail:
            if shape and any(len(p) == 3 for p in shape):  # elevated road: keep z everywhere
                pts = [
                    spec_nodes[src],
                    *(tuple(p) + (0.0,) * (3 - len(p)) for p in shape),
                    spec_nodes[dst],
                ]
            else:
                pts = [spec_nodes[src][:2], *head, *(shape or []), *tail, spec_nodes[dst][:2]]
            attrs["shape"] = " ".join(",".join(f"{v:.2f}" for v in p) for p in pts)
        ET.SubElement(edges, "edge", attrs)

    for road in spec.roads:
        shape = list(road.shape) or None
        add_edge(
            f"{road.src}_{road.dst}",
            end(road.src, road.dst),
            end(road.dst, road.src),
            road.lanes,
            road.speed_kmh,
            road.sidewalk,
            road.priority,
            shape,
            road.disallow,
        )
        if not road.oneway:
            back = list(reversed(shape)) if shape else None
            add_edge(
                f"{road.dst}_{road.src}",
                end(road.dst, road.src),
                end(road.src, road.dst),
                road.back_lanes or road.lanes,
                road.speed_kmh,
                road.sidewalk,
                road.priority,
                back,
                road.disallow,
            )
    if spec.bend_speeds:
        _add_bend_edges(spec, bends, add_edge)
    for rb in spec.roundabouts:
        ring_edges = []
        for k, (nid, ang) in enumerate(rb.nodes):
            nxt, nang = rb.nodes[(k + 1) % len(rb.nodes)]
            eid = f"{nid}_{nxt}"
            ring_edges.append(eid)
            add_edge(
                eid,
                nid,
                nxt,
                rb.lanes,
                rb.speed_kmh,
                True,
                3,
                _arc(rb.center, rb.radius, ang, nang),
            )
        ET.SubElement(
            edges,
            "roundabout",
            {"nodes": " ".join(n for n, _ in rb.nodes), "edges": " ".join(ring_edges)},
        )

    out_dir.mkdir(parents=True, exist_ok=True)
    nod = out_dir / f"{spec.name}.nod.xml"
    edg = out_dir / f"{spec.name}.edg.xml"
    for tree, path in ((nodes, nod), (edges, edg)):
        ET.indent(tree)
        ET.ElementTree(tree).write(path, encoding="utf-8", xml_declaration=True)
    return nod, edg


JUNCTION_RADIUS_M = 9.0  # kerb radius: turns an ego can take without mounting the kerb
NETCONVERT_OPTIONS = (
    "--crossings.guess",
    "true",
    "--walkingareas",
    "true",
    "--no-turnarounds",
    "true",
    "--junctions.corner-detail",
    "5",
    "--junctions.small-radius",
    "9",
    "--default.junctions.radius",
    "9",
    "--tls.default-type",
    "static",
    "--offset.disable-normalization",
    "true",
    "--geometry.remove",
    "false",
    "--no-warnings",
    "true",
)


def netconvert_binary() -> str:
    import sumo

    return str(Path(sumo.SUMO_HOME) / "bin" / "netconvert")


def build_net(spec: TownSpec, net_path: Path) -> Path:
    """Build ``net_path`` from ``spec`` with netconvert; strips the run-specific header."""
    with tempfile.TemporaryDirectory() as tmp:
        nod, edg = write_plain_xml(spec, Path(tmp))
        raw = Path(tmp) / "out.net.xml"
        cmd = [
            netconvert_binary(),
            "-n",
            str(nod),
            "-e",
            str(edg),
            "-o",
            str(raw),
            *NETCONVERT_OPTIONS,
        ]
        res = subprocess.run(cmd, capture_output=True, text=True)
        if res.returncode != 0:
            raise ConfigError(f"netconvert failed for town {spec.name!r}: {res.stderr.strip()}")
        text = raw.read_text()
    # netconvert writes the date and its input paths into a leading comment: drop it so
    # that the built file depends on the spec alone.
    if text.lstrip().startswith("<?xml"):
        head, _, rest = text.partition("?>")
        head += "?>"
    else:
        head, rest = "", text
    rest = rest.lstrip()
    if rest.startswith("<!--"):
        rest = rest[rest.index("-->") + 3 :].lstrip()
    net_path.parent.mkdir(parents=True, exist_ok=True)
    tmp_out = net_path.with_suffix(".tmp")
    tmp_out.write_text(f"{head}\n{rest}")
    tmp_out.replace(net_path)
    return net_path
