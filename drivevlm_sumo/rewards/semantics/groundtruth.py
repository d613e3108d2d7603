"""The simulator-ground-truth semantic back end (the default when no model is configured).

- Detector: the camera's ground-truth detections (``info["detections"]``, or, when the
  camera is not drawn, its quick projection pass), thinned the way a small real detector
  thins them: each visible actor is found with probability ``detector_recall`` of its box
  height and visible fraction (below). ``detector="oracle"`` keeps every visible actor.
- Describer: picks the reference description from the simulator. With the window (the
  default, ``dynamic_view="window"``): of the critical actors (pedestrian, cyclist,
  motorcycle, animal) among the detections within 50 m, the one with the highest dynamic
  risk (below) is the subject; "directly ahead on the road" when it is in the ego's
  corridor now and stays within its width over the horizon, "crossing the road ahead" when
  it moves across or into it; no actor predicted to conflict gives "The road ahead is
  clear". With the current frame only (``dynamic_view="frame"``: Table 6's "w/o
  First-View", and runs trained before 2026-12-22), the most at-risk critical detection by
  its static risk, "directly ahead" when in the ego's lane and heading along it.
- Similarity: a stand-in for CLIP cosine similarity derived from ground-truth risk.

Static risk of an actor, r in [0, 1] (0: no conflict, 1: contact), read from the current
frame (``static_risk="frame"``, the default): for an actor inside the ego's corridor (within
2.5 m of its path, or the footprint width below) and not behind it,

    r = clip((D0 - gap) / D0, 0, 1),   D0 = 10 m

with gap the bumper-to-bumper distance ahead along the path. With ``static_risk="motion"``
(runs trained before 2026-12-22) actors closing on the path within 6 m count too, and

    r = max( clip((D0 - gap) / D0, 0, 1),  clip((T0 - ttc) / T0, 0, 1) ),   T0 = 3 s

with ttc = gap / closing speed (the ego's speed less the actor's along the path).

Dynamic risk of a critical actor (docs/rewards.md#the-dynamic-pathways-ground-truth): its
plan from SUMO and its motion over the K+1 snapshots (sim/intent.py) give its predicted
positions; the ego drives on along its planned route at its speed; every 0.25 s up to the
horizon H = 3 s an actor inside the corridor and not behind the ego scores the distance term
of the gap at that time, weighted 1 - 0.5 t / H; the dynamic risk is the largest score.

The path of the static risk is, with ``risk_path``
(``SemanticConfig``), a straight line along the ego's heading ("heading", the default) or
its planned route ahead, the observation's 15 waypoints over 30 m and straight on past
them ("route"): on a turn the straight line points past the road users the ego is about
to meet (measured on the reference policy's 10 test collisions:
docs/reports/2026-12-collisions.md#straight-and-route-corridors-on-the-test-collisions);
the dynamic risk always follows the route. With ``risk_proximity="closing"`` (motion
risk only) the distance term counts only while the closing speed is above 0.1 m/s (a road
user waiting ahead of a waiting ego is no conflict: docs/rewards.md#risk-proximity);
the default, ``"always"``, counts it whatever the closing speed. With
``risk_corridor="footprint"`` "in the path" is within half the ego's width, half the
actor's and 0.5 m of the path (1.85 m for a motorcycle beside a 1.9 m wide ego), not 2.5
m: the fixed corridor holds a road user standing beside the ego's way, where it can pass
with room to spare, at risk up to 1 (docs/rewards.md#risk-corridor-width). The BEV's risk
is the largest static risk of any actor around the ego; the camera's is the risk of the
actor the describer describes (its dynamic risk with the window, its static risk with the
frame; 0 for a clear-road description); both are 1 on a collision step.
With r the view's risk:

    sim(view, positive goal) = sim(view, clear road) = sim(view, safe-driving task)
                             = S_HI - (S_HI - S_LO) r
    sim(view, negative goal)                        = S_LO + (S_HI - S_LO) r
    sim(view, description of what is in view)       = S_HI   (the true description)
    sim(view, another reference description)        = S_LO
    sim(view, "A car")  (VLM-RM's baseline prompt)   = (S_HI + S_LO) / 2

with S_HI = 0.45 and S_LO = 0.0. Consequences, with alpha = beta = 0.5 (Eqs. 2, 6, 8, 9):
the static pathway is 0.225 on a clear road and -0.225 at contact (R_norm 1 and 0 with the
paper's bounds -0.1, 0.2); the dynamic pathway (Eq. 6) is 0 when the gate is shut or the
described actor poses no risk and falls linearly to -0.225 as its risk reaches 1, the
sharp penalty of the paper's case studies (Appendix F). A wrong description (the LVLM
imperfection model) scores S_LO, so Eq. 6 gives +0.225 (1 - r): a bonus. The back end
grounds exactly these texts; any other goal is refused when the reward is built.

Detector recall (the attentional gate's "small real detector"), for a box of height h
pixels and visible fraction v in the 224-px-high default camera:

    recall(h, v) = R_MAX / (1 + exp(-(h - H50) / H_WIDTH)) * clip((v - V0) / (V1 - V0), 0, 1)

R_MAX = 0.9, H50 = 18 px, H_WIDTH = 4 px, V0 = 0.25, V1 = 0.75. Where the numbers come
from: COCO's small/medium boundary (32 x 32 px at the detector's 640-px input, about 50 px
tall for a pedestrian, 18 px in a 224-px frame) is where one-stage detectors such as
YOLOv8 find about half the objects (COCO small-object AR roughly 0.4-0.5), and large
objects are found about 90 % of the time (COCO AR_large); pedestrian benchmarks
(CityPersons, KITTI "hard") treat visibility under about 35-50 % as heavy occlusion, where
miss rates rise steeply, so recall falls linearly from 75 % to 25 % visible. Whether an
actor is found is a deterministic draw from (actor, simulation time, seed), so synchronous
and asynchronous annotation see the same detections.
"""

from __future__ import annotations

import hashlib
import math
from dataclasses import dataclass
from typing import Any

import numpy as np

from drivevlm_sumo.checked import Checked
from drivevlm_sumo.errors import ConfigError, unknown_choice
from drivevlm_sumo.rewards.context import RewardContext, wrap_angle
from drivevlm_sumo.rewards.vocabulary import (
    ANIMAL_DESCRIPTION,
    CLEAR_ROAD,
    L_NEG,
    L_POS,
    REFERENCE_DESCRIPTIONS,
    SUBJECT,
    VLM_RM_BASELINE,
    VLM_RM_TARGET,
    describe_actor,
)
from drivevlm_sumo.sim.geometry2d import path_frame
from drivevlm_sumo.sim.intent import HORIZON_S, Intent, positions
from drivevlm_sumo.sim.snapshot import ANIMAL, CLASS_SIZE

S_HI, S_LO = 0.45, 0.0
S_MID = 0.5 * (S_HI + S_LO)
D0_M, T0_S = 10.0, 3.0
CORRIDOR_M, APPROACH_M = 2.5, 6.0
# the corridor's half width with risk_corridor="footprint": both half widths and this margin
# (the interaction report's path corridor, evaluation/interactions.py)
FOOTPRINT_MARGIN_M = 0.5
RISK_CORRIDORS = ("fixed", "footprint")
RISK_PATHS = ("heading", "route")  # the ego's path: straight ahead, or its planned route
# when the distance term counts: always (the default), or only while the gap is closing
RISK_PROXIMITY = ("always", "closing")
# what the static pathway's risk reads: the current frame (where actors are now, no
# velocity: the default) | motion (closing speeds and time to collision: runs trained
# before 2026-12-22)
STATIC_RISKS = ("frame", "motion")
# what the dynamic pathway's describer reads: the K+1-frame window and SUMO's intents (the
# default) | frame (the current frame only: Table 6's "w/o First-View", and runs trained
# before 2026-12-22)
DYNAMIC_VIEWS = ("window", "frame")
# the dynamic risk (docs/rewards.md#the-dynamic-pathways-ground-truth): predicted every
# HORIZON_STEP_S up to sim.intent.HORIZON_S, a conflict at the horizon weighted this much
HORIZON_STEP_S = 0.25
HORIZON_WEIGHT = 0.5
TIMES = np.arange(0.0, HORIZON_S + 1e-9, HORIZON_STEP_S)
DISCOUNT = 1.0 - (1.0 - HORIZON_WEIGHT) * TIMES / HORIZON_S
HAZARD_DESCRIPTIONS = REFERENCE_DESCRIPTIONS[:-1]  # all but the clear road
DESCRIPTION_RANGE_M = 50.0
RISK_RANGE_M = 50.0  # no actor farther away reaches a risk above 0 (3 s at 60 km/h closing)
TEXT_SIMILARITY = 0.5  # sim(T(a), T(b)) between two different goal texts (VLM-RM)
# detector recall (module docstring)
R_MAX, H50_PX, H_WIDTH_PX = 0.9, 18.0, 4.0
V0, V1 = 0.25, 0.75
SAFE_TEXTS = (L_POS, CLEAR_ROAD, VLM_RM_TARGET)  # fall with risk
GROUNDED_TEXTS = (*SAFE_TEXTS, L_NEG, VLM_RM_BASELINE, *REFERENCE_DESCRIPTIONS)


def detector_recall(height_px: float, visible_fraction: float) -> float:
    """Probability that the ground-truth detector finds a box (module docstring)."""
    size = R_MAX / (1.0 + math.exp(-(height_px - H50_PX) / H_WIDTH_PX))
    return size * min(max((visible_fraction - V0) / (V1 - V0), 0.0), 1.0)


def _uniform(seed: int, actor_id: str, time_s: float) -> float:
    """A reproducible U(0, 1) draw for one actor at one simulation time, independent of the
    draws at other times: a cryptographic hash of the key. (A CRC is linear in its input,
    so the CRC-32 used before 2026-12-22 gave one actor's draws at nearby times in strongly
    correlated runs: a box the recall model finds 29 % of the time went unfound for 5 s in
    about 1 window in 12, where independent draws give 1 in 10^7.)"""
    key = f"{seed}:{actor_id}:{round(time_s * 1000)}".encode()
    return int.from_bytes(hashlib.blake2b(key, digest_size=8).digest(), "little") / 2**64


@dataclass(frozen=True)
class GroundTruthNoise(Checked):
    """Injected errors for sensitivity studies (all off by default). The last three are
    the LVLM imperfection model (docs/rewards.md#the-lvlm-imperfection-model): its rates
    and their sources are in ``LVLM_IMPERFECTION``."""

    miss_rate: float = 0.0  # each detection dropped with this probability
    false_alarm_rate: float = 0.0  # a spurious critical detection per step
    similarity_std: float = 0.0  # Gaussian noise on every similarity
    # LVLM imperfection: a described hazard replaced by another reference description
    wrong_description_rate: float = 0.0
    # the description reaching the reward this many env steps after the frames it
    # describes (rewards/drivevlm.py)
    latency_steps: int = 0
    # a hazard description on a frame where nothing is predicted to conflict
    spurious_description_rate: float = 0.0

    def __post_init__(self) -> None:
        super().__post_init__()
        for name in (
            "miss_rate",
            "false_alarm_rate",
            "wrong_description_rate",
            "spurious_description_rate",
        ):
            value = getattr(self, name)
            if not 0.0 <= value <= 1.0:
                raise ConfigError(f"semantics.noise.{name}={value!r} must be in [0, 1]")
        if self.latency_steps < 0 or self.similarity_std < 0:
            raise ConfigError(
                f"semantics.noise: latency_steps={self.latency_steps!r} and "
                f"similarity_std={self.similarity_std!r} must be >= 0"
            )


# The LVLM imperfection model's rates, each with its source (fixed before any training used
# them; docs/rewards.md#the-lvlm-imperfection-model): a scenario file opts in with
# ``reward_config: {semantics: {noise: ...}}``
LVLM_IMPERFECTION = {
    # the paper's pipeline annotates at about 1 Hz (§3.5.2) and cites 500-2000 ms per LVLM
    # inference (§1): 1 s is 10 steps of 0.1 s
    "latency_steps": 10,
    # each subject has two items that differ only in motion over the 4 frames ("directly
    # ahead" / "crossing"); the paper reports the LVLM confusing them without the first
    # view (§4.6.1); taken as 1 description in 5 (a stated assumption, not a measured one)
    "wrong_description_rate": 0.2,
    # hallucinated hazards on routine frames ("A vehicle might suddenly appear" on a clear
    # road, §4.6.2); taken as 1 frame in 20 (a stated assumption, not a measured one)
    "spurious_description_rate": 0.05,
}


def _risk(
    s_along: float,
    offset: float,
    rel: float,
    speed: float,
    cls: int,
    scene,
    closing_only: bool = False,
    footprint: bool = False,
    frame: bool = False,
) -> float:
    """The risk of an actor at arc length ``s_along`` along the ego's path and signed
    ``offset`` from it (left positive), heading ``rel`` from the path's direction there;
    with ``closing_only`` the distance term counts only while the gap closes; with
    ``footprint`` the corridor is as wide as the two road users plus a margin, not 2.5 m
    either side; with ``frame`` only where the actor is now counts (no velocity: the
    distance term alone, in the corridor alone)."""
    d = abs(offset)
    half = corridor_half_width(cls, scene, footprint)
    gap = max(s_along - 0.5 * scene.ego_length_m - 0.5 * float(CLASS_SIZE[cls][0]), 0.0)
    if frame:
        if d >= half or s_along < -0.5 * scene.ego_length_m:
            return 0.0
        return min(max((D0_M - gap) / D0_M, 0.0), 1.0)
    v_along, v_lat = speed * math.cos(rel), speed * math.sin(rel)
    closing_lat = -v_lat if offset > 0 else v_lat  # > 0: moving towards the path
    in_path = d < half or (d < APPROACH_M and closing_lat > 0.3)
    if not in_path or s_along < -0.5 * scene.ego_length_m:
        return 0.0
    closing = scene.ego.speed - v_along
    ttc = gap / closing if closing > 0.1 else math.inf
    proximity = min(max((D0_M - gap) / D0_M, 0.0), 1.0)
    if closing_only and not closing > 0.1:
        proximity = 0.0
    urgency = min(max((T0_S - ttc) / T0_S, 0.0), 1.0) if math.isfinite(ttc) else 0.0
    return max(proximity, urgency)


def corridor_half_width(cls: int, scene, footprint: bool) -> float:
    """How far from the ego's path an actor of class ``cls`` is in it (module docstring)."""
    if not footprint:
        return CORRIDOR_M
    return 0.5 * scene.ego_width_m + 0.5 * float(CLASS_SIZE[cls][1]) + FOOTPRINT_MARGIN_M


def actor_risk(
    ctx: RewardContext,
    index: int,
    closing_only: bool = False,
    footprint: bool = False,
    frame: bool = False,
) -> float:
    """Ground-truth risk of snapshot actor ``index`` for the ego, its path a straight line
    along the ego's heading (``risk_path="heading"``; module docstring)."""
    scene = ctx.world
    snap, st = scene.snapshot, scene.ego
    x, y, _, yaw, speed, cls = snap.rows[index]
    dx, dy = x - st.x, y - st.y
    if dx * dx + dy * dy > RISK_RANGE_M**2:
        return 0.0
    c, s = math.cos(st.yaw), math.sin(st.yaw)
    xe, ye = c * dx + s * dy, -s * dx + c * dy
    rel = wrap_angle(yaw - st.yaw)
    return _risk(xe, ye, rel, speed, cls, scene, closing_only, footprint, frame)


def route_risks(
    ctx: RewardContext, closing_only: bool = False, footprint: bool = False, frame: bool = False
) -> list[float]:
    """Every snapshot actor's ground-truth risk, its path the ego's planned route ahead
    (``risk_path="route"``; module docstring): arc length, offset and heading are taken
    along the route's polyline from the ego's centre, straight on past its last point."""
    scene = ctx.world
    snap, st = scene.snapshot, scene.ego
    n = len(snap.ids)
    if n == 0:
        return []
    route = scene.route_ahead
    if route is None or len(route) < 1:
        return [actor_risk(ctx, i, closing_only, footprint, frame) for i in range(n)]
    rel_xy = snap.xy - np.array([st.x, st.y])
    near = np.flatnonzero(np.einsum("ij,ij->i", rel_xy, rel_xy) <= RISK_RANGE_M**2)
    risks = [0.0] * n
    if len(near) == 0:
        return risks
    c, s = math.cos(st.yaw), math.sin(st.yaw)
    pts = np.column_stack(
        [c * rel_xy[near, 0] + s * rel_xy[near, 1], -s * rel_xy[near, 0] + c * rel_xy[near, 1]]
    )
    path = np.vstack([[0.0, 0.0], np.asarray(route, dtype=float)])
    along, offset, heading = (a.tolist() for a in path_frame(path, pts))
    for j, i in enumerate(near.tolist()):
        _, _, _, yaw, speed, cls = snap.rows[i]
        rel = wrap_angle(yaw - st.yaw - heading[j])
        risks[i] = _risk(
            along[j], offset[j], rel, speed, cls, scene, closing_only, footprint, frame
        )
    return risks


def ego_route(scene) -> np.ndarray:
    """The ego's planned route ahead as a polyline in its frame from its centre (straight
    ahead when the scene has none)."""
    route = scene.route_ahead
    if route is None or len(route) < 1:
        return np.array([[0.0, 0.0], [1.0, 0.0]])
    return np.vstack([[0.0, 0.0], np.asarray(route, dtype=float)])


@dataclass(frozen=True)
class Prediction:
    """An actor's predicted conflict with the ego over the horizon: the dynamic risk, when
    it peaks, and whether the actor is in the ego's path now and stays within the path's
    width over the whole horizon (standing in it or moving along it)."""

    risk: float
    peak_s: float
    in_path_now: bool
    stays_in_path: bool


def dynamic_risk(scene, intent: Intent, cls: int, footprint: bool = False) -> Prediction:
    """The predicted conflict of an actor's intent with the ego's route (module docstring,
    dynamic risk): the ego drives on along its route at its speed, the actor along its
    intent; at each time t up to the horizon, an actor inside the ego's corridor and not
    behind it scores the distance term of the gap between them, weighted
    1 - (1 - HORIZON_WEIGHT) t / HORIZON_S; the risk is the largest score."""
    st = scene.ego
    pts = positions(intent, TIMES) - (st.x, st.y)
    c, s = math.cos(st.yaw), math.sin(st.yaw)
    ego_frame = np.column_stack([c * pts[:, 0] + s * pts[:, 1], -s * pts[:, 0] + c * pts[:, 1]])
    along, offset, _ = path_frame(ego_route(scene), ego_frame)
    ahead = along - st.speed * TIMES  # from the ego's predicted centre, along its route
    half_len = 0.5 * scene.ego_length_m
    inside = (np.abs(offset) < corridor_half_width(cls, scene, footprint)) & (ahead >= -half_len)
    gap = np.maximum(ahead - half_len - 0.5 * float(CLASS_SIZE[cls][0]), 0.0)
    score = np.where(inside, np.clip((D0_M - gap) / D0_M, 0.0, 1.0), 0.0) * DISCOUNT
    k = int(np.argmax(score))
    beside = np.abs(offset) < corridor_half_width(cls, scene, footprint)
    return Prediction(float(score[k]), float(TIMES[k]), bool(inside[0]), bool(beside.all()))


def describe_prediction(cls: int, prediction: Prediction) -> str:
    """The reference description of an actor predicted to conflict: "directly ahead" when
    it is in the ego's path now and stays in it (standing or moving along), "crossing" when
    it moves across or into the path; an animal is "on the road"."""
    if cls == ANIMAL:
        return ANIMAL_DESCRIPTION
    where = (
        "is directly ahead on the road"
        if prediction.in_path_now and prediction.stays_in_path
        else "is crossing the road ahead"
    )
    return f"{SUBJECT[cls]} {where}"


@dataclass(frozen=True)
class Described:
    """The describer's true account of a step: the description, the described actor's risk
    (what the camera window shows; 0 for the clear road) and its id ("" for none)."""

    text: str
    risk: float
    actor_id: str = ""


class GroundTruthSemantics:
    """Detector, describer and similarity from simulator ground truth.

    :param noise: injected errors for sensitivity studies
    :param seed: seed of the noise and of the detector's draws
    :param oracle: the detector finds every visible actor (no recall model)
    """

    name = "groundtruth"
    needs_images = False

    def __init__(
        self,
        noise: GroundTruthNoise | None = None,
        seed: int = 0,
        oracle: bool = False,
        risk_path: str = "heading",
        risk_proximity: str = "always",
        risk_corridor: str = "fixed",
        static_risk: str = "frame",
        dynamic_view: str = "window",
    ):
        if static_risk not in STATIC_RISKS:
            raise unknown_choice("static_risk", static_risk, STATIC_RISKS)
        if dynamic_view not in DYNAMIC_VIEWS:
            raise unknown_choice("dynamic_view", dynamic_view, DYNAMIC_VIEWS)
        if static_risk == "frame" and risk_proximity == "closing":
            raise ConfigError(
                "semantics: risk_proximity='closing' reads closing speeds, which "
                "static_risk='frame' (the current frame, no velocity) does not have; use "
                "static_risk='motion' with it"
            )
        self.frame = static_risk == "frame"
        self.window = dynamic_view == "window"
        if risk_path not in RISK_PATHS:
            raise unknown_choice("risk_path", risk_path, RISK_PATHS)
        if risk_proximity not in RISK_PROXIMITY:
            raise unknown_choice("risk_proximity", risk_proximity, RISK_PROXIMITY)
        if risk_corridor not in RISK_CORRIDORS:
            raise unknown_choice("risk_corridor", risk_corridor, RISK_CORRIDORS)
        self.closing_only = risk_proximity == "closing"
        self.footprint = risk_corridor == "footprint"
        self.noise = noise or GroundTruthNoise()
        self.seed = seed
        self.oracle = oracle
        self.risk_path = risk_path
        self.rng = np.random.default_rng(seed)
        # per snapshot: (snapshot, actor risks, detections, Described, the boxes in view
        # before the detector's recall thinned them)
        self._cache: list[Any] = [None, None, None, None, None]

    def _step_cache(self, ctx: RewardContext) -> list[Any]:
        snap = ctx.world.snapshot
        if self._cache[0] is not snap:
            closing, footprint, frame = self.closing_only, self.footprint, self.frame
            if self.risk_path == "route":
                risks = route_risks(ctx, closing, footprint, frame)
            else:
                n = len(snap.ids)
                risks = [actor_risk(ctx, i, closing, footprint, frame) for i in range(n)]
            self._cache = [snap, risks, None, None, None]
        return self._cache

    def _risks(self, ctx: RewardContext) -> list[float]:
        """Every snapshot actor's risk, computed once per step."""
        return self._step_cache(ctx)[1]

    # ------------------------------------------------------------------ detector
    def detect(self, ctx: RewardContext) -> list[dict[str, Any]]:
        """This step's detections, drawn once per step."""
        cache = self._step_cache(ctx)
        if cache[2] is None:
            cache[4] = ctx.world.detect()
            cache[2] = self._detect(ctx, cache[4])
        return cache[2]

    def _detect(self, ctx: RewardContext, dets: list[dict[str, Any]]) -> list[dict[str, Any]]:
        if not self.oracle:
            t = ctx.world.snapshot.time_s
            dets = [
                d
                for d in dets
                if _uniform(self.seed, d["actor_id"], t)
                < detector_recall(d["bbox"][3] - d["bbox"][1], d["visible_fraction"])
            ]
        n = self.noise
        if n.miss_rate > 0:
            dets = [d for d in dets if self.rng.random() >= n.miss_rate]
        if n.false_alarm_rate > 0 and self.rng.random() < n.false_alarm_rate:
            dets = [
                *dets,
                {
                    "cls": "person",
                    "bbox": (0, 0, 1, 1),
                    "distance_m": 30.0,
                    "actor_id": "false_alarm",
                    "visible_fraction": 1.0,
                },
            ]
        return dets

    # ------------------------------------------------------------------ describer
    def described(self, ctx: RewardContext) -> Described:
        """The true description of the step's detections (module docstring, describer):
        with the window (the default), the detected critical actor within 50 m with the
        highest dynamic risk, or the clear road when none is predicted to conflict; with
        the current frame only, the detected critical actor with the highest static risk,
        described from where it is and which way it faces now."""
        cache = self._step_cache(ctx)
        if cache[3] is None:
            dets = self.detect(ctx)
            ids = {d["actor_id"] for d in dets if d["distance_m"] <= DESCRIPTION_RANGE_M}
            cache[3] = self._from_window(ctx, ids) if self.window else self._from_frame(ctx, ids)
        return cache[3]

    def _from_window(self, ctx: RewardContext, ids: set[str]) -> Described:
        scene = ctx.world
        snap, intents = scene.snapshot, scene.intents()
        best: tuple[float, int, Prediction] | None = None
        for i, key in enumerate(snap.ids):
            cls = snap.rows[i][5]
            if key not in ids or cls not in SUBJECT or key not in intents:
                continue
            pred = dynamic_risk(scene, intents[key], cls, self.footprint)
            if pred.risk > 0 and (best is None or pred.risk > best[0]):
                best = (pred.risk, i, pred)
        if best is None:
            return Described(CLEAR_ROAD, 0.0)
        risk, i, pred = best
        return Described(describe_prediction(snap.rows[i][5], pred), risk, snap.ids[i])

    def _from_frame(self, ctx: RewardContext, ids: set[str]) -> Described:
        snap, risks = ctx.world.snapshot, self._risks(ctx)
        best, best_r = None, -1.0
        for i, key in enumerate(snap.ids):
            if key in ids and snap.rows[i][5] in SUBJECT and risks[i] > best_r:
                best, best_r = i, risks[i]
        text = describe_actor(ctx, best) if best is not None else None
        if text is None or best is None:
            return Described(CLEAR_ROAD, 0.0)
        return Described(text, max(best_r, 0.0), snap.ids[best])

    def step_record(
        self,
    ) -> tuple[Any, list[float], list | None, Described | None, list | None]:
        """The last step's snapshot, every actor's static risk, the detections (None when
        not asked for), the describer's account (None when nothing was described: the
        gate was shut) and every box in view before the detector's recall thinned them."""
        snap, risks, dets, account, in_view = self._cache
        return snap, risks, dets, account, in_view

    def describe(self, ctx: RewardContext, detections) -> str:
        """The description the reward reads: the true one, or with the imperfection model
        (``GroundTruthNoise``) a wrong or a spurious one, drawn reproducibly from the
        simulation time."""
        text = self.described(ctx).text
        n, t = self.noise, ctx.world.snapshot.time_s
        if text == CLEAR_ROAD:
            if n.spurious_description_rate > 0:
                if _uniform(self.seed, "spurious", t) < n.spurious_description_rate:
                    pick = _uniform(self.seed, "spurious-item", t)
                    text = HAZARD_DESCRIPTIONS[int(pick * len(HAZARD_DESCRIPTIONS))]
        elif n.wrong_description_rate > 0:
            if _uniform(self.seed, "wrong", t) < n.wrong_description_rate:
                others = [d for d in REFERENCE_DESCRIPTIONS if d != text]
                text = others[int(_uniform(self.seed, "wrong-item", t) * len(others))]
        return text

    # ------------------------------------------------------------------ similarity
    def view_risk(self, ctx: RewardContext, view: str) -> float:
        """The BEV's risk (every actor around the ego) or the camera's (the described
        actor's); 1 on a collision step."""
        if ctx.collision is not None:
            return 1.0
        if view == "camera":
            return self.described(ctx).risk
        return max(self._risks(ctx), default=0.0)

    def similarity(self, view: str, ctx: RewardContext, texts: list[str]) -> list[float]:
        """Stand-in cosine similarity of the ``view`` ("bev" or "camera") to each text."""
        risk = self.view_risk(ctx, view)
        span = S_HI - S_LO
        out = []
        for text in texts:
            if text in SAFE_TEXTS:
                sim = S_HI - span * risk
            elif text == L_NEG:
                sim = S_LO + span * risk
            elif text == VLM_RM_BASELINE:
                sim = S_MID
            elif text in REFERENCE_DESCRIPTIONS:
                sim = S_HI if text == self.described(ctx).text else S_LO
            else:
                raise ValueError(
                    f"the groundtruth similarity back end cannot ground {text!r}; "
                    f"it grounds {list(GROUNDED_TEXTS)}"
                )
            out.append(sim)
        if self.noise.similarity_std > 0:
            noise = self.rng.normal(0.0, self.noise.similarity_std, size=len(out))
            out = [min(max(v + float(e), -1.0), 1.0) for v, e in zip(out, noise, strict=True)]
        return out

    def text_similarity(self, a: str, b: str) -> float:
        return 1.0 if a == b else TEXT_SIMILARITY
