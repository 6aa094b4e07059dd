"""Tasks already sampled, kept by what they were sampled from: a server's edit samples again only
the task it edits (the others are the very objects of the last request)."""

from __future__ import annotations

from ..io.recent import Recent
from .task_motion import TaskMotion


class SampledTasks(Recent[TaskMotion]):
    """The last ``size`` tasks sampled, by (machine, source, task spec); safe to share between threads."""

    def __init__(self, size: int = 32) -> None:
        super().__init__(size)
