"""Typed configuration: frozen dataclasses with defaults in one place, validated on creation.

Densities are a registry of named per-class counts; ``resolve_density`` also
accepts a dict of counts. Every error names the field, the bad value and what is allowed.
"""

from __future__ import annotations

import math
from collections.abc import Mapping
from dataclasses import asdict, dataclass, field, fields, is_dataclass
from typing import Any, get_args, get_origin, get_type_hints

from drivevlm_sumo.actors import MIN_DRAWN_BEV_M, NAMES, TRAFFIC_CLASSES
from drivevlm_sumo.checked import Checked
from drivevlm_sumo.errors import ConfigError, check_keys, unknown_choice

ACTOR_CLASSES = TRAFFIC_CLASSES  # the classes a density counts (actors.py has all)


@dataclass(frozen=True)
class TrafficCounts(Checked):
    """Target population of each class, kept constant during an episode."""

    vehicle: int = 20
    pedestrian: int = 20
    motorcycle: int = 20
    bicycle: int = 20

    def __post_init__(self) -> None:
        super().__post_init__()
        for f in fields(self):
            v = getattr(self, f.name)
            if isinstance(v, bool) or not isinstance(v, int) or v < 0 or v > 500:
                raise ConfigError(f"traffic count {f.name}={v!r} must be an integer in 0..500")

    def as_dict(self) -> dict[str, int]:
        return {f.name: getattr(self, f.name) for f in fields(self)}


DENSITIES: dict[str, TrafficCounts] = {
    "empty": TrafficCounts(0, 0, 0, 0),
    "regular": TrafficCounts(),
    "dense": TrafficCounts(vehicle=40),
    # regular traffic with the long-tail events on (LONGTAIL_PRESET)
    "longtail": TrafficCounts(),
}


def resolve_density(density: str | dict[str, int] | TrafficCounts) -> TrafficCounts:
    """A density preset name, a dict of per-class counts (others as regular), or counts."""
    if isinstance(density, TrafficCounts):
        return density
    if isinstance(density, str):
        if density not in DENSITIES:
            raise unknown_choice("density", density, [*DENSITIES, "a dict of per-class counts"])
        return DENSITIES[density]
    if isinstance(density, dict):
        bad = sorted(set(density) - set(ACTOR_CLASSES))
        if bad:
            raise ConfigError(
                f"unknown traffic class(es) {bad} in density; allowed: {', '.join(ACTOR_CLASSES)}"
            )
        return TrafficCounts(**{**DENSITIES["regular"].as_dict(), **density})
    raise ConfigError(f"density must be a preset name or a dict of counts, got {density!r}")


def density_label(density: str | dict[str, int] | TrafficCounts) -> str:
    """The one name of a density in tables, file names and infos: the preset's name, or
    ``custom-`` and every class's count (``custom-vehicle40-pedestrian5-...``)."""
    if isinstance(density, str):
        resolve_density(density)
        return density
    counts = resolve_density(density).as_dict()
    return "custom-" + "-".join(f"{k}{v}" for k, v in counts.items())


# the env's observations (observations.py builds them): every key, and the default set
OBSERVATION_KEYS = ("bev", "ego_state", "waypoints", "camera", "standing")
DEFAULT_OBSERVATIONS = ("bev", "ego_state", "waypoints")
BEV_MODES = ("rgb", "masks")


def check_observation_keys(keys: Any) -> tuple[str, ...]:
    keys = tuple(keys)
    bad = [o for o in keys if o not in OBSERVATION_KEYS]
    if bad or not keys:
        raise unknown_choice("observation", bad[0] if bad else keys, OBSERVATION_KEYS)
    return keys


def _check_positive(obj: Any, *names: str) -> None:
    for name in names:
        v = getattr(obj, name)
        if not isinstance(v, int | float) or not math.isfinite(v) or v <= 0:
            raise ConfigError(f"{type(obj).__name__}.{name}={v!r} must be a positive number")


@dataclass(frozen=True)
class EgoConfig(Checked):
    """Kinematic bicycle model of the ego with physical limits (docs/simulation.md#ego-vehicle)."""

    length_m: float = 4.6
    width_m: float = 1.9
    wheelbase_m: float = 2.7
    max_steer_deg: float = 35.0  # road-wheel angle at full lock
    # the road wheels turn at most this fast: FMVSS 126's sine-with-dwell test steers the
    # hand wheel at 720 deg/s, a robot's rate, through a steering ratio of about 16:1
    max_steer_rate_deg_s: float = 45.0
    max_accel: float = 3.0  # m/s^2 at full throttle, below the power limit's knee
    # full-throttle acceleration is at most P / (m v): 60 W/kg is a compact car's
    # (80 kW, 1.3 t), so the 3 m/s^2 hold up to 72 km/h and fall to 2.4 m/s^2 at 90 km/h
    power_to_mass_w_kg: float = 60.0
    max_brake: float = 8.0  # m/s^2 at full brake
    # tyre-road friction on dry asphalt (0.8-0.9): the combined acceleration, braking and
    # cornering together, stays within friction_coefficient * g
    friction_coefficient: float = 0.9
    drag: float = 4e-4  # quadratic drag, 1/m
    rolling: float = 0.05  # m/s^2
    max_speed_kmh: float = 120.0

    def __post_init__(self) -> None:
        super().__post_init__()
        _check_positive(
            self,
            "length_m",
            "width_m",
            "wheelbase_m",
            "max_steer_deg",
            "max_steer_rate_deg_s",
            "max_accel",
            "power_to_mass_w_kg",
            "max_brake",
            "friction_coefficient",
            "max_speed_kmh",
        )


@dataclass(frozen=True)
class BEVConfig(Checked):
    """Bird's-eye view raster: ego-centred, heading-up (the paper's §4.1.1 BEV)."""

    size: int = 224
    pixels_per_m: float = 4.0
    route_points: int = 40  # route points drawn ahead of the ego (1 m apart)
    # share of the view that lies ahead of the ego: 0.5 centres it; the VLM-RL reference
    # code's BEV has the ego 40 px above the bottom of 192 px (0.79)
    forward_view: float = 0.5
    # "rgb": one colour per layer (the paper's rendered BEV); "masks": one 0/255 channel per
    # layer and per actor class (render/bev.py MASK_LAYERS), as the VLM-RL reference code
    # feeds its CNN (docs/simulation.md#observations)
    mode: str = "rgb"
    # actors are drawn no smaller than this (length and width, metres; drawing only)
    min_actor_m: float = MIN_DRAWN_BEV_M

    def __post_init__(self) -> None:
        super().__post_init__()
        if not isinstance(self.size, int) or not 32 <= self.size <= 2048:
            raise ConfigError(f"BEVConfig.size={self.size!r} must be an integer in 32..2048")
        _check_positive(self, "pixels_per_m", "min_actor_m")
        if self.mode not in BEV_MODES:
            raise unknown_choice("BEVConfig.mode", self.mode, BEV_MODES)
        if not 0.5 <= self.forward_view < 1.0:
            raise ConfigError(f"BEVConfig.forward_view={self.forward_view!r} must lie in [0.5, 1)")


@dataclass(frozen=True)
class CameraConfig(Checked):
    """Pseudo front camera: a pinhole camera at the driver's position (docs/simulation.md)."""

    width: int = 224
    height: int = 224
    fov_deg: float = 90.0  # horizontal field of view
    height_m: float = 1.4  # above the ground
    forward_m: float = 0.5  # ahead of the ego's centre
    pitch_deg: float = 5.0  # looking down
    range_m: float = 60.0  # actors and ground farther away are not drawn
    near_m: float = 0.3  # near clipping plane

    def __post_init__(self) -> None:
        super().__post_init__()
        for name in ("width", "height"):
            v = getattr(self, name)
            if not isinstance(v, int) or not 16 <= v <= 2048:
                raise ConfigError(f"CameraConfig.{name}={v!r} must be an integer in 16..2048")
        if not 10.0 <= self.fov_deg <= 170.0:
            raise ConfigError(f"CameraConfig.fov_deg={self.fov_deg!r} must lie in 10..170")
        if not -60.0 <= self.pitch_deg <= 60.0:
            raise ConfigError(f"CameraConfig.pitch_deg={self.pitch_deg!r} must lie in -60..60")
        _check_positive(self, "height_m", "range_m", "near_m")


# the endings that are failures: the paper's three (§4.1.4) and the reference code's
# training-only "too fast" (where TerminationConfig.too_fast_kmh is set)
FAILURE_REASONS = ("collision", "off_lane", "stuck", "too_fast")


@dataclass(frozen=True)
class TerminationConfig(Checked):
    """When an episode ends (§4.1.4)."""

    stuck_speed_kmh: float = 1.0
    stuck_time_s: float = 90.0
    max_lateral_m: float = 3.0
    max_distance_m: float = 3000.0
    max_steps: int | None = None
    terminate_on_collision: bool = True
    # classes whose collision ends the episode (the no-reward-after-collision mode of §4.5
    # keeps driving after pedestrians, bicycles and motorcycles)
    collision_ends_episode: tuple[str, ...] = (*NAMES, "static")
    # static infrastructure is whatever lies beyond the road, junction and sidewalk surfaces;
    # True also counts mounting the sidewalk as a static collision
    sidewalk_collision: bool = False
    # end a (training) episode as "too_fast" once the ego is above this speed: not one of
    # the paper's three conditions (§4.1.4), the reference code's training-only "Too fast"
    # (VLM-RL carla_env/rewards.py, max_speed 35 km/h); None: never. Evaluation drops a
    # run's termination settings, so test episodes keep the paper's three
    too_fast_kmh: float | None = None

    def __post_init__(self) -> None:
        super().__post_init__()
        _check_positive(self, "stuck_time_s", "max_lateral_m", "max_distance_m")
        if self.too_fast_kmh is not None and not self.too_fast_kmh > 0:
            raise ConfigError(
                f"TerminationConfig.too_fast_kmh={self.too_fast_kmh!r} must be a positive "
                "speed in km/h or None"
            )
        bad = [c for c in self.collision_ends_episode if c not in (*NAMES, "static")]
        if bad:
            raise ConfigError(
                f"TerminationConfig.collision_ends_episode: unknown class(es) {bad}; "
                f"allowed: {', '.join((*NAMES, 'static'))}"
            )
        if self.max_steps is not None and (
            not isinstance(self.max_steps, int) or self.max_steps < 1
        ):
            raise ConfigError(
                f"TerminationConfig.max_steps={self.max_steps!r} must be a positive integer or None"
            )


@dataclass(frozen=True)
class SimConfig(Checked):
    """SUMO options of one simulation."""

    step_length_s: float = 0.1
    lateral_resolution_m: float = 0.8  # sublane model, for motorcycles and bicycles
    action_step_s: float = 0.2  # how often SUMO drivers decide (their reaction time)
    warmup_steps: int = 20
    # None: pedestrians walk between places anywhere in the town, crossing at its
    # crosswalks, as CARLA's walkers do; a radius in metres routes them around the ego
    pedestrian_radius_m: float | None = None
    snapshot_radius_m: float = 60.0  # actors farther from the ego are not read each step
    # after reset, actors are inserted only on edges lying wholly this far from the ego:
    # beyond the camera's 60 m range (the BEV lies inside it), so none pops into view
    spawn_distance_m: float = 70.0
    time_to_teleport_s: float = -1.0  # never: SUMO would teleport a waiting ego away
    # background actors brake for an ego in their path (sim/yielding.py): SUMO's own
    # models miss an ego that stands in a junction or across a lane boundary
    yield_to_ego: bool = True
    yield_headway_s: float = 1.0  # travel time an actor keeps clear ahead of it
    yield_gap_m: float = 1.0  # it stops this far short of the ego
    yield_margin_m: float = 0.3  # its path's half-width beyond its own

    def __post_init__(self) -> None:
        super().__post_init__()
        _check_positive(
            self,
            "step_length_s",
            "lateral_resolution_m",
            "snapshot_radius_m",
            "spawn_distance_m",
            "yield_headway_s",
            "yield_gap_m",
        )
        if not isinstance(self.yield_margin_m, int | float) or self.yield_margin_m < 0:
            raise ConfigError(
                f"SimConfig.yield_margin_m={self.yield_margin_m!r} must be a number >= 0"
            )
        if self.pedestrian_radius_m is not None:
            _check_positive(self, "pedestrian_radius_m")
        # SUMO's clock counts milliseconds: the step is rounded to it (1/15 s runs as
        # 0.067 s, 14.93 Hz) and the drivers' action step to a whole number of steps
        step = round(self.step_length_s, 3)
        if step <= 0 or self.action_step_s <= 0:
            raise ConfigError(
                f"SimConfig: step_length_s={self.step_length_s} and action_step_s="
                f"{self.action_step_s} must be positive (step_length_s at least 0.001 s)"
            )
        object.__setattr__(self, "step_length_s", step)
        action = max(1, round(self.action_step_s / step)) * step
        object.__setattr__(self, "action_step_s", round(action, 3))


@dataclass(frozen=True)
class LongTailConfig(Checked):
    """Rare, high-risk events ahead of the ego (sim/longtail.py), each at a rate per km the
    ego drives; all off (0) by default."""

    step_out_per_km: float = 0.0  # a walker on the kerb ahead steps out across the road
    cut_in_per_km: float = 0.0  # a motorcycle beside or behind cuts into the gap ahead
    animal_per_km: float = 0.0  # a dog, walking towards the ego, runs across the road
    ahead_m: tuple[float, float] = (12.0, 35.0)  # where ahead of the ego an event starts
    cut_in_gap_m: float = 4.0  # the gap a motorcycle cuts into, ahead of the ego's front

    def __post_init__(self) -> None:
        super().__post_init__()
        for name in ("step_out_per_km", "cut_in_per_km", "animal_per_km"):
            v = getattr(self, name)
            if not isinstance(v, int | float) or not math.isfinite(v) or not 0 <= v <= 1000:
                raise ConfigError(f"LongTailConfig.{name}={v!r} must be a rate in 0..1000 per km")
        lo, hi = (tuple(self.ahead_m) + (None, None))[:2]
        if not (isinstance(lo, int | float) and isinstance(hi, int | float) and 0 < lo < hi):
            raise ConfigError(
                f"LongTailConfig.ahead_m={self.ahead_m!r} must be two distances 0 < near < far"
            )
        object.__setattr__(self, "ahead_m", (float(lo), float(hi)))
        _check_positive(self, "cut_in_gap_m")

    @property
    def enabled(self) -> bool:
        return self.step_out_per_km > 0 or self.cut_in_per_km > 0 or self.animal_per_km > 0


# what density="longtail" turns on: about one event of each kind per 200 m driven
LONGTAIL_PRESET = LongTailConfig(step_out_per_km=5.0, cut_in_per_km=5.0, animal_per_km=5.0)


@dataclass(frozen=True)
class EnvConfig(Checked):
    """Everything ``gym.make("DriveVLMSumo-v0", ...)`` accepts besides town and density."""

    ego: EgoConfig = field(default_factory=EgoConfig)
    bev: BEVConfig = field(default_factory=BEVConfig)
    camera: CameraConfig = field(default_factory=CameraConfig)
    termination: TerminationConfig = field(default_factory=TerminationConfig)
    sim: SimConfig = field(default_factory=SimConfig)
    longtail: LongTailConfig = field(default_factory=LongTailConfig)


@dataclass(frozen=True)
class TrainEnv(Checked):
    """The env settings a run trains and is evaluated in (a training run's ``env_kwargs``):
    EnvConfig's sections and the observation options; None leaves the env's default."""

    observations: tuple[str, ...] | None = None
    max_steps: int | None = None
    camera_every_step: bool = False
    ego: EgoConfig | None = None
    bev: BEVConfig | None = None
    camera: CameraConfig | None = None
    termination: TerminationConfig | None = None
    sim: SimConfig | None = None
    longtail: LongTailConfig | None = None

    def __post_init__(self) -> None:
        super().__post_init__()
        if self.observations is not None:
            check_observation_keys(self.observations)
        if self.max_steps is not None and self.max_steps < 1:
            raise ConfigError(f"env_kwargs max_steps={self.max_steps!r} must be >= 1 or None")

    def kwargs(self) -> dict[str, Any]:
        """The env's keyword arguments: the settings given, sections as their dataclasses."""
        out = {f.name: getattr(self, f.name) for f in fields(self)}
        return {k: v for k, v in out.items() if v is not None and v is not False}

    def as_dict(self) -> dict[str, Any]:
        """``kwargs`` as plain JSON-able mappings (run.json)."""
        return {
            k: asdict(v) if is_dataclass(v) and not isinstance(v, type) else v
            for k, v in self.kwargs().items()
        }


def _dataclass_in(hint: Any) -> type | None:
    """The dataclass a field's type names (itself, or inside ``X | None``)."""
    if isinstance(hint, type) and is_dataclass(hint):
        return hint
    for arg in get_args(hint):
        if isinstance(arg, type) and is_dataclass(arg):
            return arg
    return None


def typed(cls: type, values: Any, where: str) -> Any:
    """The one loader from mappings to the typed configs: ``values`` (a mapping, an
    instance of ``cls`` or None for the defaults) into ``cls``, nested dataclass fields
    from nested mappings (but for a field marked ``checked.TYPED_BY_CLASS``, whose class
    types it),
    lists into tuple fields; unknown keys are named with what is allowed (``unknown ego
    option(s) [...]``), nested ones by their field's name."""
    if isinstance(values, cls):
        return values
    if values is None:
        return cls()
    if not isinstance(values, Mapping):
        raise ConfigError(f"{where} must be a mapping of {cls.__name__} fields, got {values!r}")
    hints = get_type_hints(cls)
    own = {f.name: f for f in fields(cls)}
    check_keys(values, hints.keys() & own.keys(), f"{where} option")
    out = {}
    for name, value in values.items():
        hint = hints[name]
        inner = _dataclass_in(hint)
        if own[name].metadata.get("typed_by_class"):  # its class types the mapping itself
            inner = None
        if inner is not None and not (value is None and inner is not hint):
            value = typed(inner, value, name)  # a mapping, or refused with the field's name
        elif get_origin(hint) is tuple and isinstance(value, list):
            value = tuple(value)
        out[name] = value
    return cls(**out)


def load_file(path: Any, cls: type, what: str, values: Any = None) -> Any:
    """The one loader of the project's YAML files (scenario, sweep, quick start): the
    file's mapping (or ``values`` already read from it) into the dataclass ``cls`` through
    ``typed``, every error prefixed with the file's name, e.g. ``sweep file 'x.yaml':
    unknown evaluate option(s) ['town']; allowed: ...``."""
    from drivevlm_sumo.errors import read_yaml

    data = read_yaml(path, what) if values is None else values
    if not isinstance(data, Mapping):
        raise ConfigError(f"{what} file {str(path)!r} must hold a mapping, got {data!r}")
    try:
        return typed(cls, data, what)
    except ConfigError as exc:
        raise ConfigError(f"{what} file {str(path)!r}: {exc}") from None
