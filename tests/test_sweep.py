"""Sweeps: grid expansion, local processes, resume, recorded failures, Ray."""

from __future__ import annotations

import contextlib
import multiprocessing
import os
import signal
import subprocess
import sys
import threading
import time
from pathlib import Path

import pandas as pd
import pytest
from helpers import alive, cmdline, descendants
from typer.testing import CliRunner

from drivevlm_sumo.cli import app
from drivevlm_sumo.errors import ConfigError
from drivevlm_sumo.resources import SCENARIOS_DIR
from drivevlm_sumo.sweep import load_sweep, run_sweep

pytestmark = pytest.mark.slow  # training runs (pytest -m 'not slow' skips them)

SWEEP = """
name: tiny
protocol: test
evaluate:
  models: {models}
  towns: [town02]
  densities: [empty]
  seeds: [0]
  episodes: 1
  max_steps: 60
"""
METRICS = ["AS", "TD", "RC", "AC", "SR", "steps", "termination_reason", "seed", "model"]


def _write(tmp_path, models="[autopilot, stationary]"):
    path = tmp_path / "sweep.yaml"
    path.write_text(SWEEP.format(models=models))
    return path


def test_the_paper_sweeps_expand_into_their_grids():

    folder = SCENARIOS_DIR / "sweeps"
    cross = load_sweep(folder / "cross_town.yaml")
    towns = {c.spec["town"] for c in cross.cells if c.kind == "evaluate"}
    assert towns == {"town01", "town02", "town03", "town04", "town05"}
    density = load_sweep(folder / "density.yaml")
    assert {c.spec["density"] for c in density.cells if c.kind == "evaluate"} == {
        "empty",
        "regular",
        "dense",
    }
    test = load_sweep(folder / "test_town02.yaml")
    n_models = len({c.spec["model"] for c in test.cells if c.kind == "evaluate"})
    assert n_models == 13 * 3 + 1  # every experiment x 3 training seeds, and the autopilot
    nrac = load_sweep(folder / "nrac_test.yaml")
    assert nrac.protocol == "nrac" and any(c.kind == "train" for c in nrac.cells)


def test_the_comparison_sweeps_train_every_method_under_one_recipe():
    """scenarios/sweeps/paper/: the twelve Table 2 methods x 3 seeds, NRAC 3 x 3, the three
    ablations x 1, each with recipe.yaml's budget, selection and update rate (SAC's
    warm-up and train_freq for the SAC methods only), tested on their protocols."""
    from drivevlm_sumo.training.config import load_scenario

    folder = SCENARIOS_DIR / "sweeps" / "paper"
    counts = {"table2": (36, 36 * 7), "nrac": (9, 9), "ablation": (3, 3)}
    for name, (n_train, n_eval) in counts.items():
        sweep = load_sweep(folder / f"{name}.yaml")
        train = [c for c in sweep.cells if c.kind == "train"]
        evals = [c for c in sweep.cells if c.kind == "evaluate"]
        assert (len(train), len(evals)) == (n_train, n_eval), name
        for cell in train:
            spec = dict(cell.spec)
            scenario = spec.pop("scenario")
            spec.pop("run")
            assert spec.pop("select") == {
                "episodes": 10,
                "max_steps": 1500,
                "criterion": "driving_score",
                "min_steps": 0,
            }
            cfg = load_scenario(scenario, **spec)
            assert cfg.total_steps == 150_000 and cfg.checkpoint_every == 20_000
            assert cfg.town == "town02" and cfg.density == "regular"
            if cfg.algo == "sac":
                assert cfg.warmup_policy == "autopilot"
                assert cfg.algo_settings()["train_freq"] == 4
            else:
                assert cfg.warmup_policy == "random"
        for cell in evals:
            assert cell.spec["model"].endswith("/best") and cell.spec["seed"] == 0
    table2 = load_sweep(folder / "table2.yaml")
    rewards = {load_scenario(c.spec["scenario"]).reward for c in table2.cells if c.kind == "train"}
    assert len(rewards) == 12
    by_protocol = {}
    for c in table2.cells:
        if c.kind == "evaluate":
            by_protocol.setdefault(c.spec["protocol"], set()).add(
                (c.spec["town"], c.spec["density"])
            )
    assert by_protocol == {
        "test": {("town02", "regular")},
        "cross_town": {(t, "regular") for t in ("town01", "town03", "town04", "town05")},
        "density": {("town02", "empty"), ("town02", "dense")},
    }


def test_a_recipe_file_is_checked_and_the_sweep_goes_on_top(tmp_path):
    (tmp_path / "recipe.yaml").write_text(
        "overrides: {total_steps: 100, density: empty}\nselect: {episodes: 2}\n"
    )
    scenario = SCENARIOS_DIR / "train" / "tirl_sac.yaml"
    path = tmp_path / "sweep.yaml"
    path.write_text(
        f"train: {{recipe: recipe.yaml, scenarios: [{scenario}], overrides: {{total_steps: 50}}}}\n"
    )
    (cell,) = load_sweep(path).cells
    assert cell.spec["total_steps"] == 50 and cell.spec["density"] == "empty"
    assert cell.spec["select"]["episodes"] == 2
    (tmp_path / "recipe.yaml").write_text("overides: {total_steps: 100}\n")
    with pytest.raises(ConfigError, match=r"recipe.yaml: unknown recipe key.*'overides'"):
        load_sweep(path)


def test_bad_sweep_files_are_named(tmp_path):
    bad = tmp_path / "bad.yaml"
    bad.write_text("evaluate: {models: [autopilot], towns: [town9]}\n")
    with pytest.raises(ConfigError, match="unknown town 'town9'"):
        load_sweep(bad)
    bad.write_text("evaluate: {models: [autopilot], speed: 3}\n")
    with pytest.raises(ConfigError, match=r"bad.yaml': unknown evaluate option.*'speed'.*allowed"):
        load_sweep(bad)
    with pytest.raises(ConfigError, match="does not exist"):
        load_sweep(tmp_path / "missing.yaml")
    bad.write_text("evaluate: {models: [trained]}\n")
    with pytest.raises(ConfigError, match="'trained' names no run"):
        load_sweep(bad)
    bad.write_text(
        "evaluate: {models: [autopilot], densities: [{vehicle: 5}, {vehicle: 9}], seeds: [0]}\n"
    )
    assert len({c.id for c in load_sweep(bad).cells}) == 2  # two custom mixes, two cells


def test_a_local_sweep_runs_resumes_and_records_a_failing_cell(tmp_path):
    path = _write(tmp_path, "[autopilot, stationary, runs/no_such_run]")
    out = tmp_path / "out"
    res = CliRunner().invoke(app, ["sweep", str(path), "--out", str(out), "--jobs", "2"])
    assert res.exit_code == 1  # one cell failed, and the sweep still finished the others
    cells = pd.read_csv(out / "cells.csv")
    assert list(cells["status"]) == ["done", "done", "failed"]
    assert "unknown model 'runs/no_such_run'" in cells["error"].iloc[2]
    eps = pd.read_parquet(out / "episodes.parquet")
    assert list(eps["model"]) == ["autopilot", "stationary"]
    assert eps["TD"].iloc[1] < 1.0 < eps["TD"].iloc[0]  # the stationary policy stays put
    done = sorted((out / "cells").glob("eval__autopilot*/episodes.parquet"))[0]
    mtime = done.stat().st_mtime_ns
    again = run_sweep(path, out, jobs=2, progress=False)
    assert list(again["skipped"]) == [True, True, False]  # only the failed cell ran again
    assert done.stat().st_mtime_ns == mtime
    assert pd.read_parquet(out / "episodes.parquet").equals(eps)
    listed = CliRunner().invoke(app, ["sweep", str(path), "--out", str(out), "--list"])
    assert [line.split()[-1] for line in listed.output.splitlines()] == ["done", "done", "failed"]


def test_a_sweep_resumes_on_results_without_their_per_step_logs(tmp_path, capsys):
    """A study's committed results keep each cell's episodes but not its steps.parquet: a
    sweep resumed on them runs the missing cell, gathers every cell's episodes and writes
    no sweep-wide steps.parquet that would miss the kept cells' steps."""
    path = _write(tmp_path)
    out = tmp_path / "out"
    run_sweep(path, out, jobs=1, progress=False)
    first = pd.read_parquet(out / "episodes.parquet")
    (out / "cells" / "eval__autopilot__town02__empty__s0" / "steps.parquet").unlink()
    stationary = out / "cells" / "eval__stationary__town02__empty__s0"
    for name in ("status.json", "episodes.parquet", "steps.parquet"):
        (stationary / name).unlink()
    cells = run_sweep(path, out, jobs=1, progress=False)
    assert list(cells["status"]) == ["done", "done"] and list(cells["skipped"]) == [True, False]
    assert pd.read_parquet(out / "episodes.parquet").equals(first)
    assert not (out / "steps.parquet").exists()
    assert "1 finished cells have no steps.parquet" in capsys.readouterr().out


def test_the_ray_backend_gives_the_local_results(tmp_path):
    pytest.importorskip("ray")
    path = _write(tmp_path)
    local = tmp_path / "local"
    run_sweep(path, local, jobs=1, progress=False)
    ray_out = tmp_path / "ray"
    cells = run_sweep(path, ray_out, jobs=2, backend="ray", progress=False)
    assert list(cells["status"]) == ["done", "done"], cells["error"].tolist()
    a = pd.read_parquet(local / "episodes.parquet")[METRICS]
    b = pd.read_parquet(ray_out / "episodes.parquet")[METRICS]
    pd.testing.assert_frame_equal(a, b)


def test_a_sweep_trains_its_runs_then_evaluates_them(tmp_path, capsys):

    scenario = SCENARIOS_DIR / "train" / "chatscene_ppo.yaml"
    path = tmp_path / "sweep.yaml"
    path.write_text(
        f"""
name: tiny_train
protocol: nrac
train:
  scenarios: [{scenario}]
  seeds: [0]
  overrides:
    total_steps: 64
    density: empty
    max_episode_steps: 30
    algo_kwargs: {{n_steps: 64, batch_size: 32, n_epochs: 1, net_arch: [32, 32]}}
evaluate:
  models: [trained]
  towns: [town02]
  densities: [empty]
  seeds: [0, 1]
  episodes: 1
  max_steps: 30
"""
    )
    cells = run_sweep(path, tmp_path / "out", jobs=2, progress=False)
    assert list(cells["kind"]) == ["train", "evaluate", "evaluate"]
    assert list(cells["status"]) == ["done"] * 3, cells["error"].tolist()
    assert (tmp_path / "out" / "train" / "chatscene_ppo_s0" / "model.zip").exists()
    eps = pd.read_parquet(tmp_path / "out" / "episodes.parquet")
    assert list(eps["model"]) == ["chatscene-ppo"] * 2 and list(eps["seed"]) == [0, 1]
    assert set(eps["protocol"]) == {"nrac"} and set(eps["run"]) == {"chatscene_ppo_s0"}
    assert list(run_sweep(path, tmp_path / "out", progress=False)["skipped"]) == [True] * 3
    # more training steps: the run resumes, and its evaluations are redone (new model.zip)
    path.write_text(path.read_text().replace("total_steps: 64", "total_steps: 128"))
    capsys.readouterr()
    again = run_sweep(path, tmp_path / "out", jobs=2, progress=True)
    assert list(again["skipped"]) == [False] * 3 and list(again["status"]) == ["done"] * 3
    log = tmp_path / "out" / "train" / "chatscene_ppo_s0" / "train.log"
    printed = capsys.readouterr().out
    assert f"started train__chatscene_ppo_s0: progress in {log}" in printed
    # one progress line per phase, its ETA from cells of its own kind
    lines = printed.splitlines()
    assert any(line.startswith("sweep tiny_train training: 1/1, ") for line in lines)
    assert any(line.startswith("sweep tiny_train evaluation: 2/2, ") for line in lines)
    import json

    run = json.loads((tmp_path / "out" / "train" / "chatscene_ppo_s0" / "run.json").read_text())
    assert run["total_steps"] == 128


def test_a_sweep_trains_sac_with_the_actor_process_in_its_worker(tmp_path):
    """The CPU profile's SAC default steps the env in an actor process: inside a sweep's
    worker process too."""
    import json

    scenario = SCENARIOS_DIR / "train" / "tirl_sac.yaml"
    path = tmp_path / "sweep.yaml"
    path.write_text(
        f"""
name: tiny_sac
train:
  scenarios: [{scenario}]
  seeds: [0]
  overrides:
    total_steps: 96
    density: empty
    max_episode_steps: 40
    algo_kwargs: {{learning_starts: 32, batch_size: 16, buffer_size: 500, train_freq: 16}}
evaluate:
  models: [trained]
  towns: [town02]
  densities: [empty]
  seeds: [0]
  episodes: 1
  max_steps: 20
"""
    )
    cells = run_sweep(path, tmp_path / "out", jobs=2, progress=False)
    assert list(cells["status"]) == ["done"] * 2, cells["error"].tolist()
    run = json.loads((tmp_path / "out" / "train" / "tirl_sac_s0" / "run.json").read_text())
    assert run["actor"] == "process" and run["torch_threads"] == 1
    assert (tmp_path / "out" / "train" / "tirl_sac_s0" / "policy.safetensors").exists()


def test_a_sweep_can_drop_each_runs_replay_buffers_once_it_is_chosen(tmp_path):
    """train.keep_replay_buffers: false frees a SAC run's replay buffers once it is chosen
    (about 2 GB per finished run at the CPU profile); its models and choice stay, a run
    finished before the setting is not retrained but freed as well, and resuming a run
    without buffers is refused by name, leaving its folder as it was."""
    import json

    from drivevlm_sumo.training.config import load_scenario
    from drivevlm_sumo.training.train import train

    scenario = SCENARIOS_DIR / "train" / "tirl_sac.yaml"
    text = f"""
name: tiny_buffers
train:
  scenarios: [{scenario}]
  seeds: [0]
  overrides:
    total_steps: 96
    checkpoint_every: 48
    density: empty
    max_episode_steps: 40
    actor: inline
    algo_kwargs: {{learning_starts: 32, batch_size: 16, buffer_size: 500, train_freq: 16}}
  select: {{episodes: 1, max_steps: 10}}
"""
    path, out = tmp_path / "sweep.yaml", tmp_path / "out"
    path.write_text(text)
    assert list(run_sweep(path, out, progress=False)["status"]) == ["done"]
    first = out / "train" / "tirl_sac_s0"
    assert len(list((first / "checkpoints").glob("model_replay_buffer_*"))) == 2  # the default
    path.write_text(text + "  keep_replay_buffers: false\n")
    cells = run_sweep(path, out, progress=False)
    assert list(cells["skipped"]) == [True]  # the same run: not trained again
    assert not list((first / "checkpoints").glob("model_replay_buffer_*"))
    assert sorted(p.name for p in (first / "checkpoints").glob("model_*_steps.zip")) == [
        "model_48_steps.zip",
        "model_96_steps.zip",
    ]
    assert (first / "best" / "policy.safetensors").exists()
    # a run trained under the setting frees its own once its checkpoint is chosen
    path.write_text(text.replace("seeds: [0]", "seeds: [0, 1]") + "  keep_replay_buffers: false\n")
    cells = run_sweep(path, out, progress=False)
    assert list(cells["skipped"]) == [True, False] and list(cells["status"]) == ["done"] * 2
    status = json.loads((out / "cells" / "train__tirl_sac_s1" / "status.json").read_text())
    assert status["replay_buffer_bytes_freed"] > 0
    second = out / "train" / "tirl_sac_s1"
    assert not list((second / "checkpoints").glob("model_replay_buffer_*"))
    assert (second / "best" / "run.json").exists()
    # extending it is refused by name, and its run.json stays as it was
    spec = {k: v for k, v in status["spec"].items() if k not in ("scenario", "run", "select")}
    spec.pop("drop_replay_buffers")
    cfg = load_scenario(str(scenario), **{**spec, "total_steps": 144})
    before = (second / "run.json").read_bytes()
    with pytest.raises(ConfigError, match="no replay buffer left.*cannot be resumed or extended"):
        train(cfg, second, progress=False)
    assert (second / "run.json").read_bytes() == before


def test_scenario_paths_fall_back_to_the_packaged_files(tmp_path, monkeypatch):
    from drivevlm_sumo.resources import scenario_path

    monkeypatch.chdir(tmp_path)  # no scenarios/ here
    packaged = SCENARIOS_DIR / "train" / "drivevlm_sac.yaml"
    assert scenario_path("scenarios/train/drivevlm_sac.yaml") == packaged
    assert scenario_path("train/drivevlm_sac.yaml") == packaged
    own = tmp_path / "scenarios" / "train" / "drivevlm_sac.yaml"
    own.parent.mkdir(parents=True)
    own.write_text("train: {total_steps: 5}\n")
    assert scenario_path("scenarios/train/drivevlm_sac.yaml") == Path(
        "scenarios/train/drivevlm_sac.yaml"
    )
    with pytest.raises(ConfigError, match=r"'train/nope.yaml' does not exist.*quickstart.yaml"):
        scenario_path("train/nope.yaml")
    assert load_sweep("scenarios/sweeps/density.yaml").name


def test_a_sweep_chooses_each_runs_checkpoint_and_evaluates_the_choice(tmp_path):
    """With train.select, each training cell ends with select's choice on validation routes
    (RUN/best, selection.csv); "trained" evaluates RUN/best, labelled with its run so the
    training seeds stay separate replicates."""
    import json

    scenario = SCENARIOS_DIR / "train" / "chatscene_ppo.yaml"
    path = tmp_path / "sweep.yaml"
    path.write_text(
        f"""
name: tiny_select
train:
  scenarios: [{scenario}]
  seeds: [0, 1]
  overrides:
    total_steps: 64
    checkpoint_every: 32
    density: empty
    max_episode_steps: 30
    algo_kwargs: {{n_steps: 32, batch_size: 32, n_epochs: 1, net_arch: [16, 16]}}
  select: {{episodes: 1, max_steps: 20}}
evaluate:
  models: [trained]
  towns: [town02]
  densities: [empty]
  seeds: [0]
  episodes: 1
  max_steps: 20
"""
    )
    sweep = load_sweep(path)
    evals = [c.spec["model"] for c in sweep.cells if c.kind == "evaluate"]
    assert evals == ["train/chatscene_ppo_s0/best", "train/chatscene_ppo_s1/best"]
    cells = run_sweep(path, tmp_path / "out", jobs=2, progress=False)
    assert list(cells["status"]) == ["done"] * 4, cells["error"].tolist()
    for seed in (0, 1):
        run = tmp_path / "out" / "train" / f"chatscene_ppo_s{seed}"
        table = pd.read_csv(run / "selection" / "selection.csv")
        assert list(table["steps"]) == [32, 64] and table["best"].sum() == 1
        chosen = json.loads((run / "best" / "run.json").read_text())["selected"]
        assert chosen["steps"] == int(table.loc[table["best"], "steps"].iloc[0])
        assert chosen["validation"] == {
            "routes": "random",
            "episodes": 1,
            "max_steps": 20,
            "seed": 900_000,
            "min_steps": 0,
        }
        # the cell timed its two parts, which add up to less than the whole cell
        cell = tmp_path / "out" / "cells" / f"train__chatscene_ppo_s{seed}"
        status = json.loads((cell / "status.json").read_text())
        assert 0 < status["select_seconds"] and 0 < status["train_seconds"]
        assert status["train_seconds"] + status["select_seconds"] <= status["seconds"] + 0.01
    eps = pd.read_parquet(tmp_path / "out" / "episodes.parquet")
    assert sorted(eps["run"]) == ["chatscene_ppo_s0", "chatscene_ppo_s1"]
    # a bad select section is refused by name before anything runs
    path.write_text(path.read_text().replace("episodes: 1, max_steps: 20", "episodes: 0"))
    with pytest.raises(ConfigError, match="episodes=0"):
        load_sweep(path)


def test_one_recipe_for_sac_and_ppo_several_protocols_and_a_part_of_the_runs(tmp_path):
    """algo_overrides reach only their algorithm's runs; each evaluate section labels its
    cells with its protocol; --runs trains and evaluates the named runs alone, and an
    unknown run is refused by name with the sweep's runs."""
    import json

    sac = SCENARIOS_DIR / "train" / "tirl_sac.yaml"
    ppo = SCENARIOS_DIR / "train" / "chatscene_ppo.yaml"
    path = tmp_path / "sweep.yaml"
    path.write_text(
        f"""
name: study
train:
  scenarios: [{sac}, {ppo}]
  seeds: [0, 1]
  overrides:
    total_steps: 32
    density: empty
    max_episode_steps: 20
    algo_kwargs: {{net_arch: [16, 16]}}
  algo_overrides:
    sac:
      warmup_policy: autopilot
      algo_kwargs: {{train_freq: 4, learning_starts: 16, batch_size: 8, buffer_size: 500}}
    ppo:
      algo_kwargs: {{n_steps: 32, batch_size: 16, n_epochs: 1}}
evaluate:
  - {{protocol: test, models: [trained], towns: [town02], densities: [empty], seeds: [0],
      episodes: 1, max_steps: 15}}
  - {{protocol: cross_town, models: [trained], towns: [town01], densities: [empty],
      seeds: [0], episodes: 1, max_steps: 15}}
"""
    )
    sweep = load_sweep(path)
    train = {c.spec["run"]: c.spec for c in sweep.cells if c.kind == "train"}
    assert train["tirl_sac_s0"]["algo_kwargs"] == {
        "net_arch": [16, 16],
        "train_freq": 4,
        "learning_starts": 16,
        "batch_size": 8,
        "buffer_size": 500,
    }
    assert train["tirl_sac_s0"]["warmup_policy"] == "autopilot"
    assert "warmup_policy" not in train["chatscene_ppo_s1"]
    assert train["chatscene_ppo_s1"]["algo_kwargs"] == {
        "net_arch": [16, 16],
        "n_steps": 32,
        "batch_size": 16,
        "n_epochs": 1,
    }
    evals = [c for c in sweep.cells if c.kind == "evaluate"]
    assert len(evals) == 8
    assert {c.spec["protocol"] for c in evals} == {"test", "cross_town"}
    assert "eval__cross_town__tirl_sac_s0__town01__empty__s0" in {c.id for c in evals}
    out = tmp_path / "out"
    result = CliRunner().invoke(
        app, ["sweep", str(path), "--out", str(out), "--runs", "chatscene_ppo_s1", "--no-progress"]
    )
    assert result.exit_code == 0, result.output
    assert sorted(p.name for p in (out / "train").iterdir()) == ["chatscene_ppo_s1"]
    eps = pd.read_parquet(out / "episodes.parquet")
    assert sorted(zip(eps["protocol"], eps["town"], strict=True)) == [
        ("cross_town", "town01"),
        ("test", "town02"),
    ]
    assert set(eps["run"]) == {"chatscene_ppo_s1"}
    cells = pd.read_csv(out / "cells.csv")
    assert int((cells["status"] == "done").sum()) == 3 and len(cells) == 12
    run = json.loads((out / "train" / "chatscene_ppo_s1" / "run.json").read_text())
    assert run["algo_kwargs"]["n_steps"] == 32
    refused = CliRunner().invoke(
        app, ["sweep", str(path), "--out", str(tmp_path / "o2"), "--runs", "lord_sac_s0"]
    )
    assert refused.exit_code != 0
    assert "lord_sac_s0" in refused.output and "tirl_sac_s0" in refused.output
    assert not (tmp_path / "o2").exists()


def _tiny_ppo_sweep(tmp_path, seeds: list[int], total_steps: int) -> Path:
    """A sweep training ChatScene-PPO for a few steps per seed, each run tested on one route."""
    ppo = SCENARIOS_DIR / "train" / "chatscene_ppo.yaml"
    path = tmp_path / "sweep.yaml"
    path.write_text(
        f"""
name: tiny_ppo
train:
  scenarios: [{ppo}]
  seeds: {seeds}
  overrides:
    total_steps: {total_steps}
    density: empty
    max_episode_steps: 20
    algo_kwargs: {{net_arch: [16, 16], n_steps: 32, batch_size: 16, n_epochs: 1}}
evaluate:
  - {{protocol: test, models: [trained], towns: [town02], densities: [empty], seeds: [0],
      episodes: 1, max_steps: 15}}
"""
    )
    return path


def test_two_sweeps_on_one_folder_each_keep_the_others_cells(tmp_path):
    """A second sweep on the same --out may finish cells while the first runs: the first,
    finishing last, lists them as done in cells.csv and gathers their episodes."""
    import shutil

    path = _tiny_ppo_sweep(tmp_path, seeds=[0, 1], total_steps=32)
    other, out = tmp_path / "other", tmp_path / "out"
    run_sweep(path, other, progress=False, runs=["chatscene_ppo_s1"])
    finished = [p for p in (other / "cells").iterdir() if "chatscene_ppo_s1" in p.name]
    assert len(finished) == 2  # its training and its evaluation

    def the_other_sweep_finishes() -> None:  # while this one trains its own run
        while not (out / "train" / "chatscene_ppo_s0").is_dir():
            time.sleep(0.01)
        shutil.copytree(other / "train" / "chatscene_ppo_s1", out / "train" / "chatscene_ppo_s1")
        for folder in finished:
            shutil.copytree(folder, out / "cells" / folder.name)

    beside = threading.Thread(target=the_other_sweep_finishes)
    beside.start()
    table = run_sweep(path, out, progress=False, runs=["chatscene_ppo_s0"])
    beside.join()
    assert list(table["status"]) == ["done"] * 4
    cells = pd.read_csv(out / "cells.csv").set_index("id")
    assert cells.loc["train__chatscene_ppo_s1", "status"] == "done"
    assert bool(cells.loc["train__chatscene_ppo_s1", "skipped"])
    assert set(pd.read_parquet(out / "episodes.parquet")["run"]) == {
        "chatscene_ppo_s0",
        "chatscene_ppo_s1",
    }


def _kill_when(find, deadline_s: float = 120) -> threading.Thread:
    """A thread sending SIGSEGV (what a crash inside SUMO ends a process with) to the first
    pid ``find()`` returns; the pid goes into the thread's ``killed`` list."""

    def run() -> None:
        deadline = time.time() + deadline_s
        while time.time() < deadline:
            pid = find()
            if pid is not None:
                os.kill(pid, signal.SIGSEGV)
                killer.killed.append(pid)
                return
            time.sleep(0.05)

    killer = threading.Thread(target=run)
    killer.killed = []
    killer.start()
    return killer


def _cell_process(prefix: str) -> int | None:
    found = [p.pid for p in multiprocessing.active_children() if p.name.startswith(prefix)]
    return found[0] if found else None


def test_a_cell_whose_process_dies_fails_alone_and_the_sweep_goes_on(tmp_path):
    """A segfault inside SUMO kills a cell's process: that cell is recorded as failed with
    the signal, and the cell beside it and the one after it still run."""
    path = _write(tmp_path, "[autopilot, stationary, random]")
    out = tmp_path / "out"
    killer = _kill_when(lambda: _cell_process("eval__autopilot"))
    cells = run_sweep(path, out, jobs=2, progress=False).set_index("id")
    killer.join()
    assert killer.killed, "the autopilot's cell never started"
    died = cells.loc["eval__autopilot__town02__empty__s0"]
    assert died["status"] == "failed" and "SIGSEGV" in died["error"]
    assert list(cells["status"].iloc[1:]) == ["done", "done"]
    assert list(pd.read_parquet(out / "episodes.parquet")["model"]) == ["stationary", "random"]


def test_a_training_cell_survives_a_crash_of_its_training_process(tmp_path):
    """A sweep's training cell trains in a child that restarts when SUMO crashes it (as
    `drivevlm-sumo train` does): the crash is recorded in the run's crashes.json and the
    run finishes, then is evaluated."""
    from drivevlm_sumo.training.restart import crashes

    path = _tiny_ppo_sweep(tmp_path, seeds=[0], total_steps=64)
    out = tmp_path / "out"

    def the_training_child() -> int | None:
        cell = _cell_process("train__chatscene_ppo_s0")
        below = [p for p in descendants(cell) if b"spawn" in cmdline(p)] if cell else []
        return below[0] if below and (out / "train" / "chatscene_ppo_s0").is_dir() else None

    killer = _kill_when(the_training_child)
    cells = run_sweep(path, out, progress=False)
    killer.join()
    assert killer.killed, "the training child never started"
    assert list(cells["status"]) == ["done", "done"]
    (crash,) = crashes(out / "train" / "chatscene_ppo_s0")
    assert crash["how"] == "SIGSEGV"
    progress = pd.read_csv(out / "train" / "chatscene_ppo_s0" / "progress.csv")
    assert progress["time/total_timesteps"].iloc[-1] == 64
    assert set(pd.read_parquet(out / "episodes.parquet")["run"]) == {"chatscene_ppo_s0"}


def test_a_sweep_killed_outright_takes_its_cells_with_it(tmp_path):
    """A sweep killed with SIGKILL (no chance to clean up) leaves no cell running: an orphan
    would go on writing the sweep's folder beside the next command's."""
    path = tmp_path / "sweep.yaml"
    long = SWEEP.format(models="[autopilot, stationary]").replace(
        "max_steps: 60", "max_steps: 3000"
    )
    path.write_text(long.replace("episodes: 1", "episodes: 30"))  # minutes, were they let run
    command = [sys.executable, "-m", "drivevlm_sumo.cli", "sweep", str(path), "--out",
               str(tmp_path / "out"), "--jobs", "2", "--no-progress"]  # fmt: skip
    proc = subprocess.Popen(command, start_new_session=True)
    try:
        deadline = time.time() + 120
        cells: list[int] = []
        while len(cells) < 2:
            assert time.time() < deadline and proc.poll() is None, "the cells never started"
            cells = [p for p in descendants(proc.pid) if b"spawn_main" in cmdline(p)]
            time.sleep(0.1)
        os.kill(proc.pid, signal.SIGKILL)  # the sweep only, not its process group
        proc.wait()
        deadline = time.time() + 10
        while any(alive(pid) for pid in cells) and time.time() < deadline:
            time.sleep(0.2)
        assert not any(alive(pid) for pid in cells), "a cell outlived its sweep"
    finally:
        with contextlib.suppress(ProcessLookupError):  # nothing of the group left
            os.killpg(proc.pid, signal.SIGKILL)
