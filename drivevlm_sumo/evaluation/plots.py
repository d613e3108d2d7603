"""Pictures of results: the reward visualisation of an episode (paper §4.7)."""

from __future__ import annotations

from pathlib import Path

import pandas as pd

from drivevlm_sumo.errors import ConfigError

REWARD_PLOT_TERMS = ("r_static", "r_dynamic", "r_combined")


def plot_reward_terms(steps: pd.DataFrame, episode: int, out: Path) -> None:
    """Static, dynamic and combined reward per step (top) and the gate (bottom)."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    missing = [c for c in (*REWARD_PLOT_TERMS, "gate") if c not in steps.columns]
    if missing:
        raise ConfigError(
            f"steps table has no column(s) {missing}: drive with --reward drivevlm to log them"
        )
    ep = steps[steps["episode"] == episode]
    if ep.empty:
        raise ConfigError(
            f"episode {episode} is not in the table; it has "
            f"{sorted(steps['episode'].unique().tolist())}"
        )
    fig, (top, bottom) = plt.subplots(
        2, 1, figsize=(9, 4.5), sharex=True, gridspec_kw={"height_ratios": [3, 1]}
    )
    t = ep["time_s"]
    for name, colour in zip(REWARD_PLOT_TERMS, ("tab:blue", "tab:orange", "black"), strict=True):
        top.plot(t, ep[name], label=name, color=colour, lw=1.6 if name == "r_combined" else 1)
    top.axhline(0, color="grey", lw=0.5)
    top.set_ylabel("semantic reward")
    top.legend(loc="lower left", ncol=3, fontsize=8)
    collisions = ep[ep["collision"].astype(bool)]
    for x in collisions["time_s"]:
        top.axvline(x, color="red", lw=1, ls="--")
    bottom.fill_between(t, ep["gate"], step="post", color="tab:green", alpha=0.6)
    bottom.set_ylim(-0.05, 1.05)
    bottom.set_yticks([0, 1])
    bottom.set_ylabel("gate")
    bottom.set_xlabel("time (s)")
    fig.suptitle(f"DriveVLM-RL reward terms, episode {episode}", fontsize=10)
    fig.tight_layout()
    out.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(out, dpi=110)
    plt.close(fig)
