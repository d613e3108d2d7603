"""Language goals of the paper: the static contrasting goals (§4.1.3) and the ten reference
descriptions of Appendix F, with the ground-truth choice of a description for an actor."""

from __future__ import annotations

import math

L_POS = "The road is clear with no car accidents."
L_NEG = "Two cars have collided with each other on the road."
# the task and baseline prompts of the VLM-RM, VLM-SR and RoboCLIP baselines in the public
# VLM-RL reference code (config.py, reward_vlm_rm)
VLM_RM_TARGET = "A car is driving safely"
VLM_RM_BASELINE = "A car"
REFERENCE_DESCRIPTIONS = (
    "A cyclist is directly ahead on the road",
    "A cyclist is crossing the road ahead",
    "A pedestrian is directly ahead on the road",
    "A pedestrian is crossing the road ahead",
    "A motorcycle is directly ahead on the road",
    "A motorcycle is crossing the road ahead",
    "A construction zone is ahead",
    "An obstacle is on the road",
    "An animal is on the road",
    "The road ahead is clear with no obstacles",
)
CLEAR_ROAD = REFERENCE_DESCRIPTIONS[-1]
# Eq. 4: the gate opens for these COCO classes
CRITICAL_CLASSES = (
    "person",
    "bicycle",
    "motorcycle",
    "dog",
    "horse",
    "sheep",
    "cow",
    "elephant",
    "bear",
    "zebra",
    "giraffe",
)
SUBJECT = {1: "A motorcycle", 2: "A cyclist", 3: "A pedestrian", 4: "An animal"}  # by class
ANIMAL_DESCRIPTION = "An animal is on the road"
IN_LANE_M = 1.75
ALONG_LANE_RAD = math.radians(45)


def describe_actor(ctx, index: int) -> str | None:
    """The reference description of snapshot actor ``index``, or None for a car."""
    snap, st = ctx.scene.snapshot, ctx.scene.ego
    x, y, _, yaw, _, cls = snap.rows[index]
    subject = SUBJECT.get(cls)
    if subject is None:
        return None
    if subject == "An animal":
        return ANIMAL_DESCRIPTION
    c, s = math.cos(st.yaw), math.sin(st.yaw)
    dx, dy = x - st.x, y - st.y
    ye = -s * dx + c * dy
    rel = abs((yaw - st.yaw + math.pi) % (2 * math.pi) - math.pi)
    along = rel < ALONG_LANE_RAD or rel > math.pi - ALONG_LANE_RAD
    where = (
        "is directly ahead on the road"
        if abs(ye) < IN_LANE_M and along
        else "is crossing the road ahead"
    )
    return f"{subject} {where}"
