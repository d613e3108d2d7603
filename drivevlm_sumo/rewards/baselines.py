"""The baseline rewards of §4.3 on the same env and observation, as published.

Sources: the public VLM-RL reference code (zihaosheng/VLM-RL, ``carla_env/rewards.py``
and ``clip/clip_reward_model.py``, which the paper's baselines follow) for TIRL, Chen,
ASAP, ChatScene, Revolve, Revolve-Auto and the CLIP baselines' formulas and prompts, and
the cited papers where the code is silent. Constants live in
``rewards/baseline_config.py``; choices made where both are silent are written next to
the formula. VLM-based baselines use the same semantic back end as DriveVLM-RL.

One deliberate difference from the reference code: its reward wrapper returns 0 on every
terminal step for every baseline (only VLM-RL's shaping reward gets the -10 there), which
silently removes the collision terms below; here each formula's own collision term is
applied on the collision step, as its source describes it.
"""

from __future__ import annotations

import math
from typing import Any

from drivevlm_sumo.rewards.base import Reward
from drivevlm_sumo.rewards.context import RewardContext
from drivevlm_sumo.sim.snapshot import CLASS_SIZE

CLASS_SIZE_LIST = CLASS_SIZE.tolist()


def collided(ctx: RewardContext) -> bool:
    return ctx.collision is not None


class RunningStd:
    """Population standard deviation of everything added since the last reset (the
    reference's ``np.std(action_list)`` over the episode's steering), in O(1) per step."""

    def __init__(self) -> None:
        self.n, self.mean, self.m2 = 0, 0.0, 0.0

    def add(self, x: float) -> float:
        self.n += 1
        d = x - self.mean
        self.mean += d / self.n
        self.m2 += d * (x - self.mean)
        return math.sqrt(max(self.m2 / self.n, 0.0))


class _Expert(Reward):
    """A hand-designed reward; its collision term is 0 in no-reward-after-collision mode."""

    def __init__(self, cfg):
        super().__init__(cfg)
        self.reset()  # per-episode state exists before the first step, wrapped or not

    def hit(self, ctx: RewardContext, penalty: float) -> float:
        if not collided(ctx) or self.cfg.no_reward_after_collision:
            return 0.0
        return penalty


def speed_lane_steer_terms(
    reward: _Expert, ctx: RewardContext, c: Any, v: float, fast_mps: float
) -> dict[str, float]:
    """The weighted terms Chen's and ChatScene's reference functions share: collision,
    speed v (m/s), too fast, out of lane, steering and the -|steer| v^2 lateral term."""
    steer = ctx.action[0]
    return {
        "r_collision": c.w_collision * reward.hit(ctx, -1.0),
        "r_speed": c.w_speed * v,
        "r_fast": -c.w_fast if v > fast_mps else 0.0,
        "r_out": -c.w_out if abs(ctx.lateral_m) > c.out_lane_m else 0.0,
        "r_steer": -c.w_steer * steer * steer,
        "r_lat": -c.w_lat * abs(steer) * v * v,
    }


class TIRL(_Expert):
    """TIRL-SAC (Cao et al. 2022, trustworthy improvement; reference ``reward_fn_simple``):
    -1 on a collision, else 0."""

    name = "tirl"

    def compute(self, ctx):
        r = self.hit(ctx, self.cfg.tirl.collision)
        return r, {"r_collision": r}


class Chen(_Expert):
    """Chen-SAC (Chen, Li, Tomizuka 2021; reference ``reward_fn_Chen``):

        r = 200 r_c + v + 10 r_f + r_o - 5 steer^2 + 0.2 r_lat - 0.1

    r_c = -1 on a collision; v the speed (m/s); r_f = -1 above 8 m/s; r_o = -1 beyond 4 m
    from the lane centre (the reference's Chen runs terminate at 4 m too: set
    ``termination={"max_lateral_m": 4.0}`` to match); steer the applied steering in
    [-1, 1]; r_lat = -|steer| v^2, the reference's lateral-acceleration proxy.
    """

    name = "chen"

    def compute(self, ctx):
        c = self.cfg.chen
        terms = speed_lane_steer_terms(self, ctx, c, ctx.speed_kmh / 3.6, c.fast_mps)
        terms["r_const"] = c.constant
        return sum(terms.values()), terms


class ASAP(_Expert):
    """ASAP-PPO (Wang et al. 2023, skill-based RL; reference ``reward_fn_ASAP``):

        r = R_progress + R_destination + R_crash + R_overtaking

    1 per 10 m driven, +1 on reaching a destination, -5 on a collision (vehicles, road
    users and kerbs), +0.1 per vehicle overtaken. Choices: progress is the distance driven
    this step / 10 m (the reference adds the episode's whole odometer every step, which
    ASAP's "1 reward for every 10 m" does not mean); the reference leaves overtaking at 0
    ("requires tracking"): here a car within 1.75 m of the ego's axis that goes from ahead
    to behind while the ego is faster counts once.
    """

    name = "asap"

    def reset(self):
        self.prev_distance = 0.0
        self.prev_routes = 0.0
        self.ahead: set[str] = set()

    def compute(self, ctx):
        c = self.cfg.asap
        distance = float(ctx.info.get("distance_m", 0.0))
        progress = c.progress_per_m * max(distance - self.prev_distance, 0.0)
        routes = float(ctx.info.get("routes_completed", 0.0))
        reason = ctx.info.get("termination_reason")
        arrived = math.floor(routes) > math.floor(self.prev_routes) or reason == "arrived"
        self.prev_distance, self.prev_routes = distance, routes
        terms = {
            "r_progress": progress,
            "r_arrival": c.arrival if arrived else 0.0,
            "r_overtake": c.overtake * self._overtakes(ctx),
            "r_collision": self.hit(ctx, c.crash),
        }
        return sum(terms.values()), terms

    def _overtakes(self, ctx) -> int:
        scene, c = ctx.scene, self.cfg.asap
        if scene is None:
            return 0
        st = scene.ego
        cy, sy = math.cos(st.yaw), math.sin(st.yaw)
        ahead, count = set(), 0
        for key, (x, y, _, _, speed, cls) in zip(
            scene.snapshot.ids, scene.snapshot.rows, strict=True
        ):
            if cls != 0:
                continue
            dx, dy = x - st.x, y - st.y
            xe, ye = cy * dx + sy * dy, -sy * dx + cy * dy
            if abs(ye) > c.overtake_lateral_m or abs(xe) > c.overtake_range_m:
                continue
            if xe > 0:
                ahead.add(key)
            elif key in self.ahead and st.speed > speed:
                count += 1
        self.ahead = ahead
        return count


class ChatScene(_Expert):
    """ChatScene-PPO (Zhang et al. 2024; reference ``reward_fn_chatscene``):

        r = r_c + v_lon + 10 r_fast + r_out - 5 steer^2 - 0.2 |steer| v_lon^2

    r_c = -1 on a collision; v_lon the speed along the lane (m/s); r_fast = -1 when v_lon
    exceeds the desired 5.5 m/s; r_out = -1 beyond 4 m from the lane centre. The paper's
    description ("smoothness-focused ... with a constant baseline signal") is of this
    function as the reference code runs it: the speed term is what drives it forward.
    """

    name = "chatscene"

    def compute(self, ctx):
        c = self.cfg.chatscene
        v_lon = ctx.speed_kmh / 3.6 * math.cos(ctx.heading_error_rad)
        terms = speed_lane_steer_terms(self, ctx, c, v_lon, c.desired_mps)
        return sum(terms.values()), terms


def _sigmoid(x: float) -> float:
    return 1.0 / (1.0 + math.exp(-x))


class Revolve(_Expert):
    """Revolve (Hazra et al. 2024), the best published human-feedback-evolved reward
    (reference ``reward_fn_revolve``): a speed score in the 4-6 m/s window through a
    sigmoid (x2), lane centring exp(-d / 0.1), steering smoothness 0.5 exp(-std / 0.1)
    over the episode's steering; a collision (-100) and then inactivity below 1.5 m/s
    (-10) take precedence; the total is clipped to [-1, 1]."""

    name = "revolve"

    def reset(self):
        self.steering = RunningStd()

    def compute(self, ctx):
        c = self.cfg.revolve
        v = ctx.speed_kmh / 3.6
        lo, hi = c.speed_window_mps
        mid = 0.5 * (lo + hi)
        score = 1.0 - abs(v - mid) / 1.75 if lo <= v <= hi else -1.0
        terms = {
            "r_speed": c.w_speed * _sigmoid(score / c.speed_temp),
            "r_position": c.w_position * math.exp(-abs(ctx.lateral_m) / c.position_temp),
            "r_smooth": c.w_smooth * math.exp(-self.steering.add(ctx.action[0]) / c.smooth_temp),
            "r_collision": self.hit(ctx, c.collision),
            "r_inactivity": c.inactivity if v < c.inactive_mps else 0.0,
        }
        if terms["r_collision"] < 0:
            total = terms["r_collision"]
        elif terms["r_inactivity"] < 0:
            total = terms["r_inactivity"]
        else:
            total = terms["r_speed"] + terms["r_position"] + terms["r_smooth"]
        return min(max(total, -c.clip), c.clip), terms


class RevolveAuto(_Expert):
    """Revolve-Auto (Hazra et al. 2024, automatic-feedback variant; reference
    ``reward_fn_revolve_auto``): lane centring exp(-2 d), speed exp(-2 |v - 5| / 2), steering
    smoothness exp(-std / 0.1), a front-distance bonus clip(d_front / 20 m), an
    inactivity term exp(-10 (1.5 - v)) below 1.5 m/s and a collision term exp(-5) as
    published; any collision or inactivity sets the total to -1; clipped to [-1, 1].
    Choice: d_front is the distance from the ego's centre to the nearest actor whose
    footprint crosses the ego's forward axis within 20 m (the reference casts a CARLA ray),
    20 m when there is none.
    """

    name = "revolve_auto"

    def reset(self):
        self.steering = RunningStd()

    def compute(self, ctx):
        c = self.cfg.revolve_auto
        v = ctx.speed_kmh / 3.6
        hit = collided(ctx) and not self.cfg.no_reward_after_collision
        lo, hi = c.speed_window_mps
        inactive = v < c.inactive_mps
        terms = {
            "r_collision": math.exp(-c.temp_collision) if hit else 0.0,
            "r_inactivity": (
                math.exp(-c.temp_inactivity * (c.inactive_mps - v)) if inactive and not hit else 0.0
            ),
            "r_center": math.exp(-c.temp_centering * abs(ctx.lateral_m)),
            "r_speed": math.exp(-c.temp_speed * abs(v - 0.5 * (lo + hi)) / (hi - lo)),
            "r_smooth": math.exp(
                -c.temp_smoothness * self.steering.add(ctx.action[0]) / c.max_steering_std
            ),
            "r_front": min(max(self.front_distance(ctx) / c.view_m, 0.0), 1.0),
        }
        total = -1.0 if hit or inactive else sum(terms.values())
        return min(max(total, -c.clip), c.clip), terms

    def front_distance(self, ctx) -> float:
        view = self.cfg.revolve_auto.view_m
        scene = ctx.scene
        if scene is None:
            return view
        st = scene.ego
        half_w = 0.5 * scene.ego_width_m
        cy, sy = math.cos(st.yaw), math.sin(st.yaw)
        best = view
        for x, y, _, _, _, cls in scene.snapshot.rows:
            dx, dy = x - st.x, y - st.y
            xe, ye = cy * dx + sy * dy, -sy * dx + cy * dy
            length, width = CLASS_SIZE_LIST[cls]
            if 0 < xe < view + length and abs(ye) < half_w + 0.5 * width:
                best = min(best, max(xe - 0.5 * length, 0.0))
        return best


class _Semantic(Reward):
    """A baseline that reads the semantic back end on the BEV (no collision penalty: the
    reference code gives these rewards none)."""

    deferred = True  # the similarity runs in the reward worker

    def sims(self, ctx, texts: list[str]) -> list[float]:
        return [float(s) for s in self.semantics.similarity("bev", ctx, texts)]


class VLMSR(_Semantic):
    """VLM-SR (Baumli et al. 2023; reference ``VLM-SR``): a binary success reward, +1 when
    the BEV's similarity to the task "A car is driving safely" exceeds 0.32, else -1."""

    name = "vlm_sr"

    def compute(self, ctx):
        c = self.cfg.vlm_sr
        (sim,) = self.sims(ctx, [c.task])
        r = c.success if sim > c.threshold else c.failure
        return r, {"sim_task": sim}


class RoboCLIP(_Semantic):
    """RoboCLIP (Sontakke et al. 2023): a sparse episodic reward, 0 during the episode and
    at its last step the mean similarity of its frames to the task "A car is driving
    safely". Choice: per-frame BEV similarity averaged over the episode stands in for the
    original's video embedding; ``roboclip.episodic=False`` gives the reference code's
    per-step similarity instead."""

    name = "roboclip"
    stateless_annotation = False  # a running mean over the episode

    def __init__(self, cfg):
        super().__init__(cfg)
        self.reset()

    def reset(self):
        self.total, self.frames = 0.0, 0

    def compute(self, ctx):
        c = self.cfg.roboclip
        (sim,) = self.sims(ctx, [c.task])
        if not c.episodic:
            return sim, {"sim_task": sim, "episode_end": 0.0}
        self.total += sim
        self.frames += 1
        last = ctx.info.get("termination_reason") is not None
        r = self.total / self.frames if last else 0.0
        return r, {"sim_task": sim, "episode_end": float(last)}


class VLMRM(_Semantic):
    """VLM-RM (Rocamonde et al. 2023; reference ``forward_vlm_rm``): goal-baseline
    projection with task "A car is driving safely", baseline "A car", alpha 0.5,

        r = 1 - 1/2 || (a P + (1 - a) I)(s - g) ||^2,  P the projection on d = g - b,

    with unit embeddings s (state), g (goal), b (baseline). Expanded in similarities only:
    ||M x||^2 = a(2 - a)(x.d)^2 / ||d||^2 + (1 - a)^2 ||x||^2 with x = s - g,
    x.d = sim(s,g) - sim(s,b) - 1 + sim(g,b), ||d||^2 = 2 - 2 sim(g,b), ||x||^2 = 2 - 2 sim(s,g).
    """

    name = "vlm_rm"

    def compute(self, ctx):
        c = self.cfg.vlm_rm
        sg, sb = self.sims(ctx, [c.task, c.baseline])
        gb = self.semantics.text_similarity(c.task, c.baseline)
        a = c.alpha
        xd = sg - sb - 1.0 + gb
        d2 = max(2.0 - 2.0 * gb, 1e-9)
        x2 = 2.0 - 2.0 * sg
        r = 1.0 - 0.5 * (a * (2 - a) * xd * xd / d2 + (1 - a) ** 2 * x2)
        return r, {"sim_goal": sg, "sim_baseline": sb}


class LORD(_Semantic):
    """LORD (Ye et al. 2025; reference ``forward_lord``): the negative goal only,
    r = 1 - sim(I(bev), T(l_neg))."""

    name = "lord"

    def compute(self, ctx):
        (s_neg,) = self.sims(ctx, [self.cfg.l_neg])
        return 1.0 - s_neg, {"sim_neg": s_neg}


BASELINES: dict[str, type[Reward]] = {
    cls.name: cls
    for cls in (TIRL, Chen, ASAP, ChatScene, Revolve, RevolveAuto, VLMSR, RoboCLIP, VLMRM, LORD)
}


def describe(name: str) -> str:
    """The first docstring line of a baseline."""
    doc: Any = BASELINES[name].__doc__ or ""
    return doc.strip().splitlines()[0]
