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

from collections.abc import Callable, Generator, Iterator
from dataclasses import dataclass, replace

import numpy as np

from ..io.errors import InputError
from ..model.names import MOTOR_NAMES
from ..motion.task_motion import TaskMotion
from ..runtime import DriveParameters, Machine, Result
from .catalog import Catalog
from .drivetrain import (
    LOSS_MODELS,
    AxisSelection,
    Candidate,
    Drivetrain,
    Pin,
    Sizing,
    SizingError,
    SizingOptions,
    apply_drivetrains,
)
from .evaluator import Evaluator
from .kinds import completing, transmission_options
from .parts import Motor
from .response_cache import ResponseCache
from .transmission import Transmission, model_transmission

__all__ = [
    "LOSS_MODELS",
    "AxisSelection",
    "Candidate",
    "Drivetrain",
    "Pin",
    "Settled",
    "Sizing",
    "SizingError",
    "SizingOptions",
    "apply_drivetrains",
    "axis_steps",
    "every_axis",
    "exhaustive_selection",
    "runner_up_steps",
    "select_axis",
    "select_drivetrains",
    "settle_drivetrains",
    "study_motors",
]


#: What a selection's steps yield: the (transmission, task) responses the next candidate reads that
#: are not evaluated yet; the caller evaluates them (with those of other axes, in one call) and resumes.
Steps = Generator[list[tuple[Transmission, int]], None, AxisSelection]


def select_axis(evaluator: Evaluator, axis: int, runner_up: bool = True, decide: bool = False) -> AxisSelection:
    """The first passing candidate in order, and (``runner_up``) the next passing one with a larger motor.

    ``decide``: only the choice is wanted (a pass whose drive is not yet settled); the candidates
    that fail are then decided without their results and not kept.
    """
    selection = _alone(evaluator, axis_steps(evaluator, axis, decide))
    return _alone(evaluator, runner_up_steps(evaluator, selection)) if runner_up else selection


def with_runner_up(evaluator: Evaluator, selection: AxisSelection) -> AxisSelection:
    """``selection`` with the next passing candidate that has a larger motor than the chosen one."""
    return _alone(evaluator, runner_up_steps(evaluator, selection))


def axis_steps(evaluator: Evaluator, axis: int, decide: bool) -> Steps:
    """:func:`select_axis` without the runner-up, as steps (see :data:`Steps`)."""
    tried: list[Candidate] = []
    chosen: Candidate | None = None
    count = 0
    for motor, transmission in evaluator.combinations(axis):
        count += 1
        if chosen is not None:
            continue
        if decide and evaluator.rejected_at_hand(motor, transmission):
            continue  # no response to evaluate, nothing to keep
        if not decide:
            screened = evaluator.screened(motor, transmission)
            if screened is not None:
                tried.append(screened)
                continue
        needs = evaluator.missing(motor, transmission, decide)
        if needs:
            yield [(transmission, task) for task in needs]
        if decide:
            chosen = evaluator.decision(motor, transmission)
            tried += [chosen] if chosen is not None else []
            continue
        candidate = evaluator.candidate(motor, transmission)
        tried.append(candidate)
        if candidate.passed:
            chosen = candidate
    return AxisSelection(MOTOR_NAMES[axis], tuple(tried), count, chosen, None)


def runner_up_steps(evaluator: Evaluator, selection: AxisSelection) -> Steps:
    """:func:`with_runner_up` as steps (see :data:`Steps`)."""
    chosen = selection.chosen
    if chosen is None:
        return selection
    axis = MOTOR_NAMES.index(selection.axis)
    seen = False  # the combinations up to the chosen motor's last were tried by the selection
    for motor, transmission in evaluator.combinations(axis):
        if motor.name == chosen.motor.name:
            seen = True
            continue
        if not seen or evaluator.rejected_at_hand(motor, transmission):
            continue
        needs = evaluator.missing(motor, transmission, decide=True)
        if needs:
            yield [(transmission, task) for task in needs]
        candidate = evaluator.decision(motor, transmission)  # the failing ones are not kept
        if candidate is not None:
            return replace(selection, candidates=(*selection.candidates, candidate), runner_up=candidate)
    return selection


def every_axis(evaluator: Evaluator, steps: list[Steps]) -> list[AxisSelection]:
    """Each axis's steps run side by side: the responses they wait for evaluated together (one call per
    task for all the axes that wait), each axis resumed in turn; the selections in axis order."""
    done: dict[int, AxisSelection] = {}
    waiting = list(range(len(steps)))
    while waiting:
        needs: list[tuple[Transmission, int]] = []
        for axis in waiting:
            try:
                needs += next(steps[axis])
            except StopIteration as stop:
                done[axis] = stop.value
        waiting = [axis for axis in waiting if axis not in done]
        evaluator.responses_of.prefetch(needs)
    return [done[axis] for axis in range(len(steps))]


def _alone(evaluator: Evaluator, steps: Steps) -> AxisSelection:
    return every_axis(evaluator, [steps])[0]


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
    evaluator = Evaluator(machine, tasks, catalog, options, drive)
    passing = []
    for motor, transmission in evaluator.combinations(axis):
        mechanical, _ = evaluator.mechanical_checks(motor, transmission)
        for completion in _completions(catalog, motor, ()):
            parts = dict(zip((kind.family for kind in completing()), completion, strict=True))
            electrical = evaluator.electrical_checks(motor, transmission, parts)
            checks = {task: mechanical[task] | electrical[task] for task in mechanical}
            candidate = Candidate(Drivetrain(motor, transmission, completion), checks)
            if candidate.passed:
                passing.append(candidate)

    def order(candidate: Candidate) -> tuple:
        train = candidate.drivetrain
        return (
            train.motor.sort_key(),
            train.transmission.sort_key(),
            *((0,) if part is None else (1, *part.sort_key()) for part in train.completion),
        )

    return min(passing, key=order) if passing else None


def _completions(catalog: Catalog, motor: Motor, chosen: tuple) -> Iterator[tuple]:
    """Every choice of every completing kind for ``motor`` (each kind's choices given the earlier ones)."""
    if len(chosen) == len(completing()):
        yield chosen
        return
    so_far = dict(zip((kind.family for kind in completing()), chosen, strict=False))
    for option in completing()[len(chosen)].part.choices(catalog, motor, so_far):  # type: ignore[attr-defined]
        yield from _completions(catalog, motor, (*chosen, option))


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
    cache: ResponseCache | None = None,
) -> Sizing:
    """Choose every axis's drive train, feeding the choice's parameters back until they no longer change.

    ``base_drive`` replaces the model's leads, reduction and friction (a drive design under study);
    its rotor inertias are the starting point. ``pinned`` fixes parts per axis (0..5): the other
    parts are chosen around them; an axis pinned whole is fitted from the start. ``cache`` keeps
    the axis responses of the task's stretches for the next sizing (a server's edits).
    """
    return settle_drivetrains(machine, tasks, catalog, options, on_iteration, base_drive, pinned, cache).completed()


@dataclass
class Settled:
    """A selection that has settled: the chosen drive trains and the final evaluation with them
    (:attr:`sizing`, whose selections have no runner-up yet, and, unless ``tried_kept``, none of the
    candidates tried before the chosen one); :meth:`completed` adds what they lack."""

    evaluator: Evaluator
    sizing: Sizing
    tried_kept: bool

    def completed(self) -> Sizing:
        """The sizing with each axis's candidates tried and its runner-up (the next passing candidate
        with a larger motor)."""
        evaluator, selections = self.evaluator, self.sizing.selections
        if not self.tried_kept:  # the settled pass again, keeping its candidates (its responses are at hand)
            kept = every_axis(evaluator, [axis_steps(evaluator, axis, False) for axis in range(6)])
            if [_names(s) for s in kept] != [_names(s) for s in selections]:
                raise RuntimeError(f"the candidates kept chose {[_names(s) for s in kept]}, the decisions otherwise")
            selections = kept
        selections = every_axis(evaluator, [runner_up_steps(evaluator, s) for s in selections])
        return replace(self.sizing, selections=selections)


def _names(selection: AxisSelection) -> tuple | None:
    return selection.chosen.drivetrain.names() if selection.chosen else None


def settle_drivetrains(
    machine: Machine,
    tasks: list[TaskMotion],
    catalog: Catalog,
    options: SizingOptions | None = None,
    on_iteration: Callable[[int, tuple], None] | None = None,
    base_drive: DriveParameters | None = None,
    pinned: dict[int, Pin] | None = None,
    cache: ResponseCache | None = None,
    keep_tried: bool = True,
) -> Settled:
    """:func:`select_drivetrains` up to the settled choice and its evaluation, without the runner-ups
    (a page draws the diagrams while they are looked for); with ``keep_tried`` False, every pass only
    decides (the candidates that fail are not kept: :meth:`Settled.completed` finds them)."""
    options = options or SizingOptions()
    pinned = pinned or {}
    _check_pins(machine, catalog, pinned)
    base = base_drive or DriveParameters.from_model(machine.model)
    drive = _pinned_drive(machine, catalog, base, pinned)
    history: list[tuple] = []
    drives: list[DriveParameters] = []
    samples: dict = {}  # each task's samples as the passes evaluate them (made once)
    for iteration in range(options.max_iterations):
        # The first pass is on the starting drive, rarely the chosen parts' own: only its choice is
        # wanted (and only the responses it reads are evaluated). The later ones are expected to
        # settle, and keep every candidate tried (with keep_tried False, they only decide too: the
        # settled pass's candidates are found by Settled.completed). The runner-up (the next larger
        # motor that passes) is looked for once the choice has settled, by Settled.completed.
        decide = iteration == 0 or not keep_tried
        lazy = decide or cache is not None  # with a cache, the tasks it holds first (the others when needed)
        evaluator = Evaluator(machine, tasks, catalog, options, drive, pinned, cache, lazy=lazy, samples=samples)
        selections = every_axis(evaluator, [axis_steps(evaluator, axis, decide) for axis in range(6)])
        choice = tuple(s.chosen.drivetrain.names() if s.chosen else None for s in selections)
        if on_iteration is not None:
            on_iteration(iteration, choice)
        history.append(choice)
        following = drive
        for s in selections:
            if s.chosen is not None:
                following = s.chosen.drivetrain.transmission.apply(following, s.chosen.motor.rotor_inertia_kg_m2)
        if following == drive:  # the choice was made with its own parts: settled
            if decide and keep_tried:  # its candidates tried, kept this time (its responses are at hand)
                selections = every_axis(evaluator, [axis_steps(evaluator, axis, False) for axis in range(6)])
            evaluator.responses_of.prefetch(
                [(s.chosen.drivetrain.transmission, task) for s in selections if s.chosen for task in range(len(tasks))]
            )
            return Settled(evaluator, _sizing(evaluator, selections, history), tried_kept=keep_tried)
        if following in drives:
            raise SizingError(
                f"the selection does not settle: it returns to {_describe(choice)} after {_describe(history[-2])}"
            )
        drives.append(drive)
        drive = following
    raise SizingError(f"the selection did not settle in {options.max_iterations} iterations: {history}")


def _sizing(evaluator: Evaluator, selections: list[AxisSelection], history: list[tuple]) -> Sizing:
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
    for index in range(len(tasks)):
        load = None
        if all(d is not None for d in demands):
            load = np.column_stack([d[index].load_inertia_kg_m2 for d in demands])  # type: ignore[index]
        dynamics.append(evaluator.responses_of.task_dynamics(index, transmission, load))
    if options.losses == "efficiency":  # the motor torques with the losses (in a copy: a cache may hold the result)
        dynamics = [replace(d, result=Result(d.result.array.copy(), d.result.names)) for d in dynamics]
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
