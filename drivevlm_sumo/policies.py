"""Reference policies: the autopilot (a lane-following controller on the waypoints that brakes
for actors ahead and for red lights), a stationary ego and uniform random actions."""

from __future__ import annotations

import math
from pathlib import Path
from typing import Any, Protocol

import numpy as np

from drivevlm_sumo.errors import ConfigError, unknown_choice
from drivevlm_sumo.nets.surfaces import CROSSWALK, SIDEWALK
from drivevlm_sumo.sim.snapshot import IS_PERSON

POLICIES = ("autopilot", "stationary", "random")


class Policy(Protocol):
    """What drives the ego in ``drive``, ``evaluate`` and the runner: the env in (its
    observation is ``env.unwrapped._last_obs``), an action ``[steer, throttle]`` in [-1, 1]
    out."""

    def __call__(self, env: Any) -> np.ndarray: ...


class Autopilot:
    """Stanley steering on the route centre line with a speed profile limited by curvature, the
    gap to actors in the path ahead and red or yellow lights at the next stop line.

    It reads the env's own state (waypoints, snapshot, route stops), like CARLA's
    autopilot reads the world: it is a reference driver, not a learner.
    """

    def __init__(
        self,
        cruise_kmh: float = 30.0,
        decel: float = 2.5,
        stop_gap_m: float = 3.0,
        lateral_accel: float = 1.5,
    ):
        self.cruise = cruise_kmh / 3.6
        self.decel = decel
        self.stop_gap = stop_gap_m
        self.lateral_accel = lateral_accel
        self.stanley_gain = 1.5

    def __call__(self, env) -> np.ndarray:
        env = env.unwrapped
        st = env.ego.state
        wp = env.waypoints  # (15, 2) ego frame, 2 m apart
        cfg = env.cfg.ego
        v = st.speed
        # steering: Stanley on the front axle (heading error + cross-track term), which keeps
        # the front of the car on the path through tight junction turns
        half_wb = 0.5 * cfg.wheelbase_m
        p = env.tracker.waypoints(env.s_now + half_wb - 2.0, st.xy, st.yaw)[:2]
        path_heading = math.atan2(p[1, 1] - p[0, 1], p[1, 0] - p[0, 0])
        cross = p[0, 1] * math.cos(path_heading) - (p[0, 0] - half_wb) * math.sin(path_heading)
        delta = path_heading + math.atan2(self.stanley_gain * cross, v + 1.0)
        steer = float(np.clip(-delta / math.radians(cfg.max_steer_deg), -1.0, 1.0))
        # speed: cruise, limited by the curvature at each waypoint ahead, by obstacles and by
        # lights; brake at the deceleration the tightest of those constraints needs
        path = np.vstack([[0.0, 0.0], wp])
        step = np.hypot(*np.diff(path, axis=0).T)
        heading = np.arctan2(*np.diff(path, axis=0)[:, ::-1].T)
        kappa = np.abs(np.diff(np.unwrap(heading))) / np.maximum(step[1:], 1e-3)
        v_lim = list(np.sqrt(self.lateral_accel / np.maximum(kappa, 1e-4)))
        s_lim = list(np.cumsum(step)[:-1])
        gap = min(self._actor_gap(env, wp), self._light_gap(env))
        if gap < math.inf:
            v_lim.append(0.0)
            s_lim.append(gap - self.stop_gap)
        v_lim_a, s_lim_a = np.array(v_lim), np.array(s_lim)
        target = min(
            self.cruise,
            float(np.min(np.sqrt(v_lim_a**2 + 2 * self.decel * np.maximum(s_lim_a, 0.0)))),
        )
        need = (v * v - v_lim_a**2) / (2 * np.maximum(s_lim_a, 0.3))
        need = float(need[v_lim_a < v].max()) if np.any(v_lim_a < v) else 0.0
        accel = 2.0 * (target - v)
        if need > 0.5 * self.decel:
            accel = min(accel, -1.2 * need)
        if gap - self.stop_gap < 0.5 and v < 1.0:
            accel = -cfg.max_brake  # hold still at the stop point
        throttle = accel / cfg.max_accel if accel >= 0 else accel / cfg.max_brake
        return np.array([steer, float(np.clip(throttle, -1.0, 1.0))], dtype=np.float32)

    def _actor_gap(self, env, wp: np.ndarray) -> float:
        """Free distance to the nearest actor in the ego's path (metres along the path)."""
        snap = env.snapshot
        if snap is None or len(snap.ids) == 0:
            return math.inf
        st = env.ego.state
        c, s = math.cos(st.yaw), math.sin(st.yaw)
        d = snap.xy - st.xy
        xe = c * d[:, 0] + s * d[:, 1]
        ye = -s * d[:, 0] + c * d[:, 1]
        ahead = np.flatnonzero(
            (xe > 0) & (xe < 32) & (np.abs(ye) < 18) & (np.abs(snap.z - env.ego_z) < 3.0)
        )
        if len(ahead) == 0:
            return math.inf
        path = np.vstack([[0.0, 0.0], wp])
        seg_s = np.concatenate([[0.0], np.cumsum(np.hypot(*np.diff(path, axis=0).T))])
        surface = env.surfaces.label_at(snap.xy[ahead])
        waiting = env.yielding.capped
        best = math.inf
        for i, label in zip(ahead, surface, strict=True):
            p = np.array([xe[i], ye[i]])
            k = int(np.argmin(np.hypot(path[:, 0] - p[0], path[:, 1] - p[1])))
            lateral = float(np.hypot(*(path[k] - p)))
            half_w = 0.5 * snap.size[i, 1] + 0.5 * env.cfg.ego.width_m + 0.5
            gap = seg_s[k] - 0.5 * env.cfg.ego.length_m - 0.5 * snap.size[i, 0]
            if IS_PERSON[snap.cls[i]]:
                if label == SIDEWALK or snap.ids[i] in waiting:
                    continue  # on the kerb, or waiting for the ego (env yielding): go on
                if label == CROSSWALK and lateral < 6.0:
                    # someone on the crossing: wait before it, never on it (SUMO pedestrians
                    # have priority there and walk on)
                    best = min(best, gap - 2.5)
                    continue
            if lateral < half_w:
                best = min(best, gap)
        return best

    def _light_gap(self, env) -> float:
        """Distance to the next stop line whose signal is red or yellow."""
        tracker, snap = env.tracker, env.snapshot
        for s_stop, tls, link in tracker.route.stops:
            ahead = s_stop - env.s_now - 0.5 * env.cfg.ego.length_m
            if ahead < -1.0:
                continue
            state = snap.tls.get(tls, "G")
            if link < len(state) and state[link] in "rRyYu":
                # past the point of no return on yellow: keep going
                if state[link] in "yY" and ahead < env.ego.state.speed**2 / (2 * self.decel):
                    return math.inf
                return ahead + self.stop_gap - 1.0
            return math.inf
        return math.inf


class TrainedPolicy:
    """A trained policy in its deployment form (§3.5.3, training/deploy.py): the policy
    network alone, no reward machinery, no semantic back end. A run trained with
    ``action_repeat`` k decides on the episode's steps 0, k, 2k, ... and holds its action
    in between, as in training.

    :param folder: a folder with ``policy.safetensors`` and ``policy.json`` (a run, its
        ``best/``, a converted policy); one with only an SB3 ``model.zip`` is refused
        unless ``trust`` is set, since loading that pickle can run any code
    """

    def __init__(self, folder: Path, trust: bool = False):
        from drivevlm_sumo.deployment import has_policy, load_policy

        if has_policy(folder):
            self.network, description = load_policy(folder)
            run = description.get("run") or {}
            self.action_repeat = int(description["network"].get("action_repeat", 1))
        elif (folder / "model.zip").is_file():
            if not trust:
                raise untrusted(folder)
            self.network, run = _load_trusted(folder)
            self.action_repeat = int(run.get("action_repeat", 1))
        else:
            raise ConfigError(
                f"{str(folder)!r} holds no policy (policy.safetensors and policy.json, written "
                "by `drivevlm-sumo train`, `select` or `convert`)"
            )
        self.run = run
        self._held: np.ndarray | None = None

    def __call__(self, env) -> np.ndarray:
        base = env.unwrapped
        if self._held is not None and base.step_count % self.action_repeat != 0:
            return self._held
        action, _ = self.network.predict(base._last_obs, deterministic=True)
        self._held = np.clip(np.asarray(action, dtype=np.float32), -1.0, 1.0)
        return self._held


def untrusted(folder: Path) -> ConfigError:
    return ConfigError(
        f"{str(folder)!r} holds only an SB3 model.zip, whose loading can run any code: "
        f"`drivevlm-sumo convert {folder}` turns it into the safe form, or pass --trust "
        "if you trust where it came from"
    )


def _load_trusted(folder: Path) -> tuple[Any, dict[str, Any]]:
    """An SB3 ``model.zip``'s policy, unpickled whole (the caller trusts the folder)."""
    import json

    from stable_baselines3 import PPO, SAC

    run: dict[str, Any] = {}
    if (folder / "run.json").is_file():
        try:
            run = json.loads((folder / "run.json").read_text())
        except json.JSONDecodeError as exc:
            raise ConfigError(f"{str(folder / 'run.json')!r} is not valid JSON ({exc})") from None
    algo = run.get("algo", "sac")
    algos: dict[str, Any] = {"sac": SAC, "ppo": PPO}
    if algo not in algos:
        raise unknown_choice("algorithm in run.json", algo, tuple(algos))
    try:
        model = algos[algo].load(folder / "model.zip", device="cpu")
    except Exception as exc:  # a truncated or foreign file
        raise ConfigError(
            f"{str(folder / 'model.zip')!r} cannot be loaded as a {algo} model "
            f"({type(exc).__name__}: {exc}); retrain or restore it"
        ) from None
    return model.policy, run


def make_policy(name: str, env, seed: int = 0, trust: bool = False) -> Policy:
    """A callable ``policy(env) -> action``: a reference policy by name, or the path of a
    policy folder (``TrainedPolicy``; ``trust``: read a bare SB3 ``model.zip`` too)."""
    if name == "autopilot":
        return Autopilot()
    if name == "stationary":
        return lambda _env: np.array([0.0, -1.0], dtype=np.float32)
    if name == "random":
        rng = np.random.default_rng(seed)
        return lambda _env: rng.uniform(-1.0, 1.0, size=2).astype(np.float32)
    if Path(name).is_dir():
        return TrainedPolicy(Path(name), trust=trust)
    raise unknown_choice("policy", name, [*POLICIES, "a trained run's folder"])
