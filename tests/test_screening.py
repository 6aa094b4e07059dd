"""The batched screen on its own: which group each motor fails first, and when a task not at hand is needed."""

from __future__ import annotations

import numpy as np

from servosizer.sizing.check_result import CheckResult
from servosizer.sizing.kinds import stage_groups
from servosizer.sizing.motor_batch import CheckBatch
from servosizer.sizing.screening import BatchedScreen

GROUPS = tuple(g for g in stage_groups("mechanical")[:2])  # inertia ratio, then speed: each batched, alone


def _batches(inertia_ratio: list[float], speed: list[float]) -> dict[str, CheckBatch]:
    def batch(name: str, uses: list[float]) -> CheckBatch:
        return CheckBatch(np.array(uses), lambda i: CheckResult(name, uses[i], uses[i], 1.0, "", None, name))

    return {"inertia_ratio": batch("inertia_ratio", inertia_ratio), "speed": batch("speed", speed)}


def test_a_task_not_at_hand_is_needed_unless_the_first_group_fails_on_the_tasks_at_hand():
    assert [[c.name for c in g] for g in GROUPS] == [["inertia_ratio"], ["speed"]]
    edited = _batches([2.0, 0.5, 0.5], [0.5, 0.5, 0.5])  # motor 0 fails the inertia ratio on the edited task only
    unedited = _batches([0.5, 2.0, 0.5], [3.0, 0.5, 0.5])  # motor 0 fails the speed there, motor 1 the ratio
    fetched: list[int] = []

    def fetch(task: int) -> dict[str, CheckBatch]:
        fetched.append(task)
        return edited

    screen = BatchedScreen(GROUPS, ("edited", "unedited"), (None, unedited), fetch)
    assert not screen.complete
    assert screen.candidate(None, None, 0) is None  # the edited task may fail an earlier group: undecided
    assert screen.candidate(None, None, 2) is None  # passes both groups where known
    decided = screen.candidate(None, None, 1)
    assert decided is not None and decided.failed_checks == ["inertia_ratio"] and not decided.passed
    assert fetched == []  # decided without the edited task
    assert {task: list(results) for task, results in decided.checks.items()} == {
        "edited": ["inertia_ratio"],
        "unedited": ["inertia_ratio"],
    }
    assert fetched == [0]  # the edited task's batches read once its results were asked for
    assert decided.checks["edited"]["inertia_ratio"].utilisation == 0.5

    whole = BatchedScreen(GROUPS, ("edited", "unedited"), (edited, unedited), fetch)
    first = whole.candidate(None, None, 0)
    assert first.failed_checks == ["inertia_ratio"]  # the edited task fails the first group: not the speed
    assert list(first.checks["unedited"]) == ["inertia_ratio"]
    assert whole.candidate(None, None, 2) is None


def test_with_no_task_at_hand_nothing_is_decided():
    screen = BatchedScreen(GROUPS, ("a", "b"), (None, None), lambda task: _batches([2.0], [2.0]))
    assert not screen.rejects(0) and screen.candidate(None, None, 0) is None
