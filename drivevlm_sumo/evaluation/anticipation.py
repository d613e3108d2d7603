"""How early the dynamic pathway sees a conflict (``drivevlm-sumo anticipation``): the
autopilot on random validation routes, the DriveVLM-RL reward computed synchronously with
the ground-truth back end, each description attributed to the actor it describes.

Per safety-critical actor (walker, cyclist, motorcycle, animal) and episode, from the
static pathway's per-actor risk (the current frame) and the describer's account:

- **conflict**: the first step its static risk exceeds ``CONFLICT_RISK`` (0.5); its
  **rise** is the first step of the run of non-zero static risk that leads to it.
- **anticipated**: the dynamic pathway described it as a hazard (gate open, a description
  other than the clear road, the actor its subject) at some step in the
  ``LOOKBACK_S`` (the prediction horizon plus 2 s) before the rise; the **lead** is the
  time from the first such description to the rise.
- **recall**: the share of conflicts anticipated; **median lead** over them.
- **precision**: of the actors described as a hazard, the share whose conflict began
  within ``LOOKBACK_S`` after their first description (or that were in conflict then).
- per conflict, what the camera had of the actor in the lookback: its best per-frame
  detector recall and, when the gate's detector never found it, why (``miss_cause``).

Also the gate-open share and how often each reference description was chosen. Targets
(docs/rewards.md#anticipation): recall >= 0.7, median lead >= 1 s, precision >= 0.4.
"""

from __future__ import annotations

import math
from collections import Counter
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import gymnasium as gym
import numpy as np

from drivevlm_sumo.atomic import replacing
from drivevlm_sumo.config import resolve_density
from drivevlm_sumo.evaluation.interactions import autopilot_episodes, check_positive
from drivevlm_sumo.policies import Autopilot
from drivevlm_sumo.rewards.semantics.groundtruth import V0, detector_recall
from drivevlm_sumo.rewards.vocabulary import CLEAR_ROAD, REFERENCE_DESCRIPTIONS, SUBJECT
from drivevlm_sumo.sim.intent import HORIZON_S

CONFLICT_RISK = 0.5
LOOKBACK_S = HORIZON_S + 2.0
# reset seeds of the validation routes here: apart from select's (900 000 on) and
# evaluate's (seed x 1000 + episode)
SEED_BASE = 700_000
TARGETS = {"recall": 0.7, "median_lead_s": 1.0, "precision": 0.4}


@dataclass
class ActorTrack:
    """One actor's static risk and descriptions over an episode (step indices)."""

    cls: int
    risk: dict[int, float] = field(default_factory=dict)
    described: list[int] = field(default_factory=list)
    seen: list[int] = field(default_factory=list)  # steps the gate's detector found it
    # steps it was in the camera at all: (box height px, visible fraction), before the
    # detector's recall thinned the boxes
    in_camera: dict[int, tuple[float, float]] = field(default_factory=dict)


def miss_cause(box_steps: list[tuple[float, float]]) -> str:
    """Why the gate's detector never found a conflicting actor, from the boxes it had in the
    camera over the lookback: never in the camera's view; always hidden to the point where
    the recall model gives 0 (visible fraction at most V0); else seen, but too small or
    occluded for the draws to find it."""
    if not box_steps:
        return "not_in_camera"
    if max(v for _, v in box_steps) <= V0:
        return "occluded"
    return "in_camera_not_found"


def _events(tracks: dict[str, ActorTrack], dt: float, episode: int) -> tuple[list, list]:
    """The conflicts and the described actors of one episode (module docstring)."""
    look = round(LOOKBACK_S / dt)
    conflicts, described = [], []
    for aid, tr in tracks.items():
        onset = next((t for t in sorted(tr.risk) if tr.risk[t] > CONFLICT_RISK), None)
        if onset is not None:
            rise = onset
            while tr.risk.get(rise - 1, 0.0) > 0.0:
                rise -= 1
            before = [t for t in tr.described if rise - look <= t < rise]
            conflicts.append(
                {
                    "episode": episode,
                    "actor": aid,
                    "class": SUBJECT[tr.cls],
                    "rise_step": rise,
                    "conflict_step": onset,
                    "described_step": before[0] if before else None,
                    "lead_s": (rise - before[0]) * dt if before else None,
                    # whether the detector found it at all in the lookback (a miss of the
                    # gate's detector, or of the camera's view, and not of the describer)
                    "detected_before": any(rise - look <= t < rise for t in tr.seen),
                    # what the camera had of it: the best per-frame recall the detector's
                    # model gives it in the lookback, and why it was missed if it was
                    **_camera_record(tr, rise - look, rise),
                }
            )
        if tr.described:
            first = tr.described[0]
            hit = onset is not None and first - 1 <= onset <= first + look
            in_conflict = tr.risk.get(first, 0.0) > CONFLICT_RISK
            described.append(
                {
                    "episode": episode,
                    "actor": aid,
                    "class": SUBJECT[tr.cls],
                    "described_step": first,
                    "came_into_conflict": bool(hit or in_conflict),
                }
            )
    return conflicts, described


def _camera_record(tr: ActorTrack, lo: int, hi: int) -> dict[str, Any]:
    boxes = [hv for t, hv in tr.in_camera.items() if lo <= t < hi]
    found = any(lo <= t < hi for t in tr.seen)
    return {
        "in_camera_steps": len(boxes),
        "best_detector_recall": max((detector_recall(*hv) for hv in boxes), default=0.0),
        "miss_cause": None if found else miss_cause(boxes),
    }


def summarise(
    conflicts: list[dict], described: list[dict], gate_steps: int, steps: int, items: Counter
) -> dict[str, Any]:
    """The figures of the module docstring from the per-actor records."""
    leads = [c["lead_s"] for c in conflicts if c["lead_s"] is not None]
    recall = len(leads) / len(conflicts) if conflicts else math.nan
    precise = sum(d["came_into_conflict"] for d in described)
    gated = sum(items.values())
    seen = [c for c in conflicts if c["detected_before"]]
    seen_leads = sum(c["lead_s"] is not None for c in seen)
    return {
        "steps": steps,
        "conflicts": len(conflicts),
        "anticipated": len(leads),
        "recall": recall,
        # the detector's share of the misses: conflicts it never found before the rise,
        # and the recall among those it did
        "undetected_conflicts": len(conflicts) - len(seen),
        "undetected_causes": dict(
            Counter(c["miss_cause"] for c in conflicts if not c["detected_before"])
        ),
        "recall_when_detected": seen_leads / len(seen) if seen else math.nan,
        "median_lead_s": float(np.median(leads)) if leads else math.nan,
        "described_actors": len(described),
        "precision": precise / len(described) if described else math.nan,
        "gate_open_share": gate_steps / steps if steps else math.nan,
        "descriptions": {d: items.get(d, 0) for d in REFERENCE_DESCRIPTIONS},
        "description_shares": {
            d: items.get(d, 0) / gated if gated else math.nan for d in REFERENCE_DESCRIPTIONS
        },
        "targets": TARGETS,
    }


def anticipation(
    town: str = "town02",
    density: Any = "regular",
    episodes: int = 10,
    seed: int = 0,
    max_steps: int = 1500,
    progress: bool = True,
    reward_config: dict | None = None,
    strip: Path | None = None,
) -> dict[str, Any]:
    """The anticipation figures (module docstring) of the autopilot on ``episodes`` random
    validation routes (reset seeds ``SEED_BASE + seed x 1000 + episode``); with ``strip``, a
    PNG of camera frames from the first anticipated conflict, each with the description."""
    resolve_density(density)
    check_positive(episodes=episodes, max_steps=max_steps)
    conflicts: list[dict] = []
    described: list[dict] = []
    items: Counter = Counter()
    steps = gate_steps = 0
    make = {
        "town": town,
        "density": density,
        "reward": "drivevlm",
        "reward_config": reward_config,
        "max_steps": max_steps,
    }
    for k, env, pilot in autopilot_episodes(
        f"anticipation on {town} ({density})",
        episodes,
        progress,
        lambda _: make,
        lambda k: SEED_BASE + seed * 1000 + k,
    ):
        inner: Any = env.unwrapped
        semantics = env.get_wrapper_attr("reward_fn").semantics.describer
        dt = inner.cfg.sim.step_length_s
        tracks: dict[str, ActorTrack] = {}
        done, t = False, 0
        while not done:
            _, _, term, trunc, info = env.step(pilot(env))
            done = term or trunc
            terms = info["reward_terms"]
            snap, risks, dets, account, in_view = semantics.step_record()
            seen = {d["actor_id"] for d in dets or ()}
            # every box the detector had in view, before its recall thinned them
            boxes = {
                d["actor_id"]: (d["bbox"][3] - d["bbox"][1], d["visible_fraction"])
                for d in in_view or ()
            }
            for i, aid in enumerate(snap.ids):
                cls = snap.rows[i][5]
                if cls in SUBJECT and (risks[i] > 0.0 or aid in seen or aid in boxes):
                    track = tracks.setdefault(aid, ActorTrack(cls))
                    if risks[i] > 0.0:
                        track.risk[t] = risks[i]
                    if aid in seen:
                        track.seen.append(t)
                    if aid in boxes:
                        track.in_camera[t] = boxes[aid]
            text = terms.get("goal_dyn", "")
            if terms.get("gate"):
                gate_steps += 1
                items[text] += 1
                if text != CLEAR_ROAD and account is not None and account.actor_id:
                    cls = snap.rows[snap.ids.index(account.actor_id)][5]
                    tracks.setdefault(account.actor_id, ActorTrack(cls)).described.append(t)
            steps += 1
            t += 1
        found, actors = _events(tracks, dt, k)
        conflicts += found
        described += actors
    figures = summarise(conflicts, described, gate_steps, steps, items)
    figures.update(episodes=episodes, max_steps=max_steps)
    figures["conflict_records"] = conflicts
    figures["described_records"] = described
    if strip is not None:
        hit = next((c for c in conflicts if c["described_step"] is not None), None)
        figures["strip"] = None
        if hit is not None:
            seed_k = SEED_BASE + seed * 1000 + hit["episode"]
            lo, hi = hit["described_step"] - 5, hit["conflict_step"]
            shown, dt = _replay_frames(make, seed_k, lo, hi, Autopilot())
            write_description_strip(shown, strip, dt)
            figures["strip"] = str(strip)
    return figures


def _replay_frames(make: dict, seed_k: int, lo: int, hi: int, pilot: Autopilot):
    """The camera frames and descriptions of steps ``lo``..``hi`` of an episode driven
    again (same reset seed, the same autopilot: the same steps)."""
    env = gym.make("DriveVLMSumo-v0", **make)
    try:
        inner: Any = env.unwrapped
        env.reset(seed=seed_k)
        frames = []
        for t in range(hi + 1):
            _, _, term, trunc, info = env.step(pilot(env))
            if t >= lo:
                text = info["reward_terms"].get("goal_dyn", "")
                frames.append((t, inner.camera_frame()[0], text))
            if term or trunc:
                break
        return frames, inner.cfg.sim.step_length_s
    finally:
        env.close()


def write_description_strip(
    frames: list[tuple[int, np.ndarray, str]], path: Path, dt: float, count: int = 6
) -> None:
    """A row of camera frames sampled evenly, each with its time and description."""
    import cv2

    idx = np.linspace(0, len(frames) - 1, min(count, len(frames))).round().astype(int)
    tiles = []
    for i in idx:
        step, img, text = frames[i]
        tile = cv2.resize(
            img, (img.shape[1] * 2, img.shape[0] * 2), interpolation=cv2.INTER_NEAREST
        )
        band = np.full((34, tile.shape[1], 3), 24, np.uint8)
        cv2.putText(
            band,
            f"t = {step * dt:.1f} s",
            (4, 12),
            cv2.FONT_HERSHEY_SIMPLEX,
            0.4,
            (255, 255, 255),
            1,
            cv2.LINE_AA,
        )
        cv2.putText(
            band,
            text or "(gate shut)",
            (4, 28),
            cv2.FONT_HERSHEY_SIMPLEX,
            0.36,
            (0, 200, 255),
            1,
            cv2.LINE_AA,
        )
        tiles += [np.vstack([tile, band]), np.full((tile.shape[0] + 34, 4, 3), 255, np.uint8)]
    path.parent.mkdir(parents=True, exist_ok=True)
    ok, data = cv2.imencode(".png", np.hstack(tiles[:-1])[:, :, ::-1])
    if not ok:
        raise RuntimeError(f"could not encode the strip for {path}")
    with replacing(path) as tmp:
        tmp.write_bytes(data.tobytes())
