"""The actor classes: one table that the simulation, the renderers, the rewards and the env
all read (names, SUMO ids and types, detector labels, footprints, heights, colours).

The first four are the background traffic, each with a count in a density preset; animals
appear only through the long-tail events (``sim/longtail.py``).
"""

from __future__ import annotations

from dataclasses import dataclass


@dataclass(frozen=True)
class ActorClass:
    name: str  # the testbed's name (densities, collision classes, metrics)
    prefix: str  # first letter of its SUMO ids
    vtype: str  # its SUMO vType (sim/vtypes.add.xml)
    coco: str  # the label the camera's detections give it (a COCO class)
    length_m: float  # footprint, as its vType
    width_m: float
    height_m: float  # the camera's box, riders included
    decel_mps2: float  # its vType's braking, for the yielding stage (persons just stop)
    person: bool  # a SUMO person: reported at its centre (vehicles: their front bumper)
    colour: tuple[int, int, int]  # BEV and camera RGB


CLASSES = (
    ActorClass("vehicle", "c", "car", "car", 4.5, 1.8, 1.5, 4.5, False, (0, 80, 255)),
    ActorClass(
        "motorcycle", "m", "motorcycle", "motorcycle", 2.2, 0.8, 1.5, 6.0, False, (255, 0, 200)
    ),
    ActorClass("bicycle", "b", "bicycle", "bicycle", 1.8, 0.65, 1.7, 3.0, False, (120, 0, 255)),
    ActorClass(
        "pedestrian", "p", "pedestrian", "person", 0.3, 0.5, 1.75, 2.0, True, (255, 150, 150)
    ),
    # a medium-sized dog (a labrador: about 0.8 m long, 0.35 m wide, 0.6 m at the shoulder)
    ActorClass("animal", "a", "dog", "dog", 0.8, 0.35, 0.6, 3.0, True, (160, 255, 80)),
)
NAMES = tuple(c.name for c in CLASSES)
TRAFFIC_CLASSES = NAMES[:4]  # the classes a density counts
BY_PREFIX = {c.prefix: i for i, c in enumerate(CLASSES)}
VEHICLE, MOTORCYCLE, BICYCLE, PEDESTRIAN, ANIMAL = range(len(CLASSES))

# Renderers draw small actors no smaller than this (length and width), so that a walker
# (0.3 m x 0.5 m above, the footprint collisions and rewards use) stays visible: the BEV at
# 1.6 px/m (the CPU profile) would give it under a pixel, the camera a sliver at 30 m.
# Drawing only: physics, collisions, risks and metrics use the footprint above.
MIN_DRAWN_BEV_M = 0.8
MIN_DRAWN_CAMERA_M = 0.5
