"""Background traffic (SPEC §3): cars, motorcycles, bicycles and pedestrians, kept at a
constant population by replacing every actor that arrives."""

from __future__ import annotations

import libsumo
import numpy as np

from drivevlm_sumo.config import TrafficCounts
from drivevlm_sumo.nets.geometry import RoadNetwork
from drivevlm_sumo.nets.points import strongly_connected_drivable

# vehicle class -> (SUMO vType, id prefix, departLane)
VEHICLE_KINDS = {
    "vehicle": ("car", "c", "best"),
    "motorcycle": ("motorcycle", "m", "random"),
    "bicycle": ("bicycle", "b", "first"),  # rightmost lane it may use
}
PED_SPEED_RANGE = (0.8, 1.5)  # m/s
MAX_START_OCCUPANCY = 0.1  # share of an edge's length covered by vehicles, to spawn on it


class TrafficManager:
    """Spawns and respawns background actors; deterministic for a given ``rng``.

    Pedestrians walk between random places on the town's sidewalks, crossing the roads at
    its crosswalks (CARLA's walkers navigate the same way); with ``ped_radius`` they are
    routed between sidewalks within that distance of a focus point (the ego) instead.
    """

    def __init__(
        self,
        network: RoadNetwork,
        counts: TrafficCounts,
        rng: np.random.Generator,
        ped_radius: float | None = None,
    ):
        self.counts = counts
        self.rng = rng
        self.ped_radius = ped_radius
        scc = strongly_connected_drivable(network)
        edges = [network.net.getEdge(e) for e in sorted(scc)]
        self.edges = {
            "vehicle": [e.getID() for e in edges],
            "motorcycle": [e.getID() for e in edges if e.allows("motorcycle")],
            "bicycle": [e.getID() for e in edges if e.allows("bicycle")],
        }
        walk = sorted(network.walkable_edges(), key=lambda e: e.getID())
        self.walk_edges = [e.getID() for e in walk]
        self.walk_len = np.array([e.getLength() for e in walk])
        self.walk_xy = np.array([np.mean(e.getShape(), axis=0) for e in walk]).reshape(-1, 2)
        self._serial = 0

    def _next_id(self, prefix: str) -> str:
        self._serial += 1
        return f"{prefix}{self._serial}"

    def add_vehicle(self, kind: str) -> None:
        vtype, prefix, lane = VEHICLE_KINDS[kind]
        pool = self.edges[kind]
        for _ in range(20):
            a, b = self.rng.choice(len(pool), size=2, replace=False)
            if libsumo.edge.getLastStepOccupancy(pool[a]) > MAX_START_OCCUPANCY:
                continue  # a queue fills it: SUMO would keep the car waiting to enter
            route = libsumo.simulation.findRoute(pool[a], pool[b], vtype).edges
            if route:
                break
        else:
            return
        vid = self._next_id(prefix)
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

    def add_pedestrian(self, focus: tuple[float, float] | np.ndarray | None) -> None:
        if not self.walk_edges:
            return
        near = np.arange(len(self.walk_edges))
        if focus is not None and self.ped_radius is not None:
            d = np.linalg.norm(self.walk_xy - focus, axis=1)
            close = np.flatnonzero(d < self.ped_radius)
            if len(close) >= 2:
                near = close
        for _ in range(20):
            a, b = (int(near[i]) for i in self.rng.choice(len(near), size=2, replace=False))
            stages = libsumo.simulation.findIntermodalRoute(self.walk_edges[a], self.walk_edges[b])
            if stages and stages[0].edges:
                break
        else:
            return
        pid = self._next_id("p")
        pos = float(self.rng.uniform(0.0, self.walk_len[a]))
        libsumo.person.add(pid, self.walk_edges[a], pos, depart=libsumo.simulation.getTime())
        for stage in stages:
            libsumo.person.appendStage(pid, stage)
        libsumo.person.setSpeed(pid, float(self.rng.uniform(*PED_SPEED_RANGE)))

    def maintain(
        self, focus: tuple[float, float] | np.ndarray | None = None, others: int = 0
    ) -> None:
        """Top every class up to its target (present in the network or waiting to enter).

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
                    self.add_vehicle(kind)
        for _ in range(counts.pedestrian - libsumo.person.getIDCount()):
            self.add_pedestrian(focus)

    @property
    def _vehicle_target(self) -> int:
        return self.counts.vehicle + self.counts.motorcycle + self.counts.bicycle
