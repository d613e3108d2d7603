"""The actor/learner split of the paper's Algorithm 1 for SAC (``actor: process``): the env
and an acting copy of the policy run in a subprocess while the learner updates, so that
both cores work.

Lockstep, so that one seed gives one run: SB3's loop alternates "collect ``train_freq`` env
steps" and "update". Here each collection hands over the steps the actor process took
while the previous update ran, then starts the next ``train_freq`` steps with the weights
as they are now, and returns, so the next update runs beside them. Every step is thus
acted with the policy of update n-1 while update n is computed (a one-update lag, the
price of the overlap), and nothing depends on which side finishes first: the messages
fix the order. The learner's side of each step (replay buffer, reward annotation,
callbacks, episode logs) is SB3's own, replayed from the handed-over steps.

The actor process acts as SB3's ``_sample_action`` does (the warmup's random or autopilot
actions before ``learning_starts``, then the squashed-Gaussian policy, gSDE noise reset per
collection) with its own generators: torch seeded ``seed + 1``, the action space ``seed``.
Its policy is SB3's actor module, called directly (``act``: the lean path, without
``predict``'s per-step checks and conversions). docs/training.md#the-actor-process.
"""

from __future__ import annotations

import multiprocessing as mp
import time
import traceback
from collections import deque
from functools import partial
from typing import Any

import numpy as np
import torch
from stable_baselines3.common.buffers import ReplayBuffer
from stable_baselines3.common.callbacks import BaseCallback
from stable_baselines3.common.preprocessing import is_image_space, is_image_space_channels_first
from stable_baselines3.common.type_aliases import RolloutReturn, TrainFreq, TrainFrequencyUnit
from stable_baselines3.common.vec_env import DummyVecEnv, VecEnv, VecTransposeImage

from drivevlm_sumo.training.config import TrainConfig
from drivevlm_sumo.training.envs import make_env, policy_spec


def act(policy: Any, obs: Any) -> np.ndarray:
    """The policy's stochastic action for a batch of (Dict) observations, in the env's
    action space: SB3's ``predict(obs, deterministic=False)`` minus its per-step checks."""
    with torch.no_grad():
        # C-contiguous as SB3's obs_to_tensor leaves them: a transposed image's strides
        # would take another convolution path, and other float sums
        tensors = {
            k: torch.as_tensor(np.ascontiguousarray(v), device=policy.device)
            for k, v in obs.items()
        }
        actions = policy.actor(tensors, deterministic=False).cpu().numpy()
    return policy.unscale_action(actions)  # SAC squashes its actions into [-1, 1]


def actor_state(policy: Any) -> dict[str, np.ndarray]:
    """The actor's weights as arrays (what the actor process loads)."""
    return {k: v.detach().cpu().numpy().copy() for k, v in policy.actor.state_dict().items()}


class _Actor:
    """The subprocess's side: the env (a one-env DummyVecEnv, auto-reset as SB3's) and the
    acting policy."""

    def __init__(self, record: dict[str, Any]):
        torch.set_num_threads(1)
        cfg = TrainConfig.from_record(record)
        self.venv = DummyVecEnv([partial(make_env, cfg, 0)])
        # the policy sees images channel-first, as SB3 wraps the learner's env
        channel_last = any(
            is_image_space(space) and not is_image_space_channels_first(space)  # type: ignore[arg-type]
            for space in self.venv.observation_space.spaces.values()  # type: ignore[attr-defined]
        )
        self.view = VecTransposeImage(self.venv) if channel_last else None
        settings = cfg.algo_settings()
        policy_class, kwargs = policy_spec(cfg)
        self.policy = policy_class(
            (self.view or self.venv).observation_space,
            self.venv.action_space,
            lambda _: 0.0,
            use_sde=settings["use_sde"],
            **kwargs,
        )
        self.policy.set_training_mode(False)
        self.use_sde = settings["use_sde"]
        self.warmup_policy = cfg.warmup_policy
        self.action_space = self.venv.action_space
        self.action_space.seed(cfg.seed)  # as SB3's set_random_seed seeds the model's
        torch.manual_seed(cfg.seed + 1)
        self.obs: dict[str, np.ndarray] | None = None

    def spaces(self) -> tuple[Any, Any]:
        return self.venv.observation_space, self.venv.action_space

    def seed(self, seeds: list[int | None], options: list[dict]) -> None:
        for i, s in enumerate(seeds):
            self.venv._seeds[i] = s
        self.venv._options = options

    def reset(self) -> Any:
        self.obs = self.venv.reset()  # type: ignore[assignment]
        return self.obs, self.venv.reset_infos

    def step(self, actions: np.ndarray) -> Any:
        out = self.venv.step(actions)
        self.obs = out[0]  # type: ignore[assignment]
        return out

    def collect(
        self, first: int, n: int, learning_starts: int, weights: dict | None, sde_freq: int
    ) -> tuple[list[tuple], float, float]:
        """``n`` env steps from env step ``first``, each as (action, buffer action, new
        observation, reward, done, info), and the seconds spent acting and in the env."""
        if weights is not None:
            self.policy.actor.load_state_dict({k: torch.from_numpy(v) for k, v in weights.items()})
        if self.use_sde:
            self.policy.actor.reset_noise(1)
        steps, acting, stepping = [], 0.0, 0.0
        for i in range(n):
            t0 = time.perf_counter()
            if self.use_sde and sde_freq > 0 and i % sde_freq == 0:
                self.policy.actor.reset_noise(1)
            if first + i < learning_starts and self.warmup_policy == "autopilot":
                # as GuidedWarmup: the autopilot's action as it is, scaled for the buffer
                action = np.asarray(self.venv.env_method("autopilot_action"), np.float32)
                buffer_action = self.policy.scale_action(action)
            else:  # as SB3's _sample_action
                if first + i < learning_starts:
                    unscaled = np.array([self.action_space.sample()])
                else:
                    assert self.obs is not None, "collect before reset"
                    obs = self.view.transpose_observations(self.obs) if self.view else self.obs
                    unscaled = act(self.policy, obs)
                buffer_action = self.policy.scale_action(unscaled)
                action = self.policy.unscale_action(buffer_action)
            t1 = time.perf_counter()
            new_obs, rewards, dones, infos = self.step(action)
            stepping += time.perf_counter() - t1
            acting += t1 - t0
            steps.append((action, buffer_action, new_obs, rewards, dones, infos))
        return steps, acting, stepping

    def env_method(self, name: str, args: tuple, kwargs: dict) -> list[Any]:
        return self.venv.env_method(name, *args, **kwargs)

    def get_attr(self, name: str) -> list[Any]:
        return self.venv.get_attr(name)

    def set_attr(self, name: str, value: Any) -> None:
        self.venv.set_attr(name, value)

    def env_is_wrapped(self, wrapper: type) -> list[bool]:
        return self.venv.env_is_wrapped(wrapper)


def _serve(conn: Any, record: dict[str, Any]) -> None:
    """The actor process: answers each (command, args) with ("ok", result) or ("error",
    traceback) until "close"."""
    actor = None
    try:
        while True:
            command, args = conn.recv()
            if command == "close":
                break
            try:
                if actor is None:
                    actor = _Actor(record)
                conn.send(("ok", getattr(actor, command)(*args)))
            except Exception:
                conn.send(("error", traceback.format_exc()))
    except (EOFError, KeyboardInterrupt):
        pass
    finally:
        if actor is not None:
            actor.venv.close()
        conn.close()


class ActorDied(RuntimeError):
    """The actor process ended without answering: killed by a signal (a fault inside
    SUMO's C++, as a crash of the training process itself would be) or exited.
    ``train_restarting`` treats it as a crash and resumes from the newest checkpoint."""

    def __init__(self, exitcode: int | None):
        self.exitcode = exitcode
        super().__init__(f"the actor process ended (exit code {exitcode})")

    def __reduce__(self):
        return (type(self), (self.exitcode,))


class RemoteActor(VecEnv):
    """A one-env VecEnv whose env, and whose acting policy, live in a subprocess.

    ``step`` works as any VecEnv's (SB3's own loop may drive it); ``start``/``finish``
    are the lockstep collection of ``RemoteCollection``. ``time_in_env``, ``time_acting``
    (the subprocess's) and ``time_waiting`` (the learner's, for the steps) tell which side
    bounds the run."""

    def __init__(self, cfg: TrainConfig):
        ctx = mp.get_context("forkserver")
        self._conn, child = ctx.Pipe()
        self._proc = ctx.Process(
            target=_serve, args=(child, cfg.to_dict()), name="actor", daemon=True
        )
        self._proc.start()
        child.close()
        self._busy: str | None = None  # the command whose answer is awaited
        self._handed: deque[tuple] = deque()  # collected steps, for step_wait to replay
        self.closed = False
        self.time_in_env = self.time_acting = self.time_waiting = 0.0
        observation_space, action_space = self._call("spaces")
        super().__init__(1, observation_space, action_space)

    # -------------------------------------------------------------- messages
    def _send(self, command: str, *args: Any) -> None:
        self._settle()
        try:
            self._conn.send((command, args))
        except (BrokenPipeError, ConnectionResetError):
            self._proc.join(timeout=10)
            raise ActorDied(self._proc.exitcode) from None
        self._busy = command

    def _receive(self) -> Any:
        t0 = time.perf_counter()
        try:
            status, value = self._conn.recv()
        except (EOFError, ConnectionResetError):
            self._proc.join(timeout=10)
            raise ActorDied(self._proc.exitcode) from None
        finally:
            self._busy = None
            self.time_waiting += time.perf_counter() - t0
        if status == "error":
            raise RuntimeError(f"the actor process failed:\n{value}")
        return value

    def _call(self, command: str, *args: Any) -> Any:
        self._send(command, *args)
        return self._receive()

    def _settle(self) -> None:
        """Drop an answer still awaited (a collection overtaken by a reset)."""
        if self._busy is not None:
            self._receive()

    # -------------------------------------------------------------- lockstep collection
    @property
    def collecting(self) -> bool:
        return self._busy == "collect"

    def start(
        self, first: int, n: int, learning_starts: int, weights: dict | None, sde_freq: int = -1
    ) -> None:
        """Start ``n`` env steps from env step ``first`` (``weights``: the actor's, or None
        to keep the last ones); returns at once."""
        self._send("collect", first, n, learning_starts, weights, sde_freq)

    def finish(self) -> list[tuple[np.ndarray, np.ndarray]]:
        """The collection started last (waits for it): its (action, buffer action) per
        step; each ``step_wait`` then returns the next of its steps (what the env gave)."""
        if not self.collecting:
            raise RuntimeError("finish() without a collection started")
        steps, acting, stepping = self._receive()
        self.time_acting += acting
        self.time_in_env += stepping
        self._handed.extend(step[2:] for step in steps)
        return [step[:2] for step in steps]

    # -------------------------------------------------------------- VecEnv
    def reset(self):
        self._handed.clear()
        self._call("seed", self._seeds, self._options)
        obs, self.reset_infos = self._call("reset")
        self._reset_seeds()
        self._reset_options()
        return obs

    def step_async(self, actions: np.ndarray) -> None:
        self._send("step", actions)

    def step_wait(self):
        if self._handed:
            return self._handed.popleft()
        return self._receive()

    def close(self) -> None:
        if self.closed:
            return
        self.closed = True
        try:
            self._settle()
            self._conn.send(("close", ()))
        except (OSError, RuntimeError, EOFError):
            pass
        self._proc.join(timeout=30)
        if self._proc.is_alive():
            self._proc.terminate()
        self._conn.close()

    def get_attr(self, attr_name: str, indices=None) -> list[Any]:
        return self._call("get_attr", attr_name)

    def set_attr(self, attr_name: str, value: Any, indices=None) -> None:
        self._call("set_attr", attr_name, value)

    def env_method(self, method_name: str, *method_args, indices=None, **method_kwargs):
        return self._call("env_method", method_name, method_args, method_kwargs)

    def env_is_wrapped(self, wrapper_class: type, indices=None) -> list[bool]:
        return self._call("env_is_wrapped", wrapper_class)


def remote_actor(env: VecEnv) -> RemoteActor | None:
    """The RemoteActor under ``env``'s wrappers, if it is one."""
    inner = env.unwrapped
    return inner if isinstance(inner, RemoteActor) else None


class RemoteCollection:
    """Mix-in for SB3's SAC: with a ``RemoteActor`` env, the lockstep collection of the
    module docstring; otherwise SB3's own."""

    num_timesteps: int
    policy: Any
    use_sde: bool
    sde_sample_freq: int
    _episode_num: int
    _total_timesteps: int

    def collect_rollouts(
        self: Any,
        env: VecEnv,
        callback: BaseCallback,
        train_freq: TrainFreq,
        replay_buffer: ReplayBuffer,
        action_noise: Any = None,
        learning_starts: int = 0,
        log_interval: int | None = None,
    ) -> RolloutReturn:
        remote = remote_actor(env)
        if remote is None:
            return super().collect_rollouts(  # type: ignore[misc]
                env, callback, train_freq, replay_buffer, action_noise, learning_starts,
                log_interval,
            )  # fmt: skip
        if train_freq.unit != TrainFrequencyUnit.STEP or action_noise is not None:
            raise ValueError("the actor process collects whole env steps without action noise")
        n = train_freq.frequency
        if not remote.collecting:  # the run's first collection: nothing runs beside it
            self._start_remote(remote, self.num_timesteps, n, learning_starts)
        steps = remote.finish()
        self._start_remote(remote, self.num_timesteps + len(steps), n, learning_starts)
        self.policy.set_training_mode(False)
        callback.on_rollout_start()
        num_collected_steps = num_collected_episodes = 0
        for actions, buffer_actions in steps:  # noqa: B007  (actions: for the callbacks)
            # each handed-over step through the env's wrappers (image transpose, pending
            # rewards), as if stepped here
            new_obs, rewards, dones, infos = env.step_wait()
            self.num_timesteps += env.num_envs
            num_collected_steps += 1
            callback.update_locals(locals())
            if not callback.on_step():
                return RolloutReturn(num_collected_steps, num_collected_episodes, False)
            self._update_info_buffer(infos, dones)
            self._store_transition(replay_buffer, buffer_actions, new_obs, rewards, dones, infos)
            self._update_current_progress_remaining(self.num_timesteps, self._total_timesteps)
            self._on_step()
            for done in dones:
                if done:
                    num_collected_episodes += 1
                    self._episode_num += 1
                    if log_interval is not None and self._episode_num % log_interval == 0:
                        self.dump_logs()
        callback.on_rollout_end()
        return RolloutReturn(num_collected_steps, num_collected_episodes, True)

    def _start_remote(self: Any, remote: RemoteActor, first: int, n: int, starts: int) -> None:
        acting = first + n > starts  # the policy acts in this collection
        weights = actor_state(self.policy) if acting else None
        remote.start(first, n, starts, weights, self.sde_sample_freq if self.use_sde else -1)
