"""What sits between a motor and its axis: a catalog part fitted to it (a screw on M1-M3, a gearhead on
M4-M6: :meth:`TransmissionPart.fit`) or the model's own drive.

A transmission sets its axis's runtime drive parameters (the lead, or the wrist reduction's
column, the shaft inertia besides the rotor, and the friction torque): the compiled dynamics
takes them as inputs, so trying a part needs no rebuild.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import TYPE_CHECKING, Any

import numpy as np

from ..io.errors import InputError
from ..model import Model
from ..runtime import DriveParameters

if TYPE_CHECKING:
    from .parts import TransmissionPart


class TransmissionError(InputError):
    """A model that lacks a field a catalog part needs, naming the field."""


@dataclass(frozen=True)
class Transmission:
    """A screw or gearhead of the catalog on an axis, or (``part`` None) the model's own drive."""

    axis: int
    part: TransmissionPart | None
    inertia_kg_m2: float  # on the motor shaft, the rotor left out
    friction_torque_nm: float
    lead_m: float | None = None  # screw axes
    reduction_column: tuple[float, float, float] | None = None  # wrist axes: this motor's column of K

    @property
    def name(self) -> str:
        return self.part.name if self.part is not None else "model drive"

    def sort_key(self) -> tuple:
        return self.part.sort_key() if self.part is not None else ()

    def apply(self, drive: DriveParameters, rotor_inertia_kg_m2: float) -> DriveParameters:
        """``drive`` with this axis's lead or reduction column, shaft inertia and friction."""
        shaft = list(drive.shaft_inertia_kg_m2)
        shaft[self.axis] = self.inertia_kg_m2 + rotor_inertia_kg_m2
        friction = list(drive.friction_torque_nm)
        friction[self.axis] = self.friction_torque_nm
        changes: dict[str, object] = {"shaft_inertia_kg_m2": tuple(shaft), "friction_torque_nm": tuple(friction)}
        if self.lead_m is not None:
            leads = list(drive.lead_m)
            leads[self.axis] = self.lead_m
            changes["lead_m"] = tuple(leads)
        if self.reduction_column is not None:
            reduction = np.array(drive.wrist_reduction, dtype=float)
            reduction[:, self.axis - 3] = self.reduction_column
            changes["wrist_reduction"] = tuple(map(tuple, reduction.tolist()))
        return drive.with_(**changes)

    @property
    def efficiency(self) -> float | None:
        return self.part.efficiency if self.part is not None else None


def required(value: object, field: str) -> Any:
    """A model field a catalog part needs to be fitted; refused naming it when absent."""
    if value is None:
        raise TransmissionError(
            f"the model's drives.{field} is needed to fit a catalog part, and it is not given", field=f"drives.{field}"
        )
    return value


def model_transmission(model: Model, axis: int) -> Transmission:
    """The model's own drive on ``axis``: its lead or reduction, its transmission inertia and friction."""
    drives = model.spec.drives
    if axis < 3:
        return Transmission(
            axis,
            None,
            drives.screws.transmission_inertia_kg_m2[axis],
            drives.screws.friction_torque_nm[axis],
            lead_m=drives.screws.lead_m[axis],
        )
    j = axis - 3
    column = tuple(float(row[j]) for row in drives.wrist.reduction)
    return Transmission(
        axis,
        None,
        drives.wrist.transmission_inertia_kg_m2[j],
        drives.wrist.friction_torque_nm[j],
        reduction_column=column,  # type: ignore[arg-type]
    )
