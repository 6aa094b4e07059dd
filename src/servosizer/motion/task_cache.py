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
    leave), by (machine, planned move, duration, start pose, rate, whether ranges are checked), at
    most ``max_bytes`` of samples together."""

    def __init__(self, size: int = 256, max_bytes: int = 32 * 2**20) -> None:
        super().__init__(size, _sample_bytes, max_bytes)


class SampledTasks(Recent[TaskMotion]):
    """The last ``size`` tasks sampled, by (machine, source, task spec), and the moves they executed
    (:attr:`moves`); safe to share between threads."""

    def __init__(self, size: int = 32) -> None:
        super().__init__(size)
        self.moves = ExecutedMoves()


def _sample_bytes(executed: tuple[ActuatorMotion, list[RangeLimitError]]) -> int:
    motion = executed[0]
    return motion.t.nbytes + motion.q.nbytes + motion.qd.nbytes + motion.qdd.nbytes
