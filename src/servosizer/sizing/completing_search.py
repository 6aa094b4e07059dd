"""The completing parts of a drive train (amplifier, then braking resistor), searched smallest first:
the first choice of each kind with which every check made with them passes."""

from __future__ import annotations

from collections.abc import Callable, Mapping

from .catalog import Catalog
from .check_result import CheckResult
from .drivetrain import Candidate, Drivetrain
from .kinds import CHECKS, completing, report_order
from .parts import Motor, Part
from .transmission import Transmission

#: The checks made with a choice of completing parts (by family), per task name and check name.
Electrical = Callable[[Mapping[str, Part | None]], dict[str, dict[str, CheckResult]]]


def first_completion(
    catalog: Catalog,
    motor: Motor,
    transmission: Transmission,
    mechanical: dict[str, dict[str, CheckResult]],
    electrical: Electrical,
    chosen: tuple[Part | None, ...] = (),
) -> tuple[Candidate | None, Candidate, set[str]]:
    """The completing kinds from ``len(chosen)`` on, choice by choice: (the first candidate that passes or
    None, the last one evaluated, the families its failures are about). ``mechanical``: the motor's and
    transmission's results per task; ``electrical(parts)``: the checks made with ``parts``."""
    level = len(chosen)
    kind = completing()[level]
    so_far = dict(zip((k.family for k in completing()), chosen, strict=False))
    later = {k.family for k in completing()[level:]}
    for option in kind.part.choices(catalog, motor, so_far):  # type: ignore[attr-defined]
        here = (*chosen, option)
        if level + 1 < len(completing()):
            passed, last, failing = first_completion(catalog, motor, transmission, mechanical, electrical, here)
        else:
            results = electrical(dict(zip((k.family for k in completing()), here, strict=True)))
            checks = {task: report_order(mechanical[task] | results[task]) for task in mechanical}
            last = Candidate(Drivetrain(motor, transmission, here), checks)  # type: ignore[arg-type]
            passed = last if last.passed else None
            failing = {CHECKS[r.check].family for task in results.values() for r in task.values() if not r.passed}
        if passed is not None:
            return passed, last, failing
        if level > 0 and not failing <= later:
            break  # e.g. the amplifier fails on current: no other resistor helps, another amplifier may
    return None, last, failing
