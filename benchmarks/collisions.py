"""Where a trained policy's test failures come from: the collision and stuck episodes of
the test protocol driven again, the road user hit followed back over the last 6 s, and
what stood in the way of an ego that stood for good.

    python benchmarks/collisions.py --model drivevlm_sumo/reference/drivevlm_sac_cpu
        [--town town02] [--density regular] [--seeds 0,1,2] [--episodes 0:8,1:3]
        [--max-steps 3000] [--out benchmarks/results/collisions]

Each episode is the one ``drivevlm-sumo evaluate`` drives (cell_job: the test route, reset
seed ``seed * 1000 + route``, the run's env settings, deterministic actions), so the same
collision happens again on the same machine and torch build. ``--episodes`` takes
``seed:route`` pairs; without it every test route of every seed is driven and the
episodes that end otherwise are left out.

For each collision: the class hit, the ego's speed and its turn over the last 4 s, where
the other road user was in the ego's frame 3, 2 and 1 s before contact and at contact
(forward, left; metres), which side of the ego it touched, how long its ground-truth risk
(rewards/semantics/groundtruth.py) had been above 0 without a break along the straight
corridor (``heading``) and the route's (``route``), how long it had been in the camera's
view, and what the policy did in the last second (mean throttle, negative is braking).
For each episode that ends stuck, when its last standing began and when it ended: the
nearest road user ahead in the route's 2.5 m corridor (class, gap, offset, speed; "held"
when the yielding stage holds it for the ego), the next signal, the largest risk, and the
share of the standing time a driver would have moved off (nothing within 10 m ahead in
the corridor, no risk, no red or yellow signal within 30 m).
Writes collisions.md (both tables), collisions.json and collisions.png (one panel per
collision: the lanes around, both tracks over the last 4 s, the route ahead 3 s before).
"""

from __future__ import annotations

import argparse
import math
import platform
import time
from collections import deque
from pathlib import Path

import gymnasium as gym
import libsumo
import numpy as np
import pandas as pd

from drivevlm_sumo.atomic import write_json, write_text
from drivevlm_sumo.evaluation.evaluate import EvalCell, cell_job
from drivevlm_sumo.nets.registry import town_files
from drivevlm_sumo.policies import make_policy
from drivevlm_sumo.rewards.context import RewardContext, wrap_angle
from drivevlm_sumo.rewards.semantics.groundtruth import CORRIDOR_M, actor_risk, route_risks
from drivevlm_sumo.sim.geometry2d import path_frame
from drivevlm_sumo.sim.snapshot import EGO_ID

HISTORY_S = 6.0
TRACK_S = 4.0


def _context(env) -> RewardContext:
    """A context that carries only the scene: what the ground-truth risk reads."""
    return RewardContext(
        step=env.step_count,
        dt=env.cfg.sim.step_length_s,
        info={},
        action=(0.0, 0.0),
        prev_action=(0.0, 0.0),
        speed_kmh=env.ego.state.speed * 3.6,
        prev_speed_kmh=0.0,
        yaw_rate=0.0,
        scene=env.scene(),
    )


def _record(env, action) -> dict:
    """The step as this analysis needs it: ego, actors, both risks, what the camera sees."""
    st, snap = env.ego.state, env.snapshot
    ctx = _context(env)
    by_route = route_risks(ctx)
    by_heading = [actor_risk(ctx, i) for i in range(len(snap.ids))]
    visible = {d["actor_id"]: d["visible_fraction"] for d in env.detect()}
    actors = {}
    for i, key in enumerate(snap.ids):
        x, y, _, yaw, speed, _ = snap.rows[i]
        actors[key] = (x, y, yaw, speed, by_heading[i], by_route[i], visible.get(key, 0.0))
    return {
        "t": float(snap.time_s),
        "ego": (st.x, st.y, st.yaw, st.speed),
        "action": (float(action[0]), float(action[1])),
        "route": np.array(env.waypoints, dtype=float),
        "actors": actors,
    }


def _ego_frame(ego: tuple, x: float, y: float) -> tuple[float, float]:
    ex, ey, yaw, _ = ego
    c, s = math.cos(yaw), math.sin(yaw)
    dx, dy = x - ex, y - ey
    return c * dx + s * dy, -s * dx + c * dy


def _run_before(history: list[dict], other: str, test) -> float:
    """Seconds before contact for which ``test(actor row)`` held without a break."""
    t_end, start = history[-1]["t"], None
    for rec in reversed(history):
        row = rec["actors"].get(other)
        if row is None or not test(row):
            break
        start = rec["t"]
    return 0.0 if start is None else t_end - start


def _at(history: list[dict], seconds_before: float) -> dict | None:
    t = history[-1]["t"] - seconds_before
    for rec in history:
        if rec["t"] >= t - 1e-6:
            return rec
    return None


def _side(forward: float, left: float) -> str:
    """Which side of the ego the other road user touched, from its bearing at contact."""
    bearing = math.degrees(math.atan2(left, forward))
    if abs(bearing) <= 35:
        return "front"
    if abs(bearing) >= 145:
        return "rear"
    return "left" if bearing > 0 else "right"


def analyse(history: list[dict], collision: dict, seed: int, route: int, road: str) -> dict:
    other, last = collision["other_id"], history[-1]
    row: dict = {
        "seed": seed,
        "route": route,
        "step": len(history),
        "hit": collision["other_class"],
        "ego_kmh": round(collision["ego_speed_kmh"], 1),
        "other_id": other,
        "road": road,
    }
    a = last["actors"].get(other)
    if a is not None:
        f, left = _ego_frame(last["ego"], a[0], a[1])
        row.update(
            side=_side(f, left),
            other_kmh=round(a[3] * 3.6, 1),
            other_heading_deg=round(math.degrees(wrap_angle(a[2] - last["ego"][2]))),
        )
    before = _at(history, TRACK_S)
    if before is not None:
        row["ego_turn_deg"] = round(math.degrees(wrap_angle(last["ego"][2] - before["ego"][2])))
    for s in (3.0, 2.0, 1.0, 0.0):
        rec = _at(history, s)
        pos = rec["actors"].get(other) if rec else None
        if pos is not None:
            f, left = _ego_frame(rec["ego"], pos[0], pos[1])
            row[f"at_{s:.0f}s"] = (round(f, 1), round(left, 1))
        else:
            row[f"at_{s:.0f}s"] = None
    row["risk_heading_s"] = round(_run_before(history[:-1], other, lambda r: r[4] > 0), 1)
    row["risk_route_s"] = round(_run_before(history[:-1], other, lambda r: r[5] > 0), 1)
    row["in_view_s"] = round(_run_before(history[:-1], other, lambda r: r[6] > 0), 1)
    rec = _at(history, 1.0)
    seen = rec["actors"].get(other) if rec else None
    row["risk_route_1s_before"] = round(seen[5], 2) if seen else None
    one_s = [r for r in history if r["t"] >= last["t"] - 1.0]
    row["throttle_last_1s"] = round(float(np.mean([r["action"][1] for r in one_s])), 2)
    row["ego_kmh_1s_before"] = round(one_s[0]["ego"][3] * 3.6, 1)
    return row


def _standing(env, max_risk: float) -> dict:
    """What holds a standing ego: the nearest road user ahead in the route's corridor
    (2.5 m either side; "(held)" when the yielding stage holds it for the ego, sim/
    yielding.py), the largest ground-truth risk, the next signal on its route."""
    st, snap = env.ego.state, env.snapshot
    ahead = None
    if len(snap.ids) and env.waypoints is not None and len(env.waypoints):
        c, s = math.cos(st.yaw), math.sin(st.yaw)
        rel = snap.xy - np.array([st.x, st.y])
        pts = np.column_stack([c * rel[:, 0] + s * rel[:, 1], -s * rel[:, 0] + c * rel[:, 1]])
        path = np.vstack([[0.0, 0.0], np.asarray(env.waypoints, dtype=float)])
        along, offset, _ = path_frame(path, pts)
        sizes = snap.size
        for i in np.argsort(along):
            if along[i] > 0 and abs(offset[i]) < CORRIDOR_M:
                gap = along[i] - 0.5 * env.cfg.ego.length_m - 0.5 * float(sizes[i][0])
                held = snap.ids[i] in env.yielding.capped  # waiting for the ego
                cls = snap.class_name(i) + (" (held)" if held else "")
                ahead = (
                    cls,
                    round(float(gap), 1),
                    round(float(offset[i]), 1),
                    round(snap.rows[i][4] * 3.6, 1),
                )
                break
    try:
        tls = libsumo.vehicle.getNextTLS(EGO_ID)
    except libsumo.TraCIException:
        tls = ()
    signal = (tls[0][3], round(tls[0][2], 1)) if tls else None
    return {
        "t": float(snap.time_s),
        "ahead": ahead,
        "max_risk": round(max_risk, 2),
        "signal": signal,
        "road": libsumo.vehicle.getRoadID(EGO_ID),
    }


def _free(rec: dict) -> bool:
    """Nothing within 10 m ahead in the corridor, no risk, and no red or yellow signal
    within 30 m: a driver would move off."""
    ahead, signal = rec["ahead"], rec["signal"]
    blocked = ahead is not None and ahead[1] < 10.0
    held = signal is not None and signal[0] in "rRyY" and signal[1] < 30.0
    return not blocked and not held and rec["max_risk"] == 0.0


def analyse_stuck(standing: list[dict], seed: int, route: int, step: int) -> dict:
    first, last = standing[0], standing[-1]
    free = [r for r in standing if _free(r)]
    return {
        "seed": seed,
        "route": route,
        "step": step,
        "stood_s": round(last["t"] - first["t"], 1),
        "road": first["road"],
        "ahead_first": first["ahead"],
        "ahead_last": last["ahead"],
        "signal_first": first["signal"],
        "signal_last": last["signal"],
        "max_risk_first": first["max_risk"],
        "max_risk_last": last["max_risk"],
        "free_share": round(len(free) / len(standing), 2),
        "free_from_s": round(free[0]["t"] - first["t"], 1) if free else None,
    }


def drive(model: str, town: str, density: str, seed: int, route: int, max_steps: int):
    """One test-protocol episode. Returns ("collision", history, collision, the roads,
    step) at the first collision with a road user, ("stuck", standing log, step) when it
    ends standing, or None when it ends otherwise."""
    cell = EvalCell(model=model, town=town, density=density, seed=seed, max_steps=max_steps)
    job = cell_job(cell)
    env = gym.make(
        "DriveVLMSumo-v0",
        town=town,
        density=job.density,
        route=route,
        max_steps=job.max_steps,
        reward="none",
        **job.env_kwargs,
    )
    try:
        policy = make_policy(job.policy, env, seed=job.seed + route)
        env.reset(seed=job.seed + route)
        base = env.unwrapped
        history: deque = deque(maxlen=int(HISTORY_S / base.cfg.sim.step_length_s) + 1)
        standing: list[dict] = []
        while True:
            action = policy(env)
            _, _, terminated, truncated, info = env.step(action)
            rec = _record(base, action)
            history.append(rec)
            if base.stuck_steps == 0:
                standing.clear()
            else:  # the route risks _record took, not computed again
                risk = max((a[5] for a in rec["actors"].values()), default=0.0)
                standing.append(_standing(base, risk))
            c = info["collision"]
            if c is not None and c["other_class"] != "static":
                try:
                    road = libsumo.vehicle.getRoadID(c["other_id"])
                except libsumo.TraCIException:
                    road = libsumo.person.getRoadID(c["other_id"])
                ego_road = libsumo.vehicle.getRoadID(EGO_ID)
                return "collision", list(history), c, f"{ego_road} / {road}", info["step"]
            if info["termination_reason"] == "stuck":
                return "stuck", standing, info["step"]
            if terminated or truncated:
                return None
    finally:
        env.close()


def table(rows: list[dict]) -> str:
    cols = (
        ("seed, route", lambda r: f"{r['seed']}, {r['route']}"),
        ("hit", lambda r: r["hit"]),
        ("ego km/h (1 s before)", lambda r: f"{r['ego_kmh']} ({r['ego_kmh_1s_before']})"),
        ("its km/h", lambda r: r.get("other_kmh", "")),
        ("side", lambda r: r.get("side", "")),
        ("its heading", lambda r: f"{r.get('other_heading_deg', '')} deg"),
        ("ego turn, 4 s", lambda r: f"{r.get('ego_turn_deg', '')} deg"),
        ("at -3 s", lambda r: r["at_3s"]),
        ("at -1 s", lambda r: r["at_1s"]),
        ("risk > 0: heading", lambda r: f"{r['risk_heading_s']} s"),
        ("route", lambda r: f"{r['risk_route_s']} s"),
        ("its risk at -1 s", lambda r: r["risk_route_1s_before"]),
        ("in view", lambda r: f"{r['in_view_s']} s"),
        ("throttle, 1 s", lambda r: r["throttle_last_1s"]),
    )
    lines = ["| " + " | ".join(c for c, _ in cols) + " |", "|" + "---|" * len(cols)]
    for r in rows:
        lines.append("| " + " | ".join(str(f(r)) for _, f in cols) + " |")
    return "\n".join(lines)


def stuck_table(rows: list[dict]) -> str:
    """Episodes that ended standing: what was ahead (class, gap m, offset m left of the
    route, km/h) and the signal
    (state, m) when the last standing began and at its end, and how much of it was free."""
    cols = (
        ("seed, route", lambda r: f"{r['seed']}, {r['route']}"),
        ("stood", lambda r: f"{r['stood_s']} s"),
        ("road", lambda r: r["road"]),
        ("ahead, first", lambda r: r["ahead_first"]),
        ("ahead, last", lambda r: r["ahead_last"]),
        ("signal, first", lambda r: r["signal_first"]),
        ("signal, last", lambda r: r["signal_last"]),
        ("max risk, first / last", lambda r: f"{r['max_risk_first']} / {r['max_risk_last']}"),
        ("free share", lambda r: r["free_share"]),
        ("free after", lambda r: "" if r["free_from_s"] is None else f"{r['free_from_s']} s"),
    )
    lines = ["| " + " | ".join(c for c, _ in cols) + " |", "|" + "---|" * len(cols)]
    for r in rows:
        lines.append("| " + " | ".join(str(f(r)) for _, f in cols) + " |")
    return "\n".join(lines)


def figure(cases: list[tuple[dict, list[dict]]], town: str, out: Path) -> None:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    import sumolib

    net = sumolib.net.readNet(str(town_files(town).net), withInternal=True)
    n = len(cases)
    cols = min(n, 3)
    rows = math.ceil(n / cols)
    fig, axes = plt.subplots(rows, cols, figsize=(4.2 * cols, 4.2 * rows), squeeze=False)
    for ax in axes.flat[n:]:
        ax.axis("off")
    for ax, (row, history) in zip(axes.flat, cases, strict=False):
        last = history[-1]
        ex, ey = last["ego"][0], last["ego"][1]
        for edge, _ in net.getNeighboringEdges(ex, ey, 40.0, includeJunctions=True):
            for lane in edge.getLanes():
                shape = np.array(lane.getShape())
                xs, ys = shape[:, 0], shape[:, 1]
                ax.plot(xs, ys, color="0.85", lw=3, solid_capstyle="round", zorder=0)
        track = [r for r in history if r["t"] >= last["t"] - TRACK_S]
        ego = np.array([r["ego"][:2] for r in track])
        ax.plot(ego[:, 0], ego[:, 1], "-", color="tab:blue", label="ego")
        other = np.array(
            [r["actors"][row["other_id"]][:2] for r in track if row["other_id"] in r["actors"]]
        )
        if len(other):
            ax.plot(other[:, 0], other[:, 1], "-", color="tab:red", label=row["hit"])
            ax.plot(*other[-1], "o", color="tab:red")
        ax.plot(ex, ey, "o", color="tab:blue")
        early = _at(history, 3.0)
        if early is not None and len(early["route"]):
            x0, y0, yaw, _ = early["ego"]
            c, s = math.cos(yaw), math.sin(yaw)
            wp = early["route"]
            ax.plot(
                x0 + c * wp[:, 0] - s * wp[:, 1],
                y0 + s * wp[:, 0] + c * wp[:, 1],
                ":",
                color="tab:green",
                label="route at -3 s",
            )
        for k in range(0, len(track), 10):  # 1 s ticks
            ax.plot(*track[k]["ego"][:2], ".", color="tab:blue", ms=4)
            o = track[k]["actors"].get(row["other_id"])
            if o is not None:
                ax.plot(o[0], o[1], ".", color="tab:red", ms=4)
        ax.set_xlim(ex - 30, ex + 30)
        ax.set_ylim(ey - 30, ey + 30)
        ax.set_aspect("equal")
        ax.set_title(
            f"seed {row['seed']}, route {row['route']}: {row['hit']}, {row['ego_kmh']} km/h",
            fontsize=9,
        )
        ax.legend(fontsize=7, loc="lower left")
        ax.tick_params(labelsize=7)
    fig.suptitle("Test collisions, last 4 s (dots every 1 s)", fontsize=11)
    fig.tight_layout()
    fig.savefig(out, dpi=110)
    plt.close(fig)


def _cpu() -> str:
    """The CPU's model name (Linux), else the platform's machine type."""
    try:
        for line in Path("/proc/cpuinfo").read_text().splitlines():
            if line.startswith("model name"):
                return line.split(":", 1)[1].strip()
    except OSError:
        pass
    return platform.machine()


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--model", default="drivevlm_sumo/reference/drivevlm_sac_cpu")
    ap.add_argument("--town", default="town02")
    ap.add_argument("--density", default="regular")
    ap.add_argument("--seeds", default="0,1,2")
    ap.add_argument("--episodes", default="", help="seed:route pairs, comma-separated")
    ap.add_argument("--max-steps", type=int, default=3000)
    ap.add_argument("--out", type=Path, default=Path("benchmarks/results/collisions"))
    args = ap.parse_args()
    if args.episodes:
        pairs = [tuple(int(v) for v in p.split(":")) for p in args.episodes.split(",")]
    else:
        pairs = [(int(s), r) for s in args.seeds.split(",") for r in range(10)]
    t0 = time.perf_counter()
    rows, cases, stuck = [], [], []
    for k, (seed, route) in enumerate(pairs, 1):
        got = drive(args.model, args.town, args.density, seed, route, args.max_steps)
        if got is None:
            print(f"[{k}/{len(pairs)}] seed {seed} route {route}: no collision, not stuck")
            continue
        if got[0] == "stuck":
            row = analyse_stuck(got[1], seed, route, got[2])
            stuck.append(row)
        else:
            _, history, collision, road, step = got
            row = analyse(history, collision, seed, route, road)
            row["step"] = step
            rows.append(row)
            cases.append((row, history))
        print(f"[{k}/{len(pairs)}] seed {seed} route {route}: {got[0]}: {row}")
    args.out.mkdir(parents=True, exist_ok=True)
    meta = {
        "model": args.model,
        "town": args.town,
        "density": args.density,
        "machine": _cpu(),
        "runtime_s": round(time.perf_counter() - t0, 1),
    }
    write_json(args.out / "collisions.json", {**meta, "collisions": rows, "stuck": stuck})
    text = table(rows) + "\n\n" + stuck_table(stuck) + "\n"
    write_text(args.out / "collisions.md", text)
    if cases:
        figure(cases, args.town, args.out / "collisions.png")
    print(text)
    print(pd.Series(meta).to_string())


if __name__ == "__main__":
    main()
