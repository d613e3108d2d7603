"""A learning check that can fail (not part of the test suite): train the CPU profile,
then drive the town02 test routes with the trained policy alone and compare it with the
stationary policy.

    python benchmarks/learning.py [--steps N] [--seed 0] [--margin-m 30] [--out DIR]

Passes (exit 0) when the trained policy's mean test-route distance beats the stationary
policy's (0 m: it never moves) by ``--margin-m`` metres and its mean speed is at least
``--min-speed-kmh``; exits 1 otherwise. The training run is the quick start's
(scenarios/quickstart.yaml: 36 000 steps unless ``--steps``) with ``--seed``, and the
checkpoint it evaluates is the one the quick start chooses on validation routes (its
``select:``; its first 6 000 steps driven by the autopilot, ``warmup_policy``). About 11
minutes of training, 1 of the choice and 1 of evaluation at the defaults on a 2-core
machine.
"""

from __future__ import annotations

import argparse
import sys
import tempfile
import time
from pathlib import Path

from drivevlm_sumo.evaluation.evaluate import evaluate
from drivevlm_sumo.quickstart import load_quickstart
from drivevlm_sumo.resources import SCENARIOS_DIR
from drivevlm_sumo.training.config import load_scenario
from drivevlm_sumo.training.select import select_as
from drivevlm_sumo.training.train import train

SCENARIO = SCENARIOS_DIR / "quickstart.yaml"


def main() -> int:
    ap = argparse.ArgumentParser(description=(__doc__ or "").splitlines()[0])
    ap.add_argument("--steps", type=int, default=None, help="default: the quick start's")
    ap.add_argument("--seed", type=int, default=0)
    ap.add_argument("--margin-m", type=float, default=30.0)
    ap.add_argument("--min-speed-kmh", type=float, default=5.0)
    ap.add_argument("--out", type=Path, default=None)
    args = ap.parse_args()
    out = args.out or Path(tempfile.mkdtemp(prefix="learning_check_"))
    sized = {} if args.steps is None else {"total_steps": args.steps}
    cfg = load_scenario(SCENARIO, seed=args.seed, **sized)
    t0 = time.perf_counter()
    train(cfg, out / "train", progress=True)
    t_train = time.perf_counter() - t0
    trained, table = select_as(out / "train", load_quickstart(SCENARIO).select, progress=False)
    if table is not None:
        print(table.to_string(index=False))
    rows = {}
    for model in (str(trained), "stationary"):
        _, eps = evaluate(model, "town02", "regular", (0,), None, 10, 1500, progress=False)
        rows[model] = (float(eps["TD"].mean()), float(eps["AS"].mean()), float(eps["SR"].mean()))
    (td, speed, sr), (td0, _, _) = rows[str(trained)], rows["stationary"]
    ok = td >= td0 + args.margin_m and speed >= args.min_speed_kmh
    print(
        f"trained {cfg.total_steps} steps (seed {args.seed}) in {t_train / 60:.1f} min; "
        f"test routes: TD {td:.1f} m (stationary {td0:.1f} m, margin {args.margin_m} m), "
        f"AS {speed:.1f} km/h (at least {args.min_speed_kmh}), SR {sr:.2f}: "
        f"{'PASS' if ok else 'FAIL'}"
    )
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
