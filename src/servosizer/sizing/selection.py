"""Drive-train selection: per axis the smallest motor x transmission, then amplifier and resistor, passing every check.

Candidates are tried in the documented order: the motor's (rated power, frame, price), then the
transmission's (screw diameter and lead, or gearhead size and ratio). A candidate passes when
every non-advisory check passes on every task; its amplifier is the smallest of those its vendor
pairs with the motor that passes, with no external resistor if the bus takes the braking energy,
else the smallest resistor that does. The chosen parts' inertias (and leads, ratios, friction)
go into the compiled dynamics as runtime drive parameters, and the selection repeats until it
no longer changes.
"""

from __future__ import annotations

from collections.abc import Callable, Iterator
from dataclasses import dataclass, field, replace

import numpy as np

from ..io.errors import InputError
from ..model.names import MOTOR_NAMES
from ..motion.task_motion import TaskMotion
from ..runtime import DriveParameters, Friction, Machine
from .catalog import Catalog
from .check_result import AxisDemand, CheckResult
from .demand import TaskDynamics, evaluate_task
from .kinds import CHECKS, report_order, stage_groups, transmission_options
from .parts import Amplifier, Motor, Resistor
from .registry import CheckContext
from .response import AxisResponse, Losses, axis_responses, response_key
from .transmission import Transmission, model_transmission

#: What each loss model means (said in the report).
LOSS_MODELS = {
    "preload": "the paper's preload friction Mt0 of each drive (eqs. 13-16); transmissions lossless",
    "efficiency": "the paper's preload friction, and each catalog screw's and gearhead's published efficiency "
    "as a power loss (torque through it / eta when driving, x eta when driven back; parts whose efficiency "
    "is not published stay lossless)",
}


class SizingError(InputError):
    """A selection that cannot be completed (e.g. it does not settle)."""


@dataclass(frozen=True)
class SizingOptions:
    """Limits and model choices of a sizing run."""

    inertia_ratio_max: float = 10.0
    friction: Friction = field(default_factory=Friction.sign_rule)
    max_iterations: int = 12
    losses: Losses = "preload"

    def __post_init__(self) -> None:
        if not self.inertia_ratio_max > 0:
            raise InputError(f"inertia_ratio_max must be > 0, got {self.inertia_ratio_max}")
        if self.losses not in ("preload", "efficiency"):
            raise InputError(f"losses must be 'preload' or 'efficiency', got {self.losses!r}")


@dataclass(frozen=True)
class Drivetrain:
    """One axis's parts."""

    motor: Motor
    transmission: Transmission
    amplifier: Amplifier | None = None
    resistor: Resistor | None = None

    def names(self) -> tuple[str, str, str | None, str | None]:
        return (
            self.motor.name,
            self.transmission.name,
            self.amplifier.name if self.amplifier else None,
            self.resistor.name if self.resistor else None,
        )


@dataclass(frozen=True)
class Candidate:
    """A drive train tried on an axis: its checks on every task."""

    drivetrain: Drivetrain
    checks: dict[str, dict[str, CheckResult]]  # task name -> check -> result
    screened: bool = False  # rejected at its first failing check: the later checks were not made

    @property
    def motor(self) -> Motor:
        return self.drivetrain.motor

    @property
    def failures(self) -> list[tuple[str, CheckResult]]:
        """(task, check) pairs that fail, advisory checks left out."""
        return [
            (task, result)
            for task, results in self.checks.items()
            for result in results.values()
            if not result.passed and not result.advisory
        ]

    @property
    def passed(self) -> bool:
        return not self.failures

    @property
    def binding(self) -> tuple[str, CheckResult]:
        """The deciding (task, check): the highest utilisation among the checks made, advisory ones left out."""
        pairs = [
            (task, result)
            for task, results in self.checks.items()
            for result in results.values()
            if not result.advisory and result.checked
        ]
        return max(pairs, key=lambda pair: pair[1].utilisation)


@dataclass(frozen=True)
class AxisSelection:
    axis: str
    candidates: tuple[Candidate, ...]  # those tried, in order: the smaller ones that fail, the chosen, the next
    options_count: int  # motor x transmission combinations the catalog offers this axis
    chosen: Candidate | None
    runner_up: Candidate | None  # the next passing candidate with a larger motor

    @property
    def rejected_smaller(self) -> list[Candidate]:
        """Candidates before the chosen one, each failing at least one check."""
        out = []
        for candidate in self.candidates:
            if candidate is self.chosen:
                break
            out.append(candidate)
        return out


@dataclass
class Sizing:
    selections: list[AxisSelection]
    dynamics: list[TaskDynamics]  # with the chosen drive trains (torques with the chosen loss model)
    drive: DriveParameters  # the drive parameters of the final evaluation
    history: list[tuple]  # the choice after each iteration
    catalog: Catalog
    options: SizingOptions

    @property
    def complete(self) -> bool:
        return all(s.chosen is not None for s in self.selections)


class _Evaluator:
    """Checks of candidate drive trains on one axis, the responses cached per transmission."""

    def __init__(
        self,
        machine: Machine,
        tasks: list[TaskMotion],
        catalog: Catalog,
        options: SizingOptions,
        drive: DriveParameters,
        pinned: dict[int, Pin] | None = None,
    ) -> None:
        self.machine, self.tasks, self.catalog, self.options, self.drive = machine, tasks, catalog, options, drive
        self.pinned = pinned or {}
        self._responses: dict[tuple, list[AxisResponse]] = {}
        self._last_demands: tuple[tuple, list[AxisDemand]] | None = None

    def responses(self, transmission: Transmission) -> list[AxisResponse]:
        """Every task's response with ``transmission``: computed once per lead or ratio and friction
        (and evaluated at the rotor itself where the axis's motor is pinned: half the work). The
        first call computes those of every transmission the axes may take, in one batch per task."""
        if not self._responses:
            self._compute_responses()
        cached = self._responses[self._response_key(transmission)]
        if cached[0].transmission == transmission:
            return cached
        return [replace(response, transmission=transmission) for response in cached]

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
            axis_responses(self.machine, task, self.drive, requests, self.options.friction) for task in self.tasks
        ]
        for k, key in enumerate(wanted):
            self._responses[key] = [responses[k] for responses in per_task]

    def demands(self, motor: Motor, transmission: Transmission) -> list[AxisDemand]:
        """Every task's demand on ``motor`` with ``transmission`` (the last pair's kept: a candidate asks twice)."""
        key = (motor.name, transmission.axis, transmission.name)
        if self._last_demands is None or self._last_demands[0] != key:
            demands = [r.demand(motor.rotor_inertia_kg_m2, self.options.losses) for r in self.responses(transmission)]
            self._last_demands = (key, demands)
        return self._last_demands[1]

    def contexts(
        self,
        motor: Motor,
        transmission: Transmission,
        amplifier: Amplifier | None = None,
        resistor: Resistor | None = None,
    ) -> list[CheckContext]:
        """What the checks of this drive train see on each task."""
        drives, ratio_max = self.machine.model.spec.drives, self.options.inertia_ratio_max
        has_amplifiers = bool(self.catalog.amplifiers)
        return [
            CheckContext(motor, transmission, demand, response, drives, ratio_max, amplifier, resistor, has_amplifiers)
            for response, demand in zip(self.responses(transmission), self.demands(motor, transmission), strict=True)
        ]

    def mechanical_checks(
        self, motor: Motor, transmission: Transmission, screen: bool = False
    ) -> tuple[dict[str, dict[str, CheckResult]], bool]:
        """Motor and transmission checks on every task, and whether all were made.

        ``screen``: stop after the first group of checks (cheapest first) that fails on some task:
        the candidate is rejected, and the checks not made are not needed to know it.
        """
        contexts = self.contexts(motor, transmission)
        out: dict[str, dict[str, CheckResult]] = {c.task.name: {} for c in contexts}
        for group in stage_groups("mechanical"):
            for context in contexts:
                out[context.task.name] |= {check.name: check.run(context) for check in group}
            if screen and any(not results[c.name].passed for results in out.values() for c in group):
                return out, False
        return out, True

    def electrical_checks(
        self, motor: Motor, transmission: Transmission, amplifier: Amplifier | None, resistor: Resistor | None
    ) -> dict[str, dict[str, CheckResult]]:
        """The checks made with the amplifier and resistor (regeneration, amplifier current, braking) on every task."""
        checks = [check for group in stage_groups("electrical") for check in group]
        return {
            context.task.name: {check.name: check.run(context) for check in checks}
            for context in self.contexts(motor, transmission, amplifier, resistor)
        }

    def candidate(self, motor: Motor, transmission: Transmission) -> Candidate:
        """The drive train of ``motor`` on ``transmission`` with the smallest amplifier and resistor that pass.

        A candidate that fails a motor or transmission check is screened: its checks stop at the
        first failing one (:attr:`Candidate.screened`).
        """
        mechanical, complete = self.mechanical_checks(motor, transmission, screen=True)
        if not complete:
            return Candidate(Drivetrain(motor, transmission), mechanical, screened=True)
        last: Candidate | None = None
        for amplifier in self.catalog.amplifiers_for(motor) or (None,):
            for resistor in (None, *self.catalog.resistors) if amplifier is not None else (None,):
                electrical = self.electrical_checks(motor, transmission, amplifier, resistor)
                checks = {task: report_order(mechanical[task] | electrical[task]) for task in mechanical}
                last = Candidate(Drivetrain(motor, transmission, amplifier, resistor), checks)  # type: ignore[arg-type]
                if last.passed:
                    return last
                if any(
                    not r.passed and not _about_resistor(r) for results in electrical.values() for r in results.values()
                ):
                    break  # the amplifier fails on current: no resistor helps, a larger amplifier may
        assert last is not None
        return last

    def transmissions(self, axis: int) -> list[Transmission]:
        """The transmissions the catalog offers ``axis`` (within its pin), in the documented order."""
        pin = self.pinned.get(axis, Pin())
        options = sorted(transmission_options(self.machine.model, self.catalog, axis), key=Transmission.sort_key)
        return [t for t in options if pin.transmission is None or t.name == pin.transmission]

    def combinations(self, axis: int) -> Iterator[tuple[Motor, Transmission]]:
        """Every motor x transmission the catalog offers ``axis`` (within its pins), in the documented order."""
        pin = self.pinned.get(axis, Pin())
        transmissions = self.transmissions(axis)
        for motor in self.catalog.motors:
            if pin.motor is None or motor.name == pin.motor:
                for transmission in transmissions:
                    yield motor, transmission


def _about_resistor(result: CheckResult) -> bool:
    """Whether a result judges the braking resistor (another resistor may pass it)."""
    return CHECKS[result.check].family == "resistor"


def select_axis(evaluator: _Evaluator, axis: int) -> AxisSelection:
    """The first passing candidate in order, and the next passing one with a larger motor."""
    tried: list[Candidate] = []
    chosen: Candidate | None = None
    runner_up: Candidate | None = None
    count = 0
    for motor, transmission in evaluator.combinations(axis):
        count += 1
        if runner_up is not None or (chosen is not None and motor.name == chosen.motor.name):
            continue
        candidate = evaluator.candidate(motor, transmission)
        if chosen is None:
            tried.append(candidate)
            if candidate.passed:
                chosen = candidate
        elif candidate.passed:
            tried.append(candidate)
            runner_up = candidate
    return AxisSelection(MOTOR_NAMES[axis], tuple(tried), count, chosen, runner_up)


def exhaustive_selection(
    machine: Machine,
    tasks: list[TaskMotion],
    catalog: Catalog,
    drive: DriveParameters,
    options: SizingOptions,
    axis: int,
) -> Candidate | None:
    """Every motor x transmission x amplifier x resistor evaluated; the smallest passing one by the order.

    The reference that :func:`select_axis`'s early stop must agree with (a test compares them).
    """
    evaluator = _Evaluator(machine, tasks, catalog, options, drive)
    passing = []
    for motor, transmission in evaluator.combinations(axis):
        mechanical, _ = evaluator.mechanical_checks(motor, transmission)
        amplifiers: list[Amplifier | None] = list(catalog.amplifiers_for(motor)) or [None]
        for amplifier in amplifiers:
            resistors = (None, *catalog.resistors) if amplifier is not None else (None,)
            for resistor in resistors:
                electrical = evaluator.electrical_checks(motor, transmission, amplifier, resistor)
                checks = {task: mechanical[task] | electrical[task] for task in mechanical}
                candidate = Candidate(Drivetrain(motor, transmission, amplifier, resistor), checks)
                if candidate.passed:
                    passing.append(candidate)

    def order(candidate: Candidate) -> tuple:
        train = candidate.drivetrain
        return (
            train.motor.sort_key(),
            train.transmission.sort_key(),
            train.amplifier.sort_key() if train.amplifier else (),
            (0,) if train.resistor is None else (1, *train.resistor.sort_key()),
        )

    return min(passing, key=order) if passing else None


def apply_drivetrains(base: DriveParameters, drivetrains: list[Drivetrain]) -> DriveParameters:
    """``base`` with every axis's transmission and motor rotor applied."""
    drive = base
    for train in drivetrains:
        drive = train.transmission.apply(drive, train.motor.rotor_inertia_kg_m2)
    return drive


@dataclass(frozen=True)
class Pin:
    """A part fixed on an axis by the user: the motor, the transmission (screw or gearhead), or both."""

    motor: str | None = None
    transmission: str | None = None


def _check_pins(machine: Machine, catalog: Catalog, pinned: dict[int, Pin]) -> None:
    for axis, pin in pinned.items():
        if pin.motor is not None and pin.motor not in {m.name for m in catalog.motors}:
            raise SizingError(f"{MOTOR_NAMES[axis]}: no motor {pin.motor!r} in catalog {catalog.name!r}")
        names = [t.name for t in transmission_options(machine.model, catalog, axis)]
        if pin.transmission is not None and pin.transmission not in names:
            raise SizingError(
                f"{MOTOR_NAMES[axis]}: {pin.transmission!r} is not a transmission the model allows on this axis "
                f"(it allows {', '.join(names) or 'none of the catalog'})"
            )


def _pinned_drive(
    machine: Machine, catalog: Catalog, drive: DriveParameters, pinned: dict[int, Pin]
) -> DriveParameters:
    """``drive`` with the axes whose motor and transmission are both pinned already fitted."""
    for axis, pin in pinned.items():
        if pin.motor is None or pin.transmission is None:
            continue
        transmission = next(t for t in transmission_options(machine.model, catalog, axis) if t.name == pin.transmission)
        drive = transmission.apply(drive, catalog.motor(pin.motor).rotor_inertia_kg_m2)
    return drive


def select_drivetrains(
    machine: Machine,
    tasks: list[TaskMotion],
    catalog: Catalog,
    options: SizingOptions | None = None,
    on_iteration: Callable[[int, tuple], None] | None = None,
    base_drive: DriveParameters | None = None,
    pinned: dict[int, Pin] | None = None,
) -> Sizing:
    """Choose every axis's drive train, feeding the choice's parameters back until they no longer change.

    ``base_drive`` replaces the model's leads, reduction and friction (a drive design under study);
    its rotor inertias are the starting point. ``pinned`` fixes parts per axis (0..5): the other
    parts are chosen around them; an axis pinned whole is fitted from the start.
    """
    options = options or SizingOptions()
    pinned = pinned or {}
    _check_pins(machine, catalog, pinned)
    base = base_drive or DriveParameters.from_model(machine.model)
    drive = _pinned_drive(machine, catalog, base, pinned)
    history: list[tuple] = []
    drives: list[DriveParameters] = []
    for iteration in range(options.max_iterations):
        evaluator = _Evaluator(machine, tasks, catalog, options, drive, pinned)
        selections = [select_axis(evaluator, axis) for axis in range(6)]
        choice = tuple(s.chosen.drivetrain.names() if s.chosen else None for s in selections)
        if on_iteration is not None:
            on_iteration(iteration, choice)
        history.append(choice)
        following = drive
        for s in selections:
            if s.chosen is not None:
                following = s.chosen.drivetrain.transmission.apply(following, s.chosen.motor.rotor_inertia_kg_m2)
        if following == drive:  # the choice was made with its own parts: settled
            return _sizing(evaluator, selections, history)
        if following in drives:
            raise SizingError(
                f"the selection does not settle: it returns to {_describe(choice)} after {_describe(history[-2])}"
            )
        drives.append(drive)
        drive = following
    raise SizingError(f"the selection did not settle in {options.max_iterations} iterations: {history}")


def _sizing(evaluator: _Evaluator, selections: list[AxisSelection], history: list[tuple]) -> Sizing:
    """The final evaluation with the settled drive: every task's dynamics with the chosen parts (their
    reflected inertias from the selection's own responses), the chosen loss model's torques."""
    machine, tasks, options, drive = evaluator.machine, evaluator.tasks, evaluator.options, evaluator.drive
    transmission = np.array(
        [
            s.chosen.drivetrain.transmission.inertia_kg_m2
            if s.chosen
            else model_transmission(machine.model, k).inertia_kg_m2
            for k, s in enumerate(selections)
        ]
    )
    demands = [
        evaluator.demands(s.chosen.motor, s.chosen.drivetrain.transmission) if s.chosen else None for s in selections
    ]
    dynamics = []
    for index, task in enumerate(tasks):
        load = None
        if all(d is not None for d in demands):
            load = np.column_stack([d[index].load_inertia_kg_m2 for d in demands])  # type: ignore[index]
        dynamics.append(evaluate_task(machine, task, drive, options.friction, transmission, load))
    if options.losses == "efficiency":
        for k, s in enumerate(selections):
            if s.chosen is None:
                continue
            train = s.chosen.drivetrain
            for d, response in zip(dynamics, evaluator.responses(train.transmission), strict=True):
                d.result.array[:, d.result.names.index(f"M{k + 1}")] = response.motor_torque(
                    train.motor.rotor_inertia_kg_m2, options.losses
                )
    return Sizing(selections, dynamics, drive, history, evaluator.catalog, options)


def _describe(choice: tuple) -> str:
    return ", ".join(
        f"{axis}={'+'.join(n for n in names if n) if names else 'none'}"
        for axis, names in zip(MOTOR_NAMES, choice, strict=True)
    )


def study_motors(
    machine: Machine, tasks: list[TaskMotion], catalog: Catalog, names: list[str] | None
) -> tuple[list[Motor], DriveParameters, str]:
    """The six motors of a study and the drive parameters with them; and whence they come.

    Without names, the sizing's choice (with its screws and gearheads); with names, those motors on
    the model's own drives.
    """
    base = DriveParameters.from_model(machine.model)
    if names is None:
        sizing = select_drivetrains(machine, tasks, catalog)
        if not sizing.complete:
            raise SizingError("no catalog drive train passes on some axis; name the six motors", field="motors")
        motors = [s.chosen.motor for s in sizing.selections]  # type: ignore[union-attr]
        return motors, sizing.drive, f"chosen by the sizing of these tasks against {catalog.source}"
    if len(names) != 6:
        raise SizingError(f"six names M1,...,M6, got {len(names)}: {','.join(names)!r}", field="motors")
    try:
        chosen = [catalog.motor(name) for name in names]
    except InputError as error:
        raise SizingError(str(error), field="motors") from None
    trains = [Drivetrain(m, model_transmission(machine.model, k)) for k, m in enumerate(chosen)]
    return chosen, apply_drivetrains(base, trains), f"given on the command line, from {catalog.source}"
