"""The package as a user gets it from an index: an sdist, a wheel built from that sdist,
installed into a fresh venv and run from outside the source tree."""

from __future__ import annotations

import shutil
import site
import subprocess
import sys
import tarfile
import zipfile
from pathlib import Path

import pytest
import yaml
from setuptools import build_meta

pytestmark = pytest.mark.slow  # builds and installs the package (pytest -m 'not slow' skips it)

ROOT = Path(__file__).parents[1]
KEEP_OUT = (".git", ".venv", "runs", "dist", "build", "__pycache__", "*.egg-info", "*_out")

USE = """
import json, sys
import gymnasium as gym
import drivevlm_sumo
from drivevlm_sumo.resources import REFERENCE_RUN
from drivevlm_sumo.training.config import load_scenario

env = gym.make("DriveVLMSumo-v0", town="town02")
obs, _ = env.reset(seed=0)
for _ in range(20):
    obs, reward, *_ = env.step([0.0, 0.6])
env.close()
print(json.dumps({
    "module": drivevlm_sumo.__file__,
    "speed_kmh": float(obs["ego_state"][2]),
    "steps": load_scenario("scenarios/quickstart.yaml").total_steps,
    "reference": (REFERENCE_RUN / "policy.safetensors").is_file(),
}))
"""


def test_sdist_and_wheel_install_and_run_outside_the_source_tree(tmp_path, monkeypatch):
    src = tmp_path / "src"
    shutil.copytree(ROOT, src, ignore=shutil.ignore_patterns(*KEEP_OUT))
    monkeypatch.chdir(src)
    sdist = build_meta.build_sdist(str(tmp_path / "dist"))
    with tarfile.open(tmp_path / "dist" / sdist) as tar:
        tar.extractall(tmp_path / "unpacked", filter="data")
    monkeypatch.chdir(tmp_path / "unpacked" / sdist.removesuffix(".tar.gz"))
    wheel = tmp_path / "dist" / build_meta.build_wheel(str(tmp_path / "dist"))
    names = zipfile.ZipFile(wheel).namelist()
    # sumo_nets/ and scenarios/ at the repository root ship inside the package
    for data in (
        "drivevlm_sumo/sumo_nets/town02/town02.net.xml",
        "drivevlm_sumo/sumo_nets/town05/routes.json",
        "drivevlm_sumo/sumo_nets/town03/town.yaml",
        "drivevlm_sumo/sim/vtypes.add.xml",
        "drivevlm_sumo/scenarios/quickstart.yaml",
        "drivevlm_sumo/scenarios/train/drivevlm_sac.yaml",
        "drivevlm_sumo/scenarios/sweeps/density.yaml",
        "drivevlm_sumo/reference/drivevlm_sac_cpu/policy.safetensors",
        "drivevlm_sumo/reference/drivevlm_sac_cpu/policy.json",
        "drivevlm_sumo/paper_numbers.csv",
    ):
        assert data in names, f"{data} missing from the wheel"
    for folder in ("sumo_nets", "scenarios"):
        for data in (ROOT / folder).rglob("*.*"):
            path = f"drivevlm_sumo/{data.relative_to(ROOT).as_posix()}"
            assert path in names, f"{path} missing from the wheel"
    # every module of the package is in it (pyproject lists the packages by hand)
    for module in (ROOT / "drivevlm_sumo").rglob("*.py"):
        assert module.relative_to(ROOT).as_posix() in names, f"{module} missing from the wheel"

    venv = tmp_path / "venv"
    subprocess.run([sys.executable, "-m", "venv", str(venv)], check=True)
    python = venv / "bin" / "python"
    # the dependencies come from this interpreter's site-packages (no index here); its
    # editable install of the package is not seen: .pth files in a folder named by a .pth
    # line are not read
    target = subprocess.run(
        [python, "-c", "import site; print(site.getsitepackages()[0])"],
        capture_output=True,
        text=True,
        check=True,
    ).stdout.strip()
    Path(target, "deps.pth").write_text("\n".join(site.getsitepackages()) + "\n")
    subprocess.run(
        [python, "-m", "pip", "install", "-q", "--no-deps", "--no-index", str(wheel)],
        check=True,
    )
    away = tmp_path / "elsewhere"
    away.mkdir()
    res = subprocess.run([python, "-c", USE], cwd=away, capture_output=True, text=True, timeout=300)
    assert res.returncode == 0, res.stderr[-3000:]
    import json

    out = json.loads(res.stdout.strip().splitlines()[-1])
    assert out["module"].startswith(str(venv)), out["module"]
    assert out["speed_kmh"] > 1.0  # the ego moved under throttle
    # the packaged quick-start scenario is the source tree's
    packaged = yaml.safe_load((ROOT / "scenarios/quickstart.yaml").read_text())
    assert out["steps"] == packaged["train"]["total_steps"] and out["reference"]
    cli = subprocess.run(
        [venv / "bin" / "drivevlm-sumo", "--help"], cwd=away, capture_output=True, text=True
    )
    assert cli.returncode == 0 and "quickstart" in cli.stdout
