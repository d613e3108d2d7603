"""Does a faster training configuration learn as well per env step? The quick start's
recipe (scenarios/quickstart.yaml) trained per variant and seed, each run's checkpoint
chosen as the quick start chooses it, then driven on held-out validation routes: random
town02 routes whose reset seeds (from ``HELD_OUT_SEED``) are used neither by the checkpoint
choice (training/select.py) nor by the test protocol (seed x 1000 + route).

    python benchmarks/equivalence.py --out runs/equivalence [--variants separate,shared]
                                     [--seeds 0,1,2] [--jobs 2] [--total-steps N]

Variants (``VARIANTS``): ``separate``, SB3's SAC loop with an encoder each for actor and
critic (the recipe as it was until 2026-12-22); ``shared``, one encoder
(``sac.encoder: shared``); ``process``, the actor process (``actor: process``,
training/actor_process.py); ``autopilot20k``, the autopilot driving the first 20 000 steps
instead of 6 000, then the quick start's 30 000 learning steps; ``tf8``, one update per 8
env steps over 66 000 steps (the same 7 500 updates on twice the driving). The last two are
candidate recipes for the quick start, not speed-ups. Each run trains on one torch thread
(two side by side on the two cores) and is resumable: the same command again skips
finished runs and resumes cut-off ones; a run's ``result.json`` copied into
``<out>/<variant>_s<seed>/`` from another machine counts as finished (one trained for another
``--total-steps`` is refused). Writes per run ``<variant>_s<seed>/result.json``
(driving score and the other figures on the held-out routes; wall time and env steps/s of
the training steps it ran, from ``resumed_from_step`` where a cut-off run resumed) and
``results.json`` with the mean and standard deviation per variant, and whether each later
variant's mean lies within one standard deviation of the first's.
"""

from __future__ import annotations

import argparse
import json
import multiprocessing as mp
import platform
import statistics
import time
from concurrent.futures import ProcessPoolExecutor
from pathlib import Path

HELD_OUT_SEED = 700_000  # reset seeds of the held-out routes: 700 000 ..
EPISODES = 10
MAX_STEPS = 1500
VARIANTS = {  # the training settings each variant sets over the quick start's
    "separate": {"actor": "inline", "algo_kwargs": {"encoder": "separate"}},
    "shared": {"actor": "inline", "algo_kwargs": {"encoder": "shared"}},
    "process": {"actor": "process", "algo_kwargs": {"encoder": "separate"}},
    # the autopilot drives the first 20 000 steps instead of 6 000, then the same 30 000
    # learning steps (7 500 updates) as the quick start: more demonstrations for about a
    # minute more of wall time (the warmup does no updates)
    "autopilot20k": {
        "actor": "inline",
        "algo_kwargs": {"encoder": "separate", "learning_starts": 20_000},
        "total_steps": 50_000,
        "checkpoint_every": 10_000,
    },
    # one update per 8 env steps instead of 4 over 66 000 steps: the recipe's 7 500 updates
    # on twice the driving, for about a minute more of wall time
    "tf8": {
        "actor": "inline",
        "algo_kwargs": {"encoder": "separate", "train_freq": 8},
        "total_steps": 66_000,
        "checkpoint_every": 16_500,
    },
}


def one_run(variant: str, seed: int, out: Path, total_steps: int | None) -> dict:
    """Train, choose and drive one run (in its own process: one SUMO each)."""
    from drivevlm_sumo.atomic import write_json
    from drivevlm_sumo.evaluation.evaluate import model_info
    from drivevlm_sumo.evaluation.runner import DriveJob, run_job
    from drivevlm_sumo.quickstart import load_quickstart
    from drivevlm_sumo.training.select import driving_scores, select_as
    from drivevlm_sumo.training.train import latest_checkpoint, train

    folder = out / f"{variant}_s{seed}"
    if (folder / "result.json").is_file():  # done here, or copied from another machine
        return json.loads((folder / "result.json").read_text())
    plan = load_quickstart(
        train={
            "seed": seed,
            "total_steps": total_steps,
            "torch_threads": 1,
            **VARIANTS[variant],
        }
    )
    cfg = plan.train
    found = latest_checkpoint(folder / "train")
    start_step = 0 if found is None else found[1]  # a cut-off run resumes from here
    t0 = time.time()
    train(cfg, folder / "train", progress=False)
    train_s = time.time() - t0
    best, _ = select_as(folder / "train", plan.select, progress=False)
    job = DriveJob(
        policy=str(best),
        town=cfg.town,
        density=cfg.density,
        episodes=EPISODES,
        seed=HELD_OUT_SEED,
        routes="random",
        max_steps=MAX_STEPS,
        env_kwargs=model_info(str(best))["env_kwargs"],
        labels={"run": folder.name, "protocol": "held-out validation"},
    )
    steps, eps = run_job(job, progress=False, out=folder / "held_out")
    result = {
        "variant": variant,
        "seed": seed,
        "total_steps": cfg.total_steps,
        "driving_score": float(driving_scores(steps, eps).mean()),
        "AS": float(eps["AS"].mean()),
        "TD": float(eps["TD"].mean()),
        "RC": float(eps["RC"].mean()),
        "collisions": int(eps["collided"].sum()),
        "arrived": int((eps["termination_reason"] == "arrived").sum()),
        # wall time and rate of the steps this call trained (a resumed run: its last part)
        "resumed_from_step": start_step,
        "train_wall_s": round(train_s, 1),
        "train_env_steps_per_s": (
            round((cfg.total_steps - start_step) / train_s, 1)
            if cfg.total_steps > start_step
            else None
        ),
        "machine": f"{platform.machine()}, {platform.processor() or platform.system()}",
    }
    write_json(folder / "result.json", result)
    return result


def summary(results: list[dict], variants: list[str]) -> dict:
    """Mean and standard deviation of the driving score per variant; a later variant is
    equivalent when its mean lies within one standard deviation of the first's, and at
    least as good when it is no lower than the first's mean less one standard deviation."""
    out: dict = {"held_out_seed": HELD_OUT_SEED, "episodes": EPISODES, "variants": {}}
    for e in variants:
        mine = [r for r in results if r.get("variant", r.get("encoder")) == e]
        scores = [r["driving_score"] for r in mine]
        rates = [r["train_env_steps_per_s"] for r in mine if r["train_env_steps_per_s"]]
        out["variants"][e] = {
            "driving_score_mean": statistics.mean(scores),
            "driving_score_std": statistics.stdev(scores) if len(scores) > 1 else 0.0,
            "per_seed": scores,
            "train_env_steps_per_s_mean": statistics.mean(rates) if rates else None,
        }
    base = out["variants"][variants[0]]
    for e in variants[1:]:
        other = out["variants"][e]
        gap = other["driving_score_mean"] - base["driving_score_mean"]
        other["within_one_std_of_" + variants[0]] = abs(gap) <= base["driving_score_std"]
        other["at_least_as_good_as_" + variants[0]] = gap >= -base["driving_score_std"]
    return out


def main() -> None:
    ap = argparse.ArgumentParser(description=(__doc__ or "").splitlines()[0])
    ap.add_argument("--out", type=Path, required=True)
    ap.add_argument("--variants", default="separate,process", help=", ".join(VARIANTS))
    ap.add_argument("--seeds", default="0,1,2")
    ap.add_argument("--jobs", type=int, default=2)
    ap.add_argument("--total-steps", type=int, default=None, help="default: the quick start's")
    args = ap.parse_args()
    variants = args.variants.split(",")
    unknown = [v for v in variants if v not in VARIANTS]
    if unknown:
        ap.error(f"unknown variant {unknown[0]!r}; allowed: {', '.join(VARIANTS)}")
    seeds = [int(s) for s in args.seeds.split(",")]
    todo = [(e, s) for s in seeds for e in variants]
    for e, s in todo:  # a copied result.json of another budget is refused before any training
        done = args.out / f"{e}_s{s}" / "result.json"
        steps = json.loads(done.read_text())["total_steps"] if done.is_file() else None
        if args.total_steps is not None and steps not in (None, args.total_steps):
            raise SystemExit(
                f"error: {done} was trained for {steps} steps, not --total-steps {args.total_steps}"
            )
    args.out.mkdir(parents=True, exist_ok=True)
    with ProcessPoolExecutor(args.jobs, mp_context=mp.get_context("spawn")) as pool:
        futures = [pool.submit(one_run, e, s, args.out, args.total_steps) for e, s in todo]
        results = []
        for (e, s), f in zip(todo, futures, strict=True):
            r = f.result()
            results.append(r)
            print(
                f"{e} seed {s}: driving score {r['driving_score']:.3f}, TD {r['TD']:.0f} m, "
                f"trained at {r['train_env_steps_per_s']} env steps/s",
                flush=True,
            )
    table = summary(results, variants)
    (args.out / "results.json").write_text(json.dumps(table, indent=1) + "\n")
    print(json.dumps(table, indent=1))


if __name__ == "__main__":
    main()
