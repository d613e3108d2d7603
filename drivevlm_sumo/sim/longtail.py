"""Long-tail events: the rare, high-risk scenes the paper's gate is built for ("animals ...
for rare but high-risk long-tail scenarios", §3.2), off unless ``LongTailConfig`` gives
them a rate (``density="longtail"`` turns all three on).

Each kind fires at its rate per km the ego drives (a Bernoulli draw per step with
probability rate x metres / 1000); a fired event waits up to ``PENDING_S`` for an actor
to play it, then lapses. Actors are taken over, never inserted in view:

- **step-out**: a walker on the kerb ``ahead_m`` ahead of the ego, at least ``MIDBLOCK_M``
  from either end of its sidewalk (the ego not in a junction), steps off mid-block and
  crosses to the far sidewalk at ``STEP_OUT_SPEED`` m/s, paying no attention to the ego
  (it is moved with ``person.moveToXY``); there it walks on. When no walker is on the
  kerb ahead (most of the time: measured, none of 8 step-outs fired in 2.25 km of town02
  at regular density found one), a walker far out of view is taken off the map and put
  on the kerb of the route ahead, mid-block and out of view (as a dog is), where it waits
  up to ``WAIT_S`` for the ego to come within ``ahead_m``; the class counts are held.
- **cut-in**: a motorcycle riding the ego's way beside or behind it (up to 20 m back, up to
  4.5 m to the side; one in the ego's lane passes it ``OVERTAKE_SIDE_M`` to its left) cuts
  into the gap ``cut_in_gap_m`` ahead of the ego's front over ``CUT_IN_S`` (its path is
  scripted in the ego's frame), then rides on in the ego's lane. When no rider is there
  (most of the time at regular density: 2 of 32 fired cut-ins found one), a motorcycle far
  out of view is taken off the map and brought in on the ego's route behind it, out of
  view too, riding ``CHASE_MPS`` faster than the ego for up to ``CHASE_S``; it cuts in
  once it is in the box; the class counts are held.
- **animal**: a dog (actor class ``animal``, labelled ``dog`` by the camera) is put on the
  kerb of the ego's route ahead, mid-block and beyond ``SimConfig.spawn_distance_m``
  (80-160 m away), where it waits; when the ego is ``ahead_m`` from it, it runs across the
  road at ``DOG_SPEED`` m/s and walks on.

The draws use their own generator, seeded from the episode's SUMO seed, so turning events
on or off leaves the rest of an episode's randomness as it was.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import libsumo
import numpy as np

from drivevlm_sumo.config import LongTailConfig
from drivevlm_sumo.sim.snapshot import ANIMAL, MOTORCYCLE, PEDESTRIAN, Snapshot
from drivevlm_sumo.sim.traffic import PED_SPEED_RANGE, PEDESTRIAN_TYPE, VEHICLE_KINDS

KINDS = ("step_out", "cut_in", "animal")
PENDING_S = 5.0
STEP_OUT_SPEED = 1.8  # m/s, a hurried walker
DOG_SPEED = 3.5  # m/s, a trotting dog
CROSS_TO_M = 4.0  # a crossing actor ends at least this far to the other side
KERB_SIDE_M = (2.0, 10.0)  # lateral offset of a walker on the kerb, from the ego's axis
CUT_IN_S = 2.0
CUT_IN_FROM = ((-20.0, 3.0), (0.0, 4.5))  # ego-frame box (ahead, side) a rider cuts in from
OVERTAKE_SIDE_M = 2.5  # a rider behind the ego in its lane passes this far to its left
SAME_WAY_RAD = math.radians(30.0)
DOG_SPAWN_M = (80.0, 160.0)  # along the route ahead, for dogs and walkers put on the kerb
PARALLEL_SIN = math.sin(math.radians(20.0))  # a kerb this close to the ego's heading
MIDBLOCK_M = 15.0  # a walker steps out at least this far from either end of its sidewalk
CHASE_S = 60.0  # a motorcycle brought in behind the ego chases it this long to cut in
CHASE_MPS = 6.0  # how much faster than the ego it rides
CHASE_BEHIND_M = 30.0  # it enters this far beyond the out-of-view distance, along the route
MOTORCYCLE_TYPE = VEHICLE_KINDS["motorcycle"][0]
WAIT_S = 120.0  # a walker put on the kerb ahead waits this long for the ego, then walks on


@dataclass
class Dart:
    """A person crossing the road on a straight line."""

    start: np.ndarray
    end: np.ndarray
    speed: float
    walk_speed: float
    s: float = 0.0
    arrived: bool = False


@dataclass
class CutIn:
    """A motorcycle moving from ``start`` to ``end`` (ego frame: ahead, left) over ``steps``."""

    start: tuple[float, float]
    end: tuple[float, float]
    steps: int
    bulge: float = 0.0  # sideways swing of the path, for a rider passing the ego
    k: int = 0

    def at(self, k: int) -> tuple[float, float]:
        u = min(max(k / self.steps, 0.0), 1.0)
        w = u * u * (3.0 - 2.0 * u)  # smoothstep: it eases into the gap
        xe = self.start[0] + (self.end[0] - self.start[0]) * w
        ye = self.start[1] + (self.end[1] - self.start[1]) * w + self.bulge * math.sin(math.pi * u)
        return xe, ye


def _ego_frame(ego, x: float, y: float) -> tuple[float, float]:
    c, s = math.cos(ego.yaw), math.sin(ego.yaw)
    dx, dy = x - ego.x, y - ego.y
    return c * dx + s * dy, -s * dx + c * dy


def _world(ego, xe: float, ye: float) -> tuple[float, float]:
    c, s = math.cos(ego.yaw), math.sin(ego.yaw)
    return ego.x + c * xe - s * ye, ego.y + s * xe + c * ye


class LongTailEvents:
    """Fires and plays the events of one episode (module docstring)."""

    def __init__(self, cfg: LongTailConfig, traffic, seed: int, spawn_distance_m: float):
        self.cfg = cfg
        self.traffic = traffic
        self.rng = np.random.default_rng((seed, 0x10A6))
        self.spawn_distance = spawn_distance_m
        rates = (cfg.step_out_per_km, cfg.cut_in_per_km, cfg.animal_per_km)
        self.rates = dict(zip(KINDS, rates, strict=True))
        self.pending = dict.fromkeys(KINDS, 0)  # steps a fired event still waits
        self.fired = dict.fromkeys(KINDS, 0)
        self.started = dict.fromkeys(KINDS, 0)
        self.darts: dict[str, Dart] = {}
        self.cut_ins: dict[str, CutIn] = {}
        self.dogs: set[str] = set()  # dogs walking towards the ego, yet to run
        self.waiting: dict[str, int] = {}  # walkers put on the kerb ahead -> steps left
        self.recruited = 0  # walkers put on the kerb ahead for a step-out
        self.chasers: dict[str, int] = {}  # motorcycles brought in behind -> steps left
        self.riders = 0  # motorcycles brought in behind the ego for a cut-in
        self.rider_cut_ins = 0  # cut-ins played by one of them
        self.dog_runs = 0  # dogs that ran across the road ahead
        self._serial = 0

    def step(self, snap: Snapshot, ego, metres: float, route_edges: list[str], dt: float):
        """Draw, start and advance events; call before the SUMO step."""
        for kind, rate in self.rates.items():
            if rate > 0 and self.rng.random() < rate * metres / 1000.0:
                self.fired[kind] += 1
                self.pending[kind] = max(self.pending[kind], round(PENDING_S / dt))
        in_junction = libsumo.vehicle.getRoadID("ego").startswith(":")
        if self.pending["step_out"] and not in_junction and self._step_out(snap, ego):
            self.pending["step_out"] = 0
            self.started["step_out"] += 1
        elif self.pending["step_out"] and self._recruit_walker(ego, route_edges, dt):
            self.pending["step_out"] = 0  # it steps out when the ego comes
            self.recruited += 1
        if self.waiting:
            self._waiting_step_out(snap, ego, in_junction)
        if self.chasers:  # before any new one: SUMO lists a rider only after a step
            self._chase(snap, ego, in_junction, dt)
        if self.pending["cut_in"] and not in_junction and self._cut_in(snap, ego, dt):
            self.pending["cut_in"] = 0
            self.started["cut_in"] += 1
        elif self.pending["cut_in"] and self._recruit_rider(ego, route_edges, dt):
            self.pending["cut_in"] = 0  # it cuts in when it has caught up
            self.riders += 1
        if self.pending["animal"] and self._spawn_dog(ego, route_edges):
            self.pending["animal"] = 0
            self.started["animal"] += 1
        if self.dogs and not in_junction:
            self._dogs_run(snap, ego)
        for kind in KINDS:
            self.pending[kind] = max(0, self.pending[kind] - 1)
        self._advance(ego, dt)

    # ------------------------------------------------------------------ step-out, dogs
    def _kerb_walkers(self, snap: Snapshot, ego, cls: int, ids=None) -> list[tuple[float, str]]:
        near, far = self.cfg.ahead_m
        out = []
        for aid, (x, y, *_r, c) in zip(snap.ids, snap.rows, strict=True):
            if c != cls or aid in self.darts or (ids is not None and aid not in ids):
                continue
            xe, ye = _ego_frame(ego, x, y)
            if near <= xe <= far and KERB_SIDE_M[0] <= abs(ye) <= KERB_SIDE_M[1]:
                edge = libsumo.person.getRoadID(aid)
                if edge.startswith(":"):
                    continue  # on a crossing or a walking area: not mid-block
                pos = libsumo.person.getLanePosition(aid)
                if not MIDBLOCK_M <= pos <= libsumo.lane.getLength(f"{edge}_0") - MIDBLOCK_M:
                    continue
                # its kerb runs along the ego's way (not a street beyond a corner's curve)
                along = math.radians(90.0 - libsumo.person.getAngle(aid)) - ego.yaw
                if abs(math.sin(along)) < PARALLEL_SIN:
                    out.append((xe, aid))
        return sorted(out)

    def _start_dart(self, aid: str, ego, speed: float) -> None:
        """Script a crossing to the sidewalk across the road: the pedestrian lane nearest to
        the walker's mirror image across the ego's axis, on another edge than its own."""
        x, y = libsumo.person.getPosition(aid)
        here = libsumo.person.getRoadID(aid)
        xe, ye = _ego_frame(ego, x, y)
        end = None
        for far in (CROSS_TO_M, CROSS_TO_M + 4.0, CROSS_TO_M + 8.0):
            gx, gy = _world(ego, xe, -math.copysign(max(abs(ye), far), ye))
            edge, pos, lane = libsumo.simulation.convertRoad(gx, gy, False, "pedestrian")
            if edge != here and not edge.startswith(":"):
                spot = libsumo.simulation.convert2D(edge, pos, lane)
                if _ego_frame(ego, *spot)[1] * math.copysign(1.0, ye) <= -0.5 * CROSS_TO_M:
                    end = spot
                    break
        if end is None:
            return
        walk = libsumo.person.getSpeed(aid)
        self.darts[aid] = Dart(np.array([x, y]), np.array(end), speed, max(walk, 1.2))
        self.waiting.pop(aid, None)

    def _step_out(self, snap: Snapshot, ego) -> bool:
        for _, aid in self._kerb_walkers(snap, ego, PEDESTRIAN):
            self._start_dart(aid, ego, STEP_OUT_SPEED)
            if aid in self.darts:
                return True
        return False

    def _kerb_ahead(self, ego, route_edges: list[str]) -> tuple[str, float] | None:
        """A mid-block spot on the kerb of a route edge ahead, ``DOG_SPAWN_M`` along the
        route from the ego and out of view (farther than ``SimConfig.spawn_distance_m`` in
        a straight line), or None."""
        here = libsumo.vehicle.getRoadID("ego")
        if here in route_edges:
            i = route_edges.index(here)
            along = libsumo.lane.getLength(libsumo.vehicle.getLaneID("ego")) - (
                libsumo.vehicle.getLanePosition("ego")
            )
        else:  # inside a junction: measured from the start of the next route edge
            route = libsumo.vehicle.getRoute("ego")
            nxt = libsumo.vehicle.getRouteIndex("ego") + 1
            if nxt >= len(route) or route[nxt] not in route_edges:
                return None
            i, along = route_edges.index(route[nxt]) - 1, 0.0
        walkable = set(self.traffic.geo.walk.ids)
        lo, hi = DOG_SPAWN_M
        spots = []
        for edge in route_edges[i + 1 :]:
            length = libsumo.lane.getLength(f"{edge}_0")
            if along > hi:
                break
            if edge in walkable:
                for pos in np.arange(MIDBLOCK_M, length - MIDBLOCK_M, 5.0):
                    if not lo <= along + pos <= hi:
                        continue
                    x, y = libsumo.simulation.convert2D(edge, float(pos), 0)
                    if math.hypot(x - ego.x, y - ego.y) > self.spawn_distance:
                        spots.append((edge, float(pos)))
            along += length
        return spots[int(self.rng.integers(len(spots)))] if spots else None

    def _spawn_dog(self, ego, route_edges: list[str]) -> bool:
        """A dog standing mid-block on the kerb of a route edge ahead, out of view (it runs
        once the ego comes within ``ahead_m``)."""
        spot = self._kerb_ahead(ego, route_edges)
        if spot is None:
            return False
        edge, pos = spot
        self._serial += 1
        dog = f"a{self._serial}"
        libsumo.person.add(dog, edge, pos, typeID="dog")
        libsumo.person.appendWalkingStage(dog, [edge], pos + 1.0)
        libsumo.person.setSpeed(dog, 0.0)  # it waits on the kerb
        self.dogs.add(dog)
        return True

    def _out_of_view(self, domain, prefix: str, ego, busy) -> list[str]:
        """The actors of ``domain`` (libsumo.person or .vehicle) whose id starts with
        ``prefix``, not in ``busy``, farther from the ego than the out-of-view distance."""
        far = []
        for aid in domain.getIDList():
            if aid[0] == prefix and aid not in busy:
                x, y = domain.getPosition(aid)
                if math.hypot(x - ego.x, y - ego.y) > self.spawn_distance:
                    far.append(aid)
        return far

    def _recruit_walker(self, ego, route_edges: list[str], dt: float) -> bool:
        """Move a walker from out of view onto the kerb ahead, out of view too, to wait
        there for the ego (module docstring); False when there is no spot or no walker."""
        far = self._out_of_view(libsumo.person, "p", ego, self.darts.keys() | self.waiting.keys())
        spot = self._kerb_ahead(ego, route_edges) if far else None
        if spot is None:
            return False
        edge, pos = spot
        stages = self.traffic.walk_to(edge, None, pos, self.rng)
        if not stages:
            return False
        libsumo.person.remove(far[int(self.rng.integers(len(far)))])
        pid = self.traffic.next_id("p")
        libsumo.person.add(pid, edge, pos, typeID=PEDESTRIAN_TYPE)
        for stage in stages:
            libsumo.person.appendStage(pid, stage)
        libsumo.person.setSpeed(pid, 0.0)  # it waits on the kerb
        self.waiting[pid] = round(WAIT_S / dt)
        return True

    def _waiting_step_out(self, snap: Snapshot, ego, in_junction: bool) -> None:
        """The walkers waiting on the kerb: one the ego has come within ``ahead_m`` of
        steps out; one that waited ``WAIT_S`` walks on."""
        if not in_junction:
            for _, aid in self._kerb_walkers(snap, ego, PEDESTRIAN, self.waiting)[:1]:
                self._start_dart(aid, ego, STEP_OUT_SPEED)
                if aid in self.darts:
                    self.started["step_out"] += 1
        for aid in list(self.waiting):
            self.waiting[aid] -= 1
            if self.waiting[aid] <= 0:
                del self.waiting[aid]
                try:
                    libsumo.person.setSpeed(aid, float(self.rng.uniform(*PED_SPEED_RANGE)))
                except libsumo.TraCIException:
                    pass  # it has left the simulation

    def _dogs_run(self, snap: Snapshot, ego) -> None:
        for _, dog in self._kerb_walkers(snap, ego, ANIMAL, self.dogs)[:1]:
            self._start_dart(dog, ego, DOG_SPEED)
            if dog in self.darts:
                self.dogs.discard(dog)
                self.dog_runs += 1

    def _walk_on(self, aid: str, speed: float) -> None:
        """After crossing: a new walk from the sidewalk SUMO put it on (its old one started
        on the other side of the road)."""
        edge = libsumo.person.getRoadID(aid)
        pos = libsumo.person.getLanePosition(aid)
        if edge.startswith(":"):
            x, y = libsumo.person.getPosition(aid)
            edge, pos, _ = libsumo.simulation.convertRoad(x, y, False, "pedestrian")
        stages = self.traffic.walk_to(edge, None, pos, self.rng)
        if not stages:
            return  # nowhere to go: it walks its old plan back to where it came from
        libsumo.person.removeStages(aid)
        for stage in stages:
            libsumo.person.appendStage(aid, stage)
        libsumo.person.setSpeed(aid, speed)

    # ------------------------------------------------------------------ cut-in
    def _cut_in(self, snap: Snapshot, ego, dt: float, only=None) -> bool:
        (back, front), (side_lo, side_hi) = CUT_IN_FROM
        best = None
        for aid, (x, y, _z, yaw, _speed, cls) in zip(snap.ids, snap.rows, strict=True):
            if cls != MOTORCYCLE or aid in self.cut_ins or (only is not None and aid not in only):
                continue
            rel = (yaw - ego.yaw + math.pi) % (2 * math.pi) - math.pi
            xe, ye = _ego_frame(ego, x, y)
            beside = abs(ye) >= 1.0 or xe < -4.0  # in the ego's lane only from behind
            if (
                abs(rel) < SAME_WAY_RAD
                and back <= xe <= front
                and side_lo <= abs(ye) <= side_hi
                and beside
            ):
                if best is None or abs(xe) < abs(best[1]):
                    best = (aid, xe, ye)
        if best is None:
            return False
        aid, xe, ye = best
        ahead = 0.5 * 4.6 + self.cfg.cut_in_gap_m + 1.1  # ego and motorcycle half lengths
        bulge = OVERTAKE_SIDE_M if abs(ye) < 1.0 else 0.0
        self.cut_ins[aid] = CutIn((xe, ye), (ahead, 0.0), max(1, round(CUT_IN_S / dt)), bulge)
        self.traffic.forget_route(aid)
        if self.chasers.pop(aid, None) is not None:
            libsumo.vehicle.setSpeed(aid, -1.0)
        return True

    def _road_behind(self, ego, route_edges: list[str]) -> tuple[int, float] | None:
        """A place on the ego's route behind it, ``CHASE_BEHIND_M`` beyond the out-of-view
        distance along the route and out of view in a straight line: (route index, position
        on that edge), or None (the ego inside a junction, or not that much route behind)."""
        here = libsumo.vehicle.getRoadID("ego")
        if here not in route_edges:
            return None
        i = route_edges.index(here)
        behind = libsumo.vehicle.getLanePosition("ego")
        want = self.spawn_distance + CHASE_BEHIND_M
        for j in range(i - 1, -1, -1):
            edge = route_edges[j]
            length = libsumo.lane.getLength(f"{edge}_0")
            for pos in np.arange(length - 5.0, 5.0, -5.0):
                if behind + length - pos < want:
                    continue
                x, y = libsumo.simulation.convert2D(edge, float(pos), 0)
                if math.hypot(x - ego.x, y - ego.y) > self.spawn_distance:
                    return j, float(pos)
            behind += length
            if behind > want + 100.0:
                break
        return None

    def _recruit_rider(self, ego, route_edges: list[str], dt: float) -> bool:
        """Move a motorcycle from out of view onto the ego's route behind it, out of view
        too, to chase the ego (module docstring); False when there is no place or rider."""
        far = self._out_of_view(
            libsumo.vehicle, "m", ego, self.cut_ins.keys() | self.chasers.keys()
        )
        place = self._road_behind(ego, route_edges) if far else None
        if place is None:
            return False
        j, pos = place
        libsumo.vehicle.remove(far[int(self.rng.integers(len(far)))])
        vid = self.traffic.next_id("m")
        edges = [e for k, e in enumerate(route_edges[j:], j) if k == j or e != route_edges[k - 1]]
        libsumo.route.add(f"r{vid}", edges)  # (a chained route repeats its first edge)
        libsumo.vehicle.add(
            vid,
            f"r{vid}",
            typeID=MOTORCYCLE_TYPE,
            depart="now",
            departLane="best",
            departPos=str(pos),
            departSpeed="max",
        )
        self.chasers[vid] = round(CHASE_S / dt)
        return True

    def _chase(self, snap: Snapshot, ego, in_junction: bool, dt: float) -> None:
        """The motorcycles brought in behind: one in the box cuts in; the others ride
        ``CHASE_MPS`` faster than the ego (SUMO keeps them from running into it) until
        ``CHASE_S`` is up."""
        if not in_junction and self._cut_in(snap, ego, dt, only=self.chasers):
            self.started["cut_in"] += 1
            self.rider_cut_ins += 1
        present = set(libsumo.vehicle.getIDList())
        pending = set(libsumo.simulation.getPendingVehicles())
        for vid in list(self.chasers):
            self.chasers[vid] -= 1
            over = self.chasers[vid] <= 0
            if vid in present:
                libsumo.vehicle.setSpeed(vid, -1.0 if over else ego.speed + CHASE_MPS)
            elif vid in pending:  # a queue at its place
                if over:
                    libsumo.vehicle.remove(vid)  # a top-up replaces it out of view
            else:
                over = True  # it has left the simulation
            if over:
                del self.chasers[vid]

    # ------------------------------------------------------------------ motion
    def _advance(self, ego, dt: float) -> None:
        for aid in list(self.darts):
            dart = self.darts[aid]
            if dart.arrived:  # SUMO has mapped it onto the far sidewalk: walk on from there
                del self.darts[aid]
                try:
                    self._walk_on(aid, dart.walk_speed)
                except libsumo.TraCIException:
                    pass
                continue
            line = dart.end - dart.start
            length = float(np.hypot(*line))
            dart.s = min(dart.s + dart.speed * dt, length)
            x, y = dart.start + line * (dart.s / max(length, 1e-9))
            angle = 90.0 - math.degrees(math.atan2(line[1], line[0]))
            try:
                libsumo.person.moveToXY(aid, "", float(x), float(y), angle, keepRoute=2)
                dart.arrived = dart.s >= length
            except libsumo.TraCIException:
                self.darts.pop(aid, None)
        for aid in list(self.cut_ins):
            cut = self.cut_ins[aid]
            cut.k += 1
            xe, ye = cut.at(cut.k)
            x0, y0 = cut.at(cut.k - 1)
            dxe, dye = xe - x0 + ego.speed * dt, ye - y0
            heading = ego.yaw + math.atan2(dye, max(dxe, 1e-3))
            cx, cy = _world(ego, xe, ye)
            fx, fy = cx + 1.1 * math.cos(heading), cy + 1.1 * math.sin(heading)
            try:
                libsumo.vehicle.moveToXY(
                    aid, "", -1, fx, fy, 90.0 - math.degrees(heading), keepRoute=2
                )
                libsumo.vehicle.setSpeed(aid, math.hypot(dxe, dye) / dt)
                # moveToXY replaces its route with the edge it is put on: roaming re-reads it
                self.traffic.forget_route(aid)
                if cut.k >= cut.steps:
                    del self.cut_ins[aid]
                    libsumo.vehicle.setSpeed(aid, -1.0)
            except libsumo.TraCIException:
                self.cut_ins.pop(aid, None)
