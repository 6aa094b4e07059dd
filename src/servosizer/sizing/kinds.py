"""The kinds of part a catalog holds and the checks each brings: the one table a new kind is added to.

:data:`KINDS` gives, in report order, each catalog family (its TOML table), its part class and
its checks; the catalog's schema, the check registry :data:`CHECKS` and the transmissions an
axis may take all follow from it.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import TYPE_CHECKING

from ..model import Model
from . import electrical_checks, motor_checks
from .parts import Amplifier, Gearhead, Motor, Part, Resistor, Screw, TransmissionPart
from .parts import gearhead as gearhead_module
from .parts import screw as screw_module
from .registry import Check
from .transmission import Transmission, model_transmission

if TYPE_CHECKING:
    from .catalog import Catalog


@dataclass(frozen=True)
class Kind:
    """A catalog family: its table name, its part class, the checks that judge it, and what the bill of
    materials calls it (``label``) and its column (``column``).

    A part class with a ``choices(catalog, motor, chosen)`` classmethod completes a drive train:
    once a motor and its transmission pass, the selection takes, kind after kind in this table's
    order, the first of its choices (None: without one) with which the drive train passes.
    """

    family: str
    part: type[Part]
    checks: tuple[Check, ...] = ()
    label: str = ""
    column: str = ""

    @property
    def completes(self) -> bool:
        return hasattr(self.part, "choices")


#: Every kind of part, in report order of their checks. The motor family is the one a catalog must have.
KINDS = (
    Kind("motor", Motor, motor_checks.CHECKS, "motor"),
    Kind("screw", Screw, screw_module.CHECKS, "ball screw"),
    Kind("gearhead", Gearhead, gearhead_module.CHECKS, "gearhead"),
    Kind("amplifier", Amplifier, electrical_checks.AMPLIFIER_CHECKS, "amplifier", "amplifier"),
    Kind("resistor", Resistor, electrical_checks.RESISTOR_CHECKS, "braking resistor", "resistor"),
)


def completing() -> tuple[Kind, ...]:
    """The kinds that complete a drive train after its motor and transmission, in the order they are chosen
    (read from :data:`KINDS` at the call: a kind added there is chosen everywhere)."""
    table, kinds = _COMPLETING
    if table is not KINDS:  # found by identity: hashing the table's checks cost more than the selection's use
        kinds = tuple(kind for kind in KINDS if kind.completes)
        _COMPLETING[:] = (KINDS, kinds)
    return kinds


_COMPLETING: list = [None, ()]  # the table the kinds were read from, and those kinds


#: The check registry: every check once, in report order.
CHECKS: dict[str, Check] = {check.name: check for kind in KINDS for check in kind.checks}

#: The catalog families (TOML tables) and their part classes.
FAMILIES: dict[str, type[Part]] = {kind.family: kind.part for kind in KINDS}

#: The kinds of part that go between a motor and its axis.
TRANSMISSION_KINDS: tuple[type[TransmissionPart], ...] = tuple(
    kind.part for kind in KINDS if issubclass(kind.part, TransmissionPart)
)


def stage_groups(stage: str) -> tuple[tuple[Check, ...], ...]:
    """The checks of ``stage`` grouped by cost, the cheapest group first (the screening order)."""
    key = (stage, tuple(map(id, CHECKS.values())))  # the registry as it is now (its checks by identity)
    if key not in _GROUPS:
        checks = tuple(CHECKS.values())
        costs = sorted({check.cost for check in checks if check.stage == stage})
        _GROUPS[key] = tuple(tuple(c for c in checks if c.stage == stage and c.cost == cost) for cost in costs)
    return _GROUPS[key]


_GROUPS: dict[tuple, tuple[tuple[Check, ...], ...]] = {}


def transmission_kind(axis: int) -> type[TransmissionPart]:
    """The kind of catalog part that drives ``axis``."""
    return next(kind for kind in TRANSMISSION_KINDS if axis in kind.axes)


def transmission_options(model: Model, catalog: Catalog, axis: int) -> list[Transmission]:
    """The catalog's parts the model allows on ``axis``, fitted; the model's own drive if the catalog
    has no part of that kind (kept with the catalog for the last model they were fitted to: both are
    immutable, and a server sizes one model again and again)."""
    fitted = catalog.__dict__.setdefault("_fitted", {})
    kept = fitted.get(axis)
    if kept is None or kept[0] is not model:
        parts = catalog.family(transmission_kind(axis).family)
        if not parts:
            options = (model_transmission(model, axis),)
        else:
            options = tuple(part.fit(model, axis) for part in parts if part.allowed(model))
        kept = fitted[axis] = (model, options)
    return list(kept[1])


def report_order(names: dict[str, object]) -> dict[str, object]:
    """``names`` (check name -> anything) in the registry's report order."""
    return {name: names[name] for name in CHECKS if name in names}


__all__ = [
    "CHECKS",
    "FAMILIES",
    "KINDS",
    "TRANSMISSION_KINDS",
    "Kind",
    "completing",
    "stage_groups",
    "transmission_options",
]
