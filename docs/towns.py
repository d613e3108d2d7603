"""Draws docs/towns.png: the five towns with their spawn points and test routes.

python docs/towns.py
"""

from __future__ import annotations

from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

from drivevlm_sumo.nets.geometry import road_network  # noqa: E402
from drivevlm_sumo.nets.registry import TOWNS, town_files  # noqa: E402
from drivevlm_sumo.render.town_map import town_map  # noqa: E402

PPM = 1.0
OUT = Path(__file__).with_name("towns.png")


def main(out: Path = OUT) -> None:
    fig, axes = plt.subplots(1, len(TOWNS), figsize=(5 * len(TOWNS), 5.4))
    for ax, town in zip(axes, TOWNS, strict=True):
        files = town_files(town)
        tm = town_map(files.net, PPM)
        net = road_network(files.net)
        points = files.load_points()
        extent = (tm.x0, tm.x1, tm.y0, tm.y1)
        ax.imshow(tm.image, extent=extent)
        xy = np.array([(p.x, p.y) for p in points])
        ax.scatter(xy[:, 0], xy[:, 1], s=4, c="white", zorder=3)
        colours = plt.cm.tab10(np.linspace(0, 1, 10))
        for k, r in enumerate(files.load_routes()):
            for edge in r.edges:
                line = np.asarray(net.driving_lane(net.net.getEdge(edge)).getShape())
                ax.plot(line[:, 0], line[:, 1], color=colours[k % 10], lw=1.5, zorder=2)
        ax.set_title(town)
        ax.set_xticks([])
        ax.set_yticks([])
    fig.tight_layout()
    tmp = out.with_name(f".{out.name}.tmp.png")
    fig.savefig(tmp, dpi=80)
    tmp.replace(out)
    print(f"wrote {out}")


if __name__ == "__main__":
    main()
