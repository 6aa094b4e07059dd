"""Each transmission's responses on each task, as a selection pass reads them: found by the
transmission's response key (its lead or reduction column, its friction and, where the axis's
motor is pinned, that rotor), evaluated when first needed (:mod:`.evaluated_responses`), and shared
as another transmission's where only the part differs."""

from __future__ import annotations

from collections.abc import Callable

import numpy as np

from ..motion.task_motion import TaskMotion
from ..runtime import DriveParameters, Friction, Machine
from .catalog import Catalog
from .demand import TaskDynamics, evaluate_task, kept_task_dynamics
from .drivetrain import Pin
from .evaluated_responses import EvaluatedResponses
from .response import AxisResponse, response_key
from .response_cache import ResponseCache, TaskSamples
from .transmission import Transmission


class TransmissionResponses:
    """The responses of the transmissions ``transmissions(axis)`` gives, on the drive ``drive``."""

    def __init__(
        self,
        machine: Machine,
        tasks: list[TaskMotion],
        catalog: Catalog,
        drive: DriveParameters,
        friction: Friction,
        pinned: dict[int, Pin],
        transmissions: Callable[[int], list[Transmission]],
        cache: ResponseCache | None,
        lazy: bool,
        samples: dict[int, TaskSamples],
    ) -> None:
        self.machine, self.tasks, self.catalog, self.drive, self.friction = machine, tasks, catalog, drive, friction
        self._pinned, self._transmissions = pinned, transmissions
        self._evaluated = EvaluatedResponses(machine, tasks, drive, friction, self._requests, cache, lazy, samples)
        # each transmission's own responses per task (None: not yet), with the transmission they are for
        self._by_transmission: dict[tuple[int, str], tuple[Transmission, list[AxisResponse | None]]] = {}
        self._keys: dict[tuple[int, str], tuple[Transmission, tuple]] = {}

    @property
    def generation(self) -> int:
        """A count that changes whenever responses are evaluated (what is at hand changes with it)."""
        return self._evaluated.generation

    def responses(self, transmission: Transmission) -> list[AxisResponse]:
        """Every task's response with ``transmission``: computed once per lead or ratio and friction
        (and evaluated at the rotor itself where the axis's motor is pinned: half the work)."""
        return [self.response_on(transmission, k) for k in range(len(self.tasks))]

    def response_on(self, transmission: Transmission, task: int) -> AxisResponse:
        """Task ``task``'s response with ``transmission`` (evaluated as :mod:`.evaluated_responses` says)."""
        key = (transmission.axis, transmission.name)
        entry = self._by_transmission.get(key)
        if entry is None or not _same(entry[0], transmission):
            entry = self._by_transmission[key] = (transmission, [None] * len(self.tasks))
        mine = entry[1]
        if mine[task] is None:
            base = self._evaluated.get(self.key(transmission), task)
            mine[task] = base if _same(base.transmission, transmission) else base.sharing(transmission)
        return mine[task]  # type: ignore[return-value]

    def at_hand(self, transmission: Transmission) -> list[bool]:
        """Per task, whether its response with ``transmission`` needs no evaluation."""
        return [response is not None for response in self._evaluated.found(self.key(transmission))]

    def task_order(self, transmission: Transmission) -> list[int]:
        """The tasks, those whose response with ``transmission`` is at hand first."""
        ready = self.at_hand(transmission)
        return sorted(range(len(self.tasks)), key=lambda k: not ready[k])

    def key(self, transmission: Transmission) -> tuple:
        """What ``transmission``'s responses are found by (made once per transmission)."""
        kept = self._keys.get((transmission.axis, transmission.name))
        if kept is not None and _same(kept[0], transmission):
            return kept[1]
        pin = self._pinned.get(transmission.axis, Pin())
        rotor = self.catalog.motor(pin.motor).rotor_inertia_kg_m2 if pin.motor is not None else None
        key = (*response_key(transmission), rotor)
        self._keys[(transmission.axis, transmission.name)] = (transmission, key)
        return key

    def prefetch(self, needs: list[tuple[Transmission, int]]) -> None:
        """Evaluate the responses of ``needs`` (transmission, task), those of every axis in one call per task."""
        self._evaluated.prefetch([(self.key(transmission), task) for transmission, task in needs])

    def task_dynamics(self, task: int, transmission: np.ndarray, load_inertia_kg_m2: np.ndarray | None) -> TaskDynamics:
        """:func:`evaluate_task` of task ``task`` on this drive (``transmission``: the shaft inertias
        without the rotors), kept in the cache (:func:`kept_task_dynamics`)."""
        friction, cache = self.friction, self._evaluated.cache
        if cache is None:
            return evaluate_task(self.machine, self.tasks[task], self.drive, friction, transmission, load_inertia_kg_m2)
        digest = self._evaluated.samples(task).digest
        return kept_task_dynamics(
            cache, self.machine, self.tasks[task], digest, self.drive, friction, transmission, load_inertia_kg_m2
        )

    def _requests(self) -> dict[tuple, tuple[Transmission, float | None]]:
        """Every response key the axes may read, with its request (the first transmission that has it)."""
        wanted: dict[tuple, tuple[Transmission, float | None]] = {}
        for axis in range(6):
            for transmission in self._transmissions(axis):
                key = self.key(transmission)
                wanted.setdefault(key, (transmission, key[-1]))
        return wanted


def _same(a: Transmission, b: Transmission) -> bool:
    return a is b or a == b
