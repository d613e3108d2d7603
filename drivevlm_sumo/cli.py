"""The ``drivevlm-sumo`` command line (docs/cli.md)."""

from __future__ import annotations

import json
import math
from pathlib import Path

import pandas as pd
import typer
from rich.console import Console
from rich.markup import escape
from rich.table import Table
from typer.core import TyperGroup

from drivevlm_sumo.errors import ConfigError, unknown_choice

console = Console()


class _Commands(TyperGroup):
    """Every command's one error handler: a ConfigError (a bad value, file, town or
    model) is one red line and exit status 2, never a traceback."""

    def invoke(self, ctx):
        try:
            return super().invoke(ctx)
        except ConfigError as exc:
            _fail(exc)


app = typer.Typer(
    cls=_Commands,
    add_completion=False,
    no_args_is_help=True,
    help="drivevlm-sumo: the DriveVLM-RL testbed on Eclipse SUMO.",
)

# options that several commands share
TOWN = typer.Option("town02", help="town01 … town05 or a .net.xml path")
DENSITY = typer.Option("regular", help="empty | regular | dense | longtail, or a JSON dict")
PROGRESS = typer.Option(True, help="show progress")
SEED = typer.Option(0, help="seed of the first episode (then +1 per episode)")
TRUST = typer.Option(
    False,
    help="also read a policy folder that holds only an SB3 model.zip (a pickle: loading it "
    "can run any code; `drivevlm-sumo convert` makes the safe form)",
)
ACTING_THREADS = 1  # torch threads of the commands that drive a policy
SUMMARY = ("episode", "route", "termination_reason", "steps", "TD", "AS", "RC", "AC", "CS", "SR")


def _fail(exc: Exception) -> None:
    # one line however narrow the terminal, the message's brackets kept as written
    console.print(f"[red]error:[/red] {escape(str(exc))}", soft_wrap=True)
    raise typer.Exit(2)


def _acting_threads() -> None:
    """Acting on one observation at a time takes nothing from a second torch thread, and
    torch's default (one per core) loses most of its speed beside any other busy process:
    one thread (docs/training.md#torch-threads)."""
    import torch

    torch.set_num_threads(ACTING_THREADS)


def _density(text: str):
    """A preset name or a JSON dict of per-class counts."""
    if text.strip().startswith("{"):
        try:
            return json.loads(text)
        except json.JSONDecodeError as exc:
            raise ConfigError(f"density {text!r} is not valid JSON: {exc}") from None
    return text


@app.command("make-nets")
def make_nets(
    town: str = typer.Option(None, help="build one built-in town (town01 … town05)"),
    all_towns: bool = typer.Option(False, "--all", help="build all five built-in towns"),
    generate: str = typer.Option(None, help="make a new town: grid | radial | random"),
    seed: int = typer.Option(0, help="generator seed"),
    out: Path = typer.Option(None, help="output folder for --generate"),
    name: str = typer.Option(None, help="name of the generated town (default: its folder)"),
    rows: int = typer.Option(None, help="grid/random: nodes per column"),
    cols: int = typer.Option(None, help="grid/random: nodes per row"),
    block_m: float = typer.Option(None, help="grid/random: block length in metres"),
    arms: int = typer.Option(None, help="radial: number of spokes"),
    rings: int = typer.Option(None, help="radial: number of ring roads"),
    lanes: int = typer.Option(None, help="lanes per direction"),
) -> None:
    """Build town networks, spawn points and evaluation routes from their source specs."""
    from drivevlm_sumo.nets.generate import generate_spec
    from drivevlm_sumo.nets.registry import TOWNS, make_builtin, make_town, write_spec
    from drivevlm_sumo.nets.spec import parse_spec

    if generate:
        if out is None:
            raise ConfigError("--generate needs --out DIR")
        params = {  # nets/generate.py takes those of its generator, refuses the others
            "rows": rows,
            "cols": cols,
            "block_m": block_m,
            "arms": arms,
            "rings": rings,
            "lanes": lanes,
        }
        spec_dict = generate_spec(generate, name or out.name, seed=seed, **params)
        write_spec(spec_dict, out / "town.yaml")
        files = make_town(parse_spec(spec_dict, str(out / "town.yaml")), out)
        console.print(
            f"built {files.net} ({len(files.load_points())} spawn points, "
            f"{len(files.load_routes())} routes)"
        )
        return
    names = list(TOWNS) if all_towns else [town] if town else []
    if not names:
        raise ConfigError("give --town NAME, --all or --generate grid|radial|random")
    for t in names:
        if t not in TOWNS:
            raise unknown_choice("town", t, TOWNS)
        files = make_builtin(t)
        console.print(
            f"built {files.net} ({len(files.load_points())} spawn points, "
            f"{len(files.load_routes())} routes)"
        )


def _summary(episodes: pd.DataFrame) -> None:
    table = Table(title="episodes")
    cols = [c for c in SUMMARY if c in episodes]
    for c in cols:
        table.add_column(c, justify="right")
    for _, row in episodes.iterrows():
        table.add_row(*[_fmt(row[c]) for c in cols])
    console.print(table)


def _fmt(v) -> str:
    if v is None or (isinstance(v, float) and math.isnan(v)):
        return "-"
    if isinstance(v, float):
        return f"{v:.2f}"
    return str(v)


def _drive(
    policy: str,
    town: str,
    density: str,
    episodes: int,
    out: Path,
    seed: int,
    routes: str,
    max_steps: int | None,
    strip: bool,
    reward: str = "none",
    progress: bool = True,
    trust: bool = False,
) -> pd.DataFrame:
    from drivevlm_sumo.evaluation.runner import DriveJob, run_job
    from drivevlm_sumo.policies import POLICIES

    if policy not in POLICIES and not Path(policy).is_dir():
        raise unknown_choice("policy", policy, [*POLICIES, "a trained run's folder"])
    env_kwargs: dict = {}  # the job's other inputs are checked by runner.validate_job
    if Path(policy).is_dir():  # a trained run drives in the env it was trained in
        from drivevlm_sumo.evaluation.evaluate import model_info

        env_kwargs = model_info(policy)["env_kwargs"]
        _acting_threads()
    job = DriveJob(
        policy=policy,
        town=town,
        density=_density(density),
        episodes=episodes,
        seed=seed,
        routes=routes,
        max_steps=max_steps,
        reward=reward,
        env_kwargs=env_kwargs,
        trust=trust,
    )
    frames: list = []
    # episodes land in OUT as they finish; the same command again drives only the rest
    steps, eps = run_job(job, frames=frames if strip else None, out=out, progress=progress)
    _summary(eps)
    if strip and frames:
        from drivevlm_sumo.render.frame import write_strip

        path = out / "bev_strip.png"
        write_strip(frames, path)
        console.print(f"BEV strip: {path}")
    console.print(f"wrote {out / 'steps.parquet'} and {out / 'episodes.parquet'}")
    _exit_on_failures(eps, out / "episodes.parquet")
    return eps


def _exit_on_failures(episodes: pd.DataFrame, where: Path) -> None:
    """Exit status 1 with one line per failed episode when any failed."""
    from drivevlm_sumo.evaluation.runner import failures

    failed = failures(episodes)
    for line in failed:
        console.print(f"[red]failed[/red] {line}", markup=True, soft_wrap=True)
    if failed:
        console.print(f"{len(failed)} of {len(episodes)} episodes failed; details: {where}")
        raise typer.Exit(1)


@app.command()
def drive(
    policy: str = typer.Option(
        "autopilot", help="autopilot | stationary | random, or a trained run's folder"
    ),
    town: str = TOWN,
    density: str = DENSITY,
    episodes: int = typer.Option(2, help="number of episodes"),
    out: Path = typer.Option(Path("runs/drive"), help="output folder"),
    seed: int = SEED,
    routes: str = typer.Option("random", help="random | test (the town's 10 fixed routes)"),
    max_steps: int = typer.Option(3000, help="step limit per episode"),
    reward: str = typer.Option("none", help="a reward name: its value and terms are logged"),
    strip: bool = typer.Option(False, help="also write bev_strip.png (BEV frames of the run)"),
    progress: bool = PROGRESS,
    trust: bool = TRUST,
) -> None:
    """Run a reference policy; writes steps.parquet and episodes.parquet."""
    _drive(
        policy,
        town,
        density,
        episodes,
        out,
        seed,
        routes,
        max_steps,
        strip=strip,
        reward=reward,
        progress=progress,
        trust=trust,
    )


@app.command()
def render(
    policy: str = typer.Option(
        "autopilot", help="autopilot | stationary | random, or a trained run's folder"
    ),
    town: str = TOWN,
    density: str = DENSITY,
    steps: int = typer.Option(300, help="at most this many steps (the episode may end first)"),
    out: Path = typer.Option(Path("episode.mp4"), help="video file: .mp4 or .gif"),
    seed: int = typer.Option(
        0, help="episode reset seed (the test protocol's: eval seed x 1000 + route)"
    ),
    route: str = typer.Option("random", help="random, or a test-route index 0..9"),
    fps: float = typer.Option(10.0, help="frames per second (10 = real time at 0.1 s steps)"),
    reward: str = typer.Option("none", help="a reward name whose terms the strip shows"),
    tail: int = typer.Option(
        0, help="keep only the episode's last N frames (0: all), e.g. a collision's run-up"
    ),
    trust: bool = TRUST,
) -> None:
    """Write an episode video: BEV, camera with detections, speed/action/reward strip."""
    from collections import deque

    import gymnasium as gym

    from drivevlm_sumo.deployment import is_policy_folder
    from drivevlm_sumo.evaluation.evaluate import model_info
    from drivevlm_sumo.policies import POLICIES, make_policy
    from drivevlm_sumo.render.video import check_video_path, write_video

    check_video_path(out)
    if policy not in POLICIES and not is_policy_folder(Path(policy)):
        raise unknown_choice("policy", policy, [*POLICIES, "a policy folder (policy.json)"])
    if steps < 1:
        raise ConfigError(f"--steps must be >= 1, got {steps}")
    if tail < 0:
        raise ConfigError(f"--tail must be >= 0 (0 keeps every frame), got {tail}")
    # a trained run drives in the env settings it was trained with, as in evaluate
    settings = {**model_info(policy)["env_kwargs"], "max_steps": steps}
    env = gym.make(
        "DriveVLMSumo-v0",
        town=town,
        density=_density(density),
        route=route if route == "random" else _route_index(route),
        render_mode="rgb_array",
        reward=reward,
        **settings,
    )
    act = make_policy(policy, env, seed=seed, trust=trust)
    ending: dict = {}

    def frames():
        env.reset(seed=seed)
        for _ in range(steps):
            _, _, terminated, truncated, info = env.step(act(env))
            ending.update(
                step=info["step"], reason=info["termination_reason"], m=info["distance_m"]
            )
            c = info["collision"]
            if c is not None:
                ending["collision"] = f"{c['other_class']} at {c['ego_speed_kmh']:.1f} km/h"
            yield env.render()
            if terminated or truncated:
                break

    count = write_video(deque(frames(), maxlen=tail) if tail else frames(), out, fps)
    env.close()
    end = f"step {ending.get('step')}, {ending.get('m', 0.0):.2f} m driven, "
    end += ending.get("reason") or "step limit"
    if "collision" in ending:
        end += f" ({ending['collision']})"
    console.print(f"wrote {out} ({count} frames; the episode ended at {end})")


def _route_index(text: str) -> int:
    try:
        return int(text)
    except ValueError:
        raise ConfigError(f"route {text!r} is not 'random' or a test-route index 0..9") from None


@app.command()
def train(
    algo: str = typer.Option(None, help="sac | ppo (default: the scenario's, else sac)"),
    reward: str = typer.Option(None, help="a reward name (default: the scenario's, else drivevlm)"),
    town: str = typer.Option(None, help="training town (default town02)"),
    density: str = typer.Option(None, help="empty | regular | dense, or a JSON dict"),
    total_steps: int = typer.Option(
        None, help="SB3 steps in all (decisions: env steps / action repeat)"
    ),
    n_envs: int = typer.Option(None, help="parallel environments (subprocesses)"),
    out: Path = typer.Option(Path("runs/train"), help="run folder (resumed if it exists)"),
    seed: int = typer.Option(None, help="seed"),
    scenario: Path = typer.Option(None, help="a scenario YAML file from scenarios/"),
    checkpoint_every: int = typer.Option(None, help="steps between checkpoints"),
    max_episode_steps: int = typer.Option(None, help="truncate episodes at this many steps"),
    set_: list[str] = typer.Option([], "--set", help="algorithm option KEY=JSON, repeatable"),
    annotation: str = typer.Option(
        None, help="async (reward worker, default) | sync (rewards in the env loop)"
    ),
    annotation_delta: int = typer.Option(None, help="the worker annotates every Delta steps"),
    n_warmup: int = typer.Option(None, help="annotated transitions before SAC learns"),
    warmup_policy: str = typer.Option(
        None, help="who drives SAC's learning_starts steps: random (default) | autopilot"
    ),
    annotation_thread: bool = typer.Option(
        None,
        "--annotation-thread/--annotation-inline",
        help="annotate in a worker thread (default) or inline at its steps (repeatable runs)",
    ),
    action_repeat: int = typer.Option(None, help="hold each action this many env steps"),
    profile: str = typer.Option(
        None, help="cpu (the CPU training profile) | paper (§4.4's settings, for GPUs)"
    ),
    device: str = typer.Option(None, help="where torch runs: auto | cpu | cuda (the profile's)"),
    torch_threads: int = typer.Option(
        None,
        help="torch threads (default: 1 at the cpu profile, torch's own at the paper's; "
        "0: torch's own, one per core)",
    ),
    actor: str = typer.Option(
        None,
        help="SAC: process (env and acting in a subprocess beside the learner; the cpu "
        "profile's default) | inline (SB3's loop)",
    ),
    restarts: int = typer.Option(
        3, help="restarts from the last checkpoint when SUMO crashes the run (0: no child)"
    ),
    progress: bool = typer.Option(True, help="show a progress bar"),
    trust: bool = typer.Option(
        False, help="resume from an older run's pickled replay buffer (.pkl: it can run code)"
    ),
    lvlm_api_key: str = typer.Option(
        None,
        help="the LVLM server's API key (default: $OPENAI_API_KEY); never written to the run",
        show_default=False,
    ),
) -> None:
    """Train SAC or PPO; kill it and start it again to resume from the last checkpoint."""
    from drivevlm_sumo.training.config import TrainConfig, load_scenario
    from drivevlm_sumo.training.restart import train_restarting

    algo_kwargs = {}
    for item in set_:
        key, sep, value = item.partition("=")
        if not sep:
            raise ConfigError(f"--set {item!r} must look like KEY=VALUE")
        try:
            algo_kwargs[key] = json.loads(value)
        except json.JSONDecodeError:
            algo_kwargs[key] = value
    overrides = {
        "algo": algo,
        "reward": reward,
        "town": town,
        "density": _density(density) if density else None,
        "total_steps": total_steps,
        "n_envs": n_envs,
        "seed": seed,
        "checkpoint_every": checkpoint_every,
        "max_episode_steps": max_episode_steps,
        "annotation": annotation,
        "annotation_delta": annotation_delta,
        "n_warmup": n_warmup,
        "warmup_policy": warmup_policy,
        "annotation_thread": annotation_thread,
        "action_repeat": action_repeat,
        "profile": profile,
        "device": device,
        "torch_threads": torch_threads,
        "actor": actor,
    }
    if algo_kwargs:  # merged into the scenario's, key by key
        overrides["algo_kwargs"] = algo_kwargs
    if scenario is not None:
        cfg = load_scenario(scenario, **overrides)
    else:
        cfg = TrainConfig(**{k: v for k, v in overrides.items() if v is not None})
    if restarts < 0:
        raise ConfigError(f"--restarts {restarts} must be 0 or more")
    if lvlm_api_key:  # the environment, not the config: the key stays out of run.json
        import os

        os.environ[cfg.reward_config.semantics.lvlm_api_key_env] = lvlm_api_key
    steps = train_restarting(cfg, out, progress=progress, restarts=restarts, trust=trust)
    console.print(f"trained {cfg.algo} for {steps} steps: {out} (policy.safetensors, model.zip)")


def _print_selection(table: pd.DataFrame) -> None:
    text = table.to_string(index=False, float_format=lambda v: f"{v:.2f}")
    console.print(text, markup=False, soft_wrap=True)  # one row per line, however narrow


@app.command("select")
def select(
    run: Path = typer.Option(..., help="a training run's folder (with checkpoints/)"),
    episodes: int = typer.Option(5, help="validation routes per checkpoint"),
    max_steps: int = typer.Option(600, help="step limit per validation route"),
    seed: int = typer.Option(
        None, help="reset seed of the first validation route (default: training.select's)"
    ),
    criterion: str = typer.Option(
        "driving_score", help="driving_score (route completion x infraction factors) | return"
    ),
    min_steps: int = typer.Option(
        0, help="only checkpoints of at least this many env steps (a long run's later ones)"
    ),
    progress: bool = PROGRESS,
) -> None:
    """Choose a run's checkpoint on random validation routes (never the test routes):
    each drives the same routes, the best by the criterion is copied to RUN/best
    (evaluate --model RUN/best)."""
    _acting_threads()
    from drivevlm_sumo.training.select import VALIDATION_SEED, select_checkpoint

    seed = VALIDATION_SEED if seed is None else seed
    table = select_checkpoint(
        run, episodes, max_steps, seed, criterion, progress=progress, min_steps=min_steps
    )
    _print_selection(table)
    chosen = table[table["best"]].iloc[0]
    console.print(f"best: {int(chosen['steps'])} steps -> {run / 'best'}")


@app.command()
def convert(
    folder: Path = typer.Argument(..., help="a run folder with an SB3 model.zip and run.json"),
    out: Path = typer.Option(None, help="where to write the policy (default: FOLDER itself)"),
) -> None:
    """Turn a run folder's SB3 model.zip into the deployment form (policy.safetensors and
    policy.json), reading only its tensors and run.json: nothing in it is executed."""
    from drivevlm_sumo.deployment import read_run
    from drivevlm_sumo.training.deploy import convert as convert_policy

    if not (folder / "model.zip").is_file():
        raise ConfigError(f"{str(folder)!r} has no model.zip to convert")
    run = read_run(folder)
    target = convert_policy(folder / "model.zip", run, out or folder)
    if out is not None:
        from drivevlm_sumo.atomic import write_json

        write_json(target / "run.json", run)
    size = (target / "policy.safetensors").stat().st_size
    console.print(f"wrote {target / 'policy.safetensors'} ({size / 1e6:.2f} MB) and policy.json")


@app.command("plot-rewards")
def plot_rewards(
    steps: Path = typer.Argument(..., help="a steps.parquet written with --reward drivevlm"),
    episode: int = typer.Option(0, help="which episode"),
    out: Path = typer.Option(Path("rewards.png"), help="PNG to write"),
) -> None:
    """Per-step static, dynamic and combined reward and the gate over one episode."""
    from drivevlm_sumo.evaluation.plots import plot_reward_terms

    if not steps.is_file():
        raise ConfigError(f"steps file {str(steps)!r} does not exist")
    df = pd.read_parquet(steps)
    plot_reward_terms(df, episode, out)
    console.print(f"wrote {out}")


def _seeds(text: str) -> tuple[int, ...]:
    from drivevlm_sumo.evaluation.evaluate import check_seeds

    try:
        seeds = tuple(int(v) for v in text.split(",") if v.strip())
    except ValueError:
        raise ConfigError(
            f"--seeds {text!r} must be comma-separated integers, e.g. 0,1,2"
        ) from None
    return check_seeds(seeds)


def _test_table(episodes: pd.DataFrame, by: tuple[str, ...] = ("model",)) -> None:
    """Print the paper's test table (mean ± std over seeds) as Markdown."""
    from drivevlm_sumo.evaluation.evaluate import summary_markdown

    text = "test routes, mean ± std over seeds:\n" + summary_markdown(episodes, by)
    console.print(text, markup=False, soft_wrap=True)


@app.command()
def evaluate(
    model: str = typer.Option(..., help="a trained run's folder, or autopilot|stationary|random"),
    town: str = typer.Option("town02", help="town01 … town05"),
    density: str = DENSITY,
    routes: str = typer.Option("test", help="test: the town's 10 fixed routes"),
    seeds: str = typer.Option("0,1,2", help="evaluation seeds, comma-separated"),
    episodes: int = typer.Option(10, help="test routes per seed"),
    max_steps: int = typer.Option(3000, help="step limit per route"),
    out: Path = typer.Option(Path("runs/eval"), help="output folder"),
    progress: bool = PROGRESS,
    trust: bool = TRUST,
    start_cutoff_steps: int = typer.Option(
        None,
        help="end an episode as not_started at this step if the ego has not yet passed its "
        "first route waypoint (the reference eval.py's cut-off: 150); default: none",
    ),
) -> None:
    """A policy on the test routes over several seeds, with the paper's test table.

    Writes steps.parquet and episodes.parquet and prints AS, RC, TD, CS, SR and AC as
    mean ± std over the seeds.
    """
    _acting_threads()
    from drivevlm_sumo.evaluation.evaluate import evaluate as run_evaluation

    if routes != "test":
        raise unknown_choice("routes", routes, ["test"])
    _, eps = run_evaluation(
        model,
        town,
        _density(density),
        _seeds(seeds),
        out,
        episodes,
        max_steps,
        progress,
        trust,
        start_cutoff_steps=start_cutoff_steps,
    )
    _test_table(eps)
    console.print(f"wrote {out / 'steps.parquet'} and {out / 'episodes.parquet'}")
    _exit_on_failures(eps, out / "episodes.parquet")


@app.command()
def sweep(
    file: Path = typer.Argument(..., help="a sweep YAML file (see scenarios/sweeps/)"),
    out: Path = typer.Option(
        Path("runs/sweep"), help="output folder (re-runs skip finished cells)"
    ),
    jobs: int = typer.Option(1, help="cells at a time"),
    backend: str = typer.Option("local", help="local (processes) | ray"),
    ray_address: str = typer.Option(None, help="an existing Ray cluster (default: local Ray)"),
    progress: bool = PROGRESS,
    list_cells: bool = typer.Option(False, "--list", help="list the cells and their status"),
    runs: str = typer.Option(
        None,
        help="comma-separated run names (<scenario>_s<seed>): only their training and "
        "evaluation cells",
    ),
) -> None:
    """Run a sweep's grid of training and evaluation cells, resumably."""
    from drivevlm_sumo.sweep import cell_status, load_sweep, run_sweep

    if list_cells:
        grid = load_sweep(file)
        for cell in grid.cells:
            st = cell_status(cell, out)
            console.print(f"{cell.id}  {st['status'] if st else 'to run'}", markup=False)
        return
    names = [r.strip() for r in runs.split(",") if r.strip()] if runs else None
    cells = run_sweep(file, out, jobs, backend, ray_address, progress, runs=names)
    done = int((cells["status"] == "done").sum())
    skipped = int(cells["skipped"].sum())
    failed = cells[~cells["status"].isin(("done", "not run"))]
    left = int((cells["status"] == "not run").sum())
    console.print(
        f"{done}/{len(cells)} cells done ({skipped - left} finished before), {len(failed)} "
        f"failed" + (f", {left} not run (--runs)" if left else "")
    )
    for _, row in failed.iterrows():
        first = str(row["error"]).splitlines()[0] if row["error"] else "?"
        console.print(f"[red]{row['id']}[/red]: {first}")
    eps_path = out / "episodes.parquet"
    if eps_path.exists():
        eps = pd.read_parquet(eps_path)
        by = ("protocol", "town", "density", "model")
        _test_table(eps, by)
    if len(failed):
        raise typer.Exit(1)


TRAFFIC_ROWS = (
    ("pedestrians entering the path ahead", "pedestrians_entering_path"),
    ("motorcycle cut-ins", "motorcycle_cut_ins"),
    ("bicycle overtakes", "bicycle_overtakes"),
    ("conflicts with TTC < 3 s", "ttc_conflicts"),
    ("actors appearing in view", "appeared_in_view"),
    ("actors vanishing in view", "vanished_in_view"),
    ("background collisions", "background_collisions"),
    ("red lights passed", "red_lights"),
)


@app.command("traffic-stats")
def traffic_stats(
    town: str = TOWN,
    density: str = DENSITY,
    episodes: int = typer.Option(None, help="episodes (default: each test route once)"),
    seed: int = typer.Option(0, help="reset seeds seed * 1000 + episode, as evaluate"),
    max_steps: int = typer.Option(3000, help="steps per episode at most"),
    out: Path = typer.Option(None, help="also write the figures to this JSON file"),
    progress: bool = PROGRESS,
) -> None:
    """Interactions around the autopilot on the test routes, per km driven."""
    from drivevlm_sumo.atomic import write_text
    from drivevlm_sumo.evaluation.interactions import traffic_stats as measure

    figures = measure(town, _density(density), episodes, seed, max_steps, progress)
    table = Table(title=f"{town}, {density}: {figures['km']:.2f} km by the autopilot")
    table.add_column("per km driven")
    table.add_column("count", justify="right")
    table.add_column("per km", justify="right")
    for label, key in TRAFFIC_ROWS:
        table.add_row(label, str(figures[key]), f"{figures[key + '_per_km']:.2f}")
    table.add_row("steps with the DriveVLM-RL gate open", "", f"{figures['gate_open_share']:.1%}")
    table.add_row(
        "steps SUMO has the ego on its route", "", f"{figures['sumo_on_route_share']:.1%}"
    )
    console.print(table)
    if out is not None:
        write_text(out, json.dumps({"town": town, "density": density, **figures}, indent=1))
        console.print(f"wrote {out}")


@app.command()
def anticipation(
    town: str = TOWN,
    density: str = DENSITY,
    episodes: int = typer.Option(10, help="random validation routes (never the test routes)"),
    seed: int = typer.Option(0, help="reset seeds 700 000 + seed * 1000 + episode"),
    max_steps: int = typer.Option(1500, help="steps per episode at most"),
    out: Path = typer.Option(None, help="also write the figures and records to this JSON"),
    strip: Path = typer.Option(None, help="a PNG of camera frames of one anticipated conflict"),
    scenario: str = typer.Option(
        None, help="a training scenario whose reward_config (semantics) to measure"
    ),
    detector: str = typer.Option(
        None, help="the gate's detector: groundtruth | oracle | yolo (default: the scenario's)"
    ),
    progress: bool = PROGRESS,
) -> None:
    """How early the dynamic pathway describes the road users the ego comes into conflict
    with (recall, lead, precision), the autopilot driving."""
    from dataclasses import asdict

    from drivevlm_sumo.atomic import write_json
    from drivevlm_sumo.evaluation.anticipation import TARGETS
    from drivevlm_sumo.evaluation.anticipation import anticipation as measure
    from drivevlm_sumo.rewards.base import DETECTOR_BACKENDS, RewardConfig
    from drivevlm_sumo.training.config import load_scenario

    if detector is not None and detector not in DETECTOR_BACKENDS:
        raise unknown_choice("--detector", detector, DETECTOR_BACKENDS)
    reward_config = asdict(load_scenario(scenario).reward_config if scenario else RewardConfig())
    if detector is not None:
        reward_config["semantics"]["detector"] = detector
    figures = measure(
        town, _density(density), episodes, seed, max_steps, progress, reward_config, strip
    )
    table = Table(title=f"{town}, {density}: {figures['steps']} steps of the autopilot")
    table.add_column("figure")
    table.add_column("value", justify="right")
    table.add_column("target", justify="right")
    table.add_row("conflicts (static risk > 0.5)", str(figures["conflicts"]), "")
    table.add_row(
        "recall (described before the static risk rose)",
        f"{figures['recall']:.2f}",
        f">= {TARGETS['recall']}",
    )
    table.add_row(
        "median lead (s)", f"{figures['median_lead_s']:.2f}", f">= {TARGETS['median_lead_s']}"
    )
    table.add_row(
        "precision (described, then in conflict)",
        f"{figures['precision']:.2f}",
        f">= {TARGETS['precision']}",
    )
    table.add_row(
        "conflicts never detected before the rise", str(figures["undetected_conflicts"]), ""
    )
    table.add_row("gate open", f"{figures['gate_open_share']:.1%}", "")
    for text, share in figures["description_shares"].items():
        table.add_row(f"  {text}", f"{share:.1%}", "")
    console.print(table)
    if out is not None:
        write_json(
            out,
            {
                "town": town,
                "density": density,
                "seed": seed,
                "scenario": scenario,
                "detector": reward_config["semantics"]["detector"],
                **figures,
            },
        )
        console.print(f"wrote {out}")
    if figures.get("strip"):
        console.print(f"wrote {strip}")


@app.command()
def report(
    results: Path = typer.Argument(..., help="a folder of training runs and/or results"),
    out: Path = typer.Option(None, help="where to write (default RESULTS/report)"),
) -> None:
    """The paper's tables (Markdown + CSV), each beside the paper's numbers, the per-run
    and cost tables, and the training curves (PNG)."""
    from drivevlm_sumo.report import report as make_report

    try:
        text = make_report(results, out)
    except FileNotFoundError as exc:
        _fail(ConfigError(str(exc)))
    console.print(text, markup=False)
    console.print(f"wrote {out or results / 'report'}")


@app.command()
def quickstart(
    out: Path = typer.Option(Path("quickstart_out"), help="output folder"),
    total_steps: int = typer.Option(None, help="SAC training steps (default: the scenario's)"),
    routes: int = typer.Option(None, help="test routes to evaluate on (default: the scenario's)"),
    max_steps: int = typer.Option(None, help="step limit per test route (default: the scenario's)"),
    max_episode_steps: int = typer.Option(None, help="truncate training episodes at this"),
    warmup_steps: int = typer.Option(
        None, help="steps the autopilot drives before SAC learns (default: the scenario's)"
    ),
    select_episodes: int = typer.Option(
        None, help="validation routes per checkpoint (default: the scenario's)"
    ),
    select_max_steps: int = typer.Option(
        None, help="step limit per validation route (default: the scenario's)"
    ),
    progress: bool = PROGRESS,
) -> None:
    """The main job (about 12 minutes on 2 cores): train, choose a checkpoint, evaluate,
    report.

    A short SAC run with the DriveVLM-RL reward (ground truth) at the CPU profile on
    town02, its checkpoint chosen on random validation routes, then it, the committed
    reference policy and the autopilot on the test routes (all configured in
    scenarios/quickstart.yaml); writes the tables and the training curves.
    """
    from drivevlm_sumo.quickstart import cap_kernels, load_quickstart, run_quickstart

    cap_kernels()  # before the first convolution: the README's table on any x86 CPU
    plan = load_quickstart(
        train={
            "total_steps": total_steps,
            "max_episode_steps": max_episode_steps,
            "algo_kwargs": None if warmup_steps is None else {"learning_starts": warmup_steps},
        },
        select={"episodes": select_episodes, "max_steps": select_max_steps},
        evaluate={"routes": routes, "max_steps": max_steps},
    )
    episodes = run_quickstart(plan, out, progress, say=console.rule, on_selection=_print_selection)
    _test_table(episodes)
    console.print(
        f"tables: {out / 'report'} (report.md), curves: {out / 'report' / 'training_curves.png'}"
    )


if __name__ == "__main__":
    app()
