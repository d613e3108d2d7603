"""The progress of long jobs (training, driving, evaluation, sweeps, traffic reports): on a
terminal a rich bar (a label, a bar, done of total, one line of live figures, time spent
and time left); elsewhere (a log file, a pipe, CI) one plain line every few seconds with
the same figures, so ``drivevlm-sumo quickstart > log`` shows how far it is."""

from __future__ import annotations

import sys
import time
from typing import Any, TextIO

from rich.progress import (
    BarColumn,
    MofNCompleteColumn,
    Progress,
    TaskID,
    TextColumn,
    TimeElapsedColumn,
    TimeRemainingColumn,
)

PLAIN_EVERY_S = 10.0  # seconds between two plain progress lines


def clock(seconds: float | None) -> str:
    """``h:mm:ss``, ``-:--:--`` when unknown."""
    if seconds is None or seconds != seconds or seconds == float("inf"):
        return "-:--:--"
    s = int(seconds)
    return f"{s // 3600}:{s // 60 % 60:02d}:{s % 60:02d}"


class _Task:
    def __init__(self, description: str, total: float | None, fields: dict[str, Any]):
        self.description, self.total, self.fields = description, total, fields
        self.completed = 0.0
        self.start = time.monotonic()
        self.first: float | None = None  # progress already done when the task began


class PlainProgress:
    """The part of ``rich.progress.Progress`` the project uses, printing a plain line
    (``label: done/total, figures, elapsed, ETA``) at most every ``every_s`` seconds and
    when a task completes."""

    def __init__(self, figures: str, every_s: float = PLAIN_EVERY_S, stream: TextIO | None = None):
        self.figures, self.every_s = figures, every_s
        self.stream = stream
        self.tasks: dict[TaskID, _Task] = {}
        self._last = 0.0

    def __enter__(self) -> PlainProgress:
        return self

    def __exit__(self, *exc: object) -> None:
        return None

    def add_task(self, description: str, total: float | None = None, **fields: Any) -> TaskID:
        task_id = TaskID(len(self.tasks))
        self.tasks[task_id] = _Task(description, total, fields)
        return task_id

    def update(
        self,
        task_id: TaskID,
        advance: float | None = None,
        completed: float | None = None,
        total: float | None = None,
        **fields: Any,
    ) -> None:
        task = self.tasks[task_id]
        if total is not None:
            task.total = total
        if completed is not None:
            task.completed = completed
        if advance:
            task.completed += advance
        task.fields.update(fields)
        if task.first is None:
            task.first = task.completed  # resumed work is not part of the rate
            return
        now = time.monotonic()
        done = task.total is not None and task.completed >= task.total
        if done or now - self._last >= self.every_s:
            self._last = now
            print(self.line(task, now), file=self.stream or sys.stdout, flush=True)

    def line(self, task: _Task, now: float) -> str:
        elapsed = now - task.start
        new = task.completed - (task.first or 0.0)
        eta = None
        if task.total is not None and new > 0:
            eta = max(task.total - task.completed, 0.0) * elapsed / new  # PPO may overshoot
        total = "?" if task.total is None else f"{task.total:g}"
        figures = self.figures.format(task=task).strip()
        return (
            f"{task.description}: {task.completed:g}/{total}, {figures}, "
            f"elapsed {clock(elapsed)}, ETA {clock(eta)}"
        )


def progress_bar(enabled: bool, figures: str) -> Progress | PlainProgress:
    """A rich progress bar on a terminal, plain lines elsewhere; ``figures`` formats the
    task's fields, e.g. ``"{task.fields[rate]:>7.0f} steps/s"``."""
    if enabled and not sys.stdout.isatty():
        return PlainProgress(figures)
    return Progress(
        TextColumn("[bold]{task.description}"),
        BarColumn(),
        MofNCompleteColumn(),
        TextColumn(figures),
        TimeElapsedColumn(),
        TimeRemainingColumn(),
        disable=not enabled,
    )
