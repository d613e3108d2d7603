"""The progress bar of long jobs (driving, evaluation, sweeps, traffic reports): a label, a
bar, done of total, one line of live figures, time spent and time left."""

from __future__ import annotations

from rich.progress import (
    BarColumn,
    MofNCompleteColumn,
    Progress,
    TextColumn,
    TimeElapsedColumn,
    TimeRemainingColumn,
)


def progress_bar(enabled: bool, figures: str) -> Progress:
    """A rich progress bar; ``figures`` formats the task's fields, e.g.
    ``"{task.fields[rate]:>7.0f} steps/s"``."""
    return Progress(
        TextColumn("[bold]{task.description}"),
        BarColumn(),
        MofNCompleteColumn(),
        TextColumn(figures),
        TimeElapsedColumn(),
        TimeRemainingColumn(),
        disable=not enabled,
    )
