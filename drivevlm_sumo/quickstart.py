"""The quick start (``drivevlm-sumo quickstart``, scenarios/quickstart.yaml): train SAC
with the DriveVLM-RL reward, choose its checkpoint on validation routes, evaluate it, the
committed reference policy and the autopilot on the test routes, and write the report."""

from __future__ import annotations

import os
from collections.abc import Callable
from dataclasses import dataclass, field, replace
from pathlib import Path
from typing import Any

import pandas as pd

from drivevlm_sumo.checked import Checked
from drivevlm_sumo.config import load_file
from drivevlm_sumo.errors import ConfigError, read_yaml
from drivevlm_sumo.resources import REFERENCE_RUN, SCENARIOS_DIR, scenario_path
from drivevlm_sumo.training.config import TrainConfig, load_scenario
from drivevlm_sumo.training.select import SelectSettings

QUICKSTART_SCENARIO = SCENARIOS_DIR / "quickstart.yaml"
# The README's quick-start table was made with oneDNN's AVX2 convolutions; an AVX-512 CPU
# picks wider kernels that sum in another order and train another policy. Capped, the
# quick start prints that table on either kind of x86 CPU, at the same speed (A/B of
# 2026-12-25: docs/reliability.md#the-same-run-on-another-cpu).
QUICKSTART_KERNELS = "AVX2"


def cap_kernels(isa: str = QUICKSTART_KERNELS) -> str:
    """Cap oneDNN's kernels at ``isa`` unless ``ONEDNN_MAX_CPU_ISA`` is set already
    (``ALL``: the CPU's widest); returns the cap in force. oneDNN reads it at its first
    convolution, so call this before anything in the process runs one."""
    return os.environ.setdefault("ONEDNN_MAX_CPU_ISA", isa)


@dataclass(frozen=True)
class TestSettings(Checked):
    """The quick start's ``evaluate:`` section: the test protocol it reports."""

    town: str | None = None  # None: the training town
    density: Any = None  # None: the training density
    seeds: tuple[int, ...] = (0,)
    routes: int = 10
    max_steps: int = 1500

    def __post_init__(self) -> None:
        super().__post_init__()
        if not self.seeds:
            raise ConfigError("evaluate: seeds must name at least one seed")
        if self.routes < 1 or self.max_steps < 1:
            raise ConfigError(
                f"evaluate: routes={self.routes} and max_steps={self.max_steps} must be >= 1"
            )


@dataclass(frozen=True)
class QuickstartFile(Checked):
    """A quick-start file's sections besides ``train:`` (read by ``load_scenario``)."""

    paper: str | None = None
    description: str | None = None
    train: dict = field(default_factory=dict)
    select: SelectSettings | None = None
    evaluate: TestSettings = field(default_factory=TestSettings)


@dataclass(frozen=True)
class Quickstart:
    """Everything the quick start runs."""

    train: TrainConfig
    select: SelectSettings | None
    evaluate: TestSettings


def load_quickstart(
    path: str | Path = QUICKSTART_SCENARIO,
    train: dict[str, Any] | None = None,
    select: dict[str, Any] | None = None,
    evaluate: dict[str, Any] | None = None,
) -> Quickstart:
    """The quick start of ``path`` with overrides per section (None values ignored;
    ``train={"algo_kwargs": {"learning_starts": 2000}}`` sets SAC's autopilot warmup)."""
    path = scenario_path(path)
    data = read_yaml(path, "quick-start")
    sections = load_file(path, QuickstartFile, "quick-start", data)
    cfg = load_scenario(path, **(train or {}))  # mapping overrides merged into the file's
    sel = sections.select
    if sel is not None and select:
        sel = replace(sel, **{k: v for k, v in select.items() if v is not None})
    ev = replace(sections.evaluate, **{k: v for k, v in (evaluate or {}).items() if v is not None})
    return Quickstart(cfg, sel, ev)


def run_quickstart(
    plan: Quickstart,
    out: Path,
    progress: bool = True,
    say: Callable[[str], None] = print,
    on_selection: Callable[[pd.DataFrame], None] | None = None,
) -> pd.DataFrame:
    """Train, choose, evaluate and report into ``out``; returns the test episodes of the
    three policies (``say`` announces each stage)."""
    from drivevlm_sumo.deployment import has_policy
    from drivevlm_sumo.evaluation.evaluate import evaluate
    from drivevlm_sumo.report import report
    from drivevlm_sumo.training.restart import train_restarting
    from drivevlm_sumo.training.select import select_as

    cfg, ev = plan.train, plan.evaluate
    run = out / "train" / "drivevlm_sac"
    say(f"1/3 training SAC with the DriveVLM-RL reward for {cfg.total_steps} steps")
    train_restarting(cfg, run, progress=progress)
    if plan.select is not None:
        say("choosing its checkpoint on random validation routes (not the test routes)")
    trained, table = select_as(run, plan.select, progress=progress)
    if table is not None and on_selection is not None:
        on_selection(table)
    say("2/3 evaluating it, the reference policy and the autopilot (test routes)")
    models = [(str(trained), "trained")]
    if has_policy(REFERENCE_RUN):  # the committed reference policy
        models.append((str(REFERENCE_RUN), "reference"))
    models.append(("autopilot", "autopilot"))
    parts = []
    for model, name in models:
        _, eps = evaluate(
            model,
            ev.town or cfg.town,
            ev.density if ev.density is not None else cfg.density,
            ev.seeds,
            out / "eval" / name,
            ev.routes,
            ev.max_steps,
            progress,
        )
        parts.append(eps)
    say("3/3 report")
    report(out)
    return pd.concat(parts, ignore_index=True)
