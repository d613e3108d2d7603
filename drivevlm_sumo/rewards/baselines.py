"""The baseline rewards of §4.3 on the same env and observation.

Each class names its source. Where the publication leaves a constant or a term open, the
choice made here is written next to it; VLM-based baselines use the same semantic back end
(and the same language goals) as DriveVLM-RL.
"""

from __future__ import annotations

import math
from typing import Any

import numpy as np

from drivevlm_sumo.rewards.base import Reward
from drivevlm_sumo.rewards.context import RewardContext

LANE_HALF_WIDTH_M = 1.75  # the towns' 3.5 m lanes


def collided(ctx: RewardContext) -> bool:
    return ctx.collision is not None


class _Expert(Reward):
    """A hand-designed reward; its collision term is 0 in no-reward-after-collision mode."""

    def hit(self, ctx: RewardContext, penalty: float) -> float:
        if not collided(ctx) or self.cfg.no_reward_after_collision:
            return 0.0
        return penalty


class TIRL(_Expert):
    """TIRL-SAC (Cao et al. 2022, trustworthy improvement): -1 on a collision, else 0."""

    name = "tirl"

    def compute(self, ctx):
        r = self.hit(ctx, -1.0)
        return r, {"r_collision": r}


class Chen(_Expert):
    """Chen-SAC (Chen, Li, Tomizuka 2021, interpretable end-to-end urban driving):

        r = 200 r_c + v_lon + 10 r_f + r_o - 5 delta^2 + 0.2 r_lat - 0.1

    r_c = -1 on a collision; v_lon the speed along the route (m/s); r_f = -1 above the
    speed limit; r_o = -1 out of the lane; delta the steering action; r_lat = -|lateral
    acceleration|. Choices: the limit is 30 km/h (the towns' urban limit), "out of the lane"
    is a lateral deviation beyond half a lane (1.75 m).
    """

    name = "chen"
    SPEED_LIMIT_KMH = 30.0

    def compute(self, ctx):
        r_c = self.hit(ctx, -1.0)
        v_lon = ctx.speed_kmh / 3.6 * math.cos(ctx.heading_error_rad)
        r_f = -1.0 if ctx.speed_kmh > self.SPEED_LIMIT_KMH else 0.0
        r_o = -1.0 if abs(ctx.lateral_m) > LANE_HALF_WIDTH_M else 0.0
        steer = ctx.action[0]
        r_lat = -abs(ctx.lat_accel)
        r = 200 * r_c + v_lon + 10 * r_f + r_o - 5 * steer**2 + 0.2 * r_lat - 0.1
        return r, {
            "r_collision": 200 * r_c,
            "v_lon": v_lon,
            "r_fast": 10 * r_f,
            "r_out": r_o,
            "r_steer": -5 * steer**2,
            "r_lat": 0.2 * r_lat,
        }


class ASAP(_Expert):
    """ASAP-PPO (Wang et al. 2023, skill-based RL): route progress plus arrival and
    overtaking bonuses, minus collision and boundary penalties.

    Choices: progress in metres along the route this step; +10 on reaching a destination,
    +1 per vehicle overtaken (a car in the ego's lane that goes from ahead to behind while
    the ego is faster); -10 on a collision; -1 per step out of the lane (beyond 1.75 m).
    """

    name = "asap"

    def reset(self):
        self.prev_routes = 0.0
        self.ahead: set[str] = set()

    def compute(self, ctx):
        env = ctx.env
        route_len = max(env.tracker.route_len, 1e-6)
        routes = ctx.info["routes_completed"]
        progress = (routes - getattr(self, "prev_routes", 0.0)) * route_len
        arrived = math.floor(routes) > math.floor(getattr(self, "prev_routes", 0.0))
        self.prev_routes = routes
        overtakes = self._overtakes(ctx)
        r_col = self.hit(ctx, -10.0)
        r_out = -1.0 if abs(ctx.lateral_m) > LANE_HALF_WIDTH_M else 0.0
        r = max(progress, -5.0) + 10.0 * arrived + overtakes + r_col + r_out
        return r, {
            "r_progress": progress,
            "r_arrival": 10.0 * arrived,
            "r_overtake": float(overtakes),
            "r_collision": r_col,
            "r_boundary": r_out,
        }

    def _overtakes(self, ctx) -> int:
        env = ctx.env
        st = env.ego.state
        c, s = math.cos(st.yaw), math.sin(st.yaw)
        ahead, count = set(), 0
        previous: set[str] = getattr(self, "ahead", set())
        for key, (x, y, _, _, speed, cls) in zip(env.snapshot.ids, env.snapshot.rows, strict=True):
            if cls != 0:
                continue
            dx, dy = x - st.x, y - st.y
            xe, ye = c * dx + s * dy, -s * dx + c * dy
            if abs(ye) > LANE_HALF_WIDTH_M or abs(xe) > 30:
                continue
            if xe > 0:
                ahead.add(key)
            elif key in previous and st.speed > speed:
                count += 1
        self.ahead = ahead
        return count


class ChatScene(_Expert):
    """ChatScene-PPO (Zhang et al. 2024): a constant baseline minus smoothness penalties
    on longitudinal acceleration, lateral acceleration and steering changes.

    Choices: r = 1 - 0.1 |a_lon| - 0.1 |a_lat| - 1.0 |delta_t - delta_{t-1}|, and -10 on a
    collision (the smoothness terms alone carry no safety signal).
    """

    name = "chatscene"

    def compute(self, ctx):
        a_lon = -0.1 * abs(ctx.long_accel)
        a_lat = -0.1 * abs(ctx.lat_accel)
        d_steer = -1.0 * abs(ctx.action[0] - ctx.prev_action[0])
        r_col = self.hit(ctx, -10.0)
        r = 1.0 + a_lon + a_lat + d_steer + r_col
        return r, {
            "r_const": 1.0,
            "r_lon_acc": a_lon,
            "r_lat_acc": a_lat,
            "r_steer_change": d_steer,
            "r_collision": r_col,
        }


class Revolve(_Expert):
    """Revolve (Hazra et al. 2024), human-feedback-evolved driving reward. The paper adopts
    the best published reward; its structure: speed tracking, lane centring, heading
    alignment and smoothness, with a collision penalty.

    Choices (reconstruction): r = 0.4 exp(-|v - 25 km/h| / 5) + 0.3 exp(-|d|) + 0.2 cos(psi)
    + 0.1 exp(-5 |delta change|), -10 on a collision.
    """

    name = "revolve"
    TARGET_KMH = 25.0

    def compute(self, ctx):
        terms = {
            "r_speed": 0.4 * math.exp(-abs(ctx.speed_kmh - self.TARGET_KMH) / 5.0),
            "r_center": 0.3 * math.exp(-abs(ctx.lateral_m)),
            "r_heading": 0.2 * math.cos(ctx.heading_error_rad),
            "r_smooth": 0.1 * math.exp(-5.0 * abs(ctx.action[0] - ctx.prev_action[0])),
            "r_collision": self.hit(ctx, -10.0),
        }
        return sum(terms.values()), terms


class RevolveAuto(_Expert):
    """Revolve-Auto (Hazra et al. 2024, automatic feedback variant).

    Choices (reconstruction): r = 0.5 min(v / 25 km/h, 1) + 0.3 (1 - min(|d| / 2 m, 1))
    + 0.2 cos(psi), -10 on a collision.
    """

    name = "revolve_auto"

    def compute(self, ctx):
        terms = {
            "r_speed": 0.5 * min(ctx.speed_kmh / 25.0, 1.0),
            "r_center": 0.3 * (1.0 - min(abs(ctx.lateral_m) / 2.0, 1.0)),
            "r_heading": 0.2 * math.cos(ctx.heading_error_rad),
            "r_collision": self.hit(ctx, -10.0),
        }
        return sum(terms.values()), terms


class _Semantic(Reward):
    """A baseline that reads the semantic back end on the BEV."""

    deferred = True  # the similarity runs in the reward worker

    def sims(self, ctx) -> tuple[float, float]:
        s_pos, s_neg = self.semantics.similarity("bev", ctx, [self.cfg.l_pos, self.cfg.l_neg])
        return float(s_pos), float(s_neg)


class VLMSR(_Semantic):
    """VLM-SR (Baumli et al. 2023): binary success reward, 1 when the goal wins the
    softmax of similarities against the alternative by more than a threshold.

    Choices: goal l_pos, alternative l_neg, temperature 0.05, threshold 0.5.
    """

    name = "vlm_sr"
    TEMPERATURE, THRESHOLD = 0.05, 0.5

    def compute(self, ctx):
        s_pos, s_neg = self.sims(ctx)
        z = np.array([s_pos, s_neg]) / self.TEMPERATURE
        p = float(np.exp(z[0] - z.max()) / np.exp(z - z.max()).sum())
        r = 1.0 if p > self.THRESHOLD else 0.0
        return r, {"p_goal": p, "sim_pos": s_pos}


class RoboCLIP(_Semantic):
    """RoboCLIP (Sontakke et al. 2023): a sparse episodic reward, 0 during the episode and
    at its last step the mean similarity of its frames to the task description.

    Choices: per-frame BEV similarity to l_pos averaged over the episode (the original
    compares a video embedding, which per-frame CLIP stands in for).
    """

    name = "roboclip"
    stateless_annotation = False  # a running mean over the episode

    def reset(self):
        self.total, self.frames = 0.0, 0

    def compute(self, ctx):
        s_pos, _ = self.sims(ctx)
        self.total, self.frames = (
            getattr(self, "total", 0.0) + s_pos,
            getattr(self, "frames", 0) + 1,
        )
        last = ctx.info.get("termination_reason") is not None
        r = self.total / self.frames if last else 0.0
        return r, {"sim_pos": s_pos, "episode_end": float(last)}


class VLMRM(_Semantic):
    """VLM-RM (Rocamonde et al. 2023): goal-baseline projection,

        r = 1 - 1/2 || (a P + (1 - a) I)(s - g) ||^2,  P the projection on d = g - b,

    with unit embeddings s (state), g (goal), b (baseline) and a = 0.5. Expanded in
    similarities only: ||M x||^2 = a(2 - a)(x.d)^2 / ||d||^2 + (1 - a)^2 ||x||^2 with
    x = s - g, x.d = sim(s,g) - sim(s,b) - 1 + sim(g,b), ||d||^2 = 2 - 2 sim(g,b),
    ||x||^2 = 2 - 2 sim(s,g). Choices: goal l_pos, baseline l_neg.
    """

    name = "vlm_rm"
    ALPHA = 0.5

    def compute(self, ctx):
        sg, sb = self.sims(ctx)
        gb = self.semantics.text_similarity(self.cfg.l_pos, self.cfg.l_neg)
        a = self.ALPHA
        xd = sg - sb - 1.0 + gb
        d2 = max(2.0 - 2.0 * gb, 1e-9)
        x2 = 2.0 - 2.0 * sg
        r = 1.0 - 0.5 * (a * (2 - a) * xd * xd / d2 + (1 - a) ** 2 * x2)
        return r, {"sim_goal": sg, "sim_baseline": sb}


class LORD(_Semantic):
    """LORD (Ye et al. 2025): the negative goal only, r = -sim(I(bev), T(l_neg))."""

    name = "lord"

    def compute(self, ctx):
        _, s_neg = self.sims(ctx)
        return -s_neg, {"sim_neg": s_neg}


BASELINES: dict[str, type[Reward]] = {
    cls.name: cls
    for cls in (TIRL, Chen, ASAP, ChatScene, Revolve, RevolveAuto, VLMSR, RoboCLIP, VLMRM, LORD)
}


def describe(name: str) -> str:
    """The first docstring line of a baseline."""
    doc: Any = BASELINES[name].__doc__ or ""
    return doc.strip().splitlines()[0]
