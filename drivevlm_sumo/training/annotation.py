"""Asynchronous reward annotation (§3.5.2, Appendix E, Algorithm 1).

The env loop stores each transition with reward NaN and ready = 0, together with what its
reward needs (the step's ``Pending``: the detached scene, images when a back end reads
pixels, and the state terms computed at capture). A reward worker thread beside the env
loop annotates the backlog every ``delta`` env-loop steps and sets ready = 1; the learner
samples only ready transitions and starts once ``n_warmup`` are annotated. PPO waits for
its rollout to be annotated before computing advantages.

Pieces: ``PendingRewards`` (vec-env wrapper: takes the pending steps out of the infos),
``RewardAnnotator`` (the worker), ``AnnotatedReplayBuffer`` (SAC, each observation stored
once) and ``AnnotatedRolloutBuffer`` (PPO), ``AnnotatedSAC`` (waits for ``n_warmup``).
"""

from __future__ import annotations

import math
import threading
import time
from collections import deque
from dataclasses import dataclass
from typing import Any

import numpy as np
from gymnasium import spaces
from stable_baselines3 import PPO, SAC
from stable_baselines3.common.buffers import BaseBuffer, DictReplayBuffer, DictRolloutBuffer
from stable_baselines3.common.type_aliases import DictReplayBufferSamples
from stable_baselines3.common.vec_env import VecEnvWrapper

from drivevlm_sumo.rewards import make_reward
from drivevlm_sumo.rewards.base import Pending
from drivevlm_sumo.training.actor_process import RemoteCollection
from drivevlm_sumo.training.repeat import RepeatedPending, pending_steps
from drivevlm_sumo.training.shared_encoder import SharedEncoderUpdates
from drivevlm_sumo.training.warmup import GuidedWarmup


class PendingRewards(VecEnvWrapper):
    """Takes each step's ``info["reward_pending"]`` out of the infos for the annotated
    buffers, and hands the algorithm a placeholder reward of 0 so that SB3's own arithmetic
    (PPO's bootstrap on truncation) stays finite; the buffers store NaN until annotated."""

    def __init__(self, venv):
        super().__init__(venv)
        self.pending: list[Pending | RepeatedPending] | None = None
        self.time_in_env = 0.0

    def reset(self):
        return self.venv.reset()

    def step_wait(self):
        t0 = time.perf_counter()
        obs, rewards, dones, infos = self.venv.step_wait()
        self.time_in_env += time.perf_counter() - t0
        try:
            self.pending = [info.pop("reward_pending") for info in infos]
        except KeyError:
            raise RuntimeError(
                "asynchronous annotation needs envs made with deferred_reward=True"
            ) from None
        return obs, np.zeros_like(rewards), dones, infos

    def take(self) -> list[Pending | RepeatedPending]:
        if self.pending is None:
            raise RuntimeError("no pending rewards: a buffer add without an env step")
        pending, self.pending = self.pending, None
        return pending


@dataclass
class _Job:
    target: Any  # a buffer with write(slot, reward)
    slot: tuple
    env: int
    pending: Pending | RepeatedPending
    step: int  # env-loop step at capture


class RewardAnnotator:
    """The reward worker thread: annotates queued steps in batches every ``delta``
    env-loop steps. ``threaded=False`` annotates each batch in the caller, at the step the
    worker would be woken: Algorithm 1's ready set with a worker that is never late, the
    same in every run (a thread's timing varies, and with it what the learner samples).

    Rewards whose annotation keeps no state annotate a batch at once (DriveVLM-RL asks the
    LVLM about every gated step of the batch concurrently). Otherwise one reward object per
    env keeps per-episode annotation state (RoboCLIP's running mean) apart and steps of one
    env are annotated in their order. A back end error stops the worker and is raised in
    the env loop at the next step.
    """

    def __init__(
        self,
        reward: str,
        reward_config: Any,
        n_envs: int,
        delta: int = 10,
        threaded: bool = True,
    ):
        if not isinstance(delta, int) or delta < 1:
            raise ValueError(f"annotation delta={delta!r} must be a positive integer")
        self.rewards = [make_reward(reward, reward_config) for _ in range(n_envs)]
        self.delta, self.threaded = delta, threaded
        self.steps = 0
        self.annotated = 0
        self.time_annotating = 0.0
        self._queue: deque[_Job] = deque()
        self._cond = threading.Condition()
        self._wake = self._busy = self._closing = False
        self._in_progress = 0
        self._error: BaseException | None = None
        self._lags: list[int] = []
        self._backlog_max = 0
        self._terms: dict[str, list[float]] = {}
        self._thread: threading.Thread | None = None
        if threaded:
            self._thread = threading.Thread(target=self._run, name="reward-worker", daemon=True)
            self._thread.start()

    # ----------------------------------------------------------------- env-loop side
    def submit(
        self, target: Any, slot: tuple, env: int, pending: Pending | RepeatedPending
    ) -> None:
        with self._cond:
            self._queue.append(_Job(target, slot, env, pending, self.steps))

    def step(self) -> None:
        """One env-loop step (every env) was stored: wake the worker every ``delta``."""
        self.steps += 1
        self.raise_error()
        self._backlog_max = max(self._backlog_max, self.backlog)
        if self.steps % self.delta != 0:
            return
        if not self.threaded:
            self._annotate(self._take())
        else:
            with self._cond:
                self._wake = True
                self._cond.notify_all()

    @property
    def backlog(self) -> int:
        """Steps stored and not yet annotated (queued, or in the batch being annotated)."""
        return len(self._queue) + self._in_progress

    def flush(self) -> None:
        """Annotate everything queued and wait for it (checkpoints, PPO rollouts)."""
        if not self.threaded:
            self._annotate(self._take())
            return
        with self._cond:
            self._wake = True
            self._cond.notify_all()
            self._cond.wait_for(lambda: (not self._queue and not self._busy) or self._error)
        self.raise_error()

    def raise_error(self) -> None:
        if self._error is not None:
            raise RuntimeError(f"the reward worker failed: {self._error!r}") from self._error

    def close(self) -> None:
        if self._thread is not None:
            with self._cond:
                self._closing = True
                self._cond.notify_all()
            self._thread.join(timeout=60)
            self._thread = None

    def stats(self) -> dict[str, float]:
        """Backlog, annotation lag (env-loop steps from capture to annotation) and the
        mean reward terms since the last call."""
        lags, self._lags = self._lags, []
        terms, self._terms = self._terms, {}
        out = {
            "annotation/backlog": float(self.backlog),
            "annotation/backlog_max": float(self._backlog_max),
            "annotation/lag_steps_mean": float(np.mean(lags)) if lags else math.nan,
            "annotation/lag_steps_max": float(max(lags)) if lags else math.nan,
            "annotation/annotated": float(self.annotated),
            "annotation/time_s": self.time_annotating,
        }
        self._backlog_max = self.backlog
        for k, vals in terms.items():
            out[f"reward/{k}"] = float(np.mean(vals))
        return out

    # ----------------------------------------------------------------- worker side
    def _take(self) -> list[_Job]:
        with self._cond:
            jobs = list(self._queue)
            self._queue.clear()
            self._busy = bool(jobs)
            self._in_progress = len(jobs)
            return jobs

    def _run(self) -> None:
        while True:
            with self._cond:
                self._cond.wait_for(lambda: self._wake or self._closing)
                self._wake = False
                if self._closing and not self._queue:
                    return
            try:
                self._annotate(self._take())
            except BaseException as exc:  # reported in the env loop
                with self._cond:
                    self._error = exc
                    self._busy = False
                    self._cond.notify_all()
                return
            with self._cond:
                self._busy = False
                self._cond.notify_all()

    def _annotate(self, jobs: list[_Job]) -> None:
        t0 = time.perf_counter()
        # a job holds one env step, or the steps of one held action (training/repeat.py),
        # whose rewards are summed
        steps = [pending_steps(job.pending) for job in jobs]
        if self.rewards[0].stateless_annotation:
            flat = iter(self.rewards[0].annotate_batch([p for group in steps for p in group]))
            results = [[next(flat) for _ in group] for group in steps]
        else:  # in order, per env, resetting at each episode's first step
            results = []
            for job, group in zip(jobs, steps, strict=True):
                reward = self.rewards[job.env]
                out = []
                for pending in group:
                    if pending.first:
                        reward.reset()
                    out.append(reward.annotate(pending))
                results.append(out)
        for job, group_results in zip(jobs, results, strict=True):
            reward = self.rewards[job.env]
            value = sum(v for v, _ in group_results)
            if not math.isfinite(value):
                raise FloatingPointError(f"reward {reward.name} gave {value}")
            job.target.write(job.slot, float(value))
            self._lags.append(self.steps - job.step)
            for _, terms in group_results:
                for k, v in terms.items():
                    if isinstance(v, int | float):
                        self._terms.setdefault(k, []).append(float(v))
        self.annotated += len(jobs)
        self.time_annotating += time.perf_counter() - t0
        self._in_progress = 0


class _Attached:
    """Buffer side of the pipeline: the vec-env wrapper it takes pending steps from and
    the annotator it hands them to (both dropped when the buffer is pickled)."""

    source: PendingRewards | None = None
    annotator: RewardAnnotator | None = None

    def attach(self, source: PendingRewards, annotator: RewardAnnotator) -> None:
        self.source, self.annotator = source, annotator

    def _pipeline(self) -> tuple[PendingRewards, RewardAnnotator]:
        if self.source is None or self.annotator is None:
            raise RuntimeError("annotated buffer used before attach(source, annotator)")
        return self.source, self.annotator

    def __getstate__(self) -> dict[str, Any]:
        state = dict(self.__dict__)
        for key in ("source", "annotator", "_lock"):
            state.pop(key, None)
        return state

    def __setstate__(self, state: dict[str, Any]) -> None:
        self.__dict__.update(state)
        self._lock = threading.Lock()


class AnnotatedReplayBuffer(_Attached, DictReplayBuffer):
    """SAC replay buffer of Algorithm 1: rewards NaN with ready = 0 until the worker
    writes them; ``sample`` draws only ready transitions.

    Each observation is stored once: the next observation of slot i is the observation
    of slot i + 1, except at an episode's end, whose terminal observation is kept aside.
    (SB3's dict buffer stores both, twice the memory: 30 GB for the paper's 100 000
    transitions of 224 x 224 BEVs.)

    ``n_steps`` > 1 gives n-step returns (SB3's ``NStepReplayBuffer``, which takes no dict
    observations): a sample from slot i carries the discounted sum of the rewards of slots
    i .. i + m, m = n - 1 or the slot where the episode ends before, the next observation
    after slot i + m, and the discount ``gamma ** (m + 1)`` for SAC's bootstrap; it is
    sampled once every reward of its window is annotated.
    """

    def __init__(
        self,
        buffer_size: int,
        observation_space: spaces.Dict,
        action_space: spaces.Space,
        device: Any = "auto",
        n_envs: int = 1,
        optimize_memory_usage: bool = False,
        handle_timeout_termination: bool = True,
        n_steps: int = 1,
        gamma: float = 0.99,
    ):
        if not isinstance(n_steps, int) or isinstance(n_steps, bool) or n_steps < 1:
            raise ValueError(f"n_steps={n_steps!r} must be an integer >= 1 (1: one-step returns)")
        BaseBuffer.__init__(self, buffer_size, observation_space, action_space, device, n_envs)
        self.n_steps, self.gamma = n_steps, gamma
        self.buffer_size = max(buffer_size // n_envs, 2)
        self.optimize_memory_usage = False
        shape = (self.buffer_size, self.n_envs)
        self.observations = {
            key: np.zeros((*shape, *obs_shape), dtype=observation_space[key].dtype)
            for key, obs_shape in self.obs_shape.items()
        }
        self.next_observations = {}  # see the class docstring
        self.actions = np.zeros(
            (*shape, self.action_dim), dtype=self._maybe_cast_dtype(action_space.dtype)
        )
        self.rewards = np.full(shape, np.nan, dtype=np.float32)
        self.dones = np.zeros(shape, dtype=np.float32)
        self.handle_timeout_termination = handle_timeout_termination
        self.timeouts = np.zeros(shape, dtype=np.float32)
        self.ready = np.zeros(shape, dtype=bool)
        self.generation = np.zeros(shape, dtype=np.int64)
        self.terminal: dict[tuple[int, int], dict[str, np.ndarray]] = {}
        self.n_ready = 0
        self._lock = threading.Lock()

    ARRAYS = ("actions", "rewards", "dones", "timeouts", "ready", "generation")

    def __getstate__(self) -> dict[str, Any]:
        """A buffer not yet full pickles only its filled rows (a checkpoint early in a run
        is small, not the whole allocation)."""
        state = super().__getstate__()
        if not self.full:
            rows = self.pos + 1  # the last row holds the newest next observation
            state["observations"] = {k: v[:rows] for k, v in self.observations.items()}
            for key in self.ARRAYS:
                state[key] = state[key][:rows]
        return state

    def __setstate__(self, state: dict[str, Any]) -> None:
        super().__setstate__(state)
        rows = len(self.rewards)
        if rows < self.buffer_size:

            def grow(arr: np.ndarray, fill: Any = 0) -> np.ndarray:
                # np.zeros leaves the unfilled rows unallocated until written (np.full would
                # touch the whole allocation: 15.8 GB on resuming a run of 1 207 steps)
                shape = (self.buffer_size, *arr.shape[1:])
                full = np.zeros(shape, arr.dtype) if fill == 0 else np.full(shape, fill, arr.dtype)
                full[:rows] = arr
                return full

            self.observations = {k: grow(v) for k, v in self.observations.items()}
            for key in self.ARRAYS:
                setattr(self, key, grow(getattr(self, key), np.nan if key == "rewards" else 0))

    def add(self, obs, next_obs, action, reward, done, infos) -> None:  # type: ignore[override]
        source, annotator = self._pipeline()
        pending = source.take()
        pos, nxt = self.pos, (self.pos + 1) % self.buffer_size
        with self._lock:
            for key, arr in self.observations.items():
                arr[pos] = np.asarray(obs[key])
                arr[nxt] = np.asarray(next_obs[key])
            self.actions[pos] = np.asarray(action).reshape(self.n_envs, self.action_dim)
            self.dones[pos] = np.asarray(done)
            if self.handle_timeout_termination:
                self.timeouts[pos] = [info.get("TimeLimit.truncated", False) for info in infos]
            self.n_ready -= int(self.ready[pos].sum())
            self.ready[pos] = False
            self.rewards[pos] = np.nan
            self.generation[pos] += 1
            for i in range(self.n_envs):
                if done[i]:
                    self.terminal[(pos, i)] = {k: np.array(v[i]) for k, v in next_obs.items()}
                else:
                    self.terminal.pop((pos, i), None)
            gens = self.generation[pos].copy()
        for i in range(self.n_envs):
            annotator.submit(self, (pos, i, int(gens[i])), i, pending[i])
        self.pos = nxt
        if nxt == 0:
            self.full = True
        annotator.step()

    def write(self, slot: tuple, reward: float) -> None:
        """The worker's write: the reward, then ready = 1 (unless the slot was reused)."""
        pos, env, gen = slot
        with self._lock:
            if self.generation[pos, env] != gen:
                return
            self.rewards[pos, env] = reward
            self.ready[pos, env] = True
            self.n_ready += 1

    def ready_indices(self) -> np.ndarray:
        """Flat indices (slot * n_envs + env) of transitions the learner may sample."""
        upper = self.buffer_size if self.full else self.pos
        with self._lock:
            ready = self.ready[:upper].copy()
            if self.n_steps > 1:
                ready = self._windows_ready(ready)
        if self.full:
            ready[self.pos] = False  # holds the newest next observation, not a transition
        return np.flatnonzero(ready)

    def _windows(self, slots: np.ndarray, envs: np.ndarray):
        """Each sample's n-step window: slot indices (B, n), whether each slot is in it
        (up to the first episode end), and the index of its last slot."""
        n = self.n_steps
        idx = (slots[:, None] + np.arange(n)[None, :]) % self.buffer_size
        ends = self.dones[idx, envs[:, None]] > 0
        last = np.where(ends.any(axis=1), ends.argmax(axis=1), n - 1)
        return idx, np.arange(n)[None, :] <= last[:, None], last

    def _windows_ready(self, ready: np.ndarray) -> np.ndarray:
        """``ready`` (rows up to the filled ones) narrowed to slots whose whole n-step
        window is annotated; a window that reaches the write position before its episode
        ends is not complete yet."""
        slots, envs = np.nonzero(ready)
        idx, inside, _ = self._windows(slots, envs)
        ok = self.ready[idx, envs[:, None]].copy()
        ok[idx == self.pos] = False  # the next write: not a stored transition yet
        if not self.full:
            ok[idx >= self.pos] = False
        complete = (ok | ~inside).all(axis=1)
        out = np.zeros_like(ready)
        out[slots[complete], envs[complete]] = True
        return out

    def sample(self, batch_size: int, env=None) -> DictReplayBufferSamples:  # type: ignore[override]
        flat = self.ready_indices()
        if len(flat) == 0:
            raise RuntimeError("no reward-annotated transition to sample yet")
        chosen = flat[np.random.randint(0, len(flat), size=batch_size)]
        slots, envs = np.divmod(chosen, self.n_envs)
        return self._get_samples(slots, envs, env)

    def _get_samples(self, slots, envs, env=None) -> DictReplayBufferSamples:  # type: ignore[override]
        discounts = None
        if self.n_steps > 1:
            idx, inside, last = self._windows(slots, envs)
            window = self.rewards[idx, envs[:, None]]
            annotated = self.ready[idx, envs[:, None]] & np.isfinite(window)
            if not (annotated | ~inside).all():
                raise FloatingPointError("a sampled n-step window has no annotated reward")
            powers = self.gamma ** np.arange(self.n_steps, dtype=np.float32)
            rewards = (np.where(inside, window, 0.0) * powers[None, :]).sum(axis=1)
            discounts = (self.gamma ** (last + 1)).astype(np.float32)
            ends = idx[np.arange(len(slots)), last]  # the window's last slot
        else:
            rewards = self.rewards[slots, envs]
            if not (self.ready[slots, envs].all() and np.isfinite(rewards).all()):
                raise FloatingPointError("a sampled transition has no annotated reward")
            ends = slots
        nxt = (ends + 1) % self.buffer_size
        obs = {k: v[slots, envs] for k, v in self.observations.items()}
        next_obs = {k: v[nxt, envs] for k, v in self.observations.items()}
        for j, (s, e) in enumerate(zip(ends.tolist(), envs.tolist(), strict=True)):
            terminal = self.terminal.get((s, e))
            if terminal is not None:
                for k in next_obs:
                    next_obs[k][j] = terminal[k]
        obs_ = self._normalize_obs(obs, env)
        next_ = self._normalize_obs(next_obs, env)
        assert isinstance(obs_, dict) and isinstance(next_, dict)
        dones = self.dones[ends, envs] * (1 - self.timeouts[ends, envs])
        return DictReplayBufferSamples(
            observations={k: self.to_torch(v) for k, v in obs_.items()},
            actions=self.to_torch(self.actions[slots, envs]),
            next_observations={k: self.to_torch(v) for k, v in next_.items()},
            dones=self.to_torch(dones).reshape(-1, 1),
            rewards=self.to_torch(self._normalize_reward(rewards.reshape(-1, 1), env)),
            discounts=None if discounts is None else self.to_torch(discounts).reshape(-1, 1),
        )


class AnnotatedRolloutBuffer(_Attached, DictRolloutBuffer):
    """PPO rollout buffer: rewards NaN until annotated; ``compute_returns_and_advantage``
    first waits for the worker to finish the rollout. SB3's bootstrap on truncation
    (gamma V(terminal), added to the placeholder reward) is kept apart and added back."""

    def reset(self) -> None:
        super().reset()
        self.bootstrap = np.zeros((self.buffer_size, self.n_envs), dtype=np.float32)
        self.ready = np.zeros((self.buffer_size, self.n_envs), dtype=bool)
        self.rollout = getattr(self, "rollout", 0) + 1
        self._lock = getattr(self, "_lock", threading.Lock())

    def add(self, obs, action, reward, episode_start, value, log_prob) -> None:  # type: ignore[override]
        source, annotator = self._pipeline()
        pending = source.take()
        pos = self.pos
        super().add(obs, action, reward, episode_start, value, log_prob)
        with self._lock:
            self.bootstrap[pos] = np.asarray(reward)
            self.rewards[pos] = np.nan
        for i in range(self.n_envs):
            annotator.submit(self, (self.rollout, pos, i), i, pending[i])
        annotator.step()

    def write(self, slot: tuple, reward: float) -> None:
        rollout, pos, env = slot
        with self._lock:
            if rollout != self.rollout:
                return
            self.rewards[pos, env] = reward + self.bootstrap[pos, env]
            self.ready[pos, env] = True

    def compute_returns_and_advantage(self, last_values, dones) -> None:
        _, annotator = self._pipeline()
        annotator.flush()
        if not (self.ready.all() and np.isfinite(self.rewards).all()):
            raise FloatingPointError("a rollout step has no annotated reward")
        super().compute_returns_and_advantage(last_values, dones)


class AnnotatedSAC(RemoteCollection, GuidedWarmup, SharedEncoderUpdates, SAC):
    """SAC whose gradient steps wait until ``n_warmup`` transitions are annotated
    (Algorithm 1: N_ready >= N_warmup) and that times them."""

    n_warmup = 0
    time_training = 0.0

    def train(self, gradient_steps: int, batch_size: int = 64) -> None:
        buffer: Any = self.replay_buffer
        if buffer.n_ready < max(self.n_warmup, 1):
            return
        t0 = time.perf_counter()
        super().train(gradient_steps, batch_size)
        self.time_training += time.perf_counter() - t0


class AnnotatedPPO(PPO):
    """PPO that times its gradient steps (its rollouts are annotated by the buffer)."""

    time_training = 0.0

    def train(self) -> None:
        t0 = time.perf_counter()
        super().train()
        self.time_training += time.perf_counter() - t0
