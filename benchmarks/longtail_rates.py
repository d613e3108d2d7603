"""How many of the long-tail events that fire are played, per town, as one Markdown table.

    python benchmarks/longtail_rates.py [--towns town01,...] [--seeds 0,1,2,3] [--steps 3000]
                                        [--out benchmarks/results/longtail_rates.json]

The autopilot on random routes at ``density="longtail"`` (regular traffic, each event at 5
per km the ego drives, ``LONGTAIL_PRESET``), one episode of ``--steps`` steps per reset
seed, collisions not ending it. An event fires at its rate and is played when an actor
takes it on (``drivevlm_sumo/sim/longtail.py``); the table gives both per km driven.
"""

from __future__ import annotations

import argparse
import json
import platform
import time
from collections import Counter
from pathlib import Path

import gymnasium as gym
from tqdm import tqdm

import drivevlm_sumo  # noqa: F401  (registers the env)
from drivevlm_sumo.atomic import write_text
from drivevlm_sumo.policies import Autopilot
from drivevlm_sumo.sim.longtail import KINDS


def measure(town: str, seeds: list[int], steps: int, bar: tqdm) -> dict:
    fired, played, km = Counter(), Counter(), 0.0
    env = gym.make(
        "DriveVLMSumo-v0",
        town=town,
        density="longtail",
        max_steps=steps,
        termination={"terminate_on_collision": False, "stuck_time_s": 1000.0},
    )
    try:
        for seed in seeds:
            env.reset(seed=seed)
            inner, pilot = env.unwrapped, Autopilot()
            for _ in range(steps):
                _, _, term, trunc, _ = env.step(pilot(env))
                bar.update()
                if term or trunc:
                    break
            fired.update(inner.longtail.fired)
            played.update(inner.longtail.started)
            km += inner.distance_m / 1000.0
    finally:
        env.close()
    row = {"town": town, "km": km}
    for kind in KINDS:
        row[f"{kind}_fired_per_km"] = fired[kind] / km if km else 0.0
        row[f"{kind}_played_per_km"] = played[kind] / km if km else 0.0
    return row


def table(rows: list[dict]) -> str:
    lines = ["| town | km | " + " | ".join(f"{k} played / fired" for k in KINDS) + " |"]
    lines.append("|" + "---|" * (2 + len(KINDS)))
    for r in rows:
        cells = [f"{r[f'{k}_played_per_km']:.2f} / {r[f'{k}_fired_per_km']:.2f}" for k in KINDS]
        lines.append(f"| {r['town']} | {r['km']:.2f} | " + " | ".join(cells) + " |")
    return "\n".join(lines)


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--towns", default="town01,town02,town03,town04,town05")
    ap.add_argument("--seeds", default="0,1,2,3")
    ap.add_argument("--steps", type=int, default=3000)
    ap.add_argument("--out", type=Path, default=Path("benchmarks/results/longtail_rates.json"))
    args = ap.parse_args()
    towns = args.towns.split(",")
    seeds = [int(s) for s in args.seeds.split(",")]
    t0 = time.perf_counter()
    rows = []
    with tqdm(total=len(towns) * len(seeds) * args.steps, unit="step") as bar:
        for town in towns:
            rows.append(measure(town, seeds, args.steps, bar))
    text = table(rows)
    print(text)
    print(f"{time.perf_counter() - t0:.0f} s")
    meta = {"machine": platform.processor() or platform.machine(), "seeds": seeds}
    write_text(args.out, json.dumps({**meta, "steps": args.steps, "rows": rows}, indent=1))
    write_text(args.out.with_suffix(".md"), text + "\n")


if __name__ == "__main__":
    main()
