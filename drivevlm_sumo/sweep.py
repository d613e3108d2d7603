"""Sweeps (the paper's §4.4-§4.6; docs/evaluation.md#sweeps): a YAML grid
expanded into cells, run in local processes or on Ray, each cell's results written
atomically so that a re-run skips finished cells.

A sweep file::

    name: cross_town
    protocol: cross_town          # a label copied into every episode row (report groups by it)
    train:                        # optional: training runs, made before any evaluation
      scenarios: [scenarios/train/drivevlm_sac.yaml]
      seeds: [0, 1, 2]
      overrides: {total_steps: 20000}      # any TrainConfig field
      select: {episodes: 10, max_steps: 1500}  # optional: choose each run's checkpoint on
                                     # validation routes (training/select.py); "trained"
                                     # then evaluates the choice, <run>/best
      keep_replay_buffers: false     # optional: free each SAC run's buffers once chosen
    evaluate:
      models: [trained, autopilot]   # run folders, reference policies; "trained": the
                                     # runs of this sweep's train section
      towns: [town01, town02, town03, town04, town05]
      densities: [regular]
      seeds: [0, 1, 2]
      episodes: 10                # test routes per cell
      max_steps: 3000

Relative run folders are looked up under the sweep's output folder first (where its own
training cells write ``train/<scenario>_s<seed>``), then from the working directory.
Output: ``cells/<id>/`` per cell (``steps.parquet``, ``episodes.parquet``, ``status.json``
written last), then ``steps.parquet``, ``episodes.parquet`` and ``cells.csv`` for the whole
sweep. A cell that raises, or whose process dies (a crash inside SUMO), is recorded (status
``failed`` with its error); the others go on. A training cell survives a SUMO crash by
resuming from its newest checkpoint (training/restart.py).
"""

from __future__ import annotations

import json
import multiprocessing
import os
import time
import traceback
from dataclasses import asdict, dataclass, field, fields
from itertools import product
from multiprocessing.connection import wait as mp_wait
from pathlib import Path
from typing import Any

import pandas as pd
from rich.progress import Progress

from drivevlm_sumo.atomic import replacing, write_json
from drivevlm_sumo.checked import Checked
from drivevlm_sumo.config import load_file
from drivevlm_sumo.errors import ConfigError, check_keys, read_yaml, unknown_choice
from drivevlm_sumo.evaluation.evaluate import EvalCell, cell_job, evaluate_cell
from drivevlm_sumo.evaluation.runner import failures, job_inputs, write_parquet
from drivevlm_sumo.progress import progress_bar
from drivevlm_sumo.resources import scenario_path
from drivevlm_sumo.training.config import ALGOS
from drivevlm_sumo.training.restart import die_with, exit_name
from drivevlm_sumo.training.select import SelectSettings

BACKENDS = ("local", "ray")


@dataclass(frozen=True)
class Cell:
    """One unit of a sweep: a training run or an evaluation cell."""

    id: str
    kind: str  # "train" | "evaluate"
    spec: dict[str, Any] = field(default_factory=dict)


@dataclass(frozen=True)
class Sweep:
    name: str
    protocol: str
    cells: tuple[Cell, ...]


@dataclass(frozen=True)
class SweepTrain(Checked):
    """A sweep file's ``train:`` section: each scenario at each seed."""

    scenarios: tuple[str, ...] = ()
    seeds: tuple[int, ...] = (0,)
    # a YAML file of shared settings (overrides, algo_overrides, select), relative to the
    # sweep file: several sweeps of one study train under one recipe; the sweep's own
    # settings go on top of it (load_sweep)
    recipe: str | None = None
    overrides: dict = field(default_factory=dict)  # any TrainConfig field
    # per algorithm, more overrides (any TrainConfig field) for that algorithm's scenarios,
    # merged key by key onto ``overrides``: one recipe for the SAC and the PPO methods
    # ({sac: {warmup_policy: autopilot, algo_kwargs: {train_freq: 4}}})
    algo_overrides: dict = field(default_factory=dict)
    # each run's checkpoint chosen on validation routes once it is trained (None: the
    # final model is evaluated); one rule for every run of the sweep
    select: SelectSettings | None = None
    # false: each run's replay buffers are removed once it is trained and chosen (about
    # 2 GB per SAC run at the CPU profile); its checkpoints, choice and evaluations stay,
    # but it can no longer be resumed or extended to a larger total_steps
    keep_replay_buffers: bool = True

    def __post_init__(self) -> None:
        super().__post_init__()
        if not self.scenarios or not self.seeds:
            raise ConfigError("train: scenarios and seeds must each name at least one")
        from drivevlm_sumo.training.config import TrainConfig

        check_keys(self.overrides, [f.name for f in fields(TrainConfig)], "train.overrides key")
        check_keys(self.algo_overrides, ALGOS, "train.algo_overrides algorithm")
        for algo, extra in self.algo_overrides.items():
            if not isinstance(extra, dict):
                raise ConfigError(f"train.algo_overrides.{algo} must be a mapping, got {extra!r}")
            names = [f.name for f in fields(TrainConfig)]
            check_keys(extra, names, f"train.algo_overrides.{algo} key")

    def overrides_for(self, algo: str) -> dict[str, Any]:
        """The overrides of a scenario of ``algo``: ``algo_overrides[algo]`` merged key by
        key onto ``overrides``."""
        from drivevlm_sumo.training.config import _merge

        return _merge(dict(self.overrides), self.algo_overrides.get(algo) or {})


@dataclass(frozen=True)
class SweepEvaluate(Checked):
    """A sweep file's ``evaluate:`` section: every model on every town, density and seed."""

    models: tuple[str, ...] = ()  # run folders, reference policies, "trained"
    # this section's label in the episode rows (default: the sweep's); a sweep with several
    # evaluate sections names each cell after its section's protocol
    protocol: str | None = None
    towns: tuple[str, ...] = ("town02",)
    densities: tuple[Any, ...] = ("regular",)
    seeds: tuple[int, ...] = (0, 1, 2)
    episodes: int = 10
    max_steps: int | None = 3000

    def __post_init__(self) -> None:
        super().__post_init__()
        from drivevlm_sumo.config import resolve_density
        from drivevlm_sumo.nets.registry import TOWNS

        for name in ("models", "towns", "densities", "seeds"):
            if not getattr(self, name):
                raise ConfigError(f"evaluate: {name} must name at least one")
        for t in self.towns:
            if t not in TOWNS:
                raise unknown_choice("town", t, TOWNS)
        for d in self.densities:
            resolve_density(d)


@dataclass(frozen=True)
class SweepFile(Checked):
    """A sweep file (module docstring)."""

    name: str | None = None
    protocol: str | None = None
    description: str | None = None
    train: SweepTrain | None = None
    evaluate: SweepEvaluate | None = None  # one section, or a list of them (load_sweep)


def load_sweep(path: str | Path) -> Sweep:
    """Read and expand a sweep file, naming what is wrong in it."""
    path = scenario_path(path)  # a file, or a packaged one (scenarios/sweeps/density.yaml)
    raw = read_yaml(path, "sweep")
    if isinstance(raw, dict) and isinstance(raw.get("train"), dict) and raw["train"].get("recipe"):
        raw = {**raw, "train": _with_recipe(raw["train"], path)}
    sections: list[SweepEvaluate] = []
    if isinstance(raw, dict) and isinstance(raw.get("evaluate"), list):
        sections = [load_file(path, SweepEvaluate, "sweep", section) for section in raw["evaluate"]]
        raw = {k: v for k, v in raw.items() if k != "evaluate"}
    data = load_file(path, SweepFile, "sweep", raw)
    if data.evaluate is not None:
        sections = [data.evaluate]
    if data.train is None and not sections:
        raise ConfigError(f"sweep file {str(path)!r} has neither 'train' nor 'evaluate'")
    name = data.name or path.stem
    protocol = data.protocol or name
    cells: list[Cell] = []
    if data.train is not None:
        from drivevlm_sumo.training.config import load_scenario

        for scenario, seed in product(data.train.scenarios, data.train.seeds):
            beside = path.parent / str(scenario)  # relative to the sweep file, else the cwd
            scenario = str(beside) if beside.is_file() else str(scenario)
            algo = load_scenario(scenario, **data.train.overrides).algo  # a bad one fails now
            overrides = data.train.overrides_for(algo)
            load_scenario(scenario, **overrides)
            run = f"{Path(scenario).stem}_s{seed}"
            spec = {"scenario": scenario, "seed": int(seed), "run": run, **overrides}
            if data.train.select is not None:
                spec["select"] = asdict(data.train.select)
            if not data.train.keep_replay_buffers:
                spec[DROP_BUFFERS] = True
            cells.append(Cell(f"train__{run}", "train", spec))
    trained = [
        f"train/{c.spec['run']}" + ("/best" if "select" in c.spec else "")
        for c in cells
        if c.kind == "train"
    ]
    for ev in sections:
        models: list[str] = []
        for m in ev.models:
            models += trained if m == "trained" else [str(m)]  # "trained": this sweep's runs
        if not models:
            raise ConfigError(f"sweep {str(path)!r}: 'trained' names no run (no train section)")
        label = ev.protocol or protocol
        prefix = "eval__" if len(sections) == 1 else f"eval__{label}__"
        for model, town, density, seed in product(models, ev.towns, ev.densities, ev.seeds):
            cell = EvalCell(str(model), town, density, int(seed), ev.episodes, ev.max_steps, label)
            cells.append(Cell(prefix + cell.key(), "evaluate", cell.to_dict()))
    ids = [c.id for c in cells]
    if len(set(ids)) != len(ids):
        raise ConfigError(f"sweep {str(path)!r} expands to duplicate cells")
    return Sweep(name, protocol, tuple(cells))


RECIPE_KEYS = ("description", "overrides", "algo_overrides", "select", "keep_replay_buffers")
# a training cell's housekeeping, not its result: a run done with or without it is done
DROP_BUFFERS = "drop_replay_buffers"


def _with_recipe(train: dict[str, Any], sweep_path: Path) -> dict[str, Any]:
    """A sweep's ``train:`` mapping on top of its recipe file's (SweepTrain.recipe)."""
    from drivevlm_sumo.training.config import _merge

    beside = sweep_path.parent / str(train["recipe"])
    path = beside if beside.is_file() else scenario_path(str(train["recipe"]))
    recipe = read_yaml(path, "recipe")
    if not isinstance(recipe, dict):
        raise ConfigError(f"recipe file {str(path)!r} must hold a mapping, got {recipe!r}")
    check_keys(recipe, RECIPE_KEYS, "recipe key", str(path))
    shared = {k: v for k, v in recipe.items() if k != "description"}
    return _merge(shared, train)


# --------------------------------------------------------------------------- one cell
def run_cell(cell: Cell, out: Path) -> dict[str, Any]:
    """Run one cell in this process and write its results; returns its status. Errors
    are caught and recorded, never raised."""
    folder = out / "cells" / cell.id
    folder.mkdir(parents=True, exist_ok=True)
    t0 = time.time()
    status: dict[str, Any] = {"id": cell.id, "kind": cell.kind, "spec": cell.spec}
    try:
        if cell.kind == "train":
            status.update(_train_cell(cell, out))
        else:
            import torch

            # a cell beside others acts on one thread (docs/training.md#torch-threads)
            torch.set_num_threads(1)
            spec = dict(cell.spec)
            spec["model"] = _resolve_model(spec["model"], out)
            # episode by episode into the cell's folder; an earlier partial run resumes
            _, episodes = evaluate_cell(EvalCell(**spec), progress=False, out=folder)
            failed = failures(episodes)
            if failed:
                raise RuntimeError(
                    f"{len(failed)} of {len(episodes)} episodes failed (episodes.parquet, "
                    f"column error); first: {failed[0]}"
                )
        status.update(status="done", error=None)
    except Exception as exc:
        status.update(
            status="failed", error=f"{type(exc).__name__}: {exc}\n{traceback.format_exc(limit=4)}"
        )
    status["seconds"] = round(time.time() - t0, 3)
    _write_json(folder / "status.json", status)
    return status


def _train_cell(cell: Cell, out: Path) -> dict[str, float]:
    """Train (or resume) the cell's run, then choose its checkpoint; returns the seconds
    this attempt spent in each, so the cost table need not guess which part a resumed
    attempt repeated."""
    from drivevlm_sumo.training.config import load_scenario
    from drivevlm_sumo.training.restart import train_restarting
    from drivevlm_sumo.training.select import select_as
    from drivevlm_sumo.training.train import drop_replay_buffers

    spec = dict(cell.spec)
    scenario, run = spec.pop("scenario"), spec.pop("run")
    select = spec.pop("select", None)
    drop = spec.pop(DROP_BUFFERS, False)
    cfg = load_scenario(scenario, **spec)  # seed and overrides before the profile's defaults
    folder = out / "train" / run
    # in a child that restarts from the newest checkpoint when SUMO crashes it, each crash
    # recorded in the run's crashes.json (docs/reliability.md#sumo-crashes-during-training);
    # a run that was cut off resumes the same way
    t0 = time.time()
    train_restarting(cfg, folder, progress=False)
    seconds = {"train_seconds": round(time.time() - t0, 3)}
    if select is not None:  # the cell is done once its choice is written
        t0 = time.time()
        select_as(folder, SelectSettings(**select), progress=False)
        seconds["select_seconds"] = round(time.time() - t0, 3)
    if drop:  # SweepTrain.keep_replay_buffers: false, once nothing needs them
        seconds["replay_buffer_bytes_freed"] = drop_replay_buffers(folder)
    return seconds


def _resolve_model(model: str, out: Path) -> str:
    from drivevlm_sumo.policies import POLICIES

    if model in POLICIES or Path(model).is_absolute():
        return model
    inside = out / model
    return str(inside) if inside.exists() else model


def _write_json(path: Path, data: dict[str, Any]) -> None:
    write_json(path, data)


def _finished(cell: Cell, status: dict[str, Any] | None, out: Path) -> bool:
    """Done with the same settings (and, for an evaluation, the same model file)."""
    if status is None or status.get("status") != "done":
        return False
    if _settings(status.get("spec")) != _settings(cell.spec):
        return False
    if cell.kind == "evaluate":  # the same inputs: town files, model file, version
        spec = {**cell.spec, "model": _resolve_model(cell.spec["model"], out)}
        marker = out / "cells" / cell.id / "job.json"
        try:
            kept = json.loads(marker.read_text())
            return kept == job_inputs(cell_job(EvalCell(**spec)))
        except (OSError, json.JSONDecodeError, ConfigError):
            return False
    return True


def _settings(spec: dict[str, Any] | None) -> str:
    """A cell's settings as compared across runs of its sweep, housekeeping left out."""
    kept = {k: v for k, v in (spec or {}).items() if k != DROP_BUFFERS}
    return json.dumps(kept, sort_keys=True, default=str)


def _record_failure(cell: Cell, out: Path, error: str) -> dict[str, Any]:
    """The status of a cell whose worker died before it could write its own."""
    status = {"id": cell.id, "kind": cell.kind, "status": "failed", "error": error}
    folder = out / "cells" / cell.id
    folder.mkdir(parents=True, exist_ok=True)
    _write_json(folder / "status.json", status)
    return status


def cell_status(cell: Cell, out: Path) -> dict[str, Any] | None:
    path = out / "cells" / cell.id / "status.json"
    if not path.is_file():
        return None
    try:
        return json.loads(path.read_text())
    except json.JSONDecodeError:
        return None


# --------------------------------------------------------------------------- back ends
def _schedule(
    cells: list[Cell],
    out: Path,
    jobs: int,
    submit,
    wait_one,
    result,
    failed: str,
    on_start,
    on_done,
) -> None:
    """The one scheduler loop of both back ends: at most ``jobs`` cells running, each done
    cell reported as it finishes; a worker that dies is recorded as the cell's failure."""
    queue = list(cells)
    running: dict[Any, Cell] = {}
    while queue or running:
        while queue and len(running) < jobs:
            cell = queue.pop(0)
            running[submit(cell)] = cell
            on_start(cell)
        for handle in wait_one(list(running)):
            cell = running.pop(handle)
            try:
                status = result(handle)
            except Exception as exc:  # the worker itself died
                status = _record_failure(cell, out, f"{failed}: {exc!r}")
            on_done(cell, status)


def _run_local(cells: list[Cell], out: Path, jobs: int, on_start, on_done) -> None:
    """Each cell in a fresh process of its own (libsumo: one simulation per process). A
    process that dies (a segfault inside SUMO) fails its own cell alone: the cells beside
    it and after it run on (a process pool would break, and fail them all). The processes
    are the sweep's own children and end with it, however it ends."""
    ctx = multiprocessing.get_context("spawn")  # children of this process (not a forkserver's)
    sweep = os.getpid()

    def submit(cell: Cell) -> tuple[Any, Any]:
        receive, send = ctx.Pipe(duplex=False)
        process = ctx.Process(target=_cell_process, args=(cell, out, send, sweep), name=cell.id)
        process.start()
        send.close()  # the child's end: the parent's copy would hide the child's death
        return process, receive

    def ended(handle: tuple[Any, Any]) -> bool:
        process, receive = handle
        return receive.poll() or not process.is_alive()

    def wait_one(handles: list[tuple[Any, Any]]) -> list[tuple[Any, Any]]:
        while True:  # polled: a sentinel alone may stay open while a sibling holds it
            done = [h for h in handles if ended(h)]
            if done:
                return done
            mp_wait([p.sentinel for p, _ in handles] + [r for _, r in handles], timeout=1.0)

    def result(handle: tuple[Any, Any]) -> dict[str, Any]:
        process, receive = handle
        try:
            status = receive.recv() if receive.poll(1.0) else None
        except EOFError:
            status = None
        finally:
            receive.close()
        process.join()
        if status is None:
            raise RuntimeError(f"it died ({exit_name(process.exitcode)})")
        return status

    _schedule(
        cells,
        out,
        jobs,
        submit=submit,
        wait_one=wait_one,
        result=result,
        failed="worker process failed",
        on_start=on_start,
        on_done=on_done,
    )


def _cell_process(cell: Cell, out: Path, send, sweep: int) -> None:
    """A local worker: one cell, its status sent back to the sweep. It ends when the sweep
    does (killed outright included): an orphan would write cells beside the next sweep."""
    import faulthandler

    die_with(sweep)
    faulthandler.enable()  # a crash in SUMO prints its Python stack to the sweep's stderr
    send.send(run_cell(cell, out))
    send.close()


def _run_ray(
    cells: list[Cell], out: Path, jobs: int, address: str | None, on_start, on_done
) -> None:
    try:
        import ray
    except ImportError:
        raise ConfigError("--backend ray needs Ray: pip install 'drivevlm-sumo[ray]'") from None
    started_here = not ray.is_initialized()
    if started_here:
        if address:
            ray.init(address=address, log_to_driver=False)
        else:
            ray.init(num_cpus=jobs, include_dashboard=False, log_to_driver=False)
    remote = ray.remote(max_calls=1, num_cpus=1)(run_cell)  # a fresh worker per cell
    try:
        _schedule(
            cells,
            out,
            jobs,
            submit=lambda cell: remote.remote(cell, out),
            wait_one=lambda refs: ray.wait(refs, num_returns=1)[0],
            result=ray.get,
            failed="ray task failed",
            on_start=on_start,
            on_done=on_done,
        )
    finally:
        if started_here:
            ray.shutdown()


def cells_of_runs(sweep: Sweep, runs: list[str] | tuple[str, ...]) -> list[Cell]:
    """The training cells of the named runs and the evaluation cells of their models (a
    part of a sweep, such as one pair of runs to finish and commit at a time)."""
    known = [c.spec["run"] for c in sweep.cells if c.kind == "train"]
    for run in runs:
        if run not in known:
            raise unknown_choice("run", run, known or ["(this sweep trains none)"])
    keep = set(runs)

    def wanted(cell: Cell) -> bool:
        if cell.kind == "train":
            return cell.spec["run"] in keep
        parts = Path(cell.spec["model"]).parts
        return len(parts) >= 2 and parts[0] == "train" and parts[1] in keep

    return [c for c in sweep.cells if wanted(c)]


def run_sweep(
    path: str | Path,
    out: Path,
    jobs: int = 1,
    backend: str = "local",
    ray_address: str | None = None,
    progress: bool = True,
    runs: list[str] | tuple[str, ...] | None = None,
) -> pd.DataFrame:
    """Run every unfinished cell of a sweep (with ``runs``: of those runs only, training
    and evaluation), then gather the results; returns the cell table (id, kind, status,
    error, seconds, skipped)."""
    if backend not in BACKENDS:
        raise unknown_choice("backend", backend, BACKENDS)
    if jobs < 1:
        raise ConfigError(f"--jobs must be >= 1, got {jobs}")
    sweep = load_sweep(path)
    chosen = cells_of_runs(sweep, runs) if runs else list(sweep.cells)
    out.mkdir(parents=True, exist_ok=True)
    statuses: dict[str, dict[str, Any]] = {}

    def unfinished(kind: str) -> list[Cell]:
        """The cells of a phase still to run; the rest are marked skipped."""
        todo = []
        for cell in (c for c in chosen if c.kind == kind):
            st = cell_status(cell, out)
            if _finished(cell, st, out):
                statuses[cell.id] = {**(st or {}), "skipped": True}
                if cell.spec.get(DROP_BUFFERS):  # a run trained before the sweep said so
                    from drivevlm_sumo.training.train import drop_replay_buffers

                    drop_replay_buffers(out / "train" / str(cell.spec["run"]))
            else:
                todo.append(cell)
        return todo

    counts = {"done": 0, "failed": 0, "running": 0}
    bar = progress_bar(progress, "running {task.fields[running]}, failed {task.fields[failed]}")
    say = bar.console.print if isinstance(bar, Progress) else print
    with bar:
        # one task per phase: its ETA is from cells of one kind (an hour-long training
        # cell does not time the evaluations, nor they it)
        task = bar.add_task(f"sweep {sweep.name} training", total=None, running=0, failed=0)

        def on_start(cell: Cell) -> None:
            counts["running"] += 1
            bar.update(task, running=counts["running"])
            if progress and cell.kind == "train":  # its own progress is in its train.log
                log = out / "train" / str(cell.spec["run"]) / "train.log"
                say(f"started {cell.id}: progress in {log}")

        def on_done(cell: Cell, status: dict[str, Any]) -> None:
            counts["running"] -= 1
            counts["done" if status.get("status") == "done" else "failed"] += 1
            statuses[cell.id] = {**status, "skipped": False}
            bar.update(task, advance=1, running=counts["running"], failed=counts["failed"])

        # evaluations may use the sweep's own runs: they are looked at once training is
        # over (a retrained run's evaluations are redone)
        for kind in ("train", "evaluate"):
            todo = unfinished(kind)
            if kind == "evaluate":
                counts.update(done=0, failed=0)
                task = bar.add_task(
                    f"sweep {sweep.name} evaluation", total=None, running=0, failed=0
                )
            bar.update(task, total=len(todo))
            if not todo:
                continue
            if backend == "ray":
                _run_ray(todo, out, jobs, ray_address, on_start, on_done)
            else:
                _run_local(todo, out, jobs, on_start, on_done)
    # the cells left out are read from disk now, at the end: a second sweep on the same
    # folder may have finished some of them while this one ran
    for cell in sweep.cells:
        if cell not in chosen:
            kept = cell_status(cell, out) or {"status": "not run"}
            statuses[cell.id] = {**kept, "skipped": True}
    table = pd.DataFrame(
        [
            {
                "id": c.id,
                "kind": c.kind,
                "status": statuses[c.id].get("status"),
                "error": statuses[c.id].get("error"),
                "seconds": statuses[c.id].get("seconds"),
                "skipped": statuses[c.id].get("skipped", False),
            }
            for c in sweep.cells
        ]
    )
    without_steps = gather(sweep, out)
    if without_steps:
        say(
            f"{len(without_steps)} finished cells have no steps.parquet (only their "
            f"episodes): {out / 'steps.parquet'} not written"
        )
    with replacing(out / "cells.csv") as tmp:
        table.to_csv(tmp, index=False)
    return table


def gather(sweep: Sweep, out: Path) -> list[str]:
    """The finished evaluation cells' results, concatenated in cell order.

    A cell's ``steps.parquet`` may be absent where its results came from elsewhere (a
    study's committed results keep the episodes and leave the per-step logs out): then the
    sweep's ``steps.parquet`` is not written, and removed if an older one is there, since
    it would not match the episodes. Returns the ids of those cells."""
    steps, episodes, without_steps = [], [], []
    for cell in sweep.cells:
        folder = out / "cells" / cell.id
        st = cell_status(cell, out)
        if cell.kind != "evaluate" or st is None or st.get("status") != "done":
            continue
        episodes.append(pd.read_parquet(folder / "episodes.parquet"))
        if (folder / "steps.parquet").is_file():
            steps.append(pd.read_parquet(folder / "steps.parquet"))
        else:
            without_steps.append(cell.id)
    if episodes:
        write_parquet(pd.concat(episodes, ignore_index=True), out / "episodes.parquet")
        if without_steps:
            (out / "steps.parquet").unlink(missing_ok=True)
        else:
            write_parquet(pd.concat(steps, ignore_index=True), out / "steps.parquet")
    return without_steps
