"""What a sizing is made of: its options, a drive train, a candidate with its checks, an axis's
selection and the sizing as a whole; parts pinned by the user."""

from __future__ import annotations

from collections.abc import Callable, Iterator, Mapping, Sequence
from dataclasses import dataclass, field
from functools import cached_property

from ..io.errors import InputError
from ..runtime import DriveParameters, Friction
from .catalog import Catalog
from .check_result import CheckResult
from .completion import WithElectricalParts
from .demand import TaskDynamics
from .kinds import completing
from .motor_batch import CheckBatch
from .parts import Motor, Part
from .response import Losses
from .transmission import Transmission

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


@dataclass(frozen=True, slots=True)
class Drivetrain(WithElectricalParts):
    """One axis's parts: the motor, its transmission and the parts that complete it (one per kind of
    :func:`~servosizer.sizing.kinds.completing`, in its order; None: without one)."""

    motor: Motor
    transmission: Transmission
    completion: tuple[Part | None, ...] = ()

    def part(self, family: str) -> Part | None:
        """The completing part of ``family`` (None if the drive train has none)."""
        return self.parts().get(family)

    def parts(self) -> dict[str, Part | None]:
        """The completing parts by family."""
        return {kind.family: part for kind, part in zip(completing(), self.completion, strict=False)}

    def names(self) -> tuple[str | None, ...]:
        padded = (*self.completion, *([None] * (len(completing()) - len(self.completion))))
        return (self.motor.name, self.transmission.name, *(part.name if part else None for part in padded))


class ScreenedChecks(Mapping[str, Mapping[str, CheckResult]]):
    """A screened candidate's checks (task name -> check -> result), read from batches when first asked.

    ``batches(k)``: task ``k``'s batches by check name (the motor's result is row ``index``);
    ``checks``: the names of the checks made; ``failed``: those that fail on some task, known
    without the results.
    """

    def __init__(
        self,
        tasks: Sequence[str],
        checks: Sequence[str],
        batches: Callable[[int], Mapping[str, CheckBatch]],
        index: int,
        failed: frozenset[str],
    ) -> None:
        self._tasks, self._checks, self._batches, self._index, self.failed = tasks, checks, batches, index, failed

    @cached_property
    def _results(self) -> dict[str, dict[str, CheckResult]]:
        out = {}
        for k, task in enumerate(self._tasks):
            batches = self._batches(k)
            out[task] = {name: batches[name].result(self._index) for name in self._checks}
        return out

    def __getitem__(self, task: str) -> Mapping[str, CheckResult]:
        return self._results[task]

    def __iter__(self) -> Iterator[str]:
        return iter(self._results)

    def __len__(self) -> int:
        return len(self._tasks)

    def __repr__(self) -> str:
        return repr(self._results)


@dataclass(frozen=True, slots=True)
class Candidate:
    """A drive train tried on an axis: its checks on every task."""

    drivetrain: Drivetrain
    checks: Mapping[str, Mapping[str, CheckResult]]  # task name -> check -> result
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
    def failed_checks(self) -> list[str]:
        """The names of the checks that fail on some task, sorted (advisory ones left out)."""
        if isinstance(self.checks, ScreenedChecks):
            return sorted(self.checks.failed)
        return sorted({result.check for _, result in self.failures})

    @property
    def passed(self) -> bool:
        if isinstance(self.checks, ScreenedChecks):
            return not self.checks.failed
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
