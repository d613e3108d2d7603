"""The step and episode records, declared once (docs/environment.md#info,
docs/evaluation.md#output-files): the keys of every step's ``info``, the columns of
``steps.parquet`` and of ``episodes.parquet``. The env fills the info, the metrics module
writes and reads the tables, and the tests check all three against this module."""

from __future__ import annotations

from typing import Any

# every step's info: key -> what it holds
INFO: dict[str, str] = {
    "step": "steps since reset",
    "time_s": "simulated seconds since reset",
    "speed_kmh": "ego speed",
    "distance_m": "metres driven this episode",
    "routes_completed": "routes completed, fractional",
    "lateral_deviation_m": "signed distance from the route's centre line",
    "heading_error_rad": "ego heading minus the route's",
    "collision": "None, or a dict of COLLISION's keys",
    "termination_reason": "None or one of TERMINATION_REASONS",
    "route": "the test-route index, or None on random routes",
    "ego_pose": "(x, y, yaw) in the network's frame",
    "red_light": "the ego passed a red light this step",
    "background_collisions": "collisions SUMO reported between other actors this step",
    "sumo_on_route": "SUMO maps the ego onto its planned route",
}
INFO_KEYS = tuple(INFO)
COLLISION_KEYS = ("other_id", "other_class", "ego_speed_kmh")
COLLISION_CLASSES = ("vehicle", "motorcycle", "bicycle", "pedestrian", "animal", "static")
TERMINATION_REASONS = (
    None,
    "collision",
    "stuck",
    "off_lane",
    "route_distance",
    "arrived",
    "too_fast",
    "time_limit",
    # evaluation only, with a start cut-off (runner.DriveJob.start_cutoff_steps)
    "not_started",
)
# with the camera drawn: one dict per visible actor; with a reward wrapper: its terms
OPTIONAL_INFO_KEYS = ("detections", "reward_terms")

# steps.parquet: these columns, then ``reward`` and one per reward term when a reward is set
STEP_COLUMNS = (
    "episode",
    "step",
    "time_s",
    "speed_kmh",
    "distance_m",
    "routes_completed",
    "lateral_deviation_m",
    "heading_error_rad",
    "collision",
    "collision_class",
    "collision_speed_kmh",
    "termination_reason",
    "red_light",
    "background_collisions",
    "sumo_on_route",
)

# episodes.parquet: the labels of an episode, then the §4.2 metrics
EPISODE_LABELS = ("episode", "town", "density", "policy", "reward", "algo", "seed", "route")
METRIC_COLUMNS = (
    "AS",
    "TD",
    "RC",
    "CS",
    "AC",
    "TCF",
    "DCF",
    "TCF_pooled",
    "DCF_pooled",
    "ICT",
    "SR",
    "collided",
    "ExtCol",
    "VehCol",
    "red_lights",
    "RLV",
    "BgCol",
    "OnRoute",
    "steps",
    "termination_reason",
)
EPISODE_COLUMNS = (*EPISODE_LABELS, *[c for c in METRIC_COLUMNS if c not in EPISODE_LABELS])


def check_info(info: dict[str, Any]) -> list[str]:
    """What is wrong with one step's info against this schema (empty when nothing)."""
    problems = [f"missing key {k!r}" for k in INFO_KEYS if k not in info]
    c = info.get("collision")
    if c is not None:
        problems += [f"collision lacks {k!r}" for k in COLLISION_KEYS if k not in c]
        if c.get("other_class") not in COLLISION_CLASSES:
            problems.append(f"collision class {c.get('other_class')!r}")
    if info.get("termination_reason") not in TERMINATION_REASONS:
        problems.append(f"termination reason {info.get('termination_reason')!r}")
    return problems
