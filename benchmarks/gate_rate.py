"""How often the DriveVLM-RL attentional gate opens (Eq. 4), per test-route episode.

    python benchmarks/gate_rate.py [--town town02] [--density regular] [--detector groundtruth]

The autopilot drives the town's 10 test routes (reset seeds 0..9, up to ``--max-steps``
steps) with reward="drivevlm" on the ground-truth back end; the gate's share of open steps
is printed per episode, beside the paper's YOLOv8s figures (10.6-65.9 % of frames per
episode, its table of gate statistics). ``--detector oracle`` counts every visible actor
(recall 1), to show what the detector model changes.
"""

from __future__ import annotations

import argparse
import platform

from drivevlm_sumo.evaluation.runner import DriveJob, run_job

PAPER_RANGE = (10.6, 65.9)  # % of frames invoking the LVLM, YOLOv8s, per episode


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--town", default="town02")
    ap.add_argument("--density", default="regular")
    ap.add_argument("--detector", default="groundtruth", choices=["groundtruth", "oracle"])
    ap.add_argument("--max-steps", type=int, default=3000)
    args = ap.parse_args()
    job = DriveJob(
        policy="autopilot",
        town=args.town,
        density=args.density,
        episodes=10,
        routes="test",
        seed=0,
        max_steps=args.max_steps,
        reward="drivevlm",
        env_kwargs={"reward_config": {"semantics": {"detector": args.detector}}},
    )
    steps, _ = run_job(job, progress=True)
    rates = steps.groupby("episode")["gate"].mean() * 100
    print(
        f"{platform.processor() or platform.machine()}, {args.town} {args.density}, "
        f"detector {args.detector}"
    )
    for ep, rate in rates.items():
        n = int((steps["episode"] == ep).sum())
        print(f"  route {ep}: gate open on {rate:5.1f} % of {n} steps")
    inside = ((rates >= PAPER_RANGE[0]) & (rates <= PAPER_RANGE[1])).sum()
    print(
        f"mean {rates.mean():.1f} %, range {rates.min():.1f}-{rates.max():.1f} %, "
        f"all steps {steps['gate'].mean() * 100:.1f} %; {inside}/10 episodes inside the "
        f"paper's {PAPER_RANGE[0]}-{PAPER_RANGE[1]} %"
    )


if __name__ == "__main__":
    main()
