"""Tasks already sampled, kept by what they were sampled from: a server's edit samples again only
the task it edits (the others are the very objects of the last request)."""

from __future__ import annotations

import threading
from collections import OrderedDict
from collections.abc import Callable, Hashable
from typing import TYPE_CHECKING

if TYPE_CHECKING:
    from .task_motion import TaskMotion


class SampledTasks:
    """The last ``size`` tasks sampled, by (machine, source, task spec); safe to share between threads."""

    def __init__(self, size: int = 32) -> None:
        self.size = size
        self._entries: OrderedDict[Hashable, TaskMotion] = OrderedDict()
        self._lock = threading.Lock()

    def get(self, key: Hashable, sample: Callable[[], TaskMotion]) -> tuple[TaskMotion, bool]:
        """The task kept by ``key``, or ``sample()`` kept; and whether it was kept already."""
        with self._lock:
            task = self._entries.get(key)
            if task is not None:
                self._entries.move_to_end(key)
                return task, True
        task = sample()
        with self._lock:
            self._entries[key] = task
            while len(self._entries) > self.size:
                self._entries.popitem(last=False)
        return task, False
