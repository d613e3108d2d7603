"""Choosing a run's checkpoint on validation routes (training/select.py)."""

from __future__ import annotations

import json
import os

import pandas as pd
import pytest
from helpers import SMALL_SAC

from drivevlm_sumo.errors import ConfigError
from drivevlm_sumo.quickstart import QuickstartFile
from drivevlm_sumo.report import load_episodes
from drivevlm_sumo.training.config import TrainConfig
from drivevlm_sumo.training.select import (
    VALIDATION_SEED,
    candidates,
    driving_scores,
    select_as,
    select_checkpoint,
)
from drivevlm_sumo.training.train import train

pytestmark = pytest.mark.slow  # training runs (pytest -m 'not slow' skips them)


def test_the_driving_score_is_route_completion_times_the_leaderboards_infraction_factors():
    episodes = pd.DataFrame(
        {"episode": [0, 1, 2, 3], "RC": [0.5, 0.8, 0.3, 1.2], "red_lights": [0, 2, 0, 1]}
    )
    steps = pd.DataFrame(
        {
            "episode": [0, 0, 1, 2, 3, 3],
            "collision": [False, True, False, False, True, False],
            "collision_class": [None, "pedestrian", None, None, "bicycle", None],
        }
    )
    scores = driving_scores(steps, episodes)
    # 0.5 x 0.50 (a pedestrian); 0.8 x 0.70^2 (two red lights); 0.3 (clean);
    # 1.2 x 0.60 (a bicycle) x 0.70 (a red light)
    assert scores.tolist() == pytest.approx([0.25, 0.392, 0.3, 0.504])


@pytest.fixture(scope="module")
def short_run(tmp_path_factory):
    run = tmp_path_factory.mktemp("select") / "run"
    cfg = TrainConfig(
        algo="sac",
        reward="drivevlm",
        density="empty",
        total_steps=100,
        checkpoint_every=48,
        max_episode_steps=40,
        profile="cpu",
        algo_kwargs=SMALL_SAC,
        annotation_thread=False,
    )
    train(cfg, run, progress=False)
    return run


def test_every_checkpoint_drives_the_same_validation_routes_and_the_best_is_kept(short_run):
    found = candidates(short_run)
    # the checkpoints at 48 and 96 env steps and the last at 112 (16-step rounds)
    assert [s for s, _ in found] == [48, 96, 112]
    table = select_checkpoint(short_run, episodes=2, max_steps=30, progress=False)
    assert table["steps"].tolist() == [48, 96, 112]
    seeds = []
    for steps in (48, 96, 112):
        eps = pd.read_parquet(short_run / "selection" / str(steps) / "episodes.parquet")
        assert (eps["protocol"] == "validation").all() and (eps["route"].isna()).all()
        assert (eps["steps"] <= 30).all()
        seeds.append(eps["episode_seed"].tolist())
        row = table[table["steps"] == steps].iloc[0]
        kept = pd.read_parquet(short_run / "selection" / str(steps) / "steps.parquet")
        assert row["return"] == pytest.approx(kept.groupby("episode")["reward"].sum().mean())
        assert row["driving_score"] == pytest.approx(driving_scores(kept, eps).mean())
    # the same random routes for every candidate, far from the training seeds
    assert seeds == [[VALIDATION_SEED, VALIDATION_SEED + 1]] * 3
    best = table[table["best"]].iloc[0]
    assert best["driving_score"] == table["driving_score"].max()
    # best/ holds the chosen checkpoint's policy network in the deployment form
    from safetensors.torch import load_file

    from drivevlm_sumo.training.deploy import zip_actor_state

    chosen = dict(found)[int(best["steps"])]
    weights = load_file(str(short_run / "best" / "policy.safetensors"))
    expected = zip_actor_state(chosen, "sac")
    assert sorted(weights) == sorted(expected) and all(k.startswith("actor.") for k in weights)
    assert all((weights[k] == expected[k]).all() for k in weights)
    assert not (short_run / "best" / "model.zip").exists()
    meta = json.loads((short_run / "best" / "run.json").read_text())
    assert meta["selected"]["steps"] == int(best["steps"])
    assert meta["selected"]["criterion"] == "driving_score"
    assert pd.read_csv(short_run / "selection" / "selection.csv")["best"].sum() == 1
    # the return criterion on the same (kept) episodes
    by_return = select_checkpoint(
        short_run, episodes=2, max_steps=30, criterion="return", progress=False
    )
    assert by_return[by_return["best"]].iloc[0]["return"] == by_return["return"].max()
    # validation episodes stay out of a results folder's test tables
    assert load_episodes(short_run).empty
    # a long run's later checkpoints only: the earlier ones are not driven or chosen
    later = select_checkpoint(short_run, episodes=2, max_steps=30, min_steps=96, progress=False)
    assert later["steps"].tolist() == [96, 112]
    assert later[["driving_score", "return"]].values.tolist() == (
        table[table["steps"] >= 96][["driving_score", "return"]].values.tolist()
    )
    meta = json.loads((short_run / "best" / "run.json").read_text())
    assert meta["selected"]["steps"] >= 96 and meta["selected"]["validation"]["min_steps"] == 96


def test_the_final_model_is_a_candidate_when_no_checkpoint_has_its_steps(short_run, tmp_path):
    import shutil

    copy = tmp_path / "run"
    shutil.copytree(short_run, copy, ignore=shutil.ignore_patterns("model_112_steps.zip"))
    assert candidates(copy)[-1] == (112, copy / "model.zip")


def test_bad_selection_settings_are_named(short_run, tmp_path):
    with pytest.raises(ConfigError, match="criterion.*'speed'"):
        select_checkpoint(short_run, criterion="speed", progress=False)
    with pytest.raises(ConfigError, match="episodes=0"):
        select_checkpoint(short_run, episodes=0, progress=False)
    with pytest.raises(ConfigError, match="min_steps=200 leaves no candidate.*48, 96, 112"):
        select_checkpoint(short_run, min_steps=200, progress=False)
    with pytest.raises(ConfigError, match="min_steps=-1"):
        select_checkpoint(short_run, min_steps=-1, progress=False)
    with pytest.raises(ConfigError, match="no run.json"):
        select_checkpoint(tmp_path, progress=False)
    from drivevlm_sumo.config import load_file

    named = r"quick-start file 'q.yaml': unknown select option.*'episode'"
    with pytest.raises(ConfigError, match=named):
        load_file("q.yaml", QuickstartFile, "quick-start", {"select": {"episode": 3}})
    with pytest.raises(ConfigError, match="criterion"):
        load_file("q.yaml", QuickstartFile, "quick-start", {"select": {"criterion": "speed"}})
    assert select_as(short_run, None) == (short_run, None)


def test_the_select_command_prints_the_table_and_names_a_bad_criterion(short_run):
    from typer.testing import CliRunner

    from drivevlm_sumo.cli import app

    args = ["select", "--run", str(short_run), "--episodes", "2", "--max-steps", "30"]
    res = CliRunner().invoke(app, [*args, "--no-progress"])
    assert res.exit_code == 0, res.output
    chosen = json.loads((short_run / "best" / "run.json").read_text())["selected"]["steps"]
    assert f"best: {chosen} steps" in res.output and "driving_score" in res.output
    res = CliRunner().invoke(app, [*args, "--criterion", "speed", "--no-progress"])
    assert res.exit_code == 2 and "speed" in res.output


def test_a_runs_provenance_records_its_code_and_configuration(short_run):
    """run.json names the commit and versions, the configuration's hash and the hashes of
    the env's and the rewards' source as this checkout has them (what the report compares
    within a table)."""
    from drivevlm_sumo.training.provenance import ENV_CODE, REWARD_CODE, code_hash

    prov = json.loads((short_run / "run.json").read_text())["provenance"]
    assert prov["code_sha256"] == {"env": code_hash(ENV_CODE), "reward": code_hash(REWARD_CODE)}
    assert prov["code_sha256"]["env"] != prov["code_sha256"]["reward"]
    assert len(prov["config_sha256"]) == 64 and prov["torch"] and prov["sumo"]
    # the kernels' instruction set, and the oneDNN cap tests/conftest.py sets
    assert prov["cpu_capability"] in ("DEFAULT", "AVX2", "AVX512", "ZVECTOR", "VSX", "SVE256")
    assert prov["onednn_max_cpu_isa"] == os.environ["ONEDNN_MAX_CPU_ISA"]
    # the hash covers each file's path and bytes: a subset of the sources hashes otherwise
    assert code_hash(("rewards/drivevlm.py",)) != code_hash(REWARD_CODE)
    assert code_hash(REWARD_CODE) == code_hash(REWARD_CODE)
