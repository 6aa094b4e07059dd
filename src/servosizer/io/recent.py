"""The values a long-running process computed for its last few keys, kept for the next request."""

from __future__ import annotations

import threading
from collections import OrderedDict
from collections.abc import Callable, Hashable
from typing import Generic, TypeVar

V = TypeVar("V")


class Recent(Generic[V]):
    """The values of the last ``size`` keys asked for, the least recently used dropped (and, with
    ``weigh``, beyond ``max_weight`` of the values' weights together, e.g. their bytes); safe to share
    between threads (a value is computed outside the lock: two threads may compute one twice)."""

    def __init__(self, size: int, weigh: Callable[[V], int] | None = None, max_weight: int = 0) -> None:
        self.size, self._weigh, self.max_weight = size, weigh, max_weight
        self._entries: OrderedDict[Hashable, V] = OrderedDict()
        self._weights: dict[Hashable, int] = {}
        self._weight = 0
        self._lock = threading.Lock()

    def kept(self, key: Hashable) -> V | None:
        """The value kept by ``key`` (now the most recently used), or None."""
        with self._lock:
            if key not in self._entries:
                return None
            self._entries.move_to_end(key)
            return self._entries[key]

    def keep(self, key: Hashable, value: V) -> None:
        """Keep ``value`` by ``key``, the least recently used dropped beyond ``size`` (or ``max_weight``)."""
        weight = 0 if self._weigh is None else self._weigh(value)
        with self._lock:
            self._weight += weight - self._weights.pop(key, 0)
            self._entries[key], self._weights[key] = value, weight
            self._entries.move_to_end(key)
            while len(self._entries) > self.size or self._weight > self.max_weight:  # unweighed: 0 > 0
                dropped, _ = self._entries.popitem(last=False)
                self._weight -= self._weights.pop(dropped)

    def get(self, key: Hashable, compute: Callable[[], V]) -> tuple[V, bool]:
        """The value kept by ``key``, or ``compute()`` kept; and whether it was kept already."""
        with self._lock:
            if key in self._entries:
                self._entries.move_to_end(key)
                return self._entries[key], True
        value = compute()
        self.keep(key, value)
        return value, False
