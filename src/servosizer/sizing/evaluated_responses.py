"""The axis responses one selection pass reads: per response key and task, evaluated once, when first
needed or asked for together.

A pass that keeps every candidate evaluates them all at once. A lazy pass (or any pass with a
cache) takes first the responses the cache holds whole (a task left unedited since the sizing
before; a cache that holds none: everything at once), and evaluates the others when asked: an axis
none of whose responses is at hand, for all of its transmissions on that task (each of its
candidates reads it); otherwise the one asked for. Asked for together (:meth:`prefetch`), those of
every axis waiting are evaluated in one call per task.
"""

from __future__ import annotations

from collections.abc import Callable

from ..motion.task_motion import TaskMotion
from ..runtime import DriveParameters, Friction, Machine
from .response import AxisResponse, axis_responses, held_responses
from .response_cache import ResponseCache, TaskSamples
from .transmission import Transmission

#: A response's request: the transmission and, for a pinned motor, its rotor inertia.
Request = tuple[Transmission, float | None]


class EvaluatedResponses:
    """Responses by key ((axis, lead or column, friction, rotor) as :meth:`TransmissionResponses.key` makes
    it) and task; ``requests()`` gives every key a pass may read, made when first needed."""

    def __init__(
        self,
        machine: Machine,
        tasks: list[TaskMotion],
        drive: DriveParameters,
        friction: Friction,
        requests: Callable[[], dict[tuple, Request]],
        cache: ResponseCache | None,
        lazy: bool,
        samples: dict[int, TaskSamples],
    ) -> None:
        self.machine, self.tasks, self.drive, self.friction = machine, tasks, drive, friction
        self.cache, self.lazy = cache, lazy
        self._requests = requests
        self._wanted: dict[tuple, Request] = {}
        self._per_task: dict[tuple, list[AxisResponse | None]] = {}  # None: not yet
        self._samples = samples  # per task, made when first evaluated (shared by the passes of a selection)
        self.generation = 0  # how many times responses were evaluated (what is at hand changes with it)

    def found(self, key: tuple) -> list[AxisResponse | None]:
        """The responses of ``key`` per task, None where not evaluated yet."""
        if not self._wanted:
            self._start()
        return self._per_task[key]

    def get(self, key: tuple, task: int) -> AxisResponse:
        """Task ``task``'s response of ``key``, evaluated if it is not yet."""
        found = self.found(key)
        if found[task] is None:
            self.prefetch([(key, task)])
        return found[task]  # type: ignore[return-value]

    def prefetch(self, needs: list[tuple[tuple, int]]) -> None:
        """Evaluate the responses of ``needs`` (key, task) not yet evaluated, in one call per task (as
        :meth:`get` would one by one)."""
        by_task: dict[int, list[tuple]] = {}
        for key, task in needs:
            if self.found(key)[task] is not None:
                continue
            mine = [k for k in self._wanted if k[0] == key[0]]
            read = any(r is not None for k in mine for r in self._per_task[k])
            keys = by_task.setdefault(task, [])
            keys += [k for k in ([key] if read else mine) if self._per_task[k][task] is None and k not in keys]
        for task, keys in by_task.items():
            self.evaluate(keys, task)

    def evaluate(self, keys: list[tuple], task: int) -> None:
        """The responses of ``keys`` on task ``task`` (those the cache holds whole taken from it)."""
        requests = [self._wanted[key] for key in keys]
        made = axis_responses(
            self.machine, self.tasks[task], self.drive, requests, self.friction, self.cache, self.samples(task)
        )
        for key, response in zip(keys, made, strict=True):
            self._per_task[key][task] = response
        self.generation += 1

    def samples(self, task: int) -> TaskSamples:
        if task not in self._samples:
            self._samples[task] = TaskSamples.of(self.tasks[task])
        return self._samples[task]

    def _start(self) -> None:
        self._wanted = self._requests()
        self._per_task = {key: [None] * len(self.tasks) for key in self._wanted}
        self.generation += 1
        held: list[list[AxisResponse | None]] = []
        if self.lazy and self.cache is not None:
            requests = list(self._wanted.values())
            held = [
                held_responses(
                    self.machine, motion, self.drive, requests, self.friction, self.cache, self.samples(k).digest
                )
                for k, motion in enumerate(self.tasks)
            ]
        if not self.lazy or (self.cache is not None and not any(r is not None for rs in held for r in rs)):
            # Everything at once: a pass that keeps its candidates, or the first sizing a cache sees
            # (which it then holds whole for the next: a repeated request evaluates nothing).
            for task in range(len(self.tasks)):
                self.evaluate(list(self._wanted), task)
            return
        for task, responses in enumerate(held):
            for key, response in zip(self._wanted, responses, strict=True):
                self._per_task[key][task] = response
            if any(response is not None for response in responses):  # a task left unedited: all of it
                self.evaluate([key for key in self._wanted if self._per_task[key][task] is None], task)
