"""Background traffic (docs/simulation.md): cars, motorcycles, bicycles and pedestrians at a
constant population that never pops in or out of the ego's view.

- At reset the town is populated anywhere (before the episode's first observation).
- Actors then roam: before a vehicle reaches the end of its route it is given a new
  destination, and before a walker finishes its walk it is given another, so trips do not
  end (a car does not vanish at a stop line).
- Any actor that still has to be replaced is inserted only where the whole edge lies
  farther than ``spawn_distance_m`` from the ego (beyond the camera's range; the BEV lies
  inside it).
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import lru_cache

import libsumo
import numpy as np

from drivevlm_sumo.config import TrafficCounts
from drivevlm_sumo.nets.geometry import RoadNetwork, resample
from drivevlm_sumo.nets.points import strongly_connected_drivable

# vehicle class -> (SUMO vType, id prefix, departLane)
VEHICLE_KINDS = {
    "vehicle": ("car", "c", "best"),
    "motorcycle": ("motorcycle", "m", "random"),
    "bicycle": ("bicycle", "b", "first"),  # rightmost lane it may use
}
PREFIX_KIND = {prefix: kind for kind, (_, prefix, _) in VEHICLE_KINDS.items()}
PEDESTRIAN_TYPE = "pedestrian"  # vtypes.add.xml
PED_SPEED_RANGE = (0.8, 1.5)  # m/s
MAX_START_OCCUPANCY = 0.1  # share of an edge's length covered by vehicles, to spawn on it
SAMPLE_SPACING_M = 5.0  # edge shapes sampled this densely for the distance test
ROAM_EVERY_STEPS = 5  # how often trips about to end are extended
ROAM_EDGES_LEFT = 3  # a vehicle with this few route edges left gets a new destination
ROAM_STAGES_LEFT = 2  # a walker with this few walks left gets another
CROSSWALK_NEAR_M = 20.0  # a sidewalk this close to a crossing is a walker's destination


@dataclass(frozen=True)
class EdgeSamples:
    """Points along a list of edges, for "is the whole edge farther than r" queries."""

    ids: list[str]
    points: np.ndarray  # (K, 2)
    starts: np.ndarray  # (E,) index of each edge's first point

    @classmethod
    def of(cls, network: RoadNetwork, ids: list[str]) -> EdgeSamples:
        pts: list[np.ndarray] = []
        starts: list[int] = []
        for eid in ids:
            shape = np.asarray(network.net.getEdge(eid).getLanes()[0].getShape(), dtype=float)
            starts.append(sum(len(p) for p in pts))
            pts.append(resample(shape, SAMPLE_SPACING_M))
        points = np.vstack(pts) if pts else np.zeros((0, 2))
        return cls(ids, points, np.array(starts, dtype=int))

    def far_from(self, focus, radius: float) -> np.ndarray:
        """Indices of the edges whose every sampled point lies farther than ``radius``."""
        if not self.ids:
            return np.zeros(0, dtype=int)
        d = np.hypot(self.points[:, 0] - focus[0], self.points[:, 1] - focus[1])
        return np.flatnonzero(np.minimum.reduceat(d, self.starts) > radius)


@dataclass(frozen=True)
class TrafficGeometry:
    """What the traffic manager needs of a network, computed once per network."""

    vehicle_edges: dict[str, EdgeSamples]  # per vehicle kind
    walk: EdgeSamples
    walk_xy: np.ndarray  # (W, 2) sidewalk midpoints
    walk_len: np.ndarray  # (W,)
    destinations: np.ndarray  # indices into walk: sidewalks near a crossing


@lru_cache(maxsize=8)
def traffic_geometry(network: RoadNetwork) -> TrafficGeometry:
    edges = [network.net.getEdge(e) for e in sorted(strongly_connected_drivable(network))]
    pools = {
        "vehicle": [e.getID() for e in edges],
        "motorcycle": [e.getID() for e in edges if e.allows("motorcycle")],
        "bicycle": [e.getID() for e in edges if e.allows("bicycle")],
    }
    walk = sorted(network.walkable_edges(), key=lambda e: e.getID())
    walk_ids = [e.getID() for e in walk]
    walk_xy = np.array([np.mean(e.getShape(), axis=0) for e in walk]).reshape(-1, 2)
    crossings = [
        np.mean(e.getShape(), axis=0)
        for e in network.net.getEdges(withInternal=True)
        if e.getFunction() == "crossing"
    ]
    destinations = np.arange(len(walk_ids))
    if crossings and len(walk_ids):
        c = np.array(crossings)
        d = np.hypot(walk_xy[:, None, 0] - c[None, :, 0], walk_xy[:, None, 1] - c[None, :, 1])
        near = np.flatnonzero(d.min(axis=1) < CROSSWALK_NEAR_M)
        if len(near) >= 2:
            destinations = near
    return TrafficGeometry(
        {kind: EdgeSamples.of(network, ids) for kind, ids in pools.items()},
        EdgeSamples.of(network, walk_ids),
        walk_xy,
        np.array([e.getLength() for e in walk]),
        destinations,
    )


class TrafficManager:
    """Spawns, roams and (rarely) replaces background actors; deterministic for a given
    ``rng``.

    Pedestrians walk between sidewalks near the town's crosswalks, crossing the roads at
    them (CARLA's walkers navigate the same way); with ``ped_radius`` their destinations
    lie within that distance of a focus point (the ego) instead.

    :param spawn_distance_m: actors are inserted after reset only where the whole edge
        lies farther than this from the ego
    """

    def __init__(
        self,
        network: RoadNetwork,
        counts: TrafficCounts,
        rng: np.random.Generator,
        ped_radius: float | None = None,
        spawn_distance_m: float = 70.0,
    ):
        self.counts = counts
        self.rng = rng
        self.ped_radius = ped_radius
        self.spawn_distance = spawn_distance_m
        self.geo = traffic_geometry(network)
        self._serial = 0
        self._steps = 0
        self._route_len: dict[str, int] = {}
        self.replaced = 0  # actors inserted after the initial population

    def next_id(self, prefix: str) -> str:
        self._serial += 1
        return f"{prefix}{self._serial}"

    def _start_pool(self, samples: EdgeSamples, focus, anywhere: bool) -> np.ndarray:
        if anywhere or focus is None:
            return np.arange(len(samples.ids))
        return samples.far_from(focus, self.spawn_distance)

    def add_vehicle(self, kind: str, focus=None, anywhere: bool = True) -> bool:
        vtype, prefix, lane = VEHICLE_KINDS[kind]
        samples = self.geo.vehicle_edges[kind]
        starts = self._start_pool(samples, focus, anywhere)
        if len(starts) == 0 or len(samples.ids) < 2:
            return False
        for _ in range(20):
            a = samples.ids[int(starts[self.rng.integers(len(starts))])]
            b = samples.ids[int(self.rng.integers(len(samples.ids)))]
            if a == b or libsumo.edge.getLastStepOccupancy(a) > MAX_START_OCCUPANCY:
                continue  # a queue fills it: SUMO would keep the car waiting to enter
            route = libsumo.simulation.findRoute(a, b, vtype).edges
            if route:
                break
        else:
            return False
        vid = self.next_id(prefix)
        libsumo.route.add(f"r{vid}", route)
        libsumo.vehicle.add(
            vid,
            f"r{vid}",
            typeID=vtype,
            depart="now",
            departLane=lane,
            departPos="random_free",
            departSpeed="random",
        )
        self._route_len[vid] = len(route)
        return True

    def walk_to(self, from_edge: str, focus, depart_pos: float = 0.0, rng=None) -> list:
        """The stages of a walk from ``from_edge`` to a random destination, or [] (drawn
        from ``rng``, by default the traffic's own generator)."""
        rng = self.rng if rng is None else rng
        geo = self.geo
        dest = geo.destinations
        if focus is not None and self.ped_radius is not None:
            d = np.hypot(geo.walk_xy[dest, 0] - focus[0], geo.walk_xy[dest, 1] - focus[1])
            close = dest[d < self.ped_radius]
            if len(close) >= 2:
                dest = close
        for _ in range(10):
            b = geo.walk.ids[int(dest[rng.integers(len(dest))])]
            if b == from_edge:
                continue
            stages = libsumo.simulation.findIntermodalRoute(from_edge, b, departPos=depart_pos)
            if stages and stages[0].edges:
                return list(stages)
        return []

    def add_pedestrian(self, focus=None, anywhere: bool = True) -> bool:
        geo = self.geo
        starts = self._start_pool(geo.walk, focus, anywhere)
        if len(starts) == 0:
            return False
        for _ in range(20):
            a = int(starts[self.rng.integers(len(starts))])
            pos = float(self.rng.uniform(0.0, geo.walk_len[a]))
            stages = self.walk_to(geo.walk.ids[a], focus, pos)
            if stages:
                break
        else:
            return False
        pid = self.next_id("p")
        libsumo.person.add(
            pid, geo.walk.ids[a], pos, depart=libsumo.simulation.getTime(), typeID=PEDESTRIAN_TYPE
        )
        for stage in stages:
            libsumo.person.appendStage(pid, stage)
        libsumo.person.setSpeed(pid, float(self.rng.uniform(*PED_SPEED_RANGE)))
        self._extend_walk(pid, focus)
        return True

    def _extend_walk(self, pid: str, focus) -> None:
        """Append a walk from where the person's last walk ends."""
        n = libsumo.person.getRemainingStages(pid)
        last = libsumo.person.getStage(pid, n - 1)
        if not last.edges:
            return
        for stage in self.walk_to(last.edges[-1], focus, last.arrivalPos):
            libsumo.person.appendStage(pid, stage)

    def roam(self, focus=None) -> None:
        """Give vehicles about to reach their destination a new one, and walkers about to
        finish another walk (every ``ROAM_EVERY_STEPS`` calls)."""
        self._steps += 1
        if self._steps % ROAM_EVERY_STEPS:
            return
        veh = libsumo.vehicle
        pools = self.geo.vehicle_edges
        for vid in veh.getIDList():
            kind = PREFIX_KIND.get(vid[0])
            if kind is None:
                continue  # the ego
            n = self._route_len.get(vid)
            if n is None:
                n = self._route_len[vid] = len(veh.getRoute(vid))
            index = veh.getRouteIndex(vid)
            if n - index > ROAM_EDGES_LEFT or veh.getRoadID(vid).startswith(":"):
                continue  # not yet, or inside a junction (the next call sees it on an edge)
            # the route is extended beyond its last edge, never changed before it: giving a
            # vehicle at a stop line another link through the junction (what changeTarget
            # does) crashes SUMO 1.28 (a segfault in the next step, town02 reset seed 385)
            route = veh.getRoute(vid)
            vtype = VEHICLE_KINDS[kind][0]
            ids = pools[kind].ids
            for _ in range(5):
                target = ids[int(self.rng.integers(len(ids)))]
                tail = libsumo.simulation.findRoute(route[-1], target, vtype).edges
                if len(tail) < 2:
                    continue  # not reachable from its destination, or the same edge
                veh.setRoute(vid, [*route[index:], *tail[1:]])
                # SUMO keeps the edges already passed in front of the new route
                self._route_len[vid] = n + len(tail) - 1
                break
        for pid in libsumo.person.getIDList():
            if libsumo.person.getRemainingStages(pid) <= ROAM_STAGES_LEFT:
                self._extend_walk(pid, focus)

    def maintain(self, focus=None, others: int = 0, anywhere: bool = False) -> None:
        """Top every class up to its target (present in the network or waiting to enter),
        inserting far from ``focus`` unless ``anywhere`` (the initial population).

        ``others`` counts vehicles in the network that are not background traffic (the ego).
        """
        counts = self.counts
        pending = libsumo.simulation.getPendingVehicles()
        if libsumo.vehicle.getIDCount() + len(pending) < self._vehicle_target + others:
            present = {"c": 0, "m": 0, "b": 0}
            for v in (*libsumo.vehicle.getIDList(), *pending):
                if v[0] in present:
                    present[v[0]] += 1
            for kind, (_, prefix, _) in VEHICLE_KINDS.items():
                for _ in range(getattr(counts, kind) - present[prefix]):
                    added = self.add_vehicle(kind, focus, anywhere)
                    self.replaced += added and not anywhere
        walkers = sum(1 for p in libsumo.person.getIDList() if p[0] == "p")  # not animals
        for _ in range(counts.pedestrian - walkers):
            added = self.add_pedestrian(focus, anywhere)
            self.replaced += added and not anywhere

    def forget_route(self, vid: str) -> None:
        """Re-read a vehicle's route at the next roaming check (it was moved off it)."""
        self._route_len.pop(vid, None)

    def drop_pending(self) -> None:
        """Withdraw the vehicles still waiting to enter (at the end of the warm-up: one of
        them could otherwise be inserted beside the ego); later top-ups replace them far
        away."""
        for vid in libsumo.simulation.getPendingVehicles():
            libsumo.vehicle.remove(vid)

    @property
    def _vehicle_target(self) -> int:
        return self.counts.vehicle + self.counts.motorcycle + self.counts.bicycle
