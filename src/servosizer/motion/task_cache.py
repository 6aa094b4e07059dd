"""Tasks already sampled, kept by what they were sampled from: a server's edit samples again only
the task it edits (the others are the very objects of the last request), and of that task only the
moves it edits (the others are executed from the same pose as before: their samples are kept)."""

from __future__ import annotations

from ..io.recent import Recent
from ..runtime.checks import RangeLimitError
from .moves import ActuatorMotion
from .task_motion import TaskMotion


class ExecutedMoves(Recent[tuple[ActuatorMotion, list[RangeLimitError]]]):
    """The last ``size`` moves executed (their samples from the move's start, and the ranges they
    leave), by (machine, planned move, duration, start pose, rate, whether ranges are checked)."""

    def __init__(self, size: int = 256) -> None:
        super().__init__(size)


class SampledTasks(Recent[TaskMotion]):
    """The last ``size`` tasks sampled, by (machine, source, task spec), and the moves they executed
    (:attr:`moves`); safe to share between threads."""

    def __init__(self, size: int = 32) -> None:
        super().__init__(size)
        self.moves = ExecutedMoves()
