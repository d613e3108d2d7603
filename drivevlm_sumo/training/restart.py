"""Training that survives a crash inside SUMO.

A fault in libsumo's C++ (a segfault in SUMO's lane-change model ended a reference run
after 215 879 steps: docs/reliability.md#sumo-crashes-during-training) kills the whole
process; Python cannot catch it. So
``train_restarting`` runs ``train`` in a child process and, when the child dies by a
signal (or the actor process it steps the env in does, training/actor_process.py),
records the crash in ``RUN/crashes.json`` and starts it again: ``train`` resumes
from the newest checkpoint that loads whole (docs/reliability.md#nothing-lost-on-a-kill), so
a crash costs at
most the steps since that checkpoint. The child enables ``faulthandler``, so the Python
stack of the crash is printed to stderr. An exception in the child (a bad setting, a back
end error) is raised in the caller as it was, never retried.
"""

from __future__ import annotations

import json
import multiprocessing as mp
import os
import signal
import time
from pathlib import Path

from drivevlm_sumo.atomic import write_text
from drivevlm_sumo.training.config import TrainConfig

CRASHES = "crashes.json"


class TrainingCrashed(RuntimeError):
    """The training process died by a signal more often than the restarts allowed."""


def die_with(parent: int) -> None:
    """End this child when its parent ends, however it ends (SIGKILL included): an
    orphaned child would go on writing the run folder beside the next command's."""
    try:
        import ctypes

        libc = ctypes.CDLL(None, use_errno=True)
        libc.prctl(1, signal.SIGTERM)  # PR_SET_PDEATHSIG (Linux)
    except (OSError, AttributeError):  # no prctl: another OS
        pass
    if os.getppid() != parent:  # the parent ended before prctl took effect
        os._exit(1)


def _child(
    cfg: TrainConfig, run_dir: Path, progress: bool, conn, parent: int, trust: bool = False
) -> None:
    import faulthandler

    die_with(parent)
    faulthandler.enable()
    from drivevlm_sumo.training.actor_process import ActorDied
    from drivevlm_sumo.training.train import train

    try:
        model = train(cfg, run_dir, progress=progress, trust=trust)
    except ActorDied as exc:  # SUMO died in the actor process: a crash, as if here
        conn.send(("crashed", exc.exitcode))
        return
    except BaseException as exc:  # noqa: BLE001 (handed to the parent, raised there)
        try:
            conn.send(("error", exc))
        except Exception:  # an exception that does not pickle
            conn.send(("error", RuntimeError(repr(exc))))
        return
    conn.send(("done", int(model.num_timesteps)))


def exit_name(exitcode: int | None) -> str:
    """How a process ended, from its exit code: the signal's name (SIGSEGV) or its status."""
    if exitcode is None or exitcode >= 0:
        return f"exit status {exitcode}"
    try:
        return signal.Signals(-exitcode).name
    except ValueError:
        return f"signal {-exitcode}"


def _newest_steps(run_dir: Path) -> int | None:
    from drivevlm_sumo.training.train import latest_checkpoint

    found = latest_checkpoint(run_dir) if run_dir.exists() else None
    return None if found is None else int(found[1])


def crashes(run_dir: Path) -> list[dict]:
    """The crashes recorded for the run in ``run_dir`` (oldest first)."""
    path = Path(run_dir) / CRASHES
    return json.loads(path.read_text()) if path.exists() else []


def train_restarting(
    cfg: TrainConfig, run_dir: Path, progress: bool = True, restarts: int = 3, trust: bool = False
) -> int:
    """``train(cfg, run_dir)`` in a child process, started again from its newest checkpoint
    up to ``restarts`` times when it dies by a signal; returns the steps trained.
    ``restarts=0`` trains in this process (no child, no protection)."""
    if isinstance(restarts, bool) or not isinstance(restarts, int) or restarts < 0:
        raise ValueError(f"restarts={restarts!r} must be an integer >= 0")
    run_dir = Path(run_dir)
    if restarts == 0:
        from drivevlm_sumo.training.train import train

        return int(train(cfg, run_dir, progress=progress, trust=trust).num_timesteps)
    ctx = mp.get_context("spawn")  # a fresh interpreter: no libsumo or torch state copied
    crashed = 0
    while True:
        receive, send = ctx.Pipe(duplex=False)
        child = ctx.Process(
            target=_child, args=(cfg, run_dir, progress, send, os.getpid(), trust), daemon=False
        )
        child.start()
        send.close()
        try:
            message = receive.recv() if _wait_readable(receive, child) else None
        except EOFError:
            message = None
        finally:
            child.join()
            receive.close()
        how, exitcode = exit_name(child.exitcode), child.exitcode
        if message is not None:
            kind, value = message
            if kind == "error":
                raise value
            if kind == "done":
                return value
            how, exitcode = f"the actor process: {exit_name(value)}", value  # "crashed"
        crashed += 1
        record = {
            "time": time.strftime("%Y-%m-%dT%H:%M:%S%z"),
            "how": how,
            "exitcode": exitcode,
            "resumes_from_step": _newest_steps(run_dir),
        }
        if run_dir.exists():
            write_text(run_dir / CRASHES, json.dumps(crashes(run_dir) + [record], indent=1))
        if crashed > restarts:
            raise TrainingCrashed(
                f"training in {run_dir} died {crashed} times ({record['how']} last; "
                f"restarts={restarts}); run the same command again to resume from step "
                f"{record['resumes_from_step']}"
            )
        print(
            f"training died ({record['how']}); restarting from step "
            f"{record['resumes_from_step']} ({crashed} of {restarts} restarts)",
            flush=True,
        )


def _wait_readable(conn, child) -> bool:
    """Wait for the child's message or its end; True when there is a message to read.
    Polled, not a blocking recv: a process the child started (an env worker) may hold the
    pipe's sending end open after the child died, and recv would then wait for ever."""
    while not conn.poll(1.0):
        if not child.is_alive():
            return conn.poll(0)
    return True
