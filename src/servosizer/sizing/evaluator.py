"""The checks of candidate drive trains on one axis: the responses computed once per transmission,
a candidate screened by its mechanical checks (cheapest first), then completed with the smallest
amplifier and resistor that pass."""

from __future__ import annotations

from collections.abc import Iterator, Mapping

import numpy as np

from ..motion.task_motion import TaskMotion
from ..runtime import DriveParameters, Machine
from .catalog import Catalog
from .check_result import AxisDemand, CheckResult
from .drivetrain import Candidate, Drivetrain, Pin, SizingOptions
from .kinds import CHECKS, completing, report_order, stage_groups, transmission_options
from .motor_batch import CheckBatch, MotorBatch, MotorTable
from .parts import Motor, Part
from .registry import Check, CheckContext
from .response import AxisResponse, axis_responses, response_key
from .response_cache import ResponseCache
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
    ) -> None:
        self.machine, self.tasks, self.catalog, self.options, self.drive = machine, tasks, catalog, options, drive
        self.pinned = pinned or {}
        self.cache = cache
        self._responses: dict[tuple, list[AxisResponse]] = {}
        self._by_transmission: dict[tuple[int, str], list[AxisResponse]] = {}  # each with its own transmission
        self._motors = MotorTable(tuple(catalog.motors))
        self._batches: dict[tuple[str, int], CheckBatch] = {}  # (check, id of a response kept above)
        self._mechanical_groups = stage_groups("mechanical")
        mechanical = [check for group in self._mechanical_groups for check in group]
        self._batched = [check for check in mechanical if check.batch is not None]
        ranked = sorted(mechanical, key=_decision_rank)  # (before the completing parts, after them)
        self._deciding = (
            tuple(c for c in ranked if not _motor_own(c)),
            tuple(c for c in ranked if _motor_own(c)),
        )
        self._passing: dict[int, np.ndarray] = {}  # id of a response kept above: the motors passing its batches
        self._transmissions: dict[int, list[Transmission]] = {}

    def responses(self, transmission: Transmission) -> list[AxisResponse]:
        """Every task's response with ``transmission``: computed once per lead or ratio and friction
        (and evaluated at the rotor itself where the axis's motor is pinned: half the work). The
        first call computes those of every transmission the axes may take, in one batch per task."""
        if not self._responses:
            self._compute_responses()
        mine = self._by_transmission.get((transmission.axis, transmission.name))
        if mine is None or not _same(mine[0].transmission, transmission):
            cached = self._responses[self._response_key(transmission)]
            if not _same(cached[0].transmission, transmission):
                cached = [response.sharing(transmission) for response in cached]
            mine = self._by_transmission[(transmission.axis, transmission.name)] = cached
        return mine

    def _response_key(self, transmission: Transmission) -> tuple:
        pin = self.pinned.get(transmission.axis, Pin())
        rotor = self.catalog.motor(pin.motor).rotor_inertia_kg_m2 if pin.motor is not None else None
        return (*response_key(transmission), rotor)

    def _compute_responses(self) -> None:
        wanted: dict[tuple, tuple[Transmission, float | None]] = {}
        for axis in range(6):
            for transmission in self.transmissions(axis):
                key = self._response_key(transmission)
                wanted.setdefault(key, (transmission, key[-1]))
        requests = list(wanted.values())
        per_task = [
            axis_responses(self.machine, task, self.drive, requests, self.options.friction, self.cache)
            for task in self.tasks
        ]
        for k, key in enumerate(wanted):
            self._responses[key] = [responses[k] for responses in per_task]

    def contexts(
        self,
        motor: Motor,
        transmission: Transmission,
        parts: Mapping[str, Part | None] | None = None,
        demands: list[AxisDemand] | None = None,
    ) -> list[CheckContext]:
        """What the checks of this drive train see on each task (``parts``: its completing parts by family;
        ``demands``: the motor's, when already built)."""
        drives, ratio_max, losses = self.machine.model.spec.drives, self.options.inertia_ratio_max, self.options.losses
        has_amplifiers = bool(self.catalog.amplifiers)
        contexts = [
            CheckContext(motor, transmission, response, drives, ratio_max, losses, parts or {}, has_amplifiers)
            for response in self.responses(transmission)
        ]
        for context, demand in zip(contexts, demands or (), strict=False):
            context.__dict__["demand"] = demand  # the cached property, filled
        return contexts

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
                    results[check.name] = check.run(contexts[k])
            if screen and any(not results[c.name].passed for results in out.values() for c in group):
                return out, False, contexts
        return out, True, contexts

    def _batch(self, check: Check, response: AxisResponse) -> CheckBatch:
        """``check`` for every catalog motor on ``response`` (made once per response)."""
        key = (check.name, id(response))
        batch = self._batches.get(key)
        if batch is None:
            demand = response.shared_demand(self.options.losses)
            batch = self._batches[key] = check.batch(MotorBatch(self._motors, demand, self.options.inertia_ratio_max))  # type: ignore[misc]
        return batch

    def _batched_passing(self, response: AxisResponse) -> np.ndarray:
        """Which catalog motors pass every batched check on ``response`` (one mask per response)."""
        passing = self._passing.get(id(response))
        if passing is None:
            passing = np.ones(len(self._motors.motors), dtype=bool)
            for check in self._batched:
                passing &= self._batch(check, response).utilisation <= 1.0  # as CheckResult.passed reads it
            self._passing[id(response)] = passing
        return passing

    def decision(self, motor: Motor, transmission: Transmission) -> Candidate | None:
        """The candidate of :meth:`candidate` if it passes, else None, found without the results of a failing one.

        A pass needs every check to pass, so the checks may be made in any order and the first
        failing one decides: the batched ones are read from a mask of the motors that pass them,
        then the transmission's checks, then the completing parts are searched for (the search
        reads only their own checks: it finds the same parts whatever the motor's checks give),
        and last the motor's own checks (those that build its torque's envelopes).
        """
        responses = self.responses(transmission)
        index = self._motors.index.get(motor.name)
        if index is not None and not all(self._batched_passing(response)[index] for response in responses):
            return None
        contexts = self.contexts(motor, transmission)
        first = self._decided(self._deciding[0], motor, responses, contexts, index)
        if first is None:
            return None
        demands = [context.demand for context in contexts]
        completed, _, _ = self._complete(motor, transmission, first, demands, ())
        if completed is None:
            return None
        last = self._decided(self._deciding[1], motor, responses, contexts, index)
        if last is None:
            return None
        checks = {task: report_order(completed.checks[task] | last[task]) for task in completed.checks}
        return Candidate(completed.drivetrain, checks)  # type: ignore[arg-type]

    def _decided(
        self,
        checks: tuple[Check, ...],
        motor: Motor,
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
                    result = check.run(context)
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
            context.task.name: {check.name: check.run(context) for check in checks}
            for context in self.contexts(motor, transmission, parts, demands)
        }

    def candidate(self, motor: Motor, transmission: Transmission) -> Candidate:
        """The drive train of ``motor`` on ``transmission`` completed with the first parts that pass: of each
        completing kind (amplifier, then braking resistor) in turn, its choices smallest first.

        A candidate that fails a motor or transmission check is screened: its checks stop at the
        first failing one (:attr:`Candidate.screened`).
        """
        mechanical, complete, contexts = self._mechanical(motor, transmission, True, None)
        if not complete:
            return Candidate(Drivetrain(motor, transmission), mechanical, screened=True)
        demands = [context.demand for context in contexts or self.contexts(motor, transmission)]
        passed, last, _ = self._complete(motor, transmission, mechanical, demands, ())
        return passed or last

    def _complete(
        self,
        motor: Motor,
        transmission: Transmission,
        mechanical: dict[str, dict[str, CheckResult]],
        demands: list[AxisDemand],
        chosen: tuple[Part | None, ...],
    ) -> tuple[Candidate | None, Candidate, set[str]]:
        """The completing kinds from ``len(chosen)`` on, choice by choice: (the first candidate that passes or
        None, the last one evaluated, the families its failures are about)."""
        level = len(chosen)
        kind = completing()[level]
        so_far = dict(zip((k.family for k in completing()), chosen, strict=False))
        later = {k.family for k in completing()[level:]}
        for option in kind.part.choices(self.catalog, motor, so_far):  # type: ignore[attr-defined]
            here = (*chosen, option)
            if level + 1 < len(completing()):
                passed, last, failing = self._complete(motor, transmission, mechanical, demands, here)
            else:
                parts = dict(zip((k.family for k in completing()), here, strict=True))
                electrical = self.electrical_checks(motor, transmission, parts, demands)
                checks = {task: report_order(mechanical[task] | electrical[task]) for task in mechanical}
                last = Candidate(Drivetrain(motor, transmission, here), checks)  # type: ignore[arg-type]
                passed = last if last.passed else None
                failing = {
                    CHECKS[r.check].family for results in electrical.values() for r in results.values() if not r.passed
                }
            if passed is not None:
                return passed, last, failing
            if level > 0 and not failing <= later:
                break  # e.g. the amplifier fails on current: no other resistor helps, another amplifier may
        return None, last, failing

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
