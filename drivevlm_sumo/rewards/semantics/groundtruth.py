"""The simulator-ground-truth semantic back end (the default when no model is configured).

- Detector: the camera's ground-truth detections (``info["detections"]``), or, when the
  camera is not drawn, a low-resolution id-buffer pass of the same camera (no pixels).
- Describer: picks the reference description from the simulator: the most at-risk
  critical actor among the detections gives the subject (cyclist, pedestrian, motorcycle,
  animal) and "directly ahead on the road" (in the ego's lane, moving along it) or
  "crossing the road ahead"; nothing critical within 50 m gives "The road ahead is clear".
- Similarity: a stand-in for CLIP cosine similarity derived from ground-truth risk.

Ground-truth risk of an actor, r in [0, 1] (0: no conflict, 1: contact), for actors in or
heading into the ego's path (within 2.5 m of its axis, or within 6 m and closing on it):

    r = max( clip((D0 - gap) / D0, 0, 1),  clip((T0 - ttc) / T0, 0, 1) ),   D0 = 10 m, T0 = 3 s

with gap the bumper-to-bumper distance ahead and ttc = gap / closing speed. A view's risk
is the largest actor risk (1 on a collision step). The similarities are then

    sim(view, positive goal)  = S_HI - (S_HI - S_LO) * r
    sim(view, negative goal)  = S_LO + (S_HI - S_LO) * r
    sim(view, description)    = S_LO + (S_HI - S_LO) * r   if it is the true risk description
                                sim(view, positive goal)  for the clear-road description
                                S_LO                       for any other description

with S_HI = 0.45 and S_LO = 0.0: with the paper's normalisation bounds (-0.1, 0.2) a clear
road maps to R_norm = 1 and a collision to R_norm = 0 (Eqs. 2, 8, 9). Optional noise:
missed detections, false alarms, wrong descriptions and Gaussian similarity noise.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Any

import numpy as np

from drivevlm_sumo.rewards.context import RewardContext, wrap_angle
from drivevlm_sumo.rewards.vocabulary import (
    CLEAR_ROAD,
    L_NEG,
    L_POS,
    REFERENCE_DESCRIPTIONS,
    describe_actor,
)
from drivevlm_sumo.sim.snapshot import CLASS_SIZE

S_HI, S_LO = 0.45, 0.0
D0_M, T0_S = 10.0, 3.0
CORRIDOR_M, APPROACH_M = 2.5, 6.0
DESCRIPTION_RANGE_M = 50.0
RISK_RANGE_M = 50.0  # no actor farther away reaches a risk above 0 (3 s at 60 km/h closing)
TEXT_SIMILARITY = 0.5  # sim(T(a), T(b)) between two different goal texts (VLM-RM)


@dataclass(frozen=True)
class GroundTruthNoise:
    """Injected errors for sensitivity studies (all off by default)."""

    miss_rate: float = 0.0  # each detection dropped with this probability
    false_alarm_rate: float = 0.0  # a spurious critical detection per step
    wrong_description_rate: float = 0.0  # a random other reference description
    similarity_std: float = 0.0  # Gaussian noise on every similarity
    min_box_height_px: int = 12  # smaller (farther) objects go unseen, as by a real detector


def actor_risk(ctx: RewardContext, index: int) -> float:
    """Ground-truth risk of snapshot actor ``index`` for the ego (see module docstring)."""
    env = ctx.env
    snap, st = env.snapshot, env.ego.state
    x, y, _, yaw, speed, cls = snap.rows[index]
    dx, dy = x - st.x, y - st.y
    if dx * dx + dy * dy > RISK_RANGE_M**2:
        return 0.0
    c, s = math.cos(st.yaw), math.sin(st.yaw)
    xe, ye = c * dx + s * dy, -s * dx + c * dy
    rel = wrap_angle(yaw - st.yaw)
    v_along, v_lat = speed * math.cos(rel), speed * math.sin(rel)
    closing_lat = -v_lat if ye > 0 else v_lat  # > 0: moving towards the ego's axis
    in_path = abs(ye) < CORRIDOR_M or (abs(ye) < APPROACH_M and closing_lat > 0.3)
    length = float(CLASS_SIZE[cls][0])
    gap = xe - 0.5 * env.cfg.ego.length_m - 0.5 * length
    if not in_path or xe < -0.5 * env.cfg.ego.length_m:
        return 0.0
    gap = max(gap, 0.0)
    closing = st.speed - v_along
    ttc = gap / closing if closing > 0.1 else math.inf
    proximity = min(max((D0_M - gap) / D0_M, 0.0), 1.0)
    urgency = min(max((T0_S - ttc) / T0_S, 0.0), 1.0) if math.isfinite(ttc) else 0.0
    return max(proximity, urgency)


class GroundTruthSemantics:
    """Detector, describer and similarity from simulator ground truth."""

    name = "groundtruth"
    needs_images = False

    def __init__(self, noise: GroundTruthNoise | None = None, seed: int = 0):
        self.noise = noise or GroundTruthNoise()
        self.rng = np.random.default_rng(seed)
        self._cache: tuple[Any, list[float], list[dict[str, Any]] | None] | None = None

    def _risks(self, ctx: RewardContext) -> list[float]:
        """Every snapshot actor's risk, computed once per step."""
        snap = ctx.env.snapshot
        if self._cache is None or self._cache[0] is not snap:
            self._cache = (snap, [actor_risk(ctx, i) for i in range(len(snap.ids))], None)
        return self._cache[1]

    def _detections(self, ctx: RewardContext) -> list[dict[str, Any]]:
        """This step's (noisy) detections, drawn once per step."""
        self._risks(ctx)
        assert self._cache is not None
        dets = self._cache[2]
        if dets is None:
            dets = self._detect(ctx)
            self._cache = (self._cache[0], self._cache[1], dets)
        return dets

    # ------------------------------------------------------------------ detector
    def detect(self, ctx: RewardContext) -> list[dict[str, Any]]:
        return self._detections(ctx)

    def _detect(self, ctx: RewardContext) -> list[dict[str, Any]]:
        dets = ctx.detections
        if dets is None:
            dets = ctx.env.detect()
        n = self.noise
        if n.min_box_height_px > 0:
            dets = [d for d in dets if d["bbox"][3] - d["bbox"][1] >= n.min_box_height_px]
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
    def _most_at_risk(self, ctx: RewardContext, detections) -> tuple[str | None, float]:
        ids = {d["actor_id"] for d in detections if d["distance_m"] <= DESCRIPTION_RANGE_M}
        snap = ctx.env.snapshot
        risks = self._risks(ctx)
        best, best_r = None, -1.0
        for i, key in enumerate(snap.ids):
            if key in ids and risks[i] > best_r:
                best, best_r = i, risks[i]
        if best is None:
            return None, 0.0
        return describe_actor(ctx, best), max(best_r, 0.0)

    def describe(self, ctx: RewardContext, detections) -> str:
        text, _ = self._most_at_risk(ctx, detections)
        text = text or CLEAR_ROAD
        if (
            self.noise.wrong_description_rate > 0
            and self.rng.random() < self.noise.wrong_description_rate
        ):
            others = [d for d in REFERENCE_DESCRIPTIONS if d != text]
            text = others[int(self.rng.integers(len(others)))]
        return text

    # ------------------------------------------------------------------ similarity
    def view_risk(self, ctx: RewardContext, view: str) -> float:
        """Largest actor risk seen by the BEV (all actors) or the camera (detections)."""
        if ctx.collision is not None:
            return 1.0
        snap = ctx.env.snapshot
        if view == "camera":
            visible = {
                d["actor_id"]
                for d in (self.detect(ctx) if ctx.detections is None else ctx.detections)
            }
            idx: list[int] = [i for i, k in enumerate(snap.ids) if k in visible]
        else:
            idx = list(range(len(snap.ids)))
        return max((actor_risk(ctx, i) for i in idx), default=0.0)

    def similarity(self, view: str, ctx: RewardContext, texts: list[str]) -> list[float]:
        """Stand-in cosine similarity of the ``view`` ("bev" or "camera") to each text."""
        risk = self.view_risk(ctx, view)
        span = S_HI - S_LO
        truth = None
        out = []
        for text in texts:
            if text in (L_POS, CLEAR_ROAD):
                sim = S_HI - span * risk
            elif text == L_NEG:
                sim = S_LO + span * risk
            elif text in REFERENCE_DESCRIPTIONS:
                if truth is None:
                    truth, _ = self._most_at_risk(
                        ctx, self.detect(ctx) if ctx.detections is None else ctx.detections
                    )
                sim = S_LO + span * risk if text == truth else S_LO
            else:
                sim = S_LO  # a text the simulator cannot ground
            out.append(sim)
        if self.noise.similarity_std > 0:
            noise = self.rng.normal(0.0, self.noise.similarity_std, size=len(out))
            out = [min(max(v + float(e), -1.0), 1.0) for v, e in zip(out, noise, strict=True)]
        return out

    def text_similarity(self, a: str, b: str) -> float:
        return 1.0 if a == b else TEXT_SIMILARITY
