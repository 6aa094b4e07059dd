"""The checks of candidate drive trains on one axis: the responses computed once per transmission,
a candidate screened by its mechanical checks (cheapest first), then completed with the smallest
amplifier and resistor that pass."""

from __future__ import annotations

from collections.abc import Iterator, Mapping
from itertools import takewhile

import numpy as np

from ..motion.task_motion import TaskMotion
from ..runtime import DriveParameters, Machine
from .batched_masks import BatchedMasks
from .catalog import Catalog
from .check_result import AxisDemand, CheckResult
from .completing_search import first_completion
from .demand import TaskDynamics, evaluate_task, kept_task_dynamics
from .drivetrain import Candidate, Drivetrain, Pin, SizingOptions
from .evaluated_responses import EvaluatedResponses
from .kinds import report_order, stage_groups, transmission_options
from .motor_batch import CheckBatch, MotorBatch, MotorTable
from .parts import Motor, Part
from .registry import Check, CheckContext, kept_result
from .response import AxisResponse, response_key
from .response_cache import ResponseCache, TaskSamples
from .screening import BatchedScreen, FreeVerdicts, Screens
from .transmission import Transmission


class Evaluator:
    """Checks of candidate drive trains on one axis, the responses cached per transmission."""

    def __init__(
        self,
        machine: Machine,
        tasks: list[TaskMotion],
        catalog: Catalog,
        options: SizingOptions,
        drive: DriveParameters,
        pinned: dict[int, Pin] | None = None,
        cache: ResponseCache | None = None,
        lazy: bool = False,
        samples: dict[int, TaskSamples] | None = None,
    ) -> None:
        self.machine, self.tasks, self.catalog, self.options, self.drive = machine, tasks, catalog, options, drive
        self.pinned = pinned or {}
        self._evaluated = EvaluatedResponses(
            machine, tasks, drive, options.friction, self._requests, cache, lazy, {} if samples is None else samples
        )
        # each transmission's own responses per task (None: not yet), with the transmission they are for
        self._by_transmission: dict[tuple[int, str], tuple[Transmission, list[AxisResponse | None]]] = {}
        self._motors = MotorTable(tuple(catalog.motors))
        self._mechanical_groups = stage_groups("mechanical")
        mechanical = [check for group in self._mechanical_groups for check in group]
        self._batched = [check for check in mechanical if check.batch is not None]
        self._leading = tuple(takewhile(lambda g: all(c.batch is not None for c in g), self._mechanical_groups))
        leading = [check for group in self._leading for check in group]
        self._screens = Screens(
            self._leading,
            tuple(t.name for t in tasks),
            lambda transmission, task: {
                check.name: self._batch(check, self.response_on(transmission, task)) for check in leading
            },
            self._at_hand,
        )
        self._keys: dict[tuple[int, str], tuple[Transmission, tuple]] = {}
        ranked = sorted(mechanical, key=_decision_rank)  # (before the completing parts, after them)
        self._deciding = (
            tuple(c for c in ranked if not _motor_own(c)),
            tuple(c for c in ranked if _motor_own(c)),
        )
        self._free = FreeVerdicts(tuple(check for check in mechanical if check.motor_free))
        self._transmissions: dict[int, list[Transmission]] = {}
        self._masks = BatchedMasks(
            lambda transmission, task: self._batched_passing(self.response_on(transmission, task)),
            lambda transmission: [r is not None for r in self._evaluated.found(self._response_key(transmission))],
            lambda: self._evaluated.generation,
        )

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
            base = self._evaluated.get(self._response_key(transmission), task)
            mine[task] = base if _same(base.transmission, transmission) else base.sharing(transmission)
        return mine[task]  # type: ignore[return-value]

    def _task_order(self, transmission: Transmission) -> list[int]:
        """The tasks, those whose response with ``transmission`` is at hand first."""
        found = self._evaluated.found(self._response_key(transmission))
        return sorted(range(len(self.tasks)), key=lambda k: found[k] is None)

    def _response_key(self, transmission: Transmission) -> tuple:
        """What ``transmission``'s responses are found by (made once per transmission)."""
        kept = self._keys.get((transmission.axis, transmission.name))
        if kept is not None and _same(kept[0], transmission):
            return kept[1]
        pin = self.pinned.get(transmission.axis, Pin())
        rotor = self.catalog.motor(pin.motor).rotor_inertia_kg_m2 if pin.motor is not None else None
        key = (*response_key(transmission), rotor)
        self._keys[(transmission.axis, transmission.name)] = (transmission, key)
        return key

    def _requests(self) -> dict[tuple, tuple[Transmission, float | None]]:
        """Every response key the axes may read, with its request (the first transmission that has it)."""
        wanted: dict[tuple, tuple[Transmission, float | None]] = {}
        for axis in range(6):
            for transmission in self.transmissions(axis):
                key = self._response_key(transmission)
                wanted.setdefault(key, (transmission, key[-1]))
        return wanted

    def missing(self, motor: Motor, transmission: Transmission, decide: bool) -> list[int]:
        """The tasks whose responses with ``transmission`` the candidate (``decide``: its decision) would
        evaluate: none where the responses at hand already reject it by the batched checks."""
        found = self._evaluated.found(self._response_key(transmission))
        absent = [task for task in range(len(self.tasks)) if found[task] is None]
        index = self._motors.index.get(motor.name)
        if not absent or index is None:
            return absent
        if decide:
            rejected = self.rejected_at_hand(motor, transmission)
        else:
            rejected = self._screen(transmission, complete=False).rejects(index)
        return [] if rejected else absent

    def rejected_at_hand(self, motor: Motor, transmission: Transmission) -> bool:
        """Whether the batched checks or the motor-free ones on the tasks whose responses are at hand
        reject the candidate: its :meth:`decision` is then None, and no response needs evaluating to know it."""
        index = self._motors.index.get(motor.name)

        def free_fails() -> bool:
            return any(self._free_fails(motor, transmission, task) for task in self._at_hand(transmission))

        return free_fails() if index is None else self._masks.rejects_at_hand(transmission, index, free_fails)

    def _free_fails(self, motor: Motor, transmission: Transmission, task: int) -> bool:
        """Whether a motor-free check fails on task ``task`` with ``transmission`` (:class:`FreeVerdicts`)."""
        if not self._free.checks:
            return False
        response = self.response_on(transmission, task)
        return self._free.fails(transmission, task, response, lambda: self._context(motor, transmission, response))

    def screened(self, motor: Motor, transmission: Transmission) -> Candidate | None:
        """The candidate :meth:`candidate` gives if the batched checks on the tasks at hand reject it
        (:mod:`.screening`), else None: it may need a response, or pass them."""
        index = self._motors.index.get(motor.name)
        if index is None:
            return None
        return self._screen(transmission, complete=False).candidate(motor, transmission, index)

    def task_dynamics(self, task: int, transmission: np.ndarray, load_inertia_kg_m2: np.ndarray | None) -> TaskDynamics:
        """:func:`evaluate_task` of task ``task`` on this drive (``transmission``: the shaft inertias
        without the rotors), kept in the cache (:func:`kept_task_dynamics`)."""
        friction, cache = self.options.friction, self._evaluated.cache
        if cache is None:
            return evaluate_task(self.machine, self.tasks[task], self.drive, friction, transmission, load_inertia_kg_m2)
        digest = self._evaluated.samples(task).digest
        return kept_task_dynamics(
            cache, self.machine, self.tasks[task], digest, self.drive, friction, transmission, load_inertia_kg_m2
        )

    def prefetch(self, needs: list[tuple[Transmission, int]]) -> None:
        """Evaluate the responses of ``needs`` (transmission, task), those of every axis in one call per task."""
        self._evaluated.prefetch([(self._response_key(transmission), task) for transmission, task in needs])

    def contexts(
        self,
        motor: Motor,
        transmission: Transmission,
        parts: Mapping[str, Part | None] | None = None,
        demands: list[AxisDemand] | None = None,
    ) -> list[CheckContext]:
        """What the checks of this drive train see on each task (``parts``: its completing parts by family;
        ``demands``: the motor's, when already built)."""
        contexts = [self._context(motor, transmission, response, parts) for response in self.responses(transmission)]
        for context, demand in zip(contexts, demands or (), strict=False):
            context.__dict__["demand"] = demand  # the cached property, filled
        return contexts

    def _context(
        self,
        motor: Motor,
        transmission: Transmission,
        response: AxisResponse,
        parts: Mapping[str, Part | None] | None = None,
    ) -> CheckContext:
        drives, ratio_max, losses = self.machine.model.spec.drives, self.options.inertia_ratio_max, self.options.losses
        return CheckContext(
            motor, transmission, response, drives, ratio_max, losses, parts or {}, bool(self.catalog.amplifiers)
        )

    def demands(self, motor: Motor, transmission: Transmission) -> list[AxisDemand]:
        """Every task's demand on ``motor`` with ``transmission``."""
        return [r.demand(motor.rotor_inertia_kg_m2, self.options.losses) for r in self.responses(transmission)]

    def mechanical_checks(
        self, motor: Motor, transmission: Transmission, screen: bool = False, contexts: list[CheckContext] | None = None
    ) -> tuple[dict[str, dict[str, CheckResult]], bool]:
        """Motor and transmission checks on every task (on ``contexts`` when given), and whether all were made.

        ``screen``: stop after the first group of checks (cheapest first) that fails on some task:
        the candidate is rejected, and the checks not made are not needed to know it.
        """
        out, complete, _ = self._mechanical(motor, transmission, screen, contexts)
        return out, complete

    def _mechanical(
        self, motor: Motor, transmission: Transmission, screen: bool, contexts: list[CheckContext] | None
    ) -> tuple[dict[str, dict[str, CheckResult]], bool, list[CheckContext] | None]:
        """:meth:`mechanical_checks`, and the contexts if a check needed them (a batched check reads its
        result from the batch of every motor on the response: no context is made for it)."""
        responses = self.responses(transmission)
        out: dict[str, dict[str, CheckResult]] = {response.task.name: {} for response in responses}
        index = self._motors.index.get(motor.name)
        for group in self._mechanical_groups:
            for k, response in enumerate(responses):
                results = out[response.task.name]
                for check in group:
                    if check.batch is not None and index is not None:
                        results[check.name] = self._batch(check, response).result(index)
                        continue
                    if contexts is None:
                        contexts = self.contexts(motor, transmission)
                    results[check.name] = kept_result(check, contexts[k])
            if screen and any(not results[c.name].passed for results in out.values() for c in group):
                return out, False, contexts
        return out, True, contexts

    def _batch(self, check: Check, response: AxisResponse) -> CheckBatch:
        """``check`` for every catalog motor on ``response``: made once per response, options and motors
        (kept with the response: a response the cache holds brings its batches to the next sizing)."""
        kept = response.__dict__.setdefault("_batches", {})
        key = (check.name, self.options.losses, self.options.inertia_ratio_max, self._motors.key)
        batch = kept.get(key)
        if batch is None:
            demand = response.shared_demand(self.options.losses)
            batch = kept[key] = check.batch(MotorBatch(self._motors, demand, self.options.inertia_ratio_max))  # type: ignore[misc]
        return batch

    def _batched_passing(self, response: AxisResponse) -> np.ndarray:
        """Which catalog motors pass every batched check on ``response`` (one mask per response, options
        and motors, kept with it as its batches are)."""
        kept = response.__dict__.setdefault("_batches", {})
        key = ("passing", self.options.losses, self.options.inertia_ratio_max, self._motors.key)
        passing = kept.get(key)
        if passing is None:
            passing = np.ones(len(self._motors.motors), dtype=bool)
            for check in self._batched:
                passing &= self._batch(check, response).utilisation <= 1.0  # as CheckResult.passed reads it
            kept[key] = passing
        return passing

    def decision(self, motor: Motor, transmission: Transmission) -> Candidate | None:
        """The candidate of :meth:`candidate` if it passes, else None, found without the results of a failing one.

        A pass needs every check to pass, so the checks may be made in any order and the first
        failing one decides: the batched ones are read from a mask of the motors that pass them,
        the motor-free ones from the transmission's verdict, then the transmission's checks, then
        the completing parts are searched for (the search reads only their own checks: it finds
        the same parts whatever the motor's checks give), and last the motor's own checks (those
        that build its torque's envelopes).
        """
        index = self._motors.index.get(motor.name)
        order = self._task_order(transmission)  # another task's response may not be needed
        if index is not None and any(not self._masks.passing(transmission, task)[index] for task in order):
            return None
        if any(self._free_fails(motor, transmission, task) for task in order):
            return None
        responses = self.responses(transmission)
        contexts = self.contexts(motor, transmission)
        first = self._decided(self._deciding[0], responses, contexts, index)
        if first is None:
            return None
        demands = [context.demand for context in contexts]
        completed, _, _ = self._complete(motor, transmission, first, demands)
        if completed is None:
            return None
        last = self._decided(self._deciding[1], responses, contexts, index)
        if last is None:
            return None
        checks = {task: report_order(completed.checks[task] | last[task]) for task in completed.checks}
        return Candidate(completed.drivetrain, checks)  # type: ignore[arg-type]

    def _decided(
        self,
        checks: tuple[Check, ...],
        responses: list[AxisResponse],
        contexts: list[CheckContext],
        index: int | None,
    ) -> dict[str, dict[str, CheckResult]] | None:
        """The results of ``checks`` on every task, or None at the first deciding one that fails."""
        out: dict[str, dict[str, CheckResult]] = {response.task.name: {} for response in responses}
        for check in checks:
            for response, context in zip(responses, contexts, strict=True):
                if check.batch is not None and index is not None:
                    result = self._batch(check, response).result(index)
                else:
                    result = kept_result(check, context)
                if not result.passed and not check.advisory:
                    return None
                out[response.task.name][check.name] = result
        return out

    def electrical_checks(
        self,
        motor: Motor,
        transmission: Transmission,
        parts: Mapping[str, Part | None],
        demands: list[AxisDemand] | None = None,
    ) -> dict[str, dict[str, CheckResult]]:
        """The checks made with the completing ``parts`` (by family: the amplifier's current, braking, the
        regeneration) on every task (``demands``: the motor's, when the mechanical checks built them)."""
        checks = [check for group in stage_groups("electrical") for check in group]
        return {
            context.task.name: {check.name: kept_result(check, context) for check in checks}
            for context in self.contexts(motor, transmission, parts, demands)
        }

    def candidate(self, motor: Motor, transmission: Transmission) -> Candidate:
        """The drive train of ``motor`` on ``transmission`` completed with the first parts that pass: of each
        completing kind (amplifier, then braking resistor) in turn, its choices smallest first.

        A candidate that fails a motor or transmission check is screened: its checks stop at the
        first failing one (:attr:`Candidate.screened`); one that the batched checks reject is read
        from their batches (:mod:`.screening`).
        """
        index = self._motors.index.get(motor.name)
        if index is not None:
            screen = self._screen(transmission, complete=False)
            screened = screen.candidate(motor, transmission, index)
            if screened is None and not screen.complete:
                screened = self._screen(transmission, complete=True).candidate(motor, transmission, index)
            if screened is not None:
                return screened
        mechanical, complete, contexts = self._mechanical(motor, transmission, True, None)
        if not complete:
            return Candidate(Drivetrain(motor, transmission), mechanical, screened=True)
        demands = [context.demand for context in contexts or self.contexts(motor, transmission)]
        passed, last, _ = self._complete(motor, transmission, mechanical, demands)
        return passed or last

    def _screen(self, transmission: Transmission, complete: bool) -> BatchedScreen:
        """The leading batched checks of every catalog motor on ``transmission``: on the tasks whose
        responses are at hand, or (``complete``) on every task (:class:`~.screening.Screens`)."""
        return self._screens.get(transmission, complete)

    def _at_hand(self, transmission: Transmission) -> list[int]:
        """The tasks whose response with ``transmission`` needs no evaluation."""
        found = self._evaluated.found(self._response_key(transmission))
        return [task for task in range(len(self.tasks)) if found[task] is not None]

    def _complete(
        self,
        motor: Motor,
        transmission: Transmission,
        mechanical: dict[str, dict[str, CheckResult]],
        demands: list[AxisDemand],
    ) -> tuple[Candidate | None, Candidate, set[str]]:
        """:func:`~.completing_search.first_completion` with this evaluator's electrical checks."""

        def electrical(parts: Mapping[str, Part | None]) -> dict[str, dict[str, CheckResult]]:
            return self.electrical_checks(motor, transmission, parts, demands)

        return first_completion(self.catalog, motor, transmission, mechanical, electrical)

    def transmissions(self, axis: int) -> list[Transmission]:
        """The transmissions the catalog offers ``axis`` (within its pin), in the documented order."""
        if axis not in self._transmissions:
            pin = self.pinned.get(axis, Pin())
            options = sorted(transmission_options(self.machine.model, self.catalog, axis), key=Transmission.sort_key)
            self._transmissions[axis] = [t for t in options if pin.transmission is None or t.name == pin.transmission]
        return self._transmissions[axis]

    def combinations(self, axis: int) -> Iterator[tuple[Motor, Transmission]]:
        """Every motor x transmission the catalog offers ``axis`` (within its pins), in the documented order."""
        pin = self.pinned.get(axis, Pin())
        transmissions = self.transmissions(axis)
        for motor in self.catalog.motors:
            if pin.motor is None or motor.name == pin.motor:
                for transmission in transmissions:
                    yield motor, transmission


def _motor_own(check: Check) -> bool:
    """A check that reads the motor's own torque (not batched over the motors), or an advisory one."""
    return check.advisory or (check.family == "motor" and check.batch is None)


def _decision_rank(check: Check) -> tuple:
    """The order :meth:`Evaluator.decision` makes the mechanical checks in: the batched ones, the
    transmission's, the motor's own, each by cost; the advisory ones (which never decide) last."""
    kind = 0 if check.batch is not None else 1 if check.family != "motor" else 2
    return (check.advisory, kind, check.cost)


def _same(a: Transmission, b: Transmission) -> bool:
    return a is b or a == b
