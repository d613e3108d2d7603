"""A refused command changes nothing on disk and says why in one ``error:`` line; output
stays inside ``--out`` (docs/reliability.md#what-is-trusted)."""

from __future__ import annotations

import shutil
from pathlib import Path

import pytest
from typer.testing import CliRunner

from drivevlm_sumo.cli import app
from drivevlm_sumo.resources import TOWNS_DIR

cli = CliRunner()
DRIVE = ["drive", "--episodes", "1", "--max-steps", "20", "--no-progress"]
EVALUATE = ["evaluate", "--model", "autopilot", "--seeds", "0", "--episodes", "1",
            "--max-steps", "20", "--no-progress"]  # fmt: skip


def _files(folder: Path) -> dict[str, bytes]:
    return {str(p.relative_to(folder)): p.read_bytes() for p in folder.rglob("*") if p.is_file()}


def _refused(args: list[str], message: str) -> None:
    res = cli.invoke(app, args)
    assert res.exit_code == 2, res.output
    lines = [line for line in res.output.splitlines() if line.strip()]
    assert len(lines) == 1 and lines[0].startswith("error:"), res.output
    assert message in lines[0], res.output


@pytest.fixture(scope="module")
def drove(tmp_path_factory):
    out = tmp_path_factory.mktemp("drive") / "out"
    res = cli.invoke(app, [*DRIVE, "--out", str(out)])
    assert res.exit_code == 0, res.output
    return out


def test_a_refused_drive_leaves_the_earlier_results_byte_identical(drove):
    before = _files(drove)
    assert {"steps.parquet", "episodes.parquet", "job.json"} <= set(before)
    for bad, message in (
        (["--density", '{"vehicle": -5}'], "vehicle=-5"),
        (["--max-steps", "-5"], "max steps -5"),
        (["--seed", "-1"], "seed -1"),
        (["--seed", str(2**40)], "too large"),
        (["--routes", "test", "--episodes", "11"], "11 is more than town02's 10 test routes"),
        (["--reward", "fun"], "unknown reward 'fun'"),
    ):
        _refused([*DRIVE, *bad, "--out", str(drove)], message)
        assert _files(drove) == before, bad


def test_a_refused_evaluate_leaves_the_earlier_results_byte_identical(tmp_path):
    out = tmp_path / "eval"
    res = cli.invoke(app, [*EVALUATE, "--out", str(out)])
    assert res.exit_code == 0, res.output
    before = _files(out)
    run = tmp_path / "run"
    run.mkdir()
    (run / "run.json").write_text("{not json")
    (run / "model.zip").write_bytes(b"PK")
    for bad, message in (
        (["--max-steps", "-5"], "max steps -5"),
        (["--seeds", "-1"], "seed -1 must be an integer in 0..1000000"),
        (["--seeds", "0,0"], "[0] given twice"),
        (["--seeds", "99999999999"], "0..1000000"),
        (["--episodes", "11"], "11 is more than town02's 10 test routes"),
        (["--town", "nowhere/town02.net.xml"], "does not exist"),
        (["--model", str(run)], "is not valid JSON"),
    ):
        _refused([*EVALUATE, *bad, "--out", str(out)], message)
        assert _files(out) == before, bad


def test_output_stays_inside_out_whatever_the_town_path(tmp_path):
    town = tmp_path / "x"
    shutil.copytree(TOWNS_DIR / "town02", town)
    (tmp_path / "a" / "b").mkdir(parents=True)
    sneaky = f"{tmp_path}/a/b/../../x/town02.net.xml"
    out = tmp_path / "deep" / "o"
    res = cli.invoke(app, [*EVALUATE, "--town", sneaky, "--out", str(out)])
    assert res.exit_code == 0, res.output
    written = [p for p in tmp_path.rglob("*") if p.is_file() and not p.is_relative_to(town)]
    assert written and all(p.resolve().is_relative_to(out.resolve()) for p in written)
    (cell,) = (out / "cells").iterdir()
    assert ".." not in cell.name and "/" not in cell.name


def test_an_out_that_is_a_file_or_too_long_is_refused(tmp_path):
    afile = tmp_path / "f"
    afile.write_text("keep")
    _refused([*DRIVE, "--out", str(afile)], "is a file, not a folder")
    _refused([*DRIVE, "--out", str(tmp_path / ("x" * 300))], "too long")
    _refused([*EVALUATE, "--out", str(afile / "below")], "which is a file")
    assert afile.read_text() == "keep"
