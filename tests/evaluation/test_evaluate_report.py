"""evaluate, report and the analysis notebooks, on real runs and on hand-made results."""

from __future__ import annotations

import json
import math
import os
from pathlib import Path

import nbformat
import numpy as np
import pandas as pd
import pytest
from nbclient import NotebookClient
from typer.testing import CliRunner

from drivevlm_sumo.cli import app
from drivevlm_sumo.errors import ConfigError
from drivevlm_sumo.evaluation.evaluate import evaluate
from drivevlm_sumo.report import report
from drivevlm_sumo.training.config import TrainConfig
from drivevlm_sumo.training.train import train

ANALYSIS = Path(__file__).parents[2] / "analysis"
SMALL_PPO = {"n_steps": 64, "batch_size": 32, "n_epochs": 1, "net_arch": [32, 32]}


def write_run(folder: Path, cfg: dict) -> None:
    """A finished run's ``run.json`` and the ``policy.json`` training writes last."""
    folder.mkdir(parents=True, exist_ok=True)
    (folder / "run.json").write_text(json.dumps(cfg))
    (folder / "policy.json").write_text("{}")


def test_evaluate_writes_labelled_results_for_each_seed(tmp_path):
    steps, eps = evaluate(
        "autopilot",
        "town02",
        "empty",
        seeds=(0, 1),
        out=tmp_path,
        episodes=2,
        max_steps=80,
        progress=False,
    )
    assert list(eps["seed"]) == [0, 0, 1, 1] and list(eps["route"]) == [0, 1, 0, 1]
    assert set(eps["model"]) == {"autopilot"} and set(eps["protocol"]) == {"test"}
    assert list(eps["episode_seed"]) == [0, 1, 1000, 1001]
    for col in ("run", "policy", "reward", "algo", "town", "density", "seed", "AS", "SR"):
        assert col in eps
    assert set(steps["seed"]) == {0, 1} and set(steps["town"]) == {"town02"}
    assert pd.read_parquet(tmp_path / "episodes.parquet").equals(eps)
    # each seed was kept as soon as it was done: a re-run (one more seed) reuses them
    kept = sorted((tmp_path / "cells").glob("*/episodes.parquet"))
    assert len(kept) == 2
    mtimes = [p.stat().st_mtime_ns for p in kept]
    _, again = evaluate(
        "autopilot",
        "town02",
        "empty",
        seeds=(0, 1, 2),
        out=tmp_path,
        episodes=2,
        max_steps=80,
        progress=False,
    )
    assert [p.stat().st_mtime_ns for p in kept] == mtimes
    assert again.iloc[:4].equals(eps) and list(again["seed"])[4:] == [2, 2]
    with pytest.raises(ConfigError, match="unknown model 'nope'"):
        evaluate("nope", seeds=(0,), progress=False)


def test_a_trained_run_is_evaluated_and_reported_with_the_autopilot(tmp_path):
    cfg = TrainConfig(
        algo="ppo",
        reward="drivevlm",
        density="empty",
        total_steps=128,
        checkpoint_every=128,
        algo_kwargs=SMALL_PPO,
        max_episode_steps=30,
    )
    train(cfg, tmp_path / "train" / "drivevlm_ppo_s0", progress=False)
    log = pd.read_csv(tmp_path / "train" / "drivevlm_ppo_s0" / "training_episodes.csv")
    assert len(log) >= 4 and log["total_steps"].is_monotonic_increasing
    reasons = {"time_limit", "collision", "off_lane", "stuck", "arrived", "route_distance"}
    assert set(log["termination_reason"]) <= reasons
    assert (log["termination_reason"] == "time_limit").sum() >= 1  # 30-step episodes
    res = CliRunner().invoke(
        app,
        [
            "evaluate",
            "--model",
            str(tmp_path / "train" / "drivevlm_ppo_s0"),
            "--density",
            "empty",
            "--seeds",
            "0",
            "--episodes",
            "1",
            "--max-steps",
            "40",
            "--out",
            str(tmp_path / "eval_trained"),
            "--no-progress",
        ],
    )
    assert res.exit_code == 0, res.output
    assert "drivevlm-ppo" in res.output and "SR" in res.output
    eps = pd.read_parquet(tmp_path / "eval_trained" / "episodes.parquet")
    assert eps["reward"].iloc[0] == "drivevlm" and eps["algo"].iloc[0] == "ppo"
    kept = next((tmp_path / "eval_trained" / "cells").glob("*/episodes.parquet"))
    before = kept.stat().st_mtime_ns
    weights = tmp_path / "train" / "drivevlm_ppo_s0" / "policy.safetensors"
    os.utime(weights, ns=(weights.stat().st_atime_ns, weights.stat().st_mtime_ns + 10**9))
    evaluate(str(weights.parent), "town02", "empty", (0,), tmp_path / "eval_trained", 1, 40, False)
    assert kept.stat().st_mtime_ns != before  # a changed model is evaluated again
    evaluate("autopilot", "town02", "empty", (0,), tmp_path / "eval_auto", 1, 40, False)
    text = report(tmp_path)
    assert "## Training" in text and "drivevlm-ppo" in text and "autopilot" in text
    assert (tmp_path / "report" / "training_curves.png").stat().st_size > 10_000
    assert (tmp_path / "report" / "test.csv").exists()


def _hand_made_results(root: Path) -> None:
    """Two models x two seeds on the test protocol, one model on two towns, and a
    training run with a known log."""
    rows = []
    for model, seed, sr, as_, ac, cs in (
        ("a", 0, True, 10.0, 0, math.nan),
        ("a", 1, False, 20.0, 2, 5.0),
        ("b", 0, True, 30.0, 0, math.nan),
        ("b", 1, True, 30.0, 0, math.nan),
    ):
        rows.append(
            {
                "run": model,
                "model": model,
                "policy": model,
                "seed": seed,
                "protocol": "test",
                "town": "town02",
                "density": "regular",
                "AS": as_,
                "TD": 100.0 * (seed + 1),
                "RC": 1.0,
                "CS": cs,
                "AC": ac,
                "SR": sr,
                "collided": ac > 0,
                "ExtCol": 0,
                "steps": 100,
            }
        )
    for town, sr in (("town01", False), ("town03", True)):
        rows.append(
            {
                "run": "a",
                "model": "a",
                "policy": "a",
                "seed": 0,
                "protocol": "cross_town",
                "town": town,
                "density": "regular",
                "AS": 12.0,
                "TD": 50.0,
                "RC": 0.5,
                "CS": math.nan,
                "AC": 0,
                "SR": sr,
                "collided": False,
                "ExtCol": 0,
                "steps": 50,
            }
        )
    (root / "sweep").mkdir(parents=True)
    pd.DataFrame(rows).to_parquet(root / "sweep" / "episodes.parquet")
    run = root / "train" / "drivevlm_sac_s0"
    run.mkdir(parents=True)
    write_run(run, {"reward": "drivevlm", "algo": "sac", "seed": 0})
    log = pd.DataFrame(
        {
            "total_steps": [100, 200, 300, 400],
            "AS": [10.0, 20.0, 20.0, 30.0],
            "TD": [100.0, 200.0, 300.0, 400.0],
            "RC": [0.0, 1.0, 1.0, 2.0],
            "CS": [10.0, math.nan, math.nan, math.nan],
            "AC": [2, 0, 0, 0],
            "collided": [True, False, False, False],
            "ExtCol": [1, 0, 0, 0],
            "steps": [100, 100, 100, 100],
        }
    )
    log.to_csv(run / "training_episodes.csv", index=False)
    nrac = root / "train" / "drivevlm_sac_nrac_s0"  # the same model without the penalty
    nrac.mkdir(parents=True)
    cfg = {
        "reward": "drivevlm",
        "algo": "sac",
        "reward_config": {"no_reward_after_collision": True},
    }
    write_run(nrac, cfg)
    log.assign(AC=0, collided=False, CS=math.nan).to_csv(
        nrac / "training_episodes.csv", index=False
    )


def test_a_run_still_training_is_named_and_left_out_of_every_table(tmp_path):
    _hand_made_results(tmp_path)
    before = report(tmp_path)
    # a second seed part-way through training: run.json and episodes, no policy.json yet
    late = tmp_path / "train" / "drivevlm_sac_s1"
    late.mkdir(parents=True)
    (late / "run.json").write_text(json.dumps({"reward": "drivevlm", "algo": "sac", "seed": 1}))
    src = tmp_path / "train" / "drivevlm_sac_s0" / "training_episodes.csv"
    pd.read_csv(src).assign(AS=99.0).to_csv(late / "training_episodes.csv", index=False)
    text = report(tmp_path)
    training = (tmp_path / "report" / "training.md").read_text()
    assert "99.00" not in training and "| drivevlm-sac | 20.00 |" in training
    assert int(pd.read_csv(tmp_path / "report" / "training.csv")["runs"].iloc[0]) == 1
    assert "drivevlm_sac_s1" not in (tmp_path / "report" / "cost.md").read_text()
    assert text.startswith(before.rstrip("\n"))  # every table as it was, then the note
    assert text.rstrip().endswith("in no table: train/drivevlm_sac_s1")
    (late / "policy.json").write_text("{}")  # its training ends: it counts
    report(tmp_path)
    assert int(pd.read_csv(tmp_path / "report" / "training.csv")["runs"].iloc[0]) == 2


def test_curves_of_a_model_average_its_runs(tmp_path):
    from drivevlm_sumo.report import model_curves, training_runs

    _hand_made_results(tmp_path)
    seed1 = tmp_path / "train" / "drivevlm_sac_s1"  # a second seed: no collisions at all
    seed1.mkdir()
    write_run(seed1, {"reward": "drivevlm", "algo": "sac", "seed": 1})
    src = tmp_path / "train" / "drivevlm_sac_s0" / "training_episodes.csv"
    pd.read_csv(src).assign(AC=0, collided=False).to_csv(seed1 / "training_episodes.csv")
    curves = model_curves(training_runs(tmp_path), points=4)
    both = curves["drivevlm-sac"]
    assert list(both["total_steps"]) == [100.0, 200.0, 300.0, 400.0]
    assert both["runs"].iloc[0] == 2
    # seed 0's CR after 1, 2, 3, 4 episodes: 1, 1/2, 1/3, 1/4; seed 1's: 0
    assert list(both["CR"]) == pytest.approx([0.5, 0.25, 1 / 6, 0.125])
    assert list(both["CR_std"]) == pytest.approx([0.5, 0.25, 1 / 6, 0.125])  # population std
    assert list(both["TD"]) == pytest.approx([100.0, 150.0, 200.0, 250.0])
    assert curves["drivevlm-sac-nrac"]["runs"].iloc[0] == 1


def test_curves_of_a_run_with_action_repeat_count_env_steps(tmp_path):
    from drivevlm_sumo.report import model_curves, training_runs, training_table

    _hand_made_results(tmp_path)
    run = tmp_path / "train" / "drivevlm_sac_s0"
    cfg = json.loads((run / "run.json").read_text())
    (run / "run.json").write_text(json.dumps({**cfg, "action_repeat": 3}))
    curves = model_curves(training_runs(tmp_path), points=4)
    # the log's SB3 steps 100..400 are decisions of 3 env steps
    assert list(curves["drivevlm-sac"]["total_steps"]) == [300.0, 600.0, 900.0, 1200.0]
    table = training_table(tmp_path)
    assert table.loc[table["model"] == "drivevlm-sac", "CR"].iloc[0] == pytest.approx(0.25)


def test_report_reproduces_the_expected_table_rows(tmp_path):
    _hand_made_results(tmp_path)
    res = CliRunner().invoke(app, ["report", str(tmp_path)])
    assert res.exit_code == 0, res.output
    test_md = (tmp_path / "report" / "test.md").read_text().splitlines()
    assert test_md[0] == "| model | AS | RC | TD | CS | SR | AC |"
    # a: AS 15 ± 7.07, TD 150 ± 70.71, CS (0, 5) -> 2.5 ± 3.54, SR 0.5 ± 0.71, AC 1 ± 1.41
    assert test_md[2] == (
        "| a | 15.00 ± 7.07 | 1.00 ± 0.00 | 150.00 ± 70.71 | 2.50 ± 3.54 | 0.50 ± 0.71 "
        "| 1.00 ± 1.41 |"
    )
    assert test_md[3].startswith("| b | 30.00 ± 0.00 | 1.00 ± 0.00 | 150.00 ± 70.71 | 0.00")
    cross = (tmp_path / "report" / "cross_town.md").read_text().splitlines()
    assert cross[0].startswith("| town | model |") and len(cross) == 5
    # town02 is the test protocol's town: model a's test row (b has no cross-town cells)
    assert cross[3] == "| town02 | " + test_md[2].removeprefix("| ")
    # one seed: the mean alone, no "± 0.00" spread
    assert cross[2].startswith("| town01 | a |") and "| 0.00 | 0.00 |" in cross[2]
    assert "±" not in cross[2]
    train_md = (tmp_path / "report" / "training.md").read_text().splitlines()
    # 4 episodes, 400 steps, 2 collisions at 10 km/h in the first (100 steps, 100 m):
    # CR 0.25, CS 20/400 = 0.05; the paper's ICT 100 (steps to the first collision
    # episode's end), DCF 1000/100 m = 10 per km, TCF 1000/100 steps = 10; CS_events: the
    # two collisions' 10 km/h
    assert train_md[0] == "| model | AS | RC | TD | CS | CR | ICT | DCF | TCF | CS_events |"
    assert train_md[2] == (
        "| drivevlm-sac | 20.00 | 1.00 | 250.00 | 0.05 | 0.25 | 100.00 | 10.00 | 10.00 | 10.00 |"
    )
    assert len(train_md) == 3  # the no-reward-after-collision run has Table 4 to itself
    nrac_md = (tmp_path / "report" / "training_nrac.md").read_text().splitlines()
    assert nrac_md[0] == "| model | AS | RC | TD | CR | ICT | ExtCR | ExtCol |"
    # its log keeps the first episode's road-user collision (ExtCol 1) with AC 0: CR over
    # vehicle collisions 0, ExtCR 1/4, ExtCol 1; ICT n/a without a collision episode
    assert nrac_md[2] == "| drivevlm-sac-nrac | 20.00 | 1.00 | 250.00 | 0.00 | n/a | 0.25 | 1.00 |"
    assert (tmp_path / "report" / "training_curves.png").exists()
    empty = tmp_path / "nothing"
    empty.mkdir()
    res = CliRunner().invoke(app, ["report", str(empty)])
    assert res.exit_code == 2 and "no training runs" in res.output


@pytest.mark.parametrize("name", ["test_tables.ipynb", "training_curves.ipynb"])
def test_the_analysis_notebooks_execute(tmp_path, name, monkeypatch):
    _hand_made_results(tmp_path)
    monkeypatch.setenv("DRIVEVLM_RESULTS", str(tmp_path))
    nb = nbformat.read(ANALYSIS / name, as_version=4)
    NotebookClient(
        nb, timeout=120, kernel_name="python3", resources={"metadata": {"path": str(ANALYSIS)}}
    ).execute()
    outputs = [o for c in nb.cells if c.cell_type == "code" for o in c.get("outputs", [])]
    assert not [o for o in outputs if o.get("output_type") == "error"]
    text = json.dumps([o.get("data", o.get("text", "")) for o in outputs], ensure_ascii=False)
    assert ("15.00 ± 7.07" in text) if name == "test_tables.ipynb" else ("drivevlm-sac" in text)
    assert os.environ["DRIVEVLM_RESULTS"] == str(tmp_path)


def test_a_runs_termination_settings_stay_with_its_training(tmp_path):
    """Evaluation takes a run's observation settings but the protocol's termination."""
    from drivevlm_sumo.evaluation.evaluate import model_info

    run = tmp_path / "run"
    run.mkdir()
    (run / "model.zip").write_bytes(b"")
    env_kwargs = {"bev": {"size": 64}, "termination": {"stuck_time_s": 15.0}}
    write_run(run, {"algo": "sac", "env_kwargs": env_kwargs})
    assert model_info(str(run))["env_kwargs"] == {"bev": {"size": 64}}


def test_curves_are_nan_without_a_warning_where_no_run_has_collided_yet(tmp_path):
    import warnings

    from drivevlm_sumo.report import model_curves, training_runs

    _hand_made_results(tmp_path)
    src = tmp_path / "train" / "drivevlm_sac_s0" / "training_episodes.csv"
    late = pd.read_csv(src)  # the first collision in the third episode of both seeds
    late = late.assign(AC=[0, 0, 2, 0], collided=[False, False, True, False])
    late = late.assign(CS=[math.nan, math.nan, 10.0, math.nan])
    late.to_csv(src, index=False)
    seed1 = tmp_path / "train" / "drivevlm_sac_s1"
    seed1.mkdir()
    write_run(seed1, {"reward": "drivevlm", "algo": "sac", "seed": 1})
    late.to_csv(seed1 / "training_episodes.csv", index=False)
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        both = model_curves(training_runs(tmp_path), points=4)["drivevlm-sac"]
    assert np.isnan(both["ICT"].iloc[0]) and np.isfinite(both["ICT"].iloc[-1])
    assert list(both["CR"]) == pytest.approx([0.0, 0.0, 1 / 3, 0.25])


def test_the_autopilots_warmup_episodes_are_left_out_of_the_training_figures(tmp_path):
    from drivevlm_sumo.report import load_training_log, training_table, warmup_env_steps

    run = tmp_path / "train" / "qs"
    run.mkdir(parents=True)
    cfg = {"reward": "drivevlm", "algo": "sac", "profile": "cpu", "warmup_policy": "autopilot"}
    cfg["algo_kwargs"] = {"learning_starts": 300}
    write_run(run, cfg)
    # the autopilot's two episodes (steps 0-300), one begun at 250 under it, two of the learner's
    log = pd.DataFrame(
        {
            "total_steps": [150, 250, 400, 500, 650],
            "AS": [20.0, 20.0, 30.0, 4.0, 6.0],
            "TD": [80.0, 80.0, 100.0, 10.0, 30.0],
            "RC": [0.2, 0.2, 0.25, 0.05, 0.1],
            "CS": [math.nan] * 5,
            "AC": [0] * 5,
            "collided": [False] * 5,
            "ExtCol": [0] * 5,
            "steps": [150, 100, 150, 100, 150],
            "termination_reason": ["stuck", "stuck", "stuck", "off_lane", "off_lane"],
        }
    )
    log.to_csv(run / "training_episodes.csv", index=False)
    assert warmup_env_steps(cfg) == 300
    assert warmup_env_steps({**cfg, "action_repeat": 3}) == 900
    assert warmup_env_steps({**cfg, "algo_kwargs": {}}) == 2000  # the CPU profile's default
    assert warmup_env_steps({**cfg, "warmup_policy": "random"}) == 0
    assert list(load_training_log(run)[1]["total_steps"]) == [500, 650]
    row = training_table(tmp_path).iloc[0]
    assert row["TD"] == pytest.approx(20.0) and row["AS"] == pytest.approx(5.0)
    (run / "run.json").write_text(json.dumps({**cfg, "warmup_policy": "random"}))
    assert len(load_training_log(run)[1]) == 5


def test_the_report_marks_a_model_trained_with_other_code(tmp_path):
    """Three training runs, two with one env and reward code hash and the third (model
    b's) with another reward code: b is marked in the training and the test table, with
    the note; a's runs are not. A run without the record is not judged."""
    from drivevlm_sumo.report import report

    rows, codes = [], {"a_s0": "r1", "a_s1": "r1", "b_s0": "r2"}
    for run, reward_code in codes.items():
        folder = tmp_path / "train" / run
        folder.mkdir(parents=True)
        prov = {"code_sha256": {"env": "e1", "reward": reward_code}}
        name = run.split("_")[0]
        write_run(folder, {"name": name, "provenance": prov})
        pd.DataFrame(
            {"total_steps": [100, 200], "AS": [10.0, 12.0], "TD": [50.0, 60.0], "RC": [0.5, 1.0],
             "CS": [math.nan, math.nan], "AC": [0, 0], "collided": [False, False],
             "ExtCol": [0, 0], "steps": [100, 100]}
        ).to_csv(folder / "training_episodes.csv", index=False)  # fmt: skip
        rows.append(
            {"run": run, "model": name, "policy": "trained", "seed": 0, "protocol": "test",
             "town": "town02", "density": "regular", "AS": 10.0, "TD": 100.0, "RC": 1.0,
             "CS": math.nan, "AC": 0, "SR": True, "collided": False, "ExtCol": 0,
             "steps": 100}
        )  # fmt: skip
    old = tmp_path / "train" / "c_s0"  # no provenance: not judged
    old.mkdir()
    write_run(old, {"name": "c"})
    pd.read_csv(tmp_path / "train" / "a_s0" / "training_episodes.csv").to_csv(
        old / "training_episodes.csv", index=False
    )
    (tmp_path / "sweep").mkdir()
    pd.DataFrame(rows).to_parquet(tmp_path / "sweep" / "episodes.parquet")
    report(tmp_path)
    for table in ("training", "test"):
        lines = (tmp_path / "report" / f"{table}.md").read_text().splitlines()
        models = [line.split("|")[1].strip() for line in lines[2:] if line.startswith("|")]
        assert models == (["a", "b †", "c"] if table == "training" else ["a", "b †"]), table
        assert lines[-1].startswith("† trained with other env or reward code")
        csv = pd.read_csv(tmp_path / "report" / f"{table}.csv")
        assert dict(zip(csv["model"], csv["code_differs"], strict=True)) == (
            {"a": False, "b": True, "c": False} if table == "training" else {"a": False, "b": True}
        )
    # the same code everywhere: no mark, no note
    prov = {"code_sha256": {"env": "e1", "reward": "r1"}}
    (tmp_path / "train" / "b_s0" / "run.json").write_text(
        json.dumps({"name": "b", "provenance": prov})
    )
    report(tmp_path)
    text = (tmp_path / "report" / "test.md").read_text()
    assert "†" not in text
