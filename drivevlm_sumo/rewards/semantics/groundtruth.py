"""The simulator-ground-truth semantic back end (the default when no model is configured).

- Detector: the camera's ground-truth detections (``info["detections"]``, or, when the
  camera is not drawn, its quick projection pass), thinned the way a small real detector
  thins them: each visible actor is found with probability ``detector_recall`` of its box
  height and visible fraction (below). ``detector="oracle"`` keeps every visible actor.
- Describer: picks the reference description from the simulator: the most at-risk
  critical actor (pedestrian, cyclist, motorcycle) among the detections gives the subject
  and "directly ahead on the road" (in the ego's lane, moving along it) or "crossing the
  road ahead"; no critical detection within 50 m gives "The road ahead is clear".
- Similarity: a stand-in for CLIP cosine similarity derived from ground-truth risk.

Ground-truth risk of an actor, r in [0, 1] (0: no conflict, 1: contact), for actors in or
heading into the ego's path (within 2.5 m of it, or within 6 m and closing on it):

    r = max( clip((D0 - gap) / D0, 0, 1),  clip((T0 - ttc) / T0, 0, 1) ),   D0 = 10 m, T0 = 3 s

with gap the bumper-to-bumper distance ahead along the path and ttc = gap / closing speed
(the ego's speed less the actor's along the path). The path is, with ``risk_path``
(``SemanticConfig``), a straight line along the ego's heading ("heading", the default) or
its planned route ahead, the observation's 15 waypoints over 30 m and straight on past
them ("route"): on a turn the straight line points past the road users the ego is about
to meet (measured on the reference policy's 10 test collisions:
docs/reports/2026-12-collisions.md#straight-and-route-corridors-on-the-test-collisions).
With
``risk_proximity="closing"`` the distance term counts only while the closing speed is above
0.1 m/s (a road user waiting ahead of a waiting ego is no conflict:
docs/rewards.md#risk-proximity);
the default, ``"always"``, counts it whatever the closing speed. With
``risk_corridor="footprint"`` "in the path" is within half the ego's width, half the
actor's and 0.5 m of the path (1.85 m for a motorcycle beside a 1.9 m wide ego), not 2.5
m: the fixed corridor holds a road user standing beside the ego's way, where it can pass
with room to spare, at risk up to 1 (docs/rewards.md#risk-corridor-width). The BEV's risk
is the largest risk of any actor around the ego; the camera's is the risk of the actor the
describer describes (0 for a clear-road description); both are 1 on a collision step.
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
sharp penalty of the paper's case studies (Appendix F). The back end grounds exactly these
texts; any other goal is refused when the reward is built.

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

import math
import zlib
from dataclasses import dataclass
from typing import Any

import numpy as np

from drivevlm_sumo.checked import Checked
from drivevlm_sumo.errors import unknown_choice
from drivevlm_sumo.rewards.context import RewardContext, wrap_angle
from drivevlm_sumo.rewards.vocabulary import (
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
from drivevlm_sumo.sim.snapshot import CLASS_SIZE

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
    """A reproducible U(0, 1) draw for one actor at one simulation time."""
    key = f"{seed}:{actor_id}:{round(time_s * 1000)}".encode()
    return zlib.crc32(key) / 2**32


@dataclass(frozen=True)
class GroundTruthNoise(Checked):
    """Injected errors for sensitivity studies (all off by default)."""

    miss_rate: float = 0.0  # each detection dropped with this probability
    false_alarm_rate: float = 0.0  # a spurious critical detection per step
    wrong_description_rate: float = 0.0  # a random other reference description
    similarity_std: float = 0.0  # Gaussian noise on every similarity


def _risk(
    s_along: float,
    offset: float,
    rel: float,
    speed: float,
    cls: int,
    scene,
    closing_only: bool = False,
    footprint: bool = False,
) -> float:
    """The risk of an actor at arc length ``s_along`` along the ego's path and signed
    ``offset`` from it (left positive), heading ``rel`` from the path's direction there;
    with ``closing_only`` the distance term counts only while the gap closes; with
    ``footprint`` the corridor is as wide as the two road users plus a margin, not 2.5 m
    either side."""
    v_along, v_lat = speed * math.cos(rel), speed * math.sin(rel)
    closing_lat = -v_lat if offset > 0 else v_lat  # > 0: moving towards the path
    d = abs(offset)
    half = CORRIDOR_M
    if footprint:
        half = 0.5 * scene.ego_width_m + 0.5 * float(CLASS_SIZE[cls][1]) + FOOTPRINT_MARGIN_M
    in_path = d < half or (d < APPROACH_M and closing_lat > 0.3)
    if not in_path or s_along < -0.5 * scene.ego_length_m:
        return 0.0
    gap = max(s_along - 0.5 * scene.ego_length_m - 0.5 * float(CLASS_SIZE[cls][0]), 0.0)
    closing = scene.ego.speed - v_along
    ttc = gap / closing if closing > 0.1 else math.inf
    proximity = min(max((D0_M - gap) / D0_M, 0.0), 1.0)
    if closing_only and not closing > 0.1:
        proximity = 0.0
    urgency = min(max((T0_S - ttc) / T0_S, 0.0), 1.0) if math.isfinite(ttc) else 0.0
    return max(proximity, urgency)


def actor_risk(
    ctx: RewardContext, index: int, closing_only: bool = False, footprint: bool = False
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
    return _risk(xe, ye, wrap_angle(yaw - st.yaw), speed, cls, scene, closing_only, footprint)


def route_risks(
    ctx: RewardContext, closing_only: bool = False, footprint: bool = False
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
        return [actor_risk(ctx, i, closing_only, footprint) for i in range(n)]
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
        risks[i] = _risk(along[j], offset[j], rel, speed, cls, scene, closing_only, footprint)
    return risks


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
    ):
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
        # per snapshot: (snapshot, actor risks, detections, (description, its risk))
        self._cache: list[Any] = [None, None, None, None]

    def _step_cache(self, ctx: RewardContext) -> list[Any]:
        snap = ctx.world.snapshot
        if self._cache[0] is not snap:
            closing, footprint = self.closing_only, self.footprint
            if self.risk_path == "route":
                risks = route_risks(ctx, closing, footprint)
            else:
                risks = [actor_risk(ctx, i, closing, footprint) for i in range(len(snap.ids))]
            self._cache = [snap, risks, None, None]
        return self._cache

    def _risks(self, ctx: RewardContext) -> list[float]:
        """Every snapshot actor's risk, computed once per step."""
        return self._step_cache(ctx)[1]

    # ------------------------------------------------------------------ detector
    def detect(self, ctx: RewardContext) -> list[dict[str, Any]]:
        """This step's detections, drawn once per step."""
        cache = self._step_cache(ctx)
        if cache[2] is None:
            cache[2] = self._detect(ctx)
        return cache[2]

    def _detect(self, ctx: RewardContext) -> list[dict[str, Any]]:
        dets = ctx.world.detect()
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
    def _described(self, ctx: RewardContext) -> tuple[str, float]:
        """The true description of the step's detections and the described actor's risk:
        the most at-risk critical actor detected within 50 m, or the clear road."""
        cache = self._step_cache(ctx)
        if cache[3] is None:
            dets = self.detect(ctx)
            ids = {d["actor_id"] for d in dets if d["distance_m"] <= DESCRIPTION_RANGE_M}
            snap, risks = ctx.world.snapshot, cache[1]
            best, best_r = None, -1.0
            for i, key in enumerate(snap.ids):
                if key in ids and snap.rows[i][5] in SUBJECT and risks[i] > best_r:
                    best, best_r = i, risks[i]
            text = describe_actor(ctx, best) if best is not None else None
            cache[3] = (text or CLEAR_ROAD, max(best_r, 0.0) if text else 0.0)
        return cache[3]

    def describe(self, ctx: RewardContext, detections) -> str:
        text, _ = self._described(ctx)
        if (
            self.noise.wrong_description_rate > 0
            and self.rng.random() < self.noise.wrong_description_rate
        ):
            others = [d for d in REFERENCE_DESCRIPTIONS if d != text]
            text = others[int(self.rng.integers(len(others)))]
        return text

    # ------------------------------------------------------------------ similarity
    def view_risk(self, ctx: RewardContext, view: str) -> float:
        """The BEV's risk (every actor around the ego) or the camera's (the described
        actor's); 1 on a collision step."""
        if ctx.collision is not None:
            return 1.0
        if view == "camera":
            return self._described(ctx)[1]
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
                sim = S_HI if text == self._described(ctx)[0] else S_LO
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
