"""The ego vehicle (docs/simulation.md): a kinematic bicycle model integrated here, its pose written
into SUMO every step so that the traffic reacts to it."""

from __future__ import annotations

import math
from dataclasses import dataclass

import libsumo
import numpy as np

from drivevlm_sumo.config import EgoConfig
from drivevlm_sumo.errors import ConfigError
from drivevlm_sumo.sim.geometry2d import corners
from drivevlm_sumo.sim.snapshot import EGO_ID

MATCH_RADIUS_M = 10.0  # SUMO looks for the ego's lane this close (default 100 m: slower)
SUMO_MARGIN_M = 0.5  # SUMO sees the ego this much wider than it is (vtypes.add.xml)


@dataclass
class EgoState:
    x: float  # footprint centre, metres
    y: float
    yaw: float  # radians, counter-clockwise from east
    speed: float  # m/s, never negative (no reverse gear)
    steer: float = 0.0  # where the road wheels are, [-1, 1] of full lock (rate-limited)
    throttle: float = 0.0  # the last throttle/brake command

    @property
    def xy(self) -> np.ndarray:
        return np.array([self.x, self.y])


def validate_action(action) -> tuple[float, float]:
    """A finite (steer, throttle/brake) pair in [-1, 1]^2, or a ConfigError naming it.

    Plain Python on purpose: this runs every step on two numbers.
    """
    try:
        if len(action) != 2:
            raise TypeError
        a, b = action[0], action[1]
        if isinstance(a, bool | complex | np.bool_ | np.complexfloating) or isinstance(
            b, bool | complex | np.bool_ | np.complexfloating
        ):
            raise TypeError
        steer, throttle = float(a), float(b)
    except (TypeError, ValueError):
        raise ConfigError(
            f"action must be 2 numbers (steer, throttle/brake), got {action!r}"
        ) from None
    if not (math.isfinite(steer) and math.isfinite(throttle)):
        raise ConfigError(
            f"action [{steer}, {throttle}] contains NaN or inf; both entries "
            "must be finite numbers in [-1, 1]"
        )
    if abs(steer) > 1.0 + 1e-6 or abs(throttle) > 1.0 + 1e-6:
        raise ConfigError(
            f"action [{steer}, {throttle}] is out of range; steer and "
            "throttle/brake must lie in [-1, 1]"
        )
    return min(max(steer, -1.0), 1.0), min(max(throttle, -1.0), 1.0)


GRAVITY = 9.81  # m/s^2


def bicycle_step(
    state: EgoState, steer: float, throttle: float, dt: float, cfg: EgoConfig
) -> EgoState:
    """Advance the kinematic bicycle model (centre of gravity at mid-wheelbase) by dt.

    steer +1 is full right (a clockwise turn), throttle > 0 accelerates, < 0 brakes.
    The physical limits (EgoConfig): the road wheels turn towards the command at
    ``max_steer_rate_deg_s`` at most (``state.steer`` is where they are); full throttle
    gives ``min(max_accel, power_to_mass_w_kg / v)``; the tyres give at most
    ``friction_coefficient * g`` in all, the longitudinal acceleration first, so a turn
    asked for beyond the grip is driven on the widest arc the grip leaves (the car
    understeers instead of cornering at several g).
    """
    step = cfg.max_steer_rate_deg_s / cfg.max_steer_deg * dt
    applied = state.steer + min(max(steer - state.steer, -step), step)
    delta = -applied * math.radians(cfg.max_steer_deg)
    if throttle >= 0:
        accel = throttle * min(cfg.max_accel, cfg.power_to_mass_w_kg / max(state.speed, 1e-6))
    else:
        accel = throttle * cfg.max_brake
    resist = cfg.rolling + cfg.drag * state.speed * state.speed if state.speed > 0 else 0.0
    v = min(max(state.speed + (accel - resist) * dt, 0.0), cfg.max_speed_kmh / 3.6)
    v_mid = 0.5 * (state.speed + v)
    half_wb = 0.5 * cfg.wheelbase_m
    sin_beta = math.sin(math.atan(0.5 * math.tan(delta)))
    # lateral acceleration v * yaw rate = v^2 sin(beta) / (L / 2), within what the
    # friction circle leaves beside the longitudinal acceleration
    grip = cfg.friction_coefficient * GRAVITY
    a_long = (v - state.speed) / dt
    lat_max = math.sqrt(max(grip * grip - a_long * a_long, 0.0))
    if v_mid * v_mid * abs(sin_beta) > lat_max * half_wb:
        sin_beta = math.copysign(lat_max * half_wb / (v_mid * v_mid), sin_beta)
    beta = math.asin(sin_beta)
    yaw = state.yaw + v_mid / half_wb * sin_beta * dt
    heading = 0.5 * (state.yaw + yaw) + beta
    x = state.x + v_mid * math.cos(heading) * dt
    y = state.y + v_mid * math.sin(heading) * dt
    yaw = (yaw + math.pi) % (2 * math.pi) - math.pi
    return EgoState(x, y, yaw, v, applied, throttle)


class EgoVehicle:
    """Keeps the ego's SUMO counterpart at the integrated pose."""

    def __init__(self, cfg: EgoConfig):
        self.cfg = cfg
        self.state = EgoState(0.0, 0.0, 0.0, 0.0)
        self.lane_heading: float | None = None  # the route's heading at the ego, if known
        self._sumo_width = cfg.width_m + SUMO_MARGIN_M

    def front(self, state: EgoState) -> tuple[float, float]:
        h = 0.5 * self.cfg.length_m
        return state.x + h * math.cos(state.yaw), state.y + h * math.sin(state.yaw)

    def insert(self, state: EgoState, edges: list[str], lane_index: int, pos: float) -> None:
        """Add the ego to SUMO on ``edges`` at its spawn pose."""
        self.state = state
        self.lane_heading = None  # until the route tracker says where the lane points
        self._sumo_width = self.cfg.width_m + SUMO_MARGIN_M  # the vType's
        libsumo.route.add("ego_route", edges)
        libsumo.vehicle.add(
            EGO_ID,
            "ego_route",
            typeID="ego",
            depart="now",
            departLane=str(lane_index),
            departPos=str(pos + 0.5 * self.cfg.length_m),
            departSpeed="0",
        )
        libsumo.vehicle.setSpeedMode(EGO_ID, 0)
        libsumo.vehicle.setLaneChangeMode(EGO_ID, 0)
        self.sync()

    def sync(self) -> None:
        """Write pose, speed and extent across the lane into SUMO (free placement,
        keepRoute=2)."""
        fx, fy = self.front(self.state)
        angle = 90.0 - math.degrees(self.state.yaw)
        libsumo.vehicle.moveToXY(
            EGO_ID, "", -1, fx, fy, angle, keepRoute=2, matchThreshold=MATCH_RADIUS_M
        )
        libsumo.vehicle.setSpeed(EGO_ID, self.state.speed)
        width = self.sumo_width()
        if abs(width - self._sumo_width) > 0.05:
            libsumo.vehicle.setWidth(EGO_ID, width)
            self._sumo_width = width

    def sumo_width(self) -> float:
        """The width SUMO must keep clear. SUMO lays a vehicle along its lane, back from
        its front bumper, with its width centred there: an ego turned by theta from the lane
        sweeps L sin(theta) + W cos(theta) / 2 to one side of its front, so SUMO gets
        2 L |sin theta| + W |cos theta| (plus a margin), and two-wheelers no longer squeeze
        past into its rear corner."""
        cfg = self.cfg
        if self.lane_heading is None:
            return cfg.width_m + SUMO_MARGIN_M
        theta = (self.state.yaw - self.lane_heading + math.pi) % (2 * math.pi) - math.pi
        span = 2 * cfg.length_m * abs(math.sin(theta)) + cfg.width_m * abs(math.cos(theta))
        return min(max(span, cfg.width_m) + SUMO_MARGIN_M, cfg.length_m + SUMO_MARGIN_M)

    def apply(self, steer: float, throttle: float, dt: float) -> EgoState:
        self.state = bicycle_step(self.state, steer, throttle, dt, self.cfg)
        self.sync()
        return self.state

    def footprint(self) -> list[tuple[float, float]]:
        """Corners of the ego rectangle (front-left, front-right, rear-right, rear-left)."""
        st = self.state
        return corners(st.x, st.y, st.yaw, self.cfg.length_m, self.cfg.width_m)
