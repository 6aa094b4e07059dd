"""The sizing's responses: the load inertia probed along each motor against the compiled Jacobian, and the
cache of task stretches a server keeps across edits giving the same sizing as none."""

from __future__ import annotations

import copy
import json
import threading

import numpy as np
import pytest

from servosizer.io.recent import Recent
from servosizer.motion import task_motion
from servosizer.motion.task_cache import SampledTasks
from servosizer.motion.task_file import TaskError, parse_tasks
from servosizer.motion.task_motion import task_motions
from servosizer.report.summary import samples_csv, summary_dict
from servosizer.runtime import DriveParameters
from servosizer.sizing.demand import evaluate_task
from servosizer.sizing.evaluated_responses import EvaluatedResponses
from servosizer.sizing.kinds import transmission_options
from servosizer.sizing.response import axis_responses
from servosizer.sizing.response_cache import ResponseCache, stretches
from servosizer.sizing.selection import Pin, SizingOptions
from servosizer.web import service


@pytest.fixture(scope="module")
def documents() -> service.Documents:
    return service.read_documents(None, None, None)


def _summary(
    documents: service.Documents, cache: ResponseCache | None = None, tasks: SampledTasks | None = None
) -> str:
    sizing, machine = service.size(documents, cache=cache, tasks_cache=tasks)
    return json.dumps(summary_dict(sizing, machine, documents.sources), sort_keys=True)


def test_the_probed_load_inertia_is_the_jacobians(documents):
    """The load inertia each motor sees (probed: torques less friction are affine in q̈) against the one
    from the compiled (q̇, q̈) Jacobian's mass-matrix diagonal, on the chosen drive trains."""
    sizing, machine = service.size(documents)
    transmission = np.array([s.chosen.drivetrain.transmission.inertia_kg_m2 for s in sizing.selections])
    for dynamics in sizing.dynamics:
        jacobian = evaluate_task(machine, dynamics.task, sizing.drive, sizing.options.friction, transmission)
        probed, expected = dynamics.load_inertia_kg_m2, jacobian.load_inertia_kg_m2
        assert np.all(expected > 0)
        assert np.abs(probed - expected).max() <= 1e-12 * np.abs(expected).max()


def test_stretches_run_from_rest_to_rest():
    qd = np.zeros((7, 6))
    qd[1:3, 0] = 1.0  # a move, then rest at row 3
    qd[4:, 2] = -1.0  # a move to the end
    assert stretches(qd) == [(0, 1), (1, 4), (4, 7)]
    assert stretches(np.ones((3, 6))) == [(0, 3)]


def test_an_edit_of_one_move_leaves_the_others_samples_to_the_bit(documents):
    """Whatever the edited move's sample count (the compiled kernels' vector lanes and scalar tail round
    a sample's last bit differently), its end pose is the same bits, and so is every sample of the
    moves after it: their stretches are found in the cache again."""
    machine = service.machine_for(documents.model, documents.sources.model)
    tasks = [service.sampled_tasks(machine, documents)[1]]
    for k in range(12):
        task = copy.deepcopy(documents.task)
        task["task"][1]["move"][0]["acceleration_m_s2"] = round(3.0 + 0.051 * k, 6)
        edited = service.Documents(documents.model, task, documents.catalog, documents.sources)
        tasks.append(service.sampled_tasks(machine, edited)[1])
    reference = tasks[0]
    assert len({task.segments[0].stop % 8 for task in tasks}) == 8  # the edited move's length: every place in 8 lanes
    for task in tasks[1:]:
        for before, after in zip(reference.segments[1:], task.segments[1:], strict=True):
            for name in ("q", "qd", "qdd"):
                a = getattr(reference, name)[before.first : before.stop]
                b = getattr(task, name)[after.first : after.stop]
                assert np.array_equal(a, b), (after.label, name, np.abs(a - b).max())


def test_a_cache_gives_the_same_sizing_and_evaluates_only_the_edited_move(documents):
    plain = _summary(documents)
    cache = ResponseCache()
    assert _summary(documents, cache) == plain  # filled
    misses = cache.misses
    assert _summary(documents, cache) == plain and cache.misses == misses  # repeated: all from the cache
    task = copy.deepcopy(documents.task)
    task["task"][0]["move"][0]["acceleration_m_s2"] = 3.5
    edited = service.Documents(documents.model, task, documents.catalog, documents.sources)
    hits = cache.hits
    assert _summary(edited, cache) == _summary(edited)
    assert cache.hits > hits  # the unedited stretches came from the cache
    tasks = SampledTasks()  # and with the tasks kept too (the server keeps both)
    assert _summary(documents, cache, tasks) == plain and _summary(edited, cache, tasks) == _summary(edited)
    assert _summary(documents, cache, tasks) == plain
    small = ResponseCache(max_bytes=1)  # everything dropped at once: still the same answer
    assert _summary(edited, small) == _summary(edited)


def test_a_task_sampled_again_gets_its_responses_back_whole_and_an_edited_one_does_not(documents):
    """The responses of a task whose samples, times and figures are unchanged come back as they were (the
    figures they computed kept), on the new task object; a task differing in one sample is evaluated."""
    machine = service.machine_for(documents.model, documents.sources.model)
    task = service.sampled_tasks(machine, documents)[0]
    catalog = service.parse_catalog(documents.catalog, documents.sources.catalog)

    drive, friction = DriveParameters.from_model(machine.model), SizingOptions().friction
    requests = [(t, None) for t in transmission_options(machine.model, catalog, 0)[:2]]
    cache = ResponseCache()
    first = axis_responses(machine, task, drive, requests, friction, cache)
    demand = first[0].shared_demand("preload")  # computed once, kept with the response
    again = copy.deepcopy(task)
    back = axis_responses(machine, again, drive, requests, friction, cache)
    assert all(r.task is again for r in back)
    assert back[0].torque_nm[0] is first[0].torque_nm[0] and back[0].shared_demand("preload") is demand
    edited = copy.deepcopy(task)
    edited.qdd[5, 0] += 1.0
    fresh = axis_responses(machine, edited, drive, requests, friction, cache)
    assert fresh[0].torque_nm[0] is not first[0].torque_nm[0]
    assert fresh[0].torque_nm[0][5] != first[0].torque_nm[0][5]
    plain = axis_responses(machine, edited, drive, requests, friction)  # no cache: the same figures
    for a, b in zip(fresh, plain, strict=True):
        assert np.array_equal(a.torque_nm[1], b.torque_nm[1]) and np.array_equal(a.load_inertia[0], b.load_inertia[0])


def test_recent_values_drop_the_least_recently_used_beyond_their_count_and_weight():
    """What the server keeps by count and, for the moves it executed, by their samples' bytes."""
    recent = Recent(3, weigh=len, max_weight=10)
    for key in "abc":
        recent.keep(key, key * 3)  # 9 together
    assert recent.kept("a") == "aaa"  # now the most recently used
    recent.keep("d", "dd")  # 11 together: b, the least recently used, is dropped
    assert [recent.kept(key) for key in "bacd"] == [None, "aaa", "ccc", "dd"]
    recent.keep("e", "e")  # four values: the least recently used (a) dropped by count
    assert [recent.kept(key) for key in "acde"] == [None, "ccc", "dd", "e"]
    recent.keep("f", "f" * 11)  # heavier than the bound alone: nothing is kept
    assert all(recent.kept(key) is None for key in "cdef")
    assert recent.get("g", lambda: "gg") == ("gg", False) and recent.get("g", lambda: "x") == ("gg", True)


def test_a_task_left_unedited_is_not_sampled_again_and_still_counts_its_samples(documents, monkeypatch):
    """Nor are the moves of an edited task that start from the pose they started from before."""
    machine = service.machine_for(documents.model, documents.sources.model)
    cache = SampledTasks()
    first = service.sampled_tasks(machine, documents, cache)
    executed: list[object] = []
    execute = task_motion._execute
    monkeypatch.setattr(task_motion, "_execute", lambda *args: executed.append(args[1]) or execute(*args))
    assert [a is b for a, b in zip(first, service.sampled_tasks(machine, documents, cache), strict=True)] == [
        True,
        True,
    ]
    task = copy.deepcopy(documents.task)
    task["task"][0]["move"][0]["acceleration_m_s2"] = 3.5
    edited = service.Documents(documents.model, task, documents.catalog, documents.sources)
    again = service.sampled_tasks(machine, edited, cache)
    assert again[0] is not first[0] and again[1] is first[1]  # only the edited task sampled again
    assert len(executed) == 1 and executed[0].acceleration_m_s2 == 3.5  # of its four moves, the edited one
    plain = service.sampled_tasks(machine, edited)
    for kept, fresh in zip(again, plain, strict=True):
        assert all(np.array_equal(getattr(kept, f), getattr(fresh, f)) for f in ("t", "q", "qd", "qdd", "payload_kg"))
    task_file = parse_tasks(documents.task, documents.sources.tasks)
    total = sum(t.t.size for t in first)
    assert [t.t.size for t in task_motions(machine, task_file, total, cache)] == [t.t.size for t in first]
    with pytest.raises(TaskError, match="limit"):  # the kept tasks count against the limit as before
        task_motions(machine, task_file, total - 1, cache)


def test_with_the_unedited_task_at_hand_the_edited_one_is_evaluated_only_where_it_decides(documents, monkeypatch):
    """With the unedited task's responses at hand (the cache), every pass reads them first: the deciding
    pass evaluates the edited task only for the transmissions where some candidate passes on the
    unedited one, and the final pass only where some candidate passes the batched checks there (the
    others are screened on the unedited task: a report's table reads their results from the batches).
    The edited task is evaluated for fewer than half the transmissions a sizing without a cache
    evaluates it for, those the axes wait for at once in one call, and the answer is the same."""
    cache, tasks = ResponseCache(), SampledTasks()
    _summary(documents, cache, tasks)
    task = copy.deepcopy(documents.task)
    task["task"][0]["move"][0]["acceleration_m_s2"] = 3.5
    edited = service.Documents(documents.model, task, documents.catalog, documents.sources)
    evaluated: list[tuple[int, int]] = []
    evaluate = EvaluatedResponses.evaluate

    def recording(self, keys, task_index):
        evaluated.append((task_index, len(keys)))
        return evaluate(self, keys, task_index)

    monkeypatch.setattr(EvaluatedResponses, "evaluate", recording)
    plain, machine = service.size(edited)
    without_cache = sum(count for task_index, count in evaluated if task_index == 0)
    evaluated.clear()
    cached, _ = service.size(edited, cache=cache, tasks_cache=tasks)
    with_cache = sum(count for task_index, count in evaluated if task_index == 0)
    assert 0 < with_cache < without_cache / 2, (with_cache, without_cache)
    # the axes waiting for the edited task are evaluated together: fewer calls than responses
    calls = sum(1 for task_index, count in evaluated if task_index == 0 and count)
    assert calls <= with_cache / 2, evaluated
    assert summary_dict(cached, machine, edited.sources) == summary_dict(plain, machine, edited.sources)
    # every candidate tried, result for result (those screened on the unedited task evaluate the
    # edited one when their results are first read)
    tried = [(s.axis, c.drivetrain.names(), repr(c.checks)) for s in plain.selections for c in s.candidates]
    assert [(s.axis, c.drivetrain.names(), repr(c.checks)) for s in cached.selections for c in s.candidates] == tried


def test_two_sizings_at_once_sharing_the_caches_answer_as_without_them(documents):
    """The server computes two requests at once: both read and fill the same caches (the responses, what
    they keep once read, the sampled tasks); each answer must be the one computed alone without any."""
    cache, tasks = ResponseCache(), SampledTasks()
    _summary(documents, cache, tasks)

    def edited(factor: float, task: int) -> service.Documents:
        data = copy.deepcopy(documents.task)
        move = data["task"][task]["move"][0]
        move["acceleration_m_s2"] = round(move["acceleration_m_s2"] * factor, 6)
        return service.Documents(documents.model, data, documents.catalog, documents.sources)

    edits = [edited(0.8 + 0.03 * k, k % 2) for k in range(4)]
    answers: list[str | None] = [None] * len(edits)

    def size(indices: range) -> None:
        for k in indices:
            answers[k] = _summary(edits[k], cache, tasks)

    threads = [threading.Thread(target=size, args=(range(j, len(edits), 2),)) for j in range(2)]
    for thread in threads:
        thread.start()
    for thread in threads:
        thread.join()
    assert answers == [_summary(edit) for edit in edits]


def test_an_edited_catalog_entry_is_checked_again_on_a_task_left_unedited(documents):
    """A check's result is kept with the response it was made on (a task left unedited brings them to the
    next sizing), found by the parts' figures: a catalog entry edited between two sizings must be checked
    again, and the answer be the one computed without any cache."""
    cache, tasks = ResponseCache(), SampledTasks()
    before = json.loads(_summary(documents, cache, tasks))
    chosen = before["axes"]["M1"]["motor"]
    catalog = copy.deepcopy(documents.catalog)
    motor = next(m for m in catalog["motor"] if m["name"] == chosen)
    motor["peak_torque_nm"] *= 0.3  # its torque checks read other figures
    motor["rated_torque_nm"] *= 0.3
    edited = service.Documents(documents.model, documents.task, catalog, documents.sources)
    after = _summary(edited, cache, tasks)
    assert after == _summary(edited)
    assert json.loads(after)["axes"]["M1"]["checks"] != before["axes"]["M1"]["checks"]  # the edit is seen


def test_options_and_pins_switched_between_sizings_on_one_cache_answer_as_without_it(documents):
    """What a response keeps once read (batches, masks, check results) is found by the options and the
    parts: edits sized one after another on one cache with other loss models, inertia-ratio limits and
    pins must each answer as the same request without any cache."""
    cache, tasks = ResponseCache(), SampledTasks()
    steps = [
        (SizingOptions(), None),
        (SizingOptions(losses="efficiency"), None),
        (SizingOptions(inertia_ratio_max=5.0), {0: Pin(motor="SGM7J-08A"), 4: Pin(transmission="NPT005 MF i=8")}),
        (SizingOptions(), None),
    ]
    for k, (options, pinned) in enumerate(steps):
        task = copy.deepcopy(documents.task)
        move = task["task"][k % 2]["move"][0]
        move["acceleration_m_s2"] = round(move["acceleration_m_s2"] * (0.9 + 0.02 * k), 6)
        edited = service.Documents(documents.model, task, documents.catalog, documents.sources)
        cached, machine = service.size(edited, options, pinned, cache, tasks)
        plain, _ = service.size(edited, options, pinned)
        assert summary_dict(cached, machine, edited.sources) == summary_dict(plain, machine, edited.sources), k
        assert samples_csv(cached) == samples_csv(plain), k  # every sample's torques (the task left unedited's kept)
