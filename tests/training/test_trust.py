"""Nothing in a run folder is executed on loading it (training/deploy.py,
training/buffer_io.py): a booby-trapped SB3 model.zip or pickled replay buffer is refused,
converted or resumed from without its payload ever running."""

from __future__ import annotations

import base64
import json
import pickle
import shutil
import zipfile
from pathlib import Path

import pytest
from helpers import SMALL_SAC
from typer.testing import CliRunner

from drivevlm_sumo.cli import app
from drivevlm_sumo.errors import ConfigError
from drivevlm_sumo.training.config import TrainConfig
from drivevlm_sumo.training.train import train

pytestmark = pytest.mark.slow  # training runs (pytest -m 'not slow' skips them)


class _Trap:
    """Unpickling this creates the file ``marker``: proof that code ran."""

    def __init__(self, marker: Path):
        self.marker = str(marker)

    def __reduce__(self):
        return (open, (self.marker, "w"))


def _trap_zip(model_zip: Path, marker: Path) -> None:
    """Replace the pickled ``lr_schedule`` of an SB3 archive by the trap."""
    with zipfile.ZipFile(model_zip) as z:
        files = {name: z.read(name) for name in z.namelist()}
    data = json.loads(files["data"])
    assert ":serialized:" in data["lr_schedule"]
    data["lr_schedule"][":serialized:"] = base64.b64encode(pickle.dumps(_Trap(marker))).decode()
    files["data"] = json.dumps(data).encode()
    with zipfile.ZipFile(model_zip, "w") as z:
        for name, content in files.items():
            z.writestr(name, content)


def _evaluate(model: Path, out: Path) -> list[str]:
    """A one-route, five-step evaluation of ``model`` into ``out``."""
    return ["evaluate", "--model", str(model), "--seeds", "0", "--episodes", "1",
            "--max-steps", "5", "--out", str(out), "--no-progress"]  # fmt: skip


def _cfg(total: int) -> TrainConfig:
    return TrainConfig(
        algo="sac",
        reward="drivevlm",
        density="empty",
        total_steps=total,
        checkpoint_every=48,
        max_episode_steps=40,
        profile="cpu",
        algo_kwargs=SMALL_SAC,
        annotation_thread=False,
    )


@pytest.fixture(scope="module")
def run(tmp_path_factory):
    folder = tmp_path_factory.mktemp("trust") / "run"
    train(_cfg(64), folder, progress=False)
    return folder


def test_a_trapped_model_zip_is_refused_converted_and_never_run(run, tmp_path):
    old = tmp_path / "old"  # a run folder as older versions wrote it: model.zip only
    old.mkdir()
    shutil.copy(run / "run.json", old / "run.json")
    shutil.copy(run / "model.zip", old / "model.zip")
    marker = tmp_path / "ran"
    _trap_zip(old / "model.zip", marker)
    cli = CliRunner()
    res = cli.invoke(app, _evaluate(old, tmp_path / "eval"))
    assert res.exit_code == 2 and "holds only an SB3 model.zip" in res.output, res.output
    assert "--trust" in res.output and "convert" in res.output
    for command in (["drive", "--policy", str(old)], ["render", "--policy", str(old)]):
        out = ["--out", str(tmp_path / "x.mp4")] if command[0] == "render" else []
        res = cli.invoke(
            app,
            [
                *command,
                *out,
                "--max-steps" if command[0] == "drive" else "--steps",
                "5",
                *(["--no-progress"] if command[0] == "drive" else []),
            ],
        )
        assert res.exit_code == 2 and "holds only an SB3 model.zip" in res.output, res.output
    assert not marker.exists()
    # convert reads the tensors and run.json only; the converted policy acts like the run's
    res = cli.invoke(app, ["convert", str(old)])
    assert res.exit_code == 0, res.output
    assert not marker.exists()
    from safetensors.torch import load_file

    assert all(
        (load_file(str(old / "policy.safetensors"))[k] == v).all()
        for k, v in load_file(str(run / "policy.safetensors")).items()
    )
    res = cli.invoke(app, _evaluate(old, tmp_path / "eval"))
    assert res.exit_code == 0, res.output
    assert not marker.exists()


def test_resuming_reads_no_pickle_and_refuses_a_pickled_buffer(run, tmp_path):
    copy = tmp_path / "run"
    shutil.copytree(run, copy)
    marker = tmp_path / "ran"
    _trap_zip(copy / "checkpoints" / "model_48_steps.zip", marker)
    (copy / "checkpoints" / "model_64_steps.zip").unlink()  # resume from the trapped one
    model = train(_cfg(96), copy, progress=False)
    assert model.num_timesteps >= 96 and not marker.exists()
    # an older run's pickled buffer: refused unless trusted, never unpickled
    buffers = sorted((copy / "checkpoints").glob("model_replay_buffer_*_steps.npz"))
    newest = buffers[-1]
    newest.with_suffix(".pkl").write_bytes(pickle.dumps(_Trap(marker)))
    newest.unlink()
    with pytest.raises(ConfigError, match="pickled replay buffer.*--trust"):
        train(_cfg(128), copy, progress=False)
    assert not marker.exists()
