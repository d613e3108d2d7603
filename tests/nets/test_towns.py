"""The five towns: each loads, has its CARLA character, spawn points and routes."""

from __future__ import annotations

import numpy as np
import pytest
from shapely.geometry import LineString

from drivevlm_sumo.nets.geometry import RoadNetwork, resample
from drivevlm_sumo.nets.registry import TOWNS, town_files


def load(town: str) -> RoadNetwork:
    return RoadNetwork(town_files(town).net)


def arms(node) -> int:
    """Distinct neighbouring nodes joined to ``node`` by car roads."""

    def road(e) -> bool:
        return not e.getFunction() and e.allows("passenger")

    nbrs = {e.getToNode().getID() for e in node.getOutgoing() if road(e)}
    nbrs |= {e.getFromNode().getID() for e in node.getIncoming() if road(e)}
    nbrs.discard(node.getID())
    return len(nbrs)


def car_lanes(edge) -> int:
    return sum(1 for lane in edge.getLanes() if lane.allows("passenger"))


def junction_arms(net) -> list[int]:
    return [arms(n) for n in net.net.getNodes() if arms(n) >= 3]


@pytest.mark.parametrize("town", TOWNS)
def test_every_town_has_sidewalks_crossings_lights_and_routes(town):
    net = load(town)
    edges = net.net.getEdges(withInternal=True)
    assert any(e.getFunction() == "crossing" for e in edges), "no crosswalks"
    assert any(e.getFunction() == "walkingarea" for e in edges)
    sidewalks = [
        ln
        for e in net.net.getEdges()
        for ln in e.getLanes()
        if ln.allows("pedestrian") and not ln.allows("passenger")
    ]
    assert len(sidewalks) > 10
    assert net.net.getTrafficLights(), "no traffic lights"
    files = town_files(town)
    points, routes = files.load_points(), files.load_routes()
    assert len(points) >= 50
    assert len(routes) == 10
    for r in routes:
        a, b = points[r.start], points[r.end]
        line = net.route_centerline(list(r.edges), a.lane, a.pos, b.lane, b.pos)
        assert 150.0 <= line.length <= 500.0
        assert abs(line.length - r.length_m) < 0.05


@pytest.mark.parametrize("town", TOWNS)
def test_right_hand_traffic(town):
    """Every driving lane lies to the right of its edge's centre line."""
    net = load(town)
    for edge in net.drivable_edges():
        centre = np.array(edge.getRawShape())[:, :2]
        lane = np.array(net.driving_lane(edge).getShape())[:, :2]
        mid = lane[len(lane) // 2] if len(lane) > 2 else lane.mean(axis=0)
        k = int(np.argmin(np.linalg.norm(centre[:-1] - mid, axis=1)))
        d = centre[k + 1] - centre[k]
        rel = mid - centre[k]
        assert d[0] * rel[1] - d[1] * rel[0] < 0, edge.getID()


def test_town01_small_t_junctions_one_lane_each_way():
    net = load("town01")
    xmin, ymin, xmax, ymax = net.net.getBoundary()
    assert 370 < xmax - xmin < 440 and 300 < ymax - ymin < 360
    assert set(junction_arms(net)) == {3}
    assert {car_lanes(e) for e in net.drivable_edges()} == {1}


def test_town02_compact_t_junctions_and_101_spawn_points():
    net = load("town02")
    xmin, ymin, xmax, ymax = net.net.getBoundary()
    assert 180 < xmax - xmin < 230 and 180 < ymax - ymin < 230
    assert set(junction_arms(net)) == {3}
    assert {car_lanes(e) for e in net.drivable_edges()} == {1}
    assert len(town_files("town02").load_points()) == 101
    assert len(net.net.getTrafficLights()) >= 2


def test_town03_roundabout_five_arm_junction_and_two_lane_arterials():
    net = load("town03")
    assert len(net.net.getRoundabouts()) >= 1
    assert max(junction_arms(net)) >= 5
    assert any(car_lanes(e) == 2 for e in net.drivable_edges())


def test_town03_two_lane_roundabout_multi_lane_signalised_cross_and_a_tunnel():
    net = load("town03")
    ring = [net.net.getEdge(e) for r in net.net.getRoundabouts() for e in r.getEdges()]
    assert ring and all(car_lanes(e) == 2 and e.getLength() > 10.0 for e in ring)
    signalised_cross = [
        n
        for n in net.net.getNodes()
        if n.getType() == "traffic_light"
        and arms(n) == 4
        and all(car_lanes(e) >= 2 for e in n.getIncoming() if not e.getID().startswith(":"))
    ]
    assert signalised_cross
    crossings = _grade_separated(net)
    # a tunnel: the lower road runs below ground where the two cross
    assert any(min(za, zb) <= -4.0 for _, _, za, zb in crossings), crossings


def test_town04_divided_figure_eight_with_an_overpass_merge_lanes_and_ramps_into_a_town():
    net = load("town04")
    highway = [e for e in net.drivable_edges() if car_lanes(e) >= 3 and e.getSpeed() >= 75 / 3.6]
    assert len(highway) >= 8
    ids = {e.getID() for e in highway}
    # divided: each carriageway is one-way (no highway edge has a reverse twin)
    pairs = {(e.getFromNode().getID(), e.getToNode().getID()) for e in highway}
    assert not any((b, a) in pairs for a, b in pairs)
    # each carriageway is a closed loop of highway edges (a figure-8 traversed one way)
    start = highway[0]
    seen, e = set(), start
    while e.getID() not in seen:
        seen.add(e.getID())
        nxt = [o for o in e.getOutgoing() if o.getID() in ids]
        assert nxt, f"highway breaks after {e.getID()}"
        e = nxt[0]
    assert e is start and len(seen) >= 4
    # highway-radius curves: no highway lane bends tighter than 150 m (circles through
    # points 20 m apart, the lane's ends, where lanes are added or dropped, left out)
    for e in highway:
        pts = resample(np.array(net.driving_lane(e).getShape()), 20.0)[1:-1]
        for a, b, c in zip(pts[:-2], pts[1:-1], pts[2:], strict=True):
            ab, bc, ca = np.linalg.norm(b - a), np.linalg.norm(c - b), np.linalg.norm(a - c)
            u, v = b - a, c - a
            area = abs(u[0] * v[1] - u[1] * v[0]) / 2
            if area > 1e-3:
                assert ab * bc * ca / (4 * area) > 150.0, e.getID()
    # the figure-8 crosses itself on an overpass
    assert any(e in ids and o in ids for e, o, _, _ in _grade_separated(net))
    # merge lanes: a 4-lane stretch where an on-ramp joins, dropping back to 3
    merges = [
        e
        for e in net.drivable_edges()
        if car_lanes(e) == 4
        and any(car_lanes(i) == 1 for i in e.getFromNode().getIncoming())
        and all(car_lanes(o) == 3 for o in e.getOutgoing())
    ]
    assert len(merges) == 2
    highway_nodes = {n.getID() for e in highway for n in (e.getFromNode(), e.getToNode())}
    ramps = [
        e
        for e in net.drivable_edges()
        if car_lanes(e) == 1
        and e.getID() not in ids
        and (e.getFromNode().getID() in highway_nodes) != (e.getToNode().getID() in highway_nodes)
    ]
    assert len(ramps) >= 4
    assert any(arms(n) >= 3 and n.getID() not in highway_nodes for n in net.net.getNodes())


def _grade_separated(net) -> list[tuple]:
    """Pairs of driving lanes that cross in plan, without a common node, 4 m+ apart in z:
    (edge, edge, z of one, z of the other) where they cross."""
    lanes = [(e, net.driving_lane(e)) for e in net.drivable_edges()]
    found = []
    for i, (e, a) in enumerate(lanes):
        for o, b in lanes[i + 1 :]:
            if {e.getFromNode(), e.getToNode()} & {o.getFromNode(), o.getToNode()}:
                continue
            la, lb = LineString(a.getShape3D()), LineString(b.getShape3D())
            hit = la.intersection(lb) if la.crosses(lb) else None
            if hit is None or hit.is_empty:
                continue
            p = hit if hit.geom_type == "Point" else list(hit.geoms)[0]
            za = la.interpolate(la.project(p)).z
            zb = lb.interpolate(lb.project(p)).z
            if abs(za - zb) >= 4.0:
                found.append((e.getID(), o.getID(), za, zb))
    return found


def test_town05_grid_with_multi_lane_cross_junctions_and_a_bridge():
    net = load("town05")
    assert junction_arms(net).count(4) >= 4
    assert {2, 3} <= {car_lanes(e) for e in net.drivable_edges()}
    assert _grade_separated(net), "no road crosses over another one"


def _corner_speeds(net_path, route: list[str], corner_xy, seconds: float = 60.0) -> list[float]:
    """A SUMO car (speed factor 1) driven along ``route``: its speeds within 6 m of the
    corner ``corner_xy``."""
    import libsumo

    from drivevlm_sumo.sim.simulation import VTYPES

    libsumo.start(
        [
            "sumo",
            "-n",
            str(net_path),
            "--additional-files",
            str(VTYPES),
            "--step-length",
            "0.1",
            "--no-step-log",
            "true",
            "--no-warnings",
            "true",
        ]
    )
    try:
        libsumo.route.add("r", route)
        libsumo.vehicle.add("c", "r", typeID="car", departSpeed="max")
        libsumo.vehicle.setSpeedFactor("c", 1.0)
        speeds = []
        for _ in range(int(seconds / 0.1)):
            libsumo.simulationStep()
            if "c" not in libsumo.vehicle.getIDList():
                break
            x, y = libsumo.vehicle.getPosition("c")
            if np.hypot(x - corner_xy[0], y - corner_xy[1]) < 6.0:
                speeds.append(libsumo.vehicle.getSpeed("c"))
        return speeds
    finally:
        libsumo.close()


def test_bend_speeds_split_the_bends_into_edges_whose_limit_sumo_cars_keep(tmp_path):
    """The spec key ``bend_speeds``: each rounded corner becomes an edge whose limit is
    what its tightest lane takes at 5.5 m/s^2 (netconvert's turn limit); a SUMO car slows
    for it, where without it it takes the corner at the road's limit."""
    import dataclasses
    import math

    import sumolib

    from drivevlm_sumo.nets.registry import make_town
    from drivevlm_sumo.nets.spec import load_spec

    spec = load_spec(town_files("town02").net.parent / "town.yaml")
    files = make_town(dataclasses.replace(spec, bend_speeds=True), tmp_path / "bends")
    plain = make_town(dataclasses.replace(spec, bend_speeds=False), tmp_path / "plain")
    net = sumolib.net.readNet(str(files.net))
    bend = net.getEdge("ne.r130.t150")
    radius = 14.0 - spec.lane_width_m  # the fillet radius less the one lane's width
    limit = math.sqrt(5.5 * radius)
    assert bend.getSpeed() == pytest.approx(limit, abs=0.01)
    assert net.getEdge("r130_ne").getSpeed() == pytest.approx(30 / 3.6, abs=0.01)  # unchanged
    assert len(files.load_points()) > 50 and len(files.load_routes()) == 10
    corner = bend.getShape()[len(bend.getShape()) // 2]
    with_bends = _corner_speeds(files.net, ["r130_ne", "ne.r130.t150", "ne_t150"], corner)
    without = _corner_speeds(plain.net, ["r130_ne", "ne_t150"], corner)
    assert with_bends and without
    assert max(with_bends) <= limit + 0.05  # it keeps the bend's limit
    assert max(without) > limit + 0.5  # without: the road's 30 km/h
