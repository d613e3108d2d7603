"""The gymnasium environment ``DriveVLMSumo-v0`` (docs/environment.md, docs/configuration.md).

One step flows one way: action -> ego dynamics -> SUMO step -> snapshot -> collisions,
route progress and termination -> observation and info.
"""

from __future__ import annotations

import math
import time
from dataclasses import replace
from pathlib import Path
from typing import Any

import gymnasium as gym
import libsumo
import numpy as np
from gymnasium import spaces

from drivevlm_sumo.actors import NAMES
from drivevlm_sumo.config import (
    ACTOR_CLASSES,
    FAILURE_REASONS,
    LONGTAIL_PRESET,
    BEVConfig,
    CameraConfig,
    EgoConfig,
    EnvConfig,
    LongTailConfig,
    SimConfig,
    TerminationConfig,
    density_label,
    resolve_density,
    typed,
)
from drivevlm_sumo.errors import ConfigError, SimulationError, unknown_choice
from drivevlm_sumo.nets.geometry import road_network
from drivevlm_sumo.nets.points import check_points
from drivevlm_sumo.nets.registry import town_files
from drivevlm_sumo.nets.surfaces import surface_map
from drivevlm_sumo.observations import (
    DEFAULT_OBSERVATIONS,
    check_observation_keys,
    ego_state_vector,
    observation_spaces,
    standing_vector,
    waypoints_vector,
)
from drivevlm_sumo.render.bev import BEVRenderer, bev_rgb
from drivevlm_sumo.render.camera import CameraRenderer
from drivevlm_sumo.render.frame import compose_frame
from drivevlm_sumo.render.town_map import town_map
from drivevlm_sumo.rewards.context import Scene
from drivevlm_sumo.sim.collision import actor_collisions, static_collision
from drivevlm_sumo.sim.ego import EgoState, EgoVehicle, bicycle_step, validate_action
from drivevlm_sumo.sim.intent import CRITICAL_ACTORS, HORIZON_S, INTENT_RANGE_M, IntentReader
from drivevlm_sumo.sim.longtail import LongTailEvents
from drivevlm_sumo.sim.route import RoutePlanner, RouteTracker, lane_index
from drivevlm_sumo.sim.simulation import SumoSimulation
from drivevlm_sumo.sim.snapshot import (
    EGO_ID,
    PREFIX_CLASS,
    Snapshot,
    read_snapshot,
    subscribe_around_ego,
)
from drivevlm_sumo.sim.traffic import TrafficManager
from drivevlm_sumo.sim.yielding import EgoYielding

COLLISION_GRID_PPM = 5.0  # resolution of the static-collision surface raster
RED_LIGHT_SLACK_M = 1.0  # a stop line passed this far beyond the step's travel still counts
STAGES = ("ego_update", "sumo_step", "state_read", "collision_check", "bev", "camera")


class DriveVLMSumoEnv(gym.Env):
    """Urban driving on a SUMO town with mixed traffic.

    :param town: ``town01`` … ``town05`` or a path to a ``.net.xml`` made by ``make-nets``
    :param density: ``empty`` | ``regular`` | ``dense`` or a dict of per-class counts
    :param reward: ``"none"`` only: the env's reward is 0; ``gym.make`` / ``make_env`` wrap
        it with a named reward (a name here is refused rather than silently giving 0)
    :param observations: subset of ``("bev", "ego_state", "waypoints", "camera",
        "standing")``; ``standing`` is the time the ego has spent below the stuck speed,
        the clock that ends an episode as stuck (not in the default set)
    :param route: ``"random"`` (random spawn points, routes chained on arrival) or the index
        of one of the town's fixed evaluation routes (the episode ends on arrival)
    :param max_steps: truncate after this many steps (None: only the 3000 m limit)
    :param ego, bev, camera, termination, sim: dicts or config dataclasses overriding the
        defaults
    :param longtail: the long-tail events' rates (``LongTailConfig``; all off by default,
        all on at ``density="longtail"``)
    :param camera_every_step: draw the camera each step although it is not observed (a
        reward that reads camera frames needs it; ``make_env`` sets it)
    """

    metadata = {"render_modes": ["rgb_array"], "render_fps": 10}

    def __init__(
        self,
        town: str | Path = "town02",
        density: Any = "regular",
        reward: str = "none",
        observations: tuple[str, ...] = DEFAULT_OBSERVATIONS,
        render_mode: str | None = None,
        route: str | int = "random",
        max_steps: int | None = None,
        ego: Any = None,
        bev: Any = None,
        camera: Any = None,
        termination: Any = None,
        sim: Any = None,
        longtail: Any = None,
        camera_every_step: bool = False,
    ):
        self.files = town_files(town)
        self.town = self.files.name
        self.counts = resolve_density(density)
        self.density = density_label(density)
        from drivevlm_sumo.rewards import names as reward_names

        if reward not in reward_names():
            raise unknown_choice("reward", reward, reward_names())
        if reward != "none":
            raise ConfigError(
                f"DriveVLMSumoEnv(reward={reward!r}) computes no reward itself: use "
                f"gym.make('DriveVLMSumo-v0', reward={reward!r}) or drivevlm_sumo.env.make_env, "
                "which wrap the env with the reward"
            )
        self.observation_keys = check_observation_keys(observations)
        if render_mode not in (None, "rgb_array"):
            raise unknown_choice("render_mode", render_mode, [None, "rgb_array"])
        self.render_mode = render_mode
        self.cfg = EnvConfig(
            ego=typed(EgoConfig, ego, "ego"),
            bev=typed(BEVConfig, bev, "bev"),
            camera=typed(CameraConfig, camera, "camera"),
            termination=typed(TerminationConfig, termination, "termination"),
            sim=typed(SimConfig, sim, "sim"),
            longtail=LONGTAIL_PRESET
            if longtail is None and self.density == "longtail"
            else typed(LongTailConfig, longtail, "longtail"),
        )
        if max_steps is not None:
            self.cfg = replace(
                self.cfg, termination=replace(self.cfg.termination, max_steps=max_steps)
            )
        self.network = road_network(self.files.net)
        self.points = self.files.load_points()
        self.routes = self.files.load_routes()
        check_points(self.files.spawn_points, self.points, self.routes, self.network)
        if route != "random":
            if (
                isinstance(route, bool)
                or not isinstance(route, int)
                or not 0 <= route < len(self.routes)
            ):
                raise ConfigError(
                    f"route {route!r} is not 'random' or a test-route index in "
                    f"0..{len(self.routes) - 1}"
                )
        self.route_mode = route
        self.surfaces = surface_map(self.files.net, COLLISION_GRID_PPM)
        self.bev_renderer = BEVRenderer(
            town_map(self.files.net, self.cfg.bev.pixels_per_m),
            self.cfg.bev,
            (self.cfg.ego.length_m, self.cfg.ego.width_m),
        )
        self.camera_renderer = CameraRenderer(
            town_map(self.files.net, self.cfg.bev.pixels_per_m), self.cfg.camera
        )
        # the camera is drawn each step when observed or asked for (a reward that reads
        # it); otherwise only on demand, so BEV-only runs pay nothing for it
        self.camera_every_step = bool(camera_every_step) or "camera" in self.observation_keys
        self._last_bev: np.ndarray | None = None
        self._autopilot: Any = None  # made on the first autopilot_action()
        self._camera: tuple[int, np.ndarray, list] | None = None
        self._detect_cache: tuple[int, list] | None = None
        self._last_action = (0.0, 0.0)
        self.tls_ids = tuple(sorted(t.getID() for t in self.network.net.getTrafficLights()))
        self.simulation = SumoSimulation(self.files.net, self.cfg.sim)
        self.planner = RoutePlanner(self.network, self.points)
        self.ego = EgoVehicle(self.cfg.ego)
        self.yielding = EgoYielding(self.cfg.sim)
        self.intent_reader = IntentReader()
        self.action_space = spaces.Box(-1.0, 1.0, shape=(2,), dtype=np.float32)
        self.observation_space = observation_spaces(self.cfg, self.observation_keys)
        self.timings = dict.fromkeys(STAGES, 0.0)
        self.snapshot: Snapshot | None = None
        self._last_obs: dict[str, np.ndarray] | None = None

    # ------------------------------------------------------------------ episode control
    def reset(self, *, seed: int | None = None, options: dict | None = None):
        super().reset(seed=seed)
        rng = self.np_random
        sumo_seed = int(rng.integers(1, 2**31 - 1))
        self.simulation.load(sumo_seed)
        self.traffic = TrafficManager(
            self.network,
            self.counts,
            np.random.default_rng(int(rng.integers(2**63))),
            self.cfg.sim.pedestrian_radius_m,
            self.cfg.sim.spawn_distance_m,
        )
        self.route_rng = np.random.default_rng(int(rng.integers(2**63)))
        self._offset_signals(np.random.default_rng(int(rng.integers(2**63))))
        if self.route_mode == "random":
            start = int(self.route_rng.integers(len(self.points)))
            first = self.planner.random(self.route_rng, start)
            chained = self.planner.random(self.route_rng, first.end)
        else:
            test = self.routes[self.route_mode]
            planned = self.planner.plan(test.start, test.end)
            if planned is None:
                raise ConfigError(f"test route {self.route_mode} of {self.town} has no path")
            first = planned
            chained = None
        self.tracker = RouteTracker(first, chained)
        lt = self.cfg.longtail
        self.longtail = (
            LongTailEvents(lt, self.traffic, sumo_seed, self.cfg.sim.spawn_distance_m)
            if lt.enabled
            else None
        )
        sp = self.points[first.start]
        state = EgoState(sp.x, sp.y, math.radians(90.0 - sp.angle), 0.0)
        self.ego.insert(state, list(first.edges), lane_index(sp.lane), sp.pos)
        subscribe_around_ego(self.cfg.sim.snapshot_radius_m)
        self.simulation.step()  # the ego takes its place before any traffic is inserted
        self.step_count = 0
        self.distance_m = 0.0
        self.routes_done = 0
        self.stuck_steps = 0
        self._touching: set[str] = set()
        self.collisions = 0  # collision events this episode
        self.background_total = 0  # collisions between SUMO actors this episode
        self.yielding.reset()
        self.intent_reader.reset(self.longtail)
        for k in range(max(1, self.cfg.sim.warmup_steps)):
            ego_xy = (self.ego.state.x, self.ego.state.y)
            self.traffic.maintain(ego_xy, others=1, anywhere=k == 0)
            self.traffic.roam(ego_xy)
            self.ego.sync()
            self.simulation.step()
        self.traffic.drop_pending()
        self.time0 = self.simulation.time_s
        self.snapshot = read_snapshot(self.tls_ids)
        self._ego_missing = False
        self._read_ego_z()
        self._next_tls = None
        self.red_lights = 0
        self._passed_red_light()
        lateral, heading, _ = self.tracker.update((self.ego.state.x, self.ego.state.y))
        self.ego.lane_heading = heading
        info = self._info(lateral, heading, None, None)
        info["red_light"] = False
        return self._observation(), info

    def step(self, action):
        steer, throttle = validate_action(action)
        if self.snapshot is None:
            raise RuntimeError("call reset() before step()")
        try:
            return self._step(self.snapshot, steer, throttle)
        except (libsumo.TraCIException, libsumo.FatalTraCIError) as exc:
            self.snapshot = None  # no step until reset() has started a new simulation
            raise SimulationError(
                f"SUMO failed at step {self.step_count + 1} of this episode "
                f"({type(exc).__name__}: {exc}); env.reset() starts a new simulation"
            ) from exc

    def _step(self, before: Snapshot, steer: float, throttle: float):
        self._last_action = (steer, throttle)
        dt = self.cfg.sim.step_length_s
        tm = self.timings
        t0 = time.perf_counter()
        prev_x, prev_y = self.ego.state.x, self.ego.state.y
        self._apply(steer, throttle, dt)
        t1 = time.perf_counter()
        ego_xy = (self.ego.state.x, self.ego.state.y)
        self.traffic.maintain(ego_xy, others=1)
        self.traffic.roam(ego_xy)
        self.yielding.update(before, self.ego.footprint(), ego_xy, self.ego.state.speed)
        if self.longtail is not None:
            travelled = math.hypot(ego_xy[0] - prev_x, ego_xy[1] - prev_y)
            nxt = self.tracker.next
            edges = [*self.tracker.route.edges, *(nxt.edges if nxt is not None else ())]
            self.longtail.step(before, self.ego.state, travelled, edges, dt)
        self.simulation.step()
        t2 = time.perf_counter()
        background = self._background_collisions()
        self.snapshot = snap = read_snapshot(self.tls_ids)
        self._read_ego_z()
        red_light = self._passed_red_light()
        t3 = time.perf_counter()
        collision = self._check_collision(snap)
        t4 = time.perf_counter()
        tm["ego_update"] += t1 - t0
        tm["sumo_step"] += t2 - t1
        tm["state_read"] += t3 - t2
        tm["collision_check"] += t4 - t3

        self.step_count += 1
        state = self.ego.state
        self.distance_m += math.hypot(state.x - prev_x, state.y - prev_y)
        lateral, heading, _ = self.tracker.update((state.x, state.y))
        self.ego.lane_heading = heading  # SUMO keeps the ego's extent across it clear
        arrived = self._check_arrival()
        reason = self._termination(collision, lateral, arrived)
        terminated = reason in FAILURE_REASONS or reason == "arrived"
        truncated = reason in ("route_distance", "time_limit")
        obs = self._observation()
        info = self._info(lateral, heading, collision, reason)
        info["red_light"] = red_light
        info["background_collisions"] = background
        info["sumo_on_route"] = self._sumo_on_route()
        self.red_lights += red_light
        return obs, self._reward(info), terminated, truncated, info

    def _apply(self, steer: float, throttle: float, dt: float) -> None:
        if self._ego_missing:
            self.ego.state = bicycle_step(self.ego.state, steer, throttle, dt, self.cfg.ego)
            self._reinsert_ego()
        else:
            self.ego.apply(steer, throttle, dt)

    def _read_ego_z(self) -> None:
        try:
            self.ego_z = libsumo.vehicle.getPosition3D(EGO_ID)[2]
            self._ego_missing = False
        except libsumo.TraCIException:
            # SUMO let the ego arrive at the end of its SUMO route; it is put back at its
            # integrated pose before the next step
            self._ego_missing = True

    def _offset_signals(self, rng: np.random.Generator) -> None:
        """Start every signal at a random point of its cycle (a random phase, a random
        share of it left), so that the lights are not in step at every reset."""
        light = libsumo.trafficlight
        for tls in self.tls_ids:
            phases = light.getAllProgramLogics(tls)[0].phases
            k = int(rng.integers(len(phases)))
            light.setPhase(tls, k)
            light.setPhaseDuration(tls, float(rng.uniform(0.0, phases[k].duration)))

    def _background_collisions(self) -> int:
        """Collisions SUMO reported at this step between actors other than the ego
        (SUMO detects them, on lanes and in junctions, and lets them pass: it never
        removes or stops the actors)."""
        n = sum(
            1 for c in libsumo.simulation.getCollisions() if EGO_ID not in (c.collider, c.victim)
        )
        self.background_total += n
        return n

    def _sumo_on_route(self) -> bool:
        """Whether SUMO maps the ego onto its planned route: an edge of the current or the
        chained route, or a junction's internal lane. SUMO's right of way and car
        following see the ego through that lane."""
        try:
            road = libsumo.vehicle.getRoadID(EGO_ID)
        except libsumo.TraCIException:
            return False
        if road.startswith(":"):
            return True
        nxt = self.tracker.next
        return road in self.tracker.route.edges or (nxt is not None and road in nxt.edges)

    def _passed_red_light(self) -> bool:
        """Whether the ego crossed a stop line at red during this step: the signal SUMO
        listed next on its route at the previous step, which was red and within this step's
        reach, is behind it now. No penalty goes with it (the paper uses none)."""
        try:
            upcoming = libsumo.vehicle.getNextTLS(EGO_ID)
        except libsumo.TraCIException:
            upcoming = ()
        previous, self._next_tls = self._next_tls, (upcoming[0] if upcoming else None)
        if previous is None:
            return False
        tls, link, dist, state = previous
        if upcoming and (upcoming[0][0], upcoming[0][1]) == (tls, link):
            return False  # still ahead
        reach = self.ego.state.speed * self.cfg.sim.step_length_s + RED_LIGHT_SLACK_M
        return state in "rR" and dist <= reach

    def _reinsert_ego(self) -> None:
        st = self.ego.state
        edge, pos, lane = libsumo.simulation.convertRoad(st.x, st.y, False, "passenger")
        self.ego.insert(st, [edge], lane, max(0.0, pos - 0.5 * self.cfg.ego.length_m))
        subscribe_around_ego(self.cfg.sim.snapshot_radius_m)
        self._ego_missing = False

    @property
    def s_now(self) -> float:
        """Arc length of the ego along its current route."""
        return self.tracker.s_now

    def _check_collision(self, snap: Snapshot) -> dict | None:
        """The collision that begins at this step, if any.

        A contact counts once, on the step it begins: an actor (or the kerb) the ego keeps
        touching is not a new collision, so modes that drive on after a collision count
        events, not the steps of one event.
        """
        corners = self.ego.footprint()
        speed_kmh = self.ego.state.speed * 3.6
        hits = actor_collisions(corners, (self.ego.state.x, self.ego.state.y), self.ego_z, snap)
        touching = {snap.ids[i] for i in hits}
        where = static_collision(corners, self.surfaces, self.cfg.termination.sidewalk_collision)
        if where is not None:
            touching.add(where)
        previous, self._touching = self._touching, touching
        for i in hits:
            if snap.ids[i] not in previous:
                return {
                    "other_id": snap.ids[i],
                    "other_class": snap.class_name(i),
                    "ego_speed_kmh": speed_kmh,
                }
        if where is not None and where not in previous:
            return {"other_id": where, "other_class": "static", "ego_speed_kmh": speed_kmh}
        return None

    def _check_arrival(self) -> bool:
        if (
            self.tracker.distance_to_end((self.ego.state.x, self.ego.state.y)) > 5.0
            or self.s_now < self.tracker.route_len - 15.0
        ):
            return False
        self.routes_done += 1
        if self.route_mode != "random":
            return True
        nxt = self.tracker.next
        assert nxt is not None  # random routes are always chained one ahead
        self.tracker.advance(self.planner.random(self.route_rng, nxt.end))
        try:
            libsumo.vehicle.setRoute(EGO_ID, _route_from_current(nxt.edges))
        except libsumo.TraCIException:
            pass  # on a junction: keepRoute=2 re-maps the ego at the next step anyway
        return False

    def _termination(self, collision: dict | None, lateral: float, arrived: bool) -> str | None:
        tc = self.cfg.termination
        dt = self.cfg.sim.step_length_s
        speed_kmh = self.ego.state.speed * 3.6
        # count steps, not summed seconds: 900 x 0.1 s must be exactly 90 s
        self.stuck_steps = self.stuck_steps + 1 if speed_kmh < tc.stuck_speed_kmh else 0
        if collision is not None:
            self.collisions += 1
            if tc.terminate_on_collision and collision["other_class"] in tc.collision_ends_episode:
                return "collision"
        if abs(lateral) > tc.max_lateral_m:
            return "off_lane"
        if self.stuck_steps > round(tc.stuck_time_s / dt):
            return "stuck"
        if tc.too_fast_kmh is not None and speed_kmh > tc.too_fast_kmh:
            return "too_fast"
        if arrived:
            return "arrived"
        if self.distance_m >= tc.max_distance_m:
            return "route_distance"
        if tc.max_steps is not None and self.step_count >= tc.max_steps:
            return "time_limit"
        return None

    def _reward(self, info: dict) -> float:
        return 0.0

    # --------------------------------------------------------------- observation, info
    def _observation(self) -> dict[str, np.ndarray]:
        st = self.ego.state
        obs: dict[str, np.ndarray] = {}
        if "bev" in self.observation_keys or self.render_mode == "rgb_array":
            t0 = time.perf_counter()
            i = self.tracker.index
            ahead = self.tracker.line[i : i + self.cfg.bev.route_points]
            assert self.snapshot is not None
            bev = self.bev_renderer.render((st.x, st.y), st.yaw, self.snapshot, ahead)
            self.timings["bev"] += time.perf_counter() - t0
            if "bev" in self.observation_keys:
                obs["bev"] = bev
            self._last_bev = bev
        if "ego_state" in self.observation_keys:
            obs["ego_state"] = ego_state_vector(st.steer, st.throttle, st.speed, self.cfg.ego)
        if self.camera_every_step:
            obs_camera, _ = self.camera_frame()
            if "camera" in self.observation_keys:
                obs["camera"] = obs_camera
        self.waypoints = self.tracker.waypoints(self.s_now, (st.x, st.y), st.yaw)
        if "waypoints" in self.observation_keys:
            obs["waypoints"] = waypoints_vector(self.waypoints)
        if "standing" in self.observation_keys:
            obs["standing"] = standing_vector(self.stuck_steps * self.cfg.sim.step_length_s)
        self._last_obs = obs
        return obs

    def _info(
        self, lateral: float, route_heading: float, collision: dict | None, reason: str | None
    ) -> dict[str, Any]:
        st = self.ego.state
        heading_error = (st.yaw - route_heading + math.pi) % (2 * math.pi) - math.pi
        frac = min(max(self.s_now / max(self.tracker.route_len, 1e-6), 0.0), 1.0)
        info: dict[str, Any] = {
            "step": self.step_count,
            "time_s": round(self.simulation.time_s - self.time0, 6),
            "speed_kmh": st.speed * 3.6,
            "distance_m": self.distance_m,
            "routes_completed": self.routes_done + (0.0 if reason == "arrived" else frac),
            "lateral_deviation_m": lateral,
            "heading_error_rad": heading_error,
            "collision": collision,
            "termination_reason": reason,
            "route": self.route_mode if self.route_mode != "random" else None,
            "ego_pose": (st.x, st.y, st.yaw),
        }
        if self._camera is not None and self._camera[0] == self.step_count:
            info["detections"] = self._camera[2]
        self._last_info = info
        return info

    def autopilot_action(self) -> np.ndarray:
        """What the autopilot (policies.Autopilot) would do now: SAC's warmup actions under
        ``warmup_policy: autopilot`` (training/warmup.py)."""
        if self._autopilot is None:
            from drivevlm_sumo.policies import Autopilot

            self._autopilot = Autopilot()
        return self._autopilot(self)

    def camera_frame(self) -> tuple[np.ndarray, list[dict[str, Any]]]:
        """The camera image and detections of the current step (drawn once, on demand)."""
        if self.snapshot is None:
            raise RuntimeError("call reset() before camera_frame()")
        if self._camera is None or self._camera[0] != self.step_count:
            t0 = time.perf_counter()
            st = self.ego.state
            img, dets = self.camera_renderer.render(st.x, st.y, st.yaw, self.snapshot)
            self._camera = (self.step_count, img, dets)
            self.timings["camera"] += time.perf_counter() - t0
        return self._camera[1], self._camera[2]

    def scene(self, history: list[Snapshot] | None = None) -> Scene:
        """This step's world as rewards read it (the env-reward contract, rewards/context.py):
        detections, the camera frame and the road users' intents are read only if a reward
        asks for them; ``history`` is the window of snapshots (oldest first, ending with this
        step's) the intents read motion from."""
        assert self.snapshot is not None
        window = history if history else [self.snapshot]
        return Scene(
            self.snapshot,
            self.ego.state,
            self.cfg.ego.length_m,
            self.cfg.ego.width_m,
            bev=self._last_bev,
            detect=self.detect,
            camera=lambda: self.camera_frame()[0],
            route_ahead=self.waypoints,
            read_intents=lambda: self.intents(window),
        )

    def intents(self, history: list[Snapshot]) -> dict[str, Any]:
        """The plans (``sim.intent.Intent``) of the safety-critical road users (walkers,
        riders, animals) the camera sees within the describer's range of the ego (the
        step's ground-truth detections: the describer reads no other), their motion read
        over the snapshot window ``history``."""
        snap = self.snapshot
        assert snap is not None
        seen = {d["actor_id"] for d in self.detect() if d["distance_m"] <= INTENT_RANGE_M}
        if not seen:
            return {}
        indices = [
            i for i, aid in enumerate(snap.ids) if aid in seen and snap.cls[i] in CRITICAL_ACTORS
        ]
        if not indices:
            return {}
        dt = self.cfg.sim.step_length_s
        return self.intent_reader.read(snap, indices, history, HORIZON_S, self.ego.state, dt)

    def detect(self) -> list[dict[str, Any]]:
        """Ground-truth detections of the current step without drawing the camera.

        The camera's own detections when it was drawn this step; otherwise its quick pass
        (projected rectangles, occlusion by nearer boxes as column covers).
        """
        if self._camera is not None and self._camera[0] == self.step_count:
            return self._camera[2]
        if self._detect_cache is None or self._detect_cache[0] != self.step_count:
            assert self.snapshot is not None
            st = self.ego.state
            dets = self.camera_renderer.quick_detections(st.x, st.y, st.yaw, self.snapshot)
            self._detect_cache = (self.step_count, dets)
        return self._detect_cache[1]

    def actor_counts(self) -> dict[str, int]:
        """How many actors of each class are in the whole network now (ego excluded)."""
        counts = dict.fromkeys(ACTOR_CLASSES, 0)
        for a in (*libsumo.vehicle.getIDList(), *libsumo.person.getIDList()):
            k = PREFIX_CLASS.get(a[0])
            if k is not None and NAMES[k] in counts:
                counts[NAMES[k]] += 1
        return counts

    def render(self):
        """With ``render_mode="rgb_array"``: BEV, camera with detection boxes and a strip of
        speed, action and reward terms, as one RGB image."""
        if self.render_mode != "rgb_array":
            return None
        if self._last_obs is None:
            raise RuntimeError("call reset() before render()")
        camera, detections = self.camera_frame()
        bev = bev_rgb(self._last_bev)
        return compose_frame(bev, camera, detections, self._last_info, self._last_action)

    def close(self) -> None:
        self.simulation.close()
        self.snapshot = None


def make_env(
    reward: str = "none", reward_config: Any = None, deferred_reward: bool = False, **kwargs
) -> gym.Env:
    """The env with the named reward wrapped around it (the ``DriveVLMSumo-v0`` entry point).

    ``reward_config`` (dict or RewardConfig) sets the reward's constants and semantic back
    ends; with ``no_reward_after_collision`` (§4.5) collisions with pedestrians, bicycles
    and motorcycles no longer end the episode. ``deferred_reward`` (asynchronous
    annotation): rewards are NaN and ``info["reward_pending"]`` carries each captured step.
    """
    from drivevlm_sumo.rewards import make_reward
    from drivevlm_sumo.rewards.wrapper import RewardWrapper

    if reward == "none":
        if reward_config:
            raise ConfigError("reward_config needs a reward name other than 'none'")
        return DriveVLMSumoEnv(**kwargs)
    fn = make_reward(reward, reward_config)
    # the env is built with what the reward needs, never patched afterwards
    if fn.cfg.no_reward_after_collision:
        term = typed(TerminationConfig, kwargs.pop("termination", None), "termination")
        kwargs["termination"] = replace(term, collision_ends_episode=("vehicle", "static"))
    kwargs["camera_every_step"] = kwargs.get("camera_every_step", False) or fn.needs_camera
    return RewardWrapper(DriveVLMSumoEnv(**kwargs), fn, deferred=deferred_reward)


def _route_from_current(edges: tuple[str, ...]) -> list[str]:
    """The SUMO route of the ego after chaining: it must start at the edge it is on."""
    current = libsumo.vehicle.getRoadID(EGO_ID)
    if current in edges:
        return list(edges[edges.index(current) :])
    return list(edges) if not current or current.startswith(":") else [current, *edges]
