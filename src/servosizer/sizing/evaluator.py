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
from .drivetrain import Candidate, Drivetrain, Pin, SizingOptions
from .kinds import report_order, stage_groups, transmission_options
from .motor_batch import CheckBatch, MotorBatch, MotorTable
from .parts import Motor, Part
from .registry import Check, CheckContext, kept_result
from .response import AxisResponse
from .response_cache import ResponseCache, TaskSamples
from .screening import BatchedScreen, Screens
from .transmission import Transmission
from .transmission_responses import TransmissionResponses


class Evaluator:
    """Checks of candidate drive trains on each axis; the responses they read are :attr:`responses_of`'s."""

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
        self._transmissions: dict[int, list[Transmission]] = {}
        #: each transmission's responses on each task (:mod:`.transmission_responses`)
        self.responses_of = TransmissionResponses(
            machine,
            tasks,
            catalog,
            drive,
            options.friction,
            self.pinned,
            self.transmissions,
            cache,
            lazy,
            {} if samples is None else samples,
        )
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
                check.name: self._batch(check, self.responses_of.response_on(transmission, task)) for check in leading
            },
            self._at_hand,
        )
        ranked = sorted(mechanical, key=_decision_rank)  # (before the completing parts, after them)
        self._deciding = (
            tuple(c for c in ranked if not _motor_own(c)),
            tuple(c for c in ranked if _motor_own(c)),
        )
        self._free = tuple(check for check in mechanical if check.motor_free)
        self._masks = BatchedMasks(
            lambda transmission, task: self._batched_passing(self.responses_of.response_on(transmission, task)),
            self.responses_of.at_hand,
            lambda: self.responses_of.generation,
        )

    def responses(self, transmission: Transmission) -> list[AxisResponse]:
        """Every task's response with ``transmission`` (:meth:`TransmissionResponses.responses`)."""
        return self.responses_of.responses(transmission)

    def missing(self, motor: Motor, transmission: Transmission, decide: bool) -> list[int]:
        """The tasks whose responses with ``transmission`` the candidate (``decide``: its decision) would
        evaluate: none where the responses at hand already reject it by the batched checks."""
        absent = [task for task, ready in enumerate(self.responses_of.at_hand(transmission)) if not ready]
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
        """Whether a motor-free check fails on task ``task`` with ``transmission``: its result made once per
        response, on the first motor's context (any motor gives the same; :func:`~.registry.kept_result`)."""
        if not self._free:
            return False
        context = self._context(motor, transmission, self.responses_of.response_on(transmission, task))
        return any(not kept_result(check, context).passed for check in self._free)

    def screened(self, motor: Motor, transmission: Transmission) -> Candidate | None:
        """The candidate :meth:`candidate` gives if the batched checks on the tasks at hand reject it
        (:mod:`.screening`), else None: it may need a response, or pass them."""
        index = self._motors.index.get(motor.name)
        if index is None:
            return None
        return self._screen(transmission, complete=False).candidate(motor, transmission, index)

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
        order = self.responses_of.task_order(transmission)  # another task's response may not be needed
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
        return [task for task, ready in enumerate(self.responses_of.at_hand(transmission)) if ready]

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
