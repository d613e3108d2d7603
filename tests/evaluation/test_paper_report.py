"""The report's side-by-side tables with the paper's numbers, its ablation, cross-town and
density tables, per-run tables and cost table, on hand-made results folders; and the
report on the study's committed results (results/paper)."""

from __future__ import annotations

import json
import math
from pathlib import Path

import pandas as pd
import pytest

from drivevlm_sumo.evaluation.paper import (
    beside_paper,
    headline_models,
    paper_condition,
    paper_numbers,
)
from drivevlm_sumo.report import report
from drivevlm_sumo.resources import PACKAGE_DIR

RESULTS = PACKAGE_DIR.parent / "results" / "paper"


def _run(root: Path, run: str, cfg: dict, train_s: float = 3.0, steps: int = 150) -> None:
    """A finished sweep run: run.json, policy.json, a training log, a progress log and the cell's
    status (its seconds: training plus 7 s of selection)."""
    folder = root / "train" / run
    folder.mkdir(parents=True)
    (folder / "run.json").write_text(json.dumps({**cfg, "provenance": {"cpu": "Test CPU, 2 CPUs"}}))
    (folder / "policy.json").write_text("{}")  # training writes it last
    pd.DataFrame(
        {"total_steps": [50, 100, 150], "AS": [10.0, 12.0, 14.0], "TD": [50.0, 60.0, 70.0],
         "RC": [0.5, 1.0, 1.5], "CS": [math.nan] * 3, "AC": [0, 0, 0],
         "collided": [False] * 3, "ExtCol": [0] * 3, "steps": [50, 50, 50]}
    ).to_csv(folder / "training_episodes.csv", index=False)  # fmt: skip
    progress = {  # SB3's last row may lack the clock: the rate is the last timed row's
        "time/total_timesteps": [steps / 2, steps, steps],
        "time/time_elapsed": [1.0, train_s, math.nan],
    }
    pd.DataFrame(progress).to_csv(folder / "progress.csv", index=False)
    cell = root / "cells" / f"train__{run}"
    cell.mkdir(parents=True)
    status = {"kind": "train", "status": "done", "spec": {"run": run}, "seconds": train_s + 7}
    (cell / "status.json").write_text(json.dumps(status))


def _episode(run: str, model: str, protocol: str, sr: bool, town: str = "town02", **kw) -> dict:
    return {
        "run": run, "model": model, "policy": "trained", "seed": 0, "protocol": protocol,
        "town": town, "density": kw.get("density", "regular"), "AS": kw.get("AS", 10.0),
        "TD": 100.0, "RC": 1.0, "CS": math.nan, "AC": 0, "SR": sr, "collided": False,
        "ExtCol": 0, "steps": 100,
    }  # fmt: skip


def _hand_made(root: Path) -> None:
    runs = {
        "chen_sac_s0": {"reward": "chen", "algo": "sac", "seed": 0},
        "chen_sac_s1": {"reward": "chen", "algo": "sac", "seed": 1},
        "drivevlm_sac_s0": {"reward": "drivevlm", "algo": "sac", "seed": 0},
        "drivevlm_sac_s1": {"reward": "drivevlm", "algo": "sac", "seed": 1},
        "drivevlm_sac_no_gating_s0": {
            "reward": "drivevlm", "algo": "sac", "seed": 0, "name": "drivevlm-sac-no-gating"
        },
    }  # fmt: skip
    for run, cfg in runs.items():
        _run(root, run, cfg)
    rows = [
        # test: chen SR 1 and 0 (mean 0.5), drivevlm 1 and 1
        _episode("chen_sac_s0", "chen-sac", "test", True, AS=20.0),
        _episode("chen_sac_s1", "chen-sac", "test", False, AS=30.0),
        _episode("drivevlm_sac_s0", "drivevlm-sac", "test", True, AS=12.0),
        _episode("drivevlm_sac_s1", "drivevlm-sac", "test", True, AS=16.0),
        # cross-town: town01 for both methods
        _episode("chen_sac_s0", "chen-sac", "cross_town", False, town="town01"),
        _episode("drivevlm_sac_s0", "drivevlm-sac", "cross_town", True, town="town01"),
        # the ablation of seed 0
        _episode("drivevlm_sac_no_gating_s0", "drivevlm-sac-no-gating", "ablation", False),
    ]
    (root / "sweep").mkdir()
    pd.DataFrame(rows).to_parquet(root / "sweep" / "episodes.parquet")
    for i, (run, seconds) in enumerate([("chen_sac_s0", 2.0), ("chen_sac_s0", 3.0)]):
        cell = root / "cells" / f"eval__{i}"
        cell.mkdir(parents=True)
        spec = {"model": f"train/{run}/best"}
        status = {"kind": "evaluate", "status": "done", "spec": spec, "seconds": seconds}
        (cell / "status.json").write_text(json.dumps(status))


def test_the_paper_numbers_hold_every_table_and_name_its_towns_and_densities():
    """The shipped CSV: the paper's Table 2 value for Chen-SAC's AS (25.06 +- 0.20, the
    paper's line 654) and the town and density labels as the paper prints them."""
    numbers = paper_numbers()
    chen = numbers[
        (numbers["table_label"] == "tab:carla_train")
        & (numbers["method"] == "Chen-SAC")
        & (numbers["metric"] == "AS")
    ]
    assert (float(chen["mean"].iloc[0]), float(chen["std"].iloc[0])) == (25.06, 0.20)
    assert paper_condition("town", "town02") == "Town 2"
    assert paper_condition("density", "regular") == "Regular"
    towns = set(numbers[numbers["table_label"] == "tab:crosstown"]["condition"])
    assert {paper_condition("town", f"town0{i}") for i in range(1, 6)} == towns


def test_the_report_puts_each_table_beside_the_papers(tmp_path):
    """Test, cross-town and ablation tables with this testbed's means and the paper's
    numbers: Chen-SAC's test AS is the mean of its two seeds (25) beside the paper's 24.32
    (line 944); the cross-town table gains town02 from the test protocol; the ablation
    compares with the full method's seed-0 run only; per-run tables hold one row a run."""
    _hand_made(tmp_path)
    report(tmp_path)
    out = tmp_path / "report"
    test = pd.read_csv(out / "test_vs_paper.csv").set_index("model")
    assert test.loc["chen-sac", "AS"] == pytest.approx(25.0)
    assert test.loc["chen-sac", "SR"] == pytest.approx(0.5)
    assert test.loc["chen-sac", "SR_std"] == pytest.approx(math.sqrt(0.5))
    assert (test.loc["chen-sac", "AS_paper"], test.loc["chen-sac", "AS_paper_std"]) == (24.32, 0.46)
    assert test.loc["chen-sac", "paper_method"] == "Chen-SAC"
    assert test.loc["chen-sac", "group"] == "Expert-designed Reward Methods"
    assert list(test.index) == ["chen-sac", "drivevlm-sac"]  # the paper's order
    md = (out / "test_vs_paper.md").read_text()
    assert (
        "| Expert-designed Reward Methods | chen-sac | Chen-SAC | 2 | 25.00 ± 7.07 | 24.32 ± 0.46 |"
        in md
    )

    cross = pd.read_csv(out / "cross_town.csv")
    assert sorted(zip(cross["town"], cross["model"], cross["seeds"], strict=True)) == [
        ("town01", "chen-sac", 1),
        ("town01", "drivevlm-sac", 1),
        ("town02", "chen-sac", 2),  # the test protocol's town, both seeds
        ("town02", "drivevlm-sac", 2),
    ]
    beside = pd.read_csv(out / "cross_town_vs_paper.csv").set_index(["town", "model"])
    assert beside.loc[("town01", "drivevlm-sac"), "AS_paper"] == 13.98  # line 1287
    assert beside.loc[("town02", "drivevlm-sac"), "SR"] == 1.0
    assert math.isnan(beside.loc[("town01", "chen-sac"), "AS_paper"])  # not in the paper's table

    ablation = pd.read_csv(out / "ablation_vs_paper.csv").set_index("model")
    assert ablation.loc["drivevlm-sac", "seeds"] == 1  # seed 0 only, as the ablation's
    assert ablation.loc["drivevlm-sac", "AS"] == 12.0
    assert ablation.loc["drivevlm-sac", "paper_method"] == "DriveVLM-RL (Full)"
    assert ablation.loc["drivevlm-sac-no-gating", "SR_paper"] == 0.30
    assert list(ablation.index) == ["drivevlm-sac-no-gating", "drivevlm-sac"]

    per_run = pd.read_csv(out / "test_per_run.csv")
    assert dict(zip(per_run["run"], per_run["AS"], strict=True)) == {
        "chen_sac_s0": 20.0, "chen_sac_s1": 30.0, "drivevlm_sac_s0": 12.0, "drivevlm_sac_s1": 16.0
    }  # fmt: skip
    training = pd.read_csv(out / "training_vs_paper.csv").set_index("model")
    assert training.loc["chen-sac", "AS_paper"] == 25.06
    assert (out / "curves_expert_summation.png").is_file()  # Chen-SAC beside DriveVLM-RL
    assert not (out / "curves_llm.png").exists()  # no Revolve run


def test_the_cost_table_sums_training_selection_and_tests(tmp_path):
    """Chen-SAC seed 0: 150 env steps in 3 s of training (50 env steps/s), 7 s more in its
    cell (the selection), 2 + 3 s of tests; CPU hours are the sum over one core. Seed 1
    crashed once and resumed at step 100, its clock starting again: 2 s, then 1.5 s more.
    DriveVLM-RL seed 0's sweep was stopped in its selection and run again: the cell's 2 s
    are its last attempt, the selection alone (less than its 3 s of training). The
    ablation run's cell timed its own selection: 4 s, whatever its whole cell took."""
    _hand_made(tmp_path)
    rerun = tmp_path / "cells" / "train__drivevlm_sac_s0" / "status.json"
    rerun.write_text(json.dumps({**json.loads(rerun.read_text()), "seconds": 2.0}))
    timed = tmp_path / "cells" / "train__drivevlm_sac_no_gating_s0" / "status.json"
    kept = json.loads(timed.read_text())
    timed.write_text(json.dumps({**kept, "train_seconds": 3.0, "select_seconds": 4.0}))
    resumed = tmp_path / "train" / "chen_sac_s1"
    pd.DataFrame(
        {"time/total_timesteps": [50, 100, 150], "time/time_elapsed": [1.0, 2.0, 1.5]}
    ).to_csv(resumed / "progress.csv", index=False)
    crash = [{"how": "SIGSEGV", "resumes_from_step": 100}]
    (resumed / "crashes.json").write_text(json.dumps(crash))
    report(tmp_path)
    cost = pd.read_csv(tmp_path / "report" / "cost.csv").set_index("run")
    row = cost.loc["chen_sac_s0"]
    assert (row["env_steps"], row["train_s"], row["env_steps_per_s"]) == (150, 3.0, 50.0)
    assert (row["select_s"], row["eval_s"]) == (7.0, 5.0)
    assert row["cpu_hours"] == pytest.approx(15.0 / 3600)
    assert row["machine"] == "Test CPU, 2 CPUs"
    assert math.isnan(cost.loc["chen_sac_s1", "eval_s"])  # no test cell of its own
    assert cost.loc["chen_sac_s1", "train_s"] == pytest.approx(3.5)
    assert cost.loc["chen_sac_s1", "env_steps_per_s"] == pytest.approx(150 / 3.5)
    assert cost.loc["drivevlm_sac_s0", "select_s"] == 2.0
    assert cost.loc["drivevlm_sac_s1", "select_s"] == 7.0
    assert cost.loc["drivevlm_sac_no_gating_s0", "select_s"] == 4.0
    assert list(cost["crashes"]) == [0, 1, 0, 0, 0]
    md = (tmp_path / "report" / "cost.md").read_text()
    assert "| **all** | 5 runs | 750 |" in md and "| 1 | |" in md


def test_the_cross_town_models_are_the_method_vlm_rl_and_the_two_best_baselines():
    test = pd.DataFrame(
        {"model": ["a", "b", "c", "drivevlm-sac", "vlm_rl-sac"], "SR": [0.4, 0.6, 0.6, 0.1, 0.2],
         "AC": [0.1, 0.3, 0.2, 0.0, 0.0]}
    )  # fmt: skip
    assert headline_models(test) == ["drivevlm-sac", "vlm_rl-sac", "c", "b"]  # tie: lower AC


def test_a_row_the_paper_lacks_goes_last_with_no_numbers():
    table = pd.DataFrame({"model": ["mine-sac", "tirl-sac"], "AS": [1.0, 2.0], "AS_std": [0, 0]})
    both = beside_paper(table, "test", ("model",), ("AS",))
    assert list(both["model"]) == ["tirl-sac", "mine-sac"]
    assert math.isnan(both.iloc[1]["AS_paper"]) and pd.isna(both.iloc[1]["paper_method"])


@pytest.mark.skipif(not (RESULTS / "table2").is_dir(), reason="no committed study results")
def test_the_report_rebuilds_the_studys_tables_from_the_committed_files(tmp_path):
    """``report results/paper`` on the committed files alone: every committed training run
    is a row of the training table (its seeds counted), every run with committed test
    episodes a replicate in the test table, each row beside its paper row."""
    report(RESULTS, tmp_path)
    # finished runs (training writes policy.json last): a run still training is left out
    runs = sorted(p.parent for p in RESULTS.glob("*/train/*/policy.json"))
    models: dict[str, int] = {}
    for run in runs:
        cfg = json.loads((run / "run.json").read_text())
        if not cfg.get("reward_config", {}).get("no_reward_after_collision"):
            name = cfg.get("name") or f"{cfg['reward']}-{cfg['algo']}"
            models[name] = models.get(name, 0) + 1
    training = pd.read_csv(tmp_path / "training.csv")
    assert dict(zip(training["model"], training["runs"], strict=True)) == models
    assert not training["code_differs"].any()
    episodes = pd.concat(
        pd.read_parquet(p) for p in RESULTS.glob("*/cells/eval__test__*/episodes.parquet")
    )
    test = pd.read_csv(tmp_path / "test_vs_paper.csv")
    expected = episodes.groupby("model")["run"].nunique().to_dict()
    assert dict(zip(test["model"], test["seeds"], strict=True)) == expected
    assert test["paper_method"].notna().all()
    cost = pd.read_csv(tmp_path / "cost.csv")
    assert len(cost) == len(runs) and (cost["env_steps"] >= 150_000).all()


def test_the_nrac_figure_counts_the_extreme_collisions_of_its_runs(tmp_path):
    """A no-reward-after-collision run hitting 0, 1 and 2 pedestrians in its three
    episodes: the NRAC curves' ExtCol is cumulative (3 at the end), ExtCR the share of
    episodes with one (2/3), and the report draws the paper's NRAC figure."""
    from drivevlm_sumo.report import NRAC_CURVE_COLUMNS, model_curves

    cfg = {"reward": "vlm_rl", "algo": "sac", "reward_config": {"no_reward_after_collision": True}}
    _run(tmp_path, "vlm_rl_sac_nrac_s0", cfg)
    log_path = tmp_path / "train" / "vlm_rl_sac_nrac_s0" / "training_episodes.csv"
    log = pd.read_csv(log_path).assign(ExtCol=[0, 1, 2], AC=[0, 1, 2], collided=[False, True, True])
    log.to_csv(log_path, index=False)
    curves = model_curves([log_path.parent], columns=NRAC_CURVE_COLUMNS)["vlm_rl-sac-nrac"]
    assert curves["ExtCol"].iloc[-1] == pytest.approx(3.0)
    assert curves["ExtCR"].iloc[-1] == pytest.approx(2 / 3)
    report(tmp_path)
    assert (tmp_path / "report" / "curves_nrac.png").is_file()
    assert pd.read_csv(tmp_path / "report" / "training_nrac_vs_paper.csv")[
        "paper_method"
    ].tolist() == ["VLM-RL"]
