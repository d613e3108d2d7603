"""Nothing lost, nothing silently wrong: failures exit non-zero, failed results are never
reused, episodes are on disk as they finish and a re-run resumes after them."""

from __future__ import annotations

import os
import signal
import subprocess
import sys
import time

import pandas as pd
import pytest
from typer.testing import CliRunner

from drivevlm_sumo.cli import app
from drivevlm_sumo.evaluation import runner
from drivevlm_sumo.evaluation.runner import DriveJob, run_job
from drivevlm_sumo.policies import make_policy

cli = CliRunner()


def test_a_bad_setting_is_one_line_and_exit_2_not_a_table_of_errors(tmp_path):
    for args in (
        ["drive", "--town", "town09", "--out", str(tmp_path / "a")],
        ["drive", "--density", "foggy", "--out", str(tmp_path / "b")],
        ["drive", "--reward", "bogus", "--out", str(tmp_path / "c")],
        ["evaluate", "--model", "autopilot", "--town", "town09", "--out", str(tmp_path / "d")],
    ):
        res = cli.invoke(app, args)
        assert res.exit_code == 2, (args, res.output)
        assert "error:" in res.output and "Traceback" not in res.output
        assert not (tmp_path / args[-1] / "episodes.parquet").exists()


def test_a_truncated_model_is_named_and_nothing_is_evaluated(tmp_path):
    run = tmp_path / "run"
    run.mkdir()
    (run / "model.zip").write_bytes(b"PK\x03\x04 not a whole zip")
    res = cli.invoke(app, ["evaluate", "--model", str(run), "--out", str(tmp_path / "e")])
    assert res.exit_code == 2
    assert "model.zip" in res.output and "convert" in res.output  # not read untrusted
    res = cli.invoke(app, ["convert", str(run)])
    assert res.exit_code == 2 and "no run.json" in res.output
    (run / "run.json").write_text('{"algo": "sac"}')
    res = cli.invoke(app, ["convert", str(run)])
    assert res.exit_code == 2 and "cannot be loaded as an SB3 model" in res.output
    res = cli.invoke(
        app, ["evaluate", "--model", str(run), "--trust", "--out", str(tmp_path / "e")]
    )
    assert res.exit_code == 2 and "cannot be loaded" in res.output
    # a deployment policy whose weights file is torn
    (run / "policy.json").write_text('{"format": "drivevlm-sumo-policy", "version": 1}')
    (run / "policy.safetensors").write_bytes(b"\x10torn")
    res = cli.invoke(app, ["evaluate", "--model", str(run), "--out", str(tmp_path / "e")])
    assert res.exit_code == 2 and "policy" in res.output


def test_failed_episodes_exit_1_are_kept_marked_and_redone_on_the_next_run(tmp_path, monkeypatch):
    job = DriveJob(policy="autopilot", town="town02", episodes=3, max_steps=40)
    out = tmp_path / "drive"

    def failing(name, env, seed=0, **kw):  # a policy that breaks down in the second episode
        act = make_policy(name, env, seed, **kw)
        if seed == 1:

            def broken(e):
                if e.unwrapped.step_count == 10:
                    raise RuntimeError("the policy broke down")
                return act(e)

            return broken
        return act

    monkeypatch.setattr(runner, "make_policy", failing)
    _, eps = run_job(job, progress=False, out=out)
    assert list(eps["termination_reason"] == "error") == [False, True, False]
    assert "the policy broke down" in eps["error"].iloc[1]
    first = pd.read_parquet(out / "steps.parquet")
    assert sorted(first["episode"].unique()) == [0, 1, 2]
    assert runner.failures(eps) == ["episode 1: RuntimeError: the policy broke down"]

    monkeypatch.setattr(runner, "make_policy", make_policy)
    driven = []
    real_make = runner.gym.make

    def counting(*args, **kwargs):
        driven.append(kwargs.get("route"))
        return real_make(*args, **kwargs)

    monkeypatch.setattr(runner.gym, "make", counting)
    _, again = run_job(job, progress=False, out=out)
    assert len(driven) == 1  # only the failed episode is driven again
    assert not (again["termination_reason"] == "error").any()
    steps = pd.read_parquet(out / "steps.parquet")
    kept = steps[steps["episode"] == 0].reset_index(drop=True)
    pd.testing.assert_frame_equal(kept, first[first["episode"] == 0].reset_index(drop=True))

    # other inputs (here the step limit): nothing of the earlier run is reused
    driven.clear()
    _, other = run_job(DriveJob(town="town02", episodes=2, max_steps=30), progress=False, out=out)
    assert len(driven) == 2 and len(other) == 2
    assert pd.read_parquet(out / "episodes.parquet")["steps"].max() <= 30


@pytest.mark.slow
def test_drive_killed_mid_run_keeps_its_finished_episodes_and_resumes(tmp_path):
    out = tmp_path / "drive"
    cmd = [
        sys.executable,
        "-m",
        "drivevlm_sumo.cli",
        "drive",
        "--episodes",
        "8",
        "--max-steps",
        "600",
        "--out",
        str(out),
    ]
    proc = subprocess.Popen(cmd, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    deadline = time.time() + 240
    while time.time() < deadline:
        if (out / "episodes.parquet").exists() and len(
            pd.read_parquet(out / "episodes.parquet")
        ) >= 2:
            break
        time.sleep(0.2)
    os.kill(proc.pid, signal.SIGKILL)
    proc.wait()
    before = pd.read_parquet(out / "episodes.parquet")
    assert 2 <= len(before) < 8
    res = subprocess.run(cmd, capture_output=True, text=True, timeout=600)
    assert res.returncode == 0, res.stderr[-2000:]
    after = pd.read_parquet(out / "episodes.parquet")
    assert list(after["episode"]) == list(range(8))
    shared = ["episode", "steps", "TD", "AS", "termination_reason"]
    pd.testing.assert_frame_equal(
        after[shared].iloc[: len(before)].reset_index(drop=True),
        before[shared].reset_index(drop=True),
    )
