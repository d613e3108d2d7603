"""The interaction report for every town at every density, as one Markdown table.

    python benchmarks/traffic_stats.py [--towns town01,...] [--densities empty,regular,dense]
                                       [--seed 0] [--out benchmarks/results/traffic_stats.json]

Each cell is ``drivevlm-sumo traffic-stats --town T --density D``: the autopilot on the
town's 10 test routes (reset seeds seed * 1000 + route), events per km driven
(``drivevlm_sumo/evaluation/interactions.py`` defines them).
"""

from __future__ import annotations

import argparse
import json
import platform
import time
from pathlib import Path

from drivevlm_sumo.atomic import write_text
from drivevlm_sumo.evaluation.interactions import traffic_stats

COLUMNS = (
    ("ped in path", "pedestrians_entering_path_per_km"),
    ("moto cut-ins", "motorcycle_cut_ins_per_km"),
    ("bike overtakes", "bicycle_overtakes_per_km"),
    ("TTC < 3 s", "ttc_conflicts_per_km"),
    ("appear in view", "appeared_in_view"),
    ("vanish in view", "vanished_in_view"),
    ("bg collisions", "background_collisions_per_km"),
    ("red lights", "red_lights_per_km"),
    ("gate open", "gate_open_share"),
    ("on route", "sumo_on_route_share"),
)


def table(rows: list[dict]) -> str:
    head = "| town | density | km | " + " | ".join(c for c, _ in COLUMNS) + " |"
    lines = [head, "|" + "---|" * (3 + len(COLUMNS))]
    for r in rows:
        cells = []
        for _, key in COLUMNS:
            v = r[key]
            if key.endswith("share"):
                cells.append(f"{v:.0%}")
            elif key in ("appeared_in_view", "vanished_in_view"):
                cells.append(str(int(v)))
            else:
                cells.append(f"{v:.1f}")
        lines.append(
            f"| {r['town']} | {r['density']} | {r['km']:.2f} | " + " | ".join(cells) + " |"
        )
    return "\n".join(lines)


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--towns", default="town01,town02,town03,town04,town05")
    ap.add_argument("--densities", default="empty,regular,dense")
    ap.add_argument("--seed", type=int, default=0)
    ap.add_argument("--out", type=Path, default=Path("benchmarks/results/traffic_stats.json"))
    args = ap.parse_args()
    rows = []
    t0 = time.perf_counter()
    for town in args.towns.split(","):
        for density in args.densities.split(","):
            figures = traffic_stats(town, density, seed=args.seed, progress=False)
            rows.append({"town": town, "density": density, **figures})
            print(f"{town} {density}: {figures['km']:.2f} km, {time.perf_counter() - t0:.0f} s")
    text = table(rows)
    print(text)
    meta = {"machine": platform.processor() or platform.machine(), "seed": args.seed}
    write_text(args.out, json.dumps({**meta, "rows": rows}, indent=1))
    write_text(args.out.with_suffix(".md"), text + "\n")


if __name__ == "__main__":
    main()
