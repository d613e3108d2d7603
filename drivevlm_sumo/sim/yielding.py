"""Background actors brake for the ego when it stands in their way.

SUMO's drivers see the ego only through the lane it is mapped to: a vehicle follows it
when both are on one lane, but the ego is placed freely (``moveToXY``), so when it stands
inside a junction, across a lane boundary or at an angle, SUMO's right-of-way and
car-following models miss it and cars, motorcycles, cyclists and pedestrians drive into a
stopped ego (measured: 7 of 9 collisions of a trained policy in training-like driving
were actors running into an ego at 0 km/h). CARLA's traffic manager has the same stage
for its vehicles, a geometric check of each vehicle's path against every actor, the hero
included; this is that check for SUMO.

Each step, for every actor of the snapshot that moves towards the ego: its path ahead is a
corridor as wide as the actor plus ``yield_margin_m`` each side, as long as its stopping
distance (``yield_headway_s`` of travel plus v^2 / 2b, b its vType's deceleration) plus
``yield_gap_m``. When the ego's footprint lies in the corridor, the actor's speed is capped
at the speed from which it can still stop ``yield_gap_m`` short of the ego,
sqrt(2 b (d - gap)), with d the distance from its front to the ego's nearest corner;
SUMO's own safe-speed rules still apply beneath the cap. The cap is lifted as soon as
the ego is out of the corridor (``SimConfig.yield_to_ego=False`` turns all this off). The
ego can still drive into anyone; only actors running into the ego are stopped, as real
road users do.

Junctions. SUMO's right of way sees the ego while it approaches a junction on a normal
lane, but not once it drives on a junction's internal lane: a minor-road car then pulls
out in front of it, a walker steps onto a crossing it is about to pass. So, besides the
corridor, the junction stage asks SUMO (``lane.getInternalFoes``) which junction paths
conflict with the ego's: the internal lane it is on, or, while it is less than
``JUNCTION_GAP_S`` of travel (plus ``JUNCTION_MARGIN_M``) from the next junction, the
internal lane it will take. A vehicle whose next junction path is such a foe is held at
its stop line (capped at sqrt(2 b (d - 0.5 m)), d the distance to it) when it must give way
(its link has no priority) or when the ego is already inside the junction; one too close
to stop goes on. A walker on a walking area whose next crossing is a foe waits there
while the ego moves (faster than ``WALKERS_WAIT_ABOVE_MPS``); an ego standing still lets
it cross, as a driver who stops for a pedestrian does (holding it would leave both
waiting for each other).

Curves. A vehicle follows its lanes, not its heading: on a corner's short internal lanes
or a turn through a junction, the straight corridor points past an ego that stands on the
curve, and the vehicle sees it late (measured with an ego stopped at 40 degrees in a
junction, town02 dense, 67 seeds: 9 collisions with the straight corridor alone, 8 of them
motorcycles, in seed 15 one following a corner's bend 1.35 m off its lane's centre; 2 with
the lane paths, both in the step the ego is turned). So a vehicle near the ego that the
straight corridor misses, the ego not behind its front, is also checked along its lane
path (its lane from its front, then the junction path and lane its route takes next), as
long as its stopping distance, moved sideways by its offset from the lane's centre
(SUMO's sublane model), as wide as the vehicle plus ``yield_margin_m`` and
``LATERAL_SLACK_M`` each side (the drift towards the ego of one passing close by):
when that path comes that close to the ego's footprint beside it (not only beyond its
end), its speed is capped the same way, with d the distance along the path to the ego's
nearest corner. Followers on the ego's own lane are left to SUMO's car following.

Letting pass. The straight corridor may hold a vehicle whose lane path curves away from
the ego (a turning motorcycle facing the ego's side in a junction): when a held vehicle
and the ego have both stood still for ``HOLD_LIMIT_S``, the vehicle's path along its lanes
(``LANE_LOOK_M``) is tested against the ego's footprint, and a vehicle whose path is clear
drives on (SUMO's own rules still apply) instead of waiting for an ego that waits for it.
"""

from __future__ import annotations

import math

import libsumo
import numpy as np
import shapely
from shapely.geometry import LineString, Polygon

from drivevlm_sumo.actors import CLASSES
from drivevlm_sumo.config import SimConfig
from drivevlm_sumo.sim.geometry2d import overlapping
from drivevlm_sumo.sim.snapshot import CLASS_SIZE, EGO_ID, IS_PERSON, PREFIX_CLASS, Snapshot

# braking per class: its vType's decel (actors.py, read once rather than from SUMO each
# step); persons simply stop
DECEL_MPS2 = tuple(c.decel_mps2 for c in CLASSES)
CLASS_LENGTH = [float(v) for v in CLASS_SIZE[:, 0]]
CLASS_WIDTH = [float(v) for v in CLASS_SIZE[:, 1]]
JUNCTION_GAP_S = 3.0  # the gap road users accept before a crossing vehicle arrives
JUNCTION_MARGIN_M = 3.0
JUNCTION_RANGE_M = 40.0  # actors this close to the junction's centre are checked
STOP_LINE_GAP_M = 0.5
WALKERS_WAIT_ABOVE_MPS = 1.0  # walkers wait only for an ego moving faster than this
EMERGENCY_DECEL_MPS2 = 9.0  # vtypes.add.xml: a vehicle that cannot stop before the line goes
HOLD_LIMIT_S = 3.0  # a vehicle and the ego both standing this long: check its own lane path
LANE_LOOK_M = 8.0  # how far along its lanes a held vehicle's path is checked
# a vehicle passing close beside the ego drifts this far towards it within its lane (SUMO's
# sublane model; measured 0.3-0.5 m for cars passing an ego turned 40 degrees)
LATERAL_SLACK_M = 0.5
OFFSET_MIN_M = 0.05  # a vehicle this close to its lane's centre rides on it
MAX_HALF_CORRIDOR_M = 2.5  # a lane-path corridor's half width is never more than this


def _stopping_reach(speed: float, cls: int, cfg: SimConfig) -> float:
    return speed * cfg.yield_headway_s + speed * speed / (2.0 * DECEL_MPS2[cls]) + cfg.yield_gap_m


def blocked_actors(
    snap: Snapshot,
    ego_corners: list[tuple],
    ego_xy: tuple[float, float],
    cfg: SimConfig,
    curving: list[tuple[str, int, float]] | None = None,
) -> dict[str, float]:
    """The actors whose straight corridor holds the ego, each with its speed cap in m/s
    (module docstring). Plain Python over the few dozen actors of the snapshot. When
    ``curving`` is given, the vehicles it misses whose lane path might still reach the ego
    (near enough, the ego not behind their front) are appended to it as (id, class,
    stopping reach)."""
    ex, ey = ego_xy
    ego_reach = max(math.hypot(px - ex, py - ey) for px, py in ego_corners)
    blocked: dict[str, float] = {}
    for aid, (x, y, _z, yaw, speed, cls) in zip(snap.ids, snap.rows, strict=True):
        reach = _stopping_reach(speed, cls, cfg)
        half = 0.5 * CLASS_LENGTH[cls]
        dist = math.hypot(x - ex, y - ey)
        if dist > half + reach + ego_reach + MAX_HALF_CORRIDOR_M:
            continue
        c, s = math.cos(yaw), math.sin(yaw)
        # the ego's corners in the actor's frame (x along its heading, from its centre)
        local = [
            (c * (px - x) + s * (py - y), -s * (px - x) + c * (py - y)) for px, py in ego_corners
        ]
        w = 0.5 * CLASS_WIDTH[cls] + cfg.yield_margin_m
        corridor = [(half + reach, w), (half + reach, -w), (half, -w), (half, w)]
        if dist <= half + reach + ego_reach and overlapping(corridor, local):
            d = max(0.0, min(px for px, _ in local) - half)
            blocked[aid] = math.sqrt(max(0.0, 2.0 * DECEL_MPS2[cls] * (d - cfg.yield_gap_m)))
        elif curving is not None and not IS_PERSON[cls] and max(px for px, _ in local) > half:
            curving.append((aid, cls, reach))
    return blocked


def _from_position(shape: list[tuple], pos: float) -> list[tuple]:
    """The part of a lane shape from arc length ``pos`` on."""
    out: list[tuple] = []
    s = 0.0
    for (x0, y0), (x1, y1) in zip(shape, shape[1:], strict=False):
        seg = math.hypot(x1 - x0, y1 - y0)
        if s + seg >= pos:
            t = (pos - s) / seg if seg > 0 and pos > s else 0.0
            if not out:
                out.append((x0 + t * (x1 - x0), y0 + t * (y1 - y0)))
            out.append((x1, y1))
        s += seg
    return out or shape[-1:]


def _cut(pts: list[tuple], length: float) -> list[tuple]:
    """The first ``length`` metres of a polyline."""
    out, s = pts[:1], 0.0
    for (x0, y0), (x1, y1) in zip(pts, pts[1:], strict=False):
        seg = math.hypot(x1 - x0, y1 - y0)
        if s + seg >= length:
            t = (length - s) / seg if seg > 0 else 0.0
            out.append((x0 + t * (x1 - x0), y0 + t * (y1 - y0)))
            return out
        out.append((x1, y1))
        s += seg
    return out


class EgoYielding:
    """Caps the speed of actors whose path the ego blocks (module docstring); one per
    simulation."""

    def __init__(self, cfg: SimConfig):
        self.cfg = cfg
        self.capped: dict[str, float] = {}  # actor -> speed to restore (pedestrians) or -1
        self.events = 0  # actors newly capped this episode
        self._foe_cache: dict[str, frozenset[str]] = {}
        self._via_cache: dict[str, frozenset[str]] = {}  # edge -> junction paths it leads onto
        self._length_cache: dict[str, float] = {}
        self._shape_cache: dict[str, list[tuple]] = {}
        self._next_cache: dict[str, list[str]] = {}
        self._junction_xy: dict[str, tuple[float, float]] = {}
        self._link_cache: dict[tuple[str, str], tuple[str, bool]] = {}  # (vehicle, lane)
        self._held: dict[str, int] = {}  # vehicle -> steps held standing by a standing ego
        self.passing: set[str] = set()  # vehicles whose own lane path clears the ego
        self.let_pass = 0  # vehicles let go this episode

    def reset(self) -> None:
        self.capped.clear()
        self.events = 0
        self._held.clear()
        self.passing.clear()
        self.let_pass = 0
        self._foe_cache.clear()  # another town may be loaded
        self._via_cache.clear()
        self._length_cache.clear()
        self._shape_cache.clear()
        self._next_cache.clear()
        self._junction_xy.clear()
        self._link_cache.clear()

    def update(
        self,
        snap: Snapshot,
        ego_corners: list[tuple],
        ego_xy: tuple[float, float],
        ego_speed: float = 0.0,
    ):
        """Cap or release every actor of ``snap`` for the coming SUMO step."""
        if not self.cfg.yield_to_ego:
            return
        curving: list[tuple[str, int, float]] = []
        blocked = blocked_actors(snap, ego_corners, ego_xy, self.cfg, curving)
        blocked.update(self.lane_path_blocked(curving, ego_corners))
        self._let_pass(blocked, snap, ego_corners, ego_speed)
        for aid, v_cap in self.junction_conflicts(snap, ego_speed).items():
            blocked[aid] = min(blocked.get(aid, math.inf), v_cap)
        for aid in [a for a in self.capped if a not in blocked]:
            self._release(aid)
        for aid, v_cap in blocked.items():
            self._cap(aid, v_cap)

    def _let_pass(
        self, blocked: dict[str, float], snap: Snapshot, ego_corners: list[tuple], ego_speed: float
    ) -> None:
        """The corridor is straight, the vehicle's lane may not be: a vehicle held still
        for ``HOLD_LIMIT_S`` by an ego that stands too (each may be waiting for the other)
        is let go when its own lane path over the next ``LANE_LOOK_M`` clears the ego's
        footprint. Walkers stay held: SUMO's would walk into the ego."""
        speeds = dict(zip(snap.ids, snap.speed.tolist(), strict=True))
        for aid in [a for a in self._held if a not in blocked]:
            del self._held[aid]
        self.passing &= set(blocked)
        for aid in blocked:
            if aid in self.passing:
                continue
            if IS_PERSON[PREFIX_CLASS[aid[0]]] or ego_speed > 0.3 or speeds.get(aid, 0) > 0.3:
                self._held.pop(aid, None)
                continue
            self._held[aid] = self._held.get(aid, 0) + 1
            if self._held[aid] * self.cfg.step_length_s >= HOLD_LIMIT_S:
                self._held[aid] = 0  # checked again after another HOLD_LIMIT_S if not clear
                if not self._lane_path_hits(aid, ego_corners):
                    self.passing.add(aid)
                    self.let_pass += 1
        for aid in self.passing:
            del blocked[aid]

    def _lane_path(
        self, aid: str, length: float, follows: tuple[str, float] = ("", 0.0)
    ) -> tuple[LineString, float] | None:
        """The vehicle's next ``length`` metres along its lanes' centre lines, from its front:
        its lane, then (in a junction) the lane it leads onto, or (before one) the junction
        path on its route and the lane after it; with its offset from the lane's centre
        (SUMO's sublane model: two-wheelers ride at their lane's edge). None when SUMO
        cannot say, or when it is on lane ``follows[0]`` before position ``follows[1]``."""
        veh = libsumo.vehicle
        try:
            lane = veh.getLaneID(aid)
            pos = veh.getLanePosition(aid)
            if lane == follows[0] and pos < follows[1]:
                return None
            offset = veh.getLateralLanePosition(aid)
            lanes = [lane]
            if self._lane_length(lane) - pos >= length:
                pass  # the path ends on its lane
            elif lane.startswith(":"):
                lanes += self._next_lane(lane)
            else:
                links = veh.getNextLinks(aid)
                if links:
                    lanes += [ln for ln in (links[0][4], links[0][0]) if ln]
            pts = _from_position(self._lane_shape(lanes[0]), pos)
            for ln in lanes[1:]:
                pts += self._lane_shape(ln)
        except libsumo.TraCIException:
            return None
        path = _cut(pts, length)
        return (LineString(path), offset) if len(path) >= 2 else None

    @staticmethod
    def _path_near(path: LineString, offset: float, ego: Polygon, half_width: float):
        """The path moved sideways to where the vehicle rides, when it comes within
        ``half_width`` of the ego's footprint; else None."""
        if path.distance(ego) >= half_width + abs(offset):
            return None  # too far whichever side it rides on
        if abs(offset) > OFFSET_MIN_M:
            path = shapely.offset_curve(path, offset)
            if path.distance(ego) >= half_width:
                return None
        return path

    def _next_lane(self, internal_lane: str) -> list[str]:
        """The lane a junction's internal lane leads onto (a list of one, or empty)."""
        nxt = self._next_cache.get(internal_lane)
        if nxt is None:
            nxt = self._next_cache[internal_lane] = [
                link[0] for link in libsumo.lane.getLinks(internal_lane)[:1]
            ]
        return nxt

    def _lane_shape(self, lane: str) -> list[tuple]:
        shape = self._shape_cache.get(lane)
        if shape is None:
            shape = self._shape_cache[lane] = [p[:2] for p in libsumo.lane.getShape(lane)]
        return shape

    def _lane_path_hits(self, aid: str, ego_corners: list[tuple]) -> bool:
        """Whether the vehicle's next ``LANE_LOOK_M`` along its lanes (its width plus the
        corridor margin) overlap the ego."""
        found = self._lane_path(aid, LANE_LOOK_M)
        if found is None:
            return True  # keep it held
        path, offset = found
        half_width = 0.5 * CLASS_WIDTH[PREFIX_CLASS[aid[0]]] + self.cfg.yield_margin_m
        return self._path_near(path, offset, Polygon(ego_corners), half_width) is not None

    def lane_path_blocked(
        self, curving: list[tuple[str, int, float]], ego_corners: list[tuple]
    ) -> dict[str, float]:
        """Of the vehicles near the ego that their straight corridor misses (``curving``,
        from ``blocked_actors``), those whose lane path over their stopping distance comes
        within their half width plus ``yield_margin_m`` and ``LATERAL_SLACK_M`` of the ego:
        actor -> speed cap (module docstring, Curves)."""
        if not curving:
            return {}
        try:
            ego_at = (libsumo.vehicle.getLaneID(EGO_ID), libsumo.vehicle.getLanePosition(EGO_ID))
        except libsumo.TraCIException:
            ego_at = ("", 0.0)
        ego_poly: Polygon | None = None
        caps: dict[str, float] = {}
        for aid, cls, reach in curving:
            # followers on the ego's lane are skipped: SUMO's car following has it as leader
            found = self._lane_path(aid, reach, follows=ego_at)
            if found is None:
                continue
            path, offset = found
            if ego_poly is None:
                ego_poly, ego_points = Polygon(ego_corners), shapely.points(ego_corners)
            half_width = 0.5 * CLASS_WIDTH[cls] + self.cfg.yield_margin_m + LATERAL_SLACK_M
            path = self._path_near(path, offset, ego_poly, half_width)
            if path is None:
                continue
            d = float(shapely.line_locate_point(path, ego_points).min())
            if d >= path.length - 1e-6:
                continue  # the ego lies beyond the path's end, not beside it
            caps[aid] = math.sqrt(max(0.0, 2.0 * DECEL_MPS2[cls] * (d - self.cfg.yield_gap_m)))
        return caps

    def _lane_length(self, lane: str) -> float:
        length = self._length_cache.get(lane)
        if length is None:
            length = self._length_cache[lane] = libsumo.lane.getLength(lane)
        return length

    def _edge_vias(self, lane: str) -> frozenset[str]:
        """The junction paths (internal lanes) that any lane of ``lane``'s edge leads
        onto: a vehicle's next junction path is one of them, whichever lane it ends on."""
        edge = lane.rsplit("_", 1)[0]
        vias = self._via_cache.get(edge)
        if vias is None:
            lanes = [f"{edge}_{i}" for i in range(libsumo.edge.getLaneNumber(edge))]
            vias = frozenset(
                link[4] for ln in lanes for link in libsumo.lane.getLinks(ln) if link[4]
            )
            self._via_cache[edge] = vias
        return vias

    def _foes(self, lane: str) -> frozenset[str]:
        foes = self._foe_cache.get(lane)
        if foes is None:
            foes = self._foe_cache[lane] = frozenset(libsumo.lane.getInternalFoes(lane))
        return foes

    def _ego_paths(self, ego_speed: float) -> tuple[frozenset[str], bool, str]:
        """The junction paths the ego holds or is about to take, whether it is inside the
        junction, and the junction's id ("" when none)."""
        veh = libsumo.vehicle
        try:
            lane = veh.getLaneID(EGO_ID)
            if lane.startswith(":"):
                return frozenset([lane]), True, lane[1:].rsplit("_", 2)[0]
            ahead = self._lane_length(lane) - veh.getLanePosition(EGO_ID)
            if ahead > ego_speed * JUNCTION_GAP_S + JUNCTION_MARGIN_M:
                return frozenset(), False, ""
            links = veh.getNextLinks(EGO_ID)
        except libsumo.TraCIException:
            return frozenset(), False, ""
        if not links or not links[0][4]:
            return frozenset(), False, ""
        via = links[0][4]
        return frozenset([via]), False, via[1:].rsplit("_", 2)[0]

    def junction_conflicts(self, snap: Snapshot, ego_speed: float) -> dict[str, float]:
        """The junction stage of the module docstring: actor -> speed cap."""
        paths, inside, junction = self._ego_paths(ego_speed)
        if not paths:
            return {}
        foes = frozenset().union(*(self._foes(p) for p in paths))
        if not foes:
            return {}  # no path crosses the ego's (a corner's joint, a plain merge-free link)
        if junction not in self._junction_xy:
            self._junction_xy[junction] = libsumo.junction.getPosition(junction)
        jx, jy = self._junction_xy[junction]
        caps: dict[str, float] = {}
        veh = libsumo.vehicle
        rel = snap.xy - (jx, jy)
        near = np.flatnonzero(np.einsum("ij,ij->i", rel, rel) <= JUNCTION_RANGE_M**2)
        for i in near.tolist():
            aid, (_x, _y, _z, _yaw, speed, cls) = snap.ids[i], snap.rows[i]
            try:
                if IS_PERSON[cls]:
                    if ego_speed < WALKERS_WAIT_ABOVE_MPS:
                        continue  # a standing ego lets walkers go (it waits for them)
                    road = libsumo.person.getRoadID(aid)
                    if road.startswith(":") and "_w" in road:
                        if libsumo.person.getNextEdge(aid) + "_0" in foes:
                            caps[aid] = 0.0
                    continue
                lane = veh.getLaneID(aid)
                if lane.startswith(":"):
                    continue  # already in the junction: the corridor stage watches it
                if foes.isdisjoint(self._edge_vias(lane)):
                    continue  # no path from its edge crosses the ego's
                link = self._next_link(aid, lane)
                if link is None or link[0] not in foes or (link[1] and not inside):
                    continue
                d = self._lane_length(lane) - veh.getLanePosition(aid)
                if d < speed * speed / (2.0 * EMERGENCY_DECEL_MPS2):
                    continue  # too close to stop
                caps[aid] = math.sqrt(2.0 * DECEL_MPS2[cls] * max(0.0, d - STOP_LINE_GAP_M))
            except libsumo.TraCIException:
                continue  # it left the simulation
        return caps

    def _next_link(self, aid: str, lane: str) -> tuple[str, bool] | None:
        """(junction path, has priority) of the vehicle's next link from ``lane``. Kept per
        (vehicle, lane): routes are only ever extended past their last edge (traffic.py),
        so the next link from a lane stays the same while the vehicle is on it; a vehicle
        on its route's last edge has none, and is asked again next step."""
        key = (aid, lane)
        link = self._link_cache.get(key)
        if link is None:
            links = libsumo.vehicle.getNextLinks(aid)
            if not links:
                return None
            link = self._link_cache[key] = (links[0][4], bool(links[0][1]))
        return link

    def _cap(self, aid: str, v_cap: float) -> None:
        pedestrian = IS_PERSON[PREFIX_CLASS[aid[0]]]
        try:
            if aid not in self.capped:
                self.events += 1
                if pedestrian:
                    walk = libsumo.person.getSpeed(aid)
                    self.capped[aid] = walk if walk > 0.3 else libsumo.person.getMaxSpeed(aid)
                else:
                    self.capped[aid] = -1.0
            if pedestrian:
                # a walker either keeps walking or waits: SUMO persons have no braking
                libsumo.person.setSpeed(aid, 0.0 if v_cap < self.capped[aid] else self.capped[aid])
            else:
                libsumo.vehicle.setSpeed(aid, v_cap)
        except libsumo.TraCIException:
            self.capped.pop(aid, None)  # it left the simulation

    def _release(self, aid: str) -> None:
        restore = self.capped.pop(aid)
        try:
            if IS_PERSON[PREFIX_CLASS[aid[0]]]:
                libsumo.person.setSpeed(aid, restore)
            else:
                libsumo.vehicle.setSpeed(aid, -1.0)
        except libsumo.TraCIException:
            pass  # it left the simulation
