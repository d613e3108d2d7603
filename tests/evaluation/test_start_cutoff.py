"""The public VLM-RL reference's evaluation cut-off (eval.py: an episode ends at step 150
when the ego is still before its first route waypoint) as an evaluation option, on real
SUMO runs of town02's test routes."""

from __future__ import annotations

import pytest
from typer.testing import CliRunner

from drivevlm_sumo.cli import app
from drivevlm_sumo.errors import ConfigError
from drivevlm_sumo.evaluation.evaluate import evaluate
from drivevlm_sumo.evaluation.runner import DriveJob, job_inputs, run_job


def job(policy: str, **kw) -> DriveJob:
    return DriveJob(policy=policy, town="town02", density="empty", episodes=1, seed=0,
                    routes="test", max_steps=80, **kw)  # fmt: skip


def test_a_policy_that_never_starts_ends_at_the_cutoff_one_that_drives_does_not():
    steps, eps = run_job(job("stationary", start_cutoff_steps=30), progress=False)
    assert len(steps) == 30 and steps["step"].iloc[-1] == 30
    assert eps["termination_reason"].iloc[0] == "not_started" and not eps["SR"].iloc[0]
    # without the option the same episode runs to its step limit
    steps, eps = run_job(job("stationary"), progress=False)
    assert len(steps) == 80 and eps["termination_reason"].iloc[0] == "time_limit"
    # the autopilot has driven more than a metre by step 30: no cut-off
    steps, eps = run_job(job("autopilot", start_cutoff_steps=30), progress=False)
    assert steps["distance_m"].iloc[29] > 1.0
    assert len(steps) == 80 and eps["termination_reason"].iloc[0] != "not_started"


def test_the_cutoff_is_checked_and_part_of_a_jobs_inputs(tmp_path):
    for bad in (0, -5, True, 2.5):
        with pytest.raises(ConfigError, match="start cut-off"):
            run_job(job("stationary", start_cutoff_steps=bad), progress=False, out=tmp_path)
    assert not tmp_path.joinpath("steps.parquet").exists()
    assert "start_cutoff_steps" not in job_inputs(job("stationary"))["job"]  # old results hold
    assert job_inputs(job("stationary", start_cutoff_steps=150))["job"]["start_cutoff_steps"] == 150
    args = ["evaluate", "--model", "stationary", "--seeds", "0", "--episodes", "1"]
    args += ["--max-steps", "40", "--density", "empty", "--start-cutoff-steps", "25"]
    res = CliRunner().invoke(app, [*args, "--out", str(tmp_path / "e")])
    assert res.exit_code == 0, res.output
    _, eps = evaluate("stationary", density="empty", seeds=(0,), out=tmp_path / "e", episodes=1,
                      max_steps=40, progress=False, start_cutoff_steps=25)  # fmt: skip
    assert eps["termination_reason"].tolist() == ["not_started"] and eps["steps"].iloc[0] == 25
