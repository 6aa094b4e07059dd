"""Candidates rejected by the batched motor checks, read from the batches of every motor at once.

Most of the candidates a selection tries fail the first batched check (a small motor's rotor
against a large reflected inertia). The checks made in the cheapest groups are batched over the
catalog's motors, so which group each motor fails first, and on which task, is known from the
batches' utilisations: a candidate screened there is made without its results, which are read
from the batches when first asked (a report's table of the candidates tried) and equal those the
checks made one by one give. A task whose response is not at hand (the one an edit changed) is
not needed when the tasks at hand already fail every check of the first group.
"""

from __future__ import annotations

from collections.abc import Callable, Mapping
from dataclasses import dataclass
from functools import cached_property

import numpy as np

from .drivetrain import Candidate, Drivetrain, ScreenedChecks
from .motor_batch import CheckBatch
from .parts import Motor
from .registry import Check
from .transmission import Transmission


@dataclass(frozen=True)
class BatchedScreen:
    """For one transmission, the first group of the leading batched checks each motor fails.

    ``groups``: the mechanical check groups in the order they are made, as far as every check of
    a group is batched; ``tasks``: every task's name; ``at_hand``: per task, its batches by check
    name (None: its response not evaluated yet); ``fetch(k)``: task ``k``'s batches, evaluated.
    """

    groups: tuple[tuple[Check, ...], ...]
    tasks: tuple[str, ...]
    at_hand: tuple[Mapping[str, CheckBatch] | None, ...]
    fetch: Callable[[int], Mapping[str, CheckBatch]]

    @cached_property
    def complete(self) -> bool:
        """Every task's batches at hand."""
        return all(batches is not None for batches in self.at_hand)

    @cached_property
    def _failing(self) -> dict[str, np.ndarray]:
        """Per check, which motors fail it on some task at hand (as CheckResult.passed reads it)."""
        hand = [batches for batches in self.at_hand if batches is not None]
        return {
            check.name: np.logical_or.reduce([batches[check.name].utilisation > 1.0 for batches in hand])
            for group in self.groups
            for check in group
        }

    @cached_property
    def _positions(self) -> list[int]:
        """Per motor, the position of the first group it fails on a task at hand (len(groups): none)."""
        first = np.full(len(next(iter(self._failing.values()))), len(self.groups))
        for position in reversed(range(len(self.groups))):
            first[np.logical_or.reduce([self._failing[check.name] for check in self.groups[position]])] = position
        return first.tolist()

    @cached_property
    def _failing_lists(self) -> dict[str, list[bool]]:
        return {name: failing.tolist() for name, failing in self._failing.items()}

    def _failed(self, index: int, position: int) -> frozenset[str]:
        """The checks of group ``position`` that motor ``index`` fails on a task at hand."""
        failing = self._failing_lists
        return frozenset(check.name for check in self.groups[position] if failing[check.name][index])

    @cached_property
    def _rejected(self) -> list[bool]:
        """Per motor, :meth:`rejects` (made once for every motor); empty where no batch is at hand."""
        if not self.groups or all(batches is None for batches in self.at_hand):
            return []
        count = len(self.groups)
        if self.complete:
            return [position < count for position in self._positions]
        # a task not at hand may fail an earlier group, or more of this one
        first = [check.name for check in self.groups[0]]
        every = np.logical_and.reduce([self._failing[name] for name in first]).tolist()
        return [position == 0 and all_failed for position, all_failed in zip(self._positions, every, strict=True)]

    def rejects(self, index: int) -> bool:
        """Whether motor ``index`` is rejected by the batched groups, known from the tasks at hand."""
        rejected = self._rejected
        return bool(rejected) and rejected[index]

    @cached_property
    def _made(self) -> list[tuple[str, ...]]:
        """Per group position, the checks made one by one up to it."""
        return [
            tuple(check.name for g in self.groups[: position + 1] for check in g)
            for position in range(len(self.groups))
        ]

    def candidate(self, motor: Motor, transmission: Transmission, index: int) -> Candidate | None:
        """Motor ``index``'s candidate on the transmission if the batched groups reject it, else None (it
        passes them, or a task not at hand could change how it fails).

        Its checks are those made one by one up to the failing group (every task: the screen stops
        after the first group that fails on any), read from the batches.
        """
        if not self.rejects(index):
            return None
        position = self._positions[index]
        checks = ScreenedChecks(self.tasks, self._made[position], self._batches, index, self._failed(index, position))
        return Candidate(Drivetrain(motor, transmission), checks, screened=True)

    def _batches(self, task: int) -> Mapping[str, CheckBatch]:
        batches = self.at_hand[task]
        return self.fetch(task) if batches is None else batches


class Screens:
    """Each transmission's :class:`BatchedScreen`, made once: on the tasks whose responses are at hand,
    or made again on every task when a complete one is asked for.

    ``groups``: as :class:`BatchedScreen`'s; ``tasks``: every task's name; ``batches(transmission,
    task)``: that response's batches by check name (evaluating it if needed); ``at_hand(transmission)``:
    the tasks whose responses need no evaluation.
    """

    def __init__(
        self,
        groups: tuple[tuple[Check, ...], ...],
        tasks: tuple[str, ...],
        batches: Callable[[Transmission, int], Mapping[str, CheckBatch]],
        at_hand: Callable[[Transmission], list[int]],
    ) -> None:
        self.groups, self.tasks, self._batches, self._at_hand = groups, tasks, batches, at_hand
        self._kept: dict[tuple[int, str], tuple[Transmission, BatchedScreen]] = {}

    def get(self, transmission: Transmission, complete: bool) -> BatchedScreen:
        key = (transmission.axis, transmission.name)
        kept = self._kept.get(key)
        same = kept is not None and (kept[0] is transmission or kept[0] == transmission)
        if kept is not None and same and (kept[1].complete or not complete):
            return kept[1]

        def fetch(task: int) -> Mapping[str, CheckBatch]:
            return self._batches(transmission, task)

        ready = set(range(len(self.tasks))) if complete else set(self._at_hand(transmission))
        at_hand = tuple(fetch(task) if task in ready else None for task in range(len(self.tasks)))
        screen = BatchedScreen(self.groups, self.tasks, at_hand, fetch)
        self._kept[key] = (transmission, screen)
        return screen
