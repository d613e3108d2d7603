"""The command line: drive writes the tables of schema.py; bad names are refused clearly."""

from __future__ import annotations

import json
import os

import pandas as pd
import pytest
from typer.testing import CliRunner

from drivevlm_sumo import schema
from drivevlm_sumo.cli import app
from drivevlm_sumo.quickstart import QUICKSTART_SCENARIO, cap_kernels
from drivevlm_sumo.training.config import load_scenario

STEP_COLUMNS = set(schema.STEP_COLUMNS)
EPISODE_COLUMNS = set(schema.EPISODE_COLUMNS)


def test_drive_writes_steps_and_episodes(tmp_path):
    res = CliRunner().invoke(
        app,
        [
            "drive",
            "--policy",
            "stationary",
            "--town",
            "town01",
            "--density",
            "empty",
            "--episodes",
            "2",
            "--max-steps",
            "40",
            "--out",
            str(tmp_path),
            "--no-progress",
        ],
    )
    assert res.exit_code == 0, res.output
    steps = pd.read_parquet(tmp_path / "steps.parquet")
    eps = pd.read_parquet(tmp_path / "episodes.parquet")
    assert STEP_COLUMNS <= set(steps.columns)
    assert EPISODE_COLUMNS <= set(eps.columns)
    assert len(steps) == 80 and list(eps["steps"]) == [40, 40]
    assert list(eps["termination_reason"]) == ["time_limit", "time_limit"]
    assert (eps["TD"] == 0).all() and (eps["AS"] == 0).all()
    assert list(eps["seed"]) == [0, 1] and set(eps["town"]) == {"town01"}


def test_drive_test_routes_record_the_route_index(tmp_path):
    res = CliRunner().invoke(
        app,
        [
            "drive",
            "--policy",
            "random",
            "--density",
            "empty",
            "--episodes",
            "2",
            "--routes",
            "test",
            "--max-steps",
            "30",
            "--out",
            str(tmp_path),
        ],
    )
    assert res.exit_code == 0, res.output
    eps = pd.read_parquet(tmp_path / "episodes.parquet")
    assert list(eps["route"]) == [0, 1]


def test_unknown_policy_and_density_are_named(tmp_path):
    res = CliRunner().invoke(app, ["drive", "--policy", "expert", "--out", str(tmp_path)])
    assert res.exit_code == 2
    assert "unknown policy 'expert'" in res.output and "autopilot" in res.output
    res = CliRunner().invoke(
        app, ["drive", "--density", "rush", "--episodes", "1", "--out", str(tmp_path)]
    )
    assert "unknown density 'rush'" in res.output


def test_train_names_a_bad_action_repeat(tmp_path):
    out = tmp_path / "run"
    res = CliRunner().invoke(app, ["train", "--action-repeat", "0", "--out", str(out)])
    assert res.exit_code == 2 and "action_repeat=0 must be a positive integer" in res.output
    assert not out.exists()
    res = CliRunner().invoke(app, ["train", "--restarts", "-1", "--out", str(out)])
    assert res.exit_code == 2 and "--restarts -1 must be 0 or more" in res.output
    assert not out.exists()


def test_drive_with_a_reward_logs_it_and_its_terms(tmp_path):
    res = CliRunner().invoke(
        app,
        [
            "drive",
            "--policy",
            "autopilot",
            "--density",
            "regular",
            "--episodes",
            "1",
            "--max-steps",
            "30",
            "--reward",
            "drivevlm",
            "--out",
            str(tmp_path),
        ],
    )
    assert res.exit_code == 0, res.output
    steps = pd.read_parquet(tmp_path / "steps.parquet")
    assert {
        "reward",
        "r_static",
        "r_dynamic",
        "gate",
        "goal_dyn",
        "r_combined",
        "r_norm",
        "f_speed",
        "f_center",
        "f_angle",
        "f_stability",
        "r_final",
    } <= set(steps.columns)
    assert (steps["reward"] == steps["r_final"]).all()
    out = tmp_path / "rewards.png"
    res = CliRunner().invoke(
        app, ["plot-rewards", str(tmp_path / "steps.parquet"), "--out", str(out)]
    )
    assert res.exit_code == 0, res.output
    assert out.stat().st_size > 10_000
    res = CliRunner().invoke(
        app, ["plot-rewards", str(tmp_path / "steps.parquet"), "--episode", "5", "--out", str(out)]
    )
    assert res.exit_code == 2 and "episode 5 is not in the table" in res.output


def test_the_quick_start_caps_onednn_unless_a_cap_is_set(monkeypatch):
    """The README's table was made with AVX2 convolutions: the quick start caps oneDNN
    there, and leaves a user's own cap (ALL: the CPU's widest) alone."""
    monkeypatch.delenv("ONEDNN_MAX_CPU_ISA", raising=False)
    assert cap_kernels() == "AVX2" and os.environ["ONEDNN_MAX_CPU_ISA"] == "AVX2"
    monkeypatch.setenv("ONEDNN_MAX_CPU_ISA", "ALL")
    assert cap_kernels() == "ALL" and os.environ["ONEDNN_MAX_CPU_ISA"] == "ALL"


@pytest.mark.slow
def test_quickstart_trains_evaluates_and_reports(tmp_path):
    out = tmp_path / "qs"
    args = ["quickstart", "--out", str(out), "--total-steps", "200", "--routes", "1"]
    args += ["--max-episode-steps", "50"]  # training episodes end, so the log has rows
    args += ["--warmup-steps", "60"]  # the autopilot's first 60, then the learner's
    args += ["--select-episodes", "1", "--select-max-steps", "30"]
    res = CliRunner().invoke(app, [*args, "--max-steps", "40", "--no-progress"])
    assert res.exit_code == 0, res.output
    assert "| autopilot |" in res.output and "| drivevlm-sac (quick start) |" in res.output
    assert (out / "train" / "drivevlm_sac" / "model.zip").exists()
    # the checkpoint chosen on a validation route is the one evaluated
    best = json.loads((out / "train" / "drivevlm_sac" / "best" / "run.json").read_text())
    assert best["selected"]["validation"] == {
        "routes": "random",
        "episodes": 1,
        "max_steps": 30,
        "seed": 900_000,
        "min_steps": 0,
    }
    trained = pd.read_parquet(out / "eval" / "trained" / "episodes.parquet")
    assert (trained["run"] == "drivevlm_sac").all()  # the chosen checkpoint, named after its run
    run = json.loads((out / "train" / "drivevlm_sac" / "run.json").read_text())
    assert run["profile"] == "cpu" and run["total_steps"] == 200  # scenarios/quickstart.yaml
    assert run["warmup_policy"] == "autopilot" and run["algo_kwargs"]["learning_starts"] == 60
    packaged = load_scenario(QUICKSTART_SCENARIO)
    assert (
        packaged.warmup_policy == "autopilot"
        and packaged.algo_settings()["learning_starts"] == 6000
    )
    for name in ("trained", "autopilot"):
        eps = pd.read_parquet(out / "eval" / name / "episodes.parquet")
        assert list(eps["route"]) == [0] and eps["steps"].iloc[0] <= 40
    report = (out / "report" / "report.md").read_text()
    assert "## Training" in report and "## test" in report
    assert (out / "report" / "training_curves.png").exists()


def test_progress_reaches_a_log_as_plain_lines(tmp_path):
    """Output that is not a terminal (CliRunner's, a file, a pipe) gets plain progress
    lines with done, rate and ETA instead of a live bar."""
    res = CliRunner().invoke(
        app,
        ["drive", "--episodes", "2", "--max-steps", "10", "--out", str(tmp_path / "d")],
    )
    assert res.exit_code == 0, res.output
    line = next(x for x in res.output.splitlines() if x.startswith("autopilot on town02: 2/2"))
    assert "steps/s" in line and "elapsed" in line and "ETA" in line


def test_a_task_past_its_total_shows_no_negative_eta():
    """PPO's last rollout overshoots the run's total (150 528 of 150 000): ETA 0:00:00."""
    import io

    from drivevlm_sumo.progress import PlainProgress

    stream = io.StringIO()
    bar = PlainProgress("", every_s=0.0, stream=stream)
    task = bar.add_task("training", total=150_000)
    bar.update(task, completed=0)
    bar.tasks[task].start -= 1_000.0  # 1 000 s of training: the overshoot's 3.5 s
    bar.update(task, completed=150_528)
    assert stream.getvalue().splitlines()[-1].endswith("ETA 0:00:00")
