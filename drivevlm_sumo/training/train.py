"""SAC / PPO training runs: vector envs in subprocesses, checkpoints, resume, logs (§4.4).

A run lives in one folder: ``run.json`` (its configuration), ``checkpoints/`` (model and,
for SAC, replay buffer every ``checkpoint_every`` steps), ``progress.csv`` and TensorBoard
event files (the training metrics of the paper's Table 2 and the mean reward terms),
``model.zip`` and the deployment policy (``policy.safetensors``, ``policy.json``:
training/deploy.py) at the end. Starting the same command again resumes from the newest
checkpoint, read so that nothing in the folder is executed: the model's pickled fields
are all replaced by the ones this configuration builds, its tensors are read with
``weights_only``, the replay buffer is an ``.npz`` archive (training/buffer_io.py). An
older run's pickled buffer (``.pkl``) is read only with ``trust``.
"""

from __future__ import annotations

import json
import re
import sys
import time
import warnings
import zipfile
from collections import deque
from functools import partial
from pathlib import Path
from typing import Any

import numpy as np
import pandas as pd
import torch
from stable_baselines3 import PPO
from stable_baselines3.common.callbacks import BaseCallback, CallbackList
from stable_baselines3.common.logger import KVWriter, configure, filter_excluded_keys
from stable_baselines3.common.vec_env import DummyVecEnv, SubprocVecEnv, VecEnv

from drivevlm_sumo.atomic import replacing, write_text
from drivevlm_sumo.errors import ConfigError
from drivevlm_sumo.evaluation.metrics import (
    STEP_COLUMNS,
    episode_metrics,
    step_row,
    training_metrics,
)
from drivevlm_sumo.progress import PlainProgress
from drivevlm_sumo.training.actor_process import RemoteActor
from drivevlm_sumo.training.annotation import (
    AnnotatedPPO,
    AnnotatedReplayBuffer,
    AnnotatedRolloutBuffer,
    AnnotatedSAC,
    PendingRewards,
    RewardAnnotator,
)
from drivevlm_sumo.training.buffer_io import load_buffer, save_buffer
from drivevlm_sumo.training.config import POLICY_KEYS, TrainConfig
from drivevlm_sumo.training.deploy import save_policy
from drivevlm_sumo.training.envs import make_env, policy_spec
from drivevlm_sumo.training.provenance import provenance
from drivevlm_sumo.training.warmup import WarmupSAC

ALGO_CLASSES: dict[str, Any] = {"sac": WarmupSAC, "ppo": PPO}
CHECKPOINT_RE = re.compile(r"model_(\d+)_steps\.zip$")
BUFFER_RE = re.compile(r"model_replay_buffer_(\d+)_steps\.(npz|pkl)$")
ROLLING = 100  # episodes in the rolling training metrics (CR, ExtCR, ...)


def make_vec_env(cfg: TrainConfig) -> VecEnv:
    """``n_envs`` envs; more than one run in subprocesses (libsumo: one SUMO per process).
    In asynchronous mode the envs defer their rewards and ``PendingRewards`` wraps them."""
    fns: list[Any] = [partial(make_env, cfg, rank) for rank in range(cfg.n_envs)]
    venv: VecEnv
    if cfg.actor == "process":  # the env, and the acting policy, in a subprocess
        venv = RemoteActor(cfg)
    elif cfg.n_envs == 1:
        venv = DummyVecEnv(fns)
    else:
        venv = SubprocVecEnv(fns, start_method="forkserver")
    return PendingRewards(venv) if cfg.asynchronous else venv


def algo_class(cfg: TrainConfig) -> Any:
    if cfg.asynchronous:
        return AnnotatedSAC if cfg.algo == "sac" else AnnotatedPPO
    return ALGO_CLASSES[cfg.algo]


def checkpoint_files(run_dir: Path) -> list[tuple[Path, int]]:
    """A run's checkpoints (model file, env steps), newest first."""
    found = []
    for p in (run_dir / "checkpoints").glob("model_*_steps.zip"):
        m = CHECKPOINT_RE.search(p.name)
        if m:
            found.append((int(m.group(1)), p))
    return [(path, steps) for steps, path in sorted(found, reverse=True)]


def buffer_files(folder: Path) -> list[tuple[Path, int]]:
    """The replay buffers in a run's ``checkpoints`` folder (file, env steps), oldest first."""
    found = []
    for p in folder.glob("model_replay_buffer_*_steps.*"):
        m = BUFFER_RE.search(p.name)
        if m:
            found.append((int(m.group(1)), p))
    return [(path, steps) for steps, path in sorted(found)]


def latest_checkpoint(run_dir: Path) -> tuple[Path, int] | None:
    found = checkpoint_files(run_dir)
    return found[0] if found else None


def serialized_fields(path: Path) -> list[str]:
    """The entries of an SB3 ``model.zip`` that SB3 would unpickle on loading."""
    with zipfile.ZipFile(path) as archive:
        data = json.loads(archive.read("data"))
    return [k for k, v in data.items() if isinstance(v, dict) and ":serialized:" in v]


def load_checkpoint(algo, cfg: TrainConfig, env, path: Path):
    """An SB3 checkpoint loaded with every pickled field (schedules, spaces, classes)
    replaced by the one a fresh model of this configuration has (``custom_objects``):
    only its JSON counters and its tensors (``weights_only``) are read."""
    fresh = build_model(cfg, env, path.parent)
    own = {k: getattr(fresh, k) for k in serialized_fields(path) if hasattr(fresh, k)}
    unknown = [k for k in serialized_fields(path) if k not in own]
    own.update(dict.fromkeys(unknown))  # nothing of the file is unpickled
    del fresh
    return algo.load(path, env=env, device=cfg.device, custom_objects=own)


def buffer_file(run_dir: Path, steps: int, trust: bool = False) -> Path | None:
    """A checkpoint's replay buffer: the ``.npz`` archive, else (``trust`` only) an older
    run's pickle."""
    folder = run_dir / "checkpoints"
    safe = folder / f"model_replay_buffer_{steps}_steps.npz"
    if safe.is_file():
        return safe
    pickled = folder / f"model_replay_buffer_{steps}_steps.pkl"
    if pickled.is_file():
        if not trust:
            raise ConfigError(
                f"{pickled} is a pickled replay buffer, whose loading can run any code: "
                "resume with --trust if you trust where the run folder came from"
            )
        return pickled
    return None


def drop_replay_buffers(run_dir: Path) -> int:
    """Remove a run's replay buffers (``checkpoints/model_replay_buffer_*``), about 2 GB
    for a finished SAC run at the CPU profile; returns the bytes freed. Its checkpoints,
    choice, evaluations and report need none; only resuming or extending it does, and it
    then cannot be (``resume`` says so)."""
    freed = 0
    for path, _ in buffer_files(run_dir / "checkpoints"):
        freed += path.stat().st_size
        path.unlink(missing_ok=True)
    return freed


def resume(algo, cfg: TrainConfig, env, run_dir: Path, trust: bool = False):
    """The model of the newest checkpoint that loads whole (SAC: with its replay buffer),
    and its step; a corrupt or incomplete newer one is passed over with a warning naming
    the file. None when the run has no checkpoint yet."""
    found = checkpoint_files(run_dir)
    if cfg.algo == "sac" and found and not buffer_files(run_dir / "checkpoints"):
        raise ConfigError(
            f"{run_dir} has checkpoints but no replay buffer left (removed: "
            "drop_replay_buffers, a sweep's train.keep_replay_buffers: false): it cannot be "
            "resumed or extended; train it again in another folder"
        )
    for path, steps in found:
        buffer = buffer_file(run_dir, steps, trust) if cfg.algo == "sac" else None
        if cfg.algo == "sac" and buffer is None:
            warnings.warn(
                f"the replay buffer of {path} is missing: trying the checkpoint before",
                stacklevel=2,
            )
            continue
        try:
            model = load_checkpoint(algo, cfg, env, path)
        except Exception as exc:
            warnings.warn(f"{path} cannot be loaded ({exc!r}): trying the one before", stacklevel=2)
            continue
        if buffer is not None:
            try:
                if buffer.suffix == ".npz":
                    load_buffer(model.replay_buffer, buffer)
                else:
                    model.load_replay_buffer(buffer)  # trusted: a pickle
            except Exception as exc:
                warnings.warn(
                    f"{buffer} cannot be loaded ({exc!r}): trying the checkpoint before",
                    stacklevel=2,
                )
                continue
        return model, steps
    if found:
        raise ConfigError(
            f"no checkpoint of {run_dir} loads whole (newest: {found[0][0]}); "
            "delete the run folder's checkpoints/ to start again"
        )
    return None


def trim_logs(run_dir: Path, steps: int) -> None:
    """Before a resumed run logs again: its logs lose the rows past the checkpoint's step
    (they are trained again), keep all the others."""
    for name, column in (
        ("training_episodes.csv", "total_steps"),
        ("progress.csv", "time/total_timesteps"),
    ):
        path = run_dir / name
        if not path.is_file() or path.stat().st_size == 0:
            continue
        log = pd.read_csv(path, on_bad_lines="skip")
        if column in log:
            log = log[pd.to_numeric(log[column], errors="coerce") <= steps]
        with replacing(path) as tmp:
            log.to_csv(tmp, index=False)


class ResumableCSV(KVWriter):
    """progress.csv that a resumed run continues instead of overwriting (SB3's CSV writer
    truncates the file): the rows so far plus each new one, rewritten atomically."""

    def __init__(self, path: Path):
        self.path = path
        self.rows: list[dict[str, Any]] = []
        if path.is_file() and path.stat().st_size > 0:
            self.rows = pd.read_csv(path, on_bad_lines="skip").to_dict("records")

    def write(self, key_values, key_excluded, step: int = 0) -> None:
        values = filter_excluded_keys(key_values, key_excluded, "csv")
        self.rows.append({k: v for k, v in values.items() if isinstance(v, int | float | str)})
        with replacing(self.path) as tmp:
            pd.DataFrame(self.rows).to_csv(tmp, index=False)

    def close(self) -> None:
        pass


class AtomicCheckpoint(BaseCallback):
    """Model (and SAC replay buffer) every ``every`` environment steps, written atomically:
    each file goes to a temporary name and is renamed when complete, the buffer before the
    model, so a model file on disk always has its buffer and a killed run never leaves a
    torn checkpoint behind."""

    def __init__(
        self,
        folder: Path,
        every: int,
        with_buffer: bool,
        annotator: RewardAnnotator | None = None,
    ):
        super().__init__()
        self.folder, self.every, self.with_buffer = folder, every, with_buffer
        self.annotator = annotator  # flushed first: a saved buffer has no pending reward
        self._last = 0

    def _on_training_start(self) -> None:
        self._last = self.num_timesteps

    def _on_step(self) -> bool:
        if self.num_timesteps - self._last >= self.every:
            self.save()
        return True

    def save(self) -> None:
        self.folder.mkdir(parents=True, exist_ok=True)
        steps = self.num_timesteps
        model: Any = self.model
        if self.annotator is not None:
            self.annotator.flush()
        if self.with_buffer:
            with replacing(self.folder / f"model_replay_buffer_{steps}_steps.npz") as tmp:
                save_buffer(model.replay_buffer, tmp)
        with replacing(self.folder / f"model_{steps}_steps.zip") as tmp:
            model.save(tmp)
        self._last = steps
        self._prune_buffers()

    def _prune_buffers(self) -> None:
        """Keep the replay buffers of the newest ``KEEP_BUFFERS`` checkpoints only: each is
        up to the whole buffer (1.2 GB at the CPU profile), models are a few MB and stay."""
        for path, _ in buffer_files(self.folder)[: -self.KEEP_BUFFERS]:
            path.unlink(missing_ok=True)

    KEEP_BUFFERS = 2


class TrainingMetrics(BaseCallback):
    """Training-time metrics of the paper's §4.2 and Table 2
    (``evaluation.metrics.training_metrics``: CR, ExtCR, ExtCol, AS, RC, TD, CS, ICT, DCF,
    TCF over the last 100 episodes) and the mean
    reward terms, logged as ``drive/*`` and ``reward/*``. Every finished episode is also
    appended to ``training_episodes.csv`` in the run folder (the training curves)."""

    COLUMNS = (
        "total_steps",
        "AS",
        "TD",
        "RC",
        "CS",
        "AC",
        "collided",
        "ExtCol",
        "steps",
        "termination_reason",
    )

    def __init__(
        self, n_envs: int, annotator: RewardAnnotator | None = None, log: Path | None = None
    ):
        super().__init__()
        self.annotator = annotator  # asynchronous mode: reward terms come from the worker
        self.log = log
        self.episodes: deque = deque(maxlen=ROLLING)
        self.ext_total = 0
        self._open: list[list[dict[str, Any]]] = [[] for _ in range(n_envs)]  # step rows
        self._terms: dict[str, list[float]] = {}
        if log is not None and log.exists():
            done = pd.read_csv(log, on_bad_lines="skip")
            self.episodes.extend(done.tail(ROLLING).to_dict("records"))
            self.ext_total = int(done["ExtCol"].sum())

    def _on_step(self) -> bool:
        for i, (info, done) in enumerate(
            zip(self.locals["infos"], self.locals["dones"], strict=True)
        ):
            for step in info.get("repeat_infos", (info,)):  # every env step of the action
                self._open[i].append(step_row(0, step, None))
                for k, v in (step.get("reward_terms") or {}).items():
                    if isinstance(v, int | float):
                        self._terms.setdefault(k, []).append(float(v))
            if done:
                self._finish(self._open[i])
                self._open[i] = []
        return True

    def _finish(self, steps: list[dict[str, Any]]) -> None:
        """An episode's row: its §4.2 metrics from evaluation/metrics.py."""
        m = episode_metrics(pd.DataFrame(steps, columns=STEP_COLUMNS))
        m["termination_reason"] = m["termination_reason"] or ""
        row = {"total_steps": self.num_timesteps, **{c: m[c] for c in self.COLUMNS[1:]}}
        self.ext_total += int(m["ExtCol"])
        self.episodes.append(row)
        if self.log is not None:
            new = not self.log.exists()
            with self.log.open("a") as f:  # append-only; a torn last line is skipped on read
                if new:
                    f.write(",".join(self.COLUMNS) + "\n")
                f.write(",".join(str(row[c]) for c in self.COLUMNS) + "\n")

    def summary(self) -> dict[str, float]:
        if not self.episodes:
            return {}
        out = training_metrics(pd.DataFrame(list(self.episodes)))
        out["ExtCol"] = float(self.ext_total)
        return out

    def _on_rollout_end(self) -> None:
        self.record()

    def record(self) -> None:
        for k, v in self.summary().items():
            self.logger.record(f"drive/{k}", v)
        for k, vals in self._terms.items():
            if vals:
                self.logger.record(f"reward/{k}", float(np.mean(vals)))
        self._terms = {}
        if self.annotator is not None:
            for k, v in self.annotator.stats().items():
                self.logger.record(k, v)
            buffer = getattr(self.model, "replay_buffer", None)
            if buffer is not None and hasattr(buffer, "n_ready"):
                self.logger.record("annotation/ready", float(buffer.n_ready))


def build_model(cfg: TrainConfig, env: VecEnv, run_dir: Path, policy: Any = None):
    """The SB3 model of a run (``policy``: another SB3 policy class, for benchmarks)."""
    settings = cfg.algo_settings()
    lr0 = settings.pop("learning_rate")
    schedule = settings.pop("lr_schedule")
    policy, policy_kwargs = policy_spec(cfg, policy)
    for key in POLICY_KEYS:
        settings.pop(key, None)
    if cfg.asynchronous:
        key = "replay_buffer_class" if cfg.algo == "sac" else "rollout_buffer_class"
        settings[key] = AnnotatedReplayBuffer if cfg.algo == "sac" else AnnotatedRolloutBuffer
    if cfg.algo == "sac":
        settings.pop("encoder", None)
        n_steps = settings.pop("n_steps", 1)
        if n_steps > 1:  # the annotated buffer's (SB3's own takes no dict observations)
            settings["replay_buffer_kwargs"] = {"n_steps": n_steps, "gamma": settings["gamma"]}
    model = algo_class(cfg)(
        policy,
        env,
        learning_rate=(lambda progress: lr0 * progress) if schedule == "linear" else lr0,
        policy_kwargs=policy_kwargs,
        seed=cfg.seed,
        verbose=0,
        device=cfg.device,
        **settings,
    )
    return model


def attach_annotator(model: Any, cfg: TrainConfig, env: VecEnv) -> RewardAnnotator | None:
    """Asynchronous mode: start the reward worker and connect the model's buffer to it."""
    if not cfg.asynchronous:
        return None
    assert isinstance(env, PendingRewards)
    annotator = RewardAnnotator(
        cfg.reward,
        cfg.reward_config,
        cfg.n_envs,
        delta=cfg.annotation_delta,
        threaded=cfg.annotation_thread,
    )
    buffer = model.replay_buffer if cfg.algo == "sac" else model.rollout_buffer
    buffer.attach(env, annotator)
    if cfg.algo == "sac":
        model.n_warmup = (
            cfg.n_warmup if cfg.n_warmup is not None else cfg.algo_settings()["learning_starts"]
        )
    return annotator


def train(cfg: TrainConfig, run_dir: Path, progress: bool = True, trust: bool = False):
    """Train, or resume the run in ``run_dir``; returns the model. ``run.json`` is written
    once the env and the model are built: a run that fails before leaves nothing behind.
    ``trust``: an older run's pickled replay buffer may be read on resuming."""
    if cfg.torch_threads:  # 0 or None: torch's own setting
        torch.set_num_threads(cfg.torch_threads)
    created = not run_dir.exists()
    saved = run_dir / "run.json"
    if saved.exists():
        try:
            before = TrainConfig.from_record(json.loads(saved.read_text())).to_dict()
        except (json.JSONDecodeError, ConfigError) as exc:
            raise ConfigError(
                f"{saved} is not a run configuration this version reads ({exc}); use another --out"
            ) from None
        now = cfg.to_dict()
        changed = sorted(
            k
            for k, v in now.items()
            if k not in ("total_steps", "torch_threads", "device") and before.get(k) != v
        )
        if changed:
            raise ConfigError(
                f"{run_dir} holds a run with other settings ({changed}); "
                "use another --out or the same settings to resume"
            )
    env = None
    try:
        env = make_vec_env(cfg)
        algo = algo_class(cfg)
        found = resume(algo, cfg, env, run_dir, trust) if run_dir.exists() else None
        run_dir.mkdir(parents=True, exist_ok=True)
        if found is not None:
            model, steps = found
            trim_logs(run_dir, steps)
        else:
            model = build_model(cfg, env, run_dir)
            for name in ("progress.csv", "training_episodes.csv"):  # a run killed before
                (run_dir / name).unlink(missing_ok=True)  # its first checkpoint starts over
    except BaseException:
        if env is not None:
            env.close()
        if created and run_dir.exists() and not any(run_dir.iterdir()):
            run_dir.rmdir()
        raise
    record = {**cfg.to_dict(), "provenance": provenance(cfg.to_dict())}
    write_text(saved, json.dumps(record, indent=1, default=str))
    if cfg.algo == "sac":
        model.warmup_policy = cfg.warmup_policy
    logger = configure(str(run_dir), ["tensorboard"])
    logger.output_formats.append(ResumableCSV(run_dir / "progress.csv"))
    model.set_logger(logger)
    annotator = attach_annotator(model, cfg, env)
    remaining = cfg.total_steps - model.num_timesteps
    metrics = TrainingMetrics(cfg.n_envs, annotator, run_dir / "training_episodes.csv")
    checkpoints = AtomicCheckpoint(
        run_dir / "checkpoints", cfg.checkpoint_every, cfg.algo == "sac", annotator
    )
    try:
        _learn(model, cfg, run_dir, remaining, found is not None, checkpoints, metrics, progress)
    finally:
        if annotator is not None:
            annotator.close()
    try:
        with replacing(run_dir / "model.zip") as tmp:
            model.save(tmp)
        save_policy(run_dir, model.policy, record, env.observation_space, env.action_space)
    finally:
        env.close()
    return model


class ProgressLines(BaseCallback):
    """Plain progress lines (env steps done of the run's total, env steps/s, ETA) every
    few seconds into the run's ``train.log``, and to standard output when it is not a
    terminal (a terminal gets SB3's bar)."""

    def __init__(self, total: int, log: Path, to_stdout: bool):
        super().__init__()
        self.total, self.log_path, self.to_stdout = total, log, to_stdout
        self.outputs: list[PlainProgress] = []
        self._log: Any = None

    def _on_training_start(self) -> None:
        self._log = open(self.log_path, "a", buffering=1)  # noqa: SIM115 (closed at the end)
        self.outputs = [PlainProgress("{task.fields[rate]:.0f} env steps/s", stream=self._log)]
        if self.to_stdout:
            self.outputs.append(PlainProgress("{task.fields[rate]:.0f} env steps/s"))
        self._t0, self._n0 = time.monotonic(), self.num_timesteps
        for out in self.outputs:
            self.task = out.add_task("training", total=self.total, rate=0.0)
            out.update(self.task, completed=self.num_timesteps)

    def _on_step(self) -> bool:
        rate = (self.num_timesteps - self._n0) / max(time.monotonic() - self._t0, 1e-9)
        for out in self.outputs:
            out.update(self.task, completed=self.num_timesteps, rate=rate)
        return True

    def _on_training_end(self) -> None:
        if self._log is not None:
            self._log.close()


def _learn(model, cfg, run_dir, remaining, resumed, checkpoints, metrics, progress) -> None:
    if remaining > 0:
        terminal = progress and sys.stdout.isatty()
        lines = ProgressLines(cfg.total_steps, run_dir / "train.log", progress and not terminal)
        model.learn(
            remaining,
            callback=CallbackList([checkpoints, metrics, lines]),
            reset_num_timesteps=not resumed,
            progress_bar=terminal,
            log_interval=1 if cfg.algo == "ppo" else max(cfg.log_every // 1000, 1),
        )
        metrics.record()
        model.logger.record("time/total_timesteps", model.num_timesteps)
        model.logger.dump(model.num_timesteps)
        newest = latest_checkpoint(run_dir)
        if newest is None or newest[1] != model.num_timesteps:
            checkpoints.save()
