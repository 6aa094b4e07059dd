"""What sits between a motor and its axis: a catalog screw (M1-M3), gearhead (M4-M6) or the model's own drive.

A transmission option sets its axis's runtime drive parameters (the lead, or the wrist
reduction's column, the shaft inertia besides the rotor, and the friction torque): the
compiled dynamics takes them as inputs, so trying a part needs no rebuild.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ..io.errors import InputError
from ..model import Model
from ..runtime import DriveParameters
from .catalog import Catalog
from .parts import Gearhead, Screw


class TransmissionError(InputError):
    """A model that lacks a field a catalog part needs, naming the field."""


@dataclass(frozen=True)
class Transmission:
    """A screw or gearhead of the catalog on an axis, or (``part`` None) the model's own drive."""

    axis: int
    part: Screw | Gearhead | None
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
        shaft = list(drive.rotor_inertia_kg_m2)
        shaft[self.axis] = self.inertia_kg_m2 + rotor_inertia_kg_m2
        friction = list(drive.friction_torque_nm)
        friction[self.axis] = self.friction_torque_nm
        changes: dict[str, object] = {"rotor_inertia_kg_m2": tuple(shaft), "friction_torque_nm": tuple(friction)}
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


def _required(value: object, field: str) -> object:
    if value is None:
        raise TransmissionError(f"the model's drives.{field} is needed to fit a catalog part, and it is not given")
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


def screw_transmission(model: Model, axis: int, screw: Screw) -> Transmission:
    """A catalog screw on screw axis ``axis``: shaft over the model's screw length, plus the coupling."""
    screws = model.spec.drives.screws
    length = _required(screws.screw_length_m, "screws.screw_length_m")[axis]  # type: ignore[index]
    coupling = screws.coupling_inertia_kg_m2[axis]
    friction = screw.preload_torque_nm if screw.preload_torque_nm is not None else screws.friction_torque_nm[axis]
    return Transmission(axis, screw, screw.inertia_per_m * length + coupling, friction, lead_m=screw.lead_m)


def gearhead_transmission(model: Model, axis: int, gearhead: Gearhead) -> Transmission:
    """A catalog gearhead as wrist motor ``axis``'s first stage: K's column = downstream / ratio."""
    wrist = model.spec.drives.wrist
    j = axis - 3
    first = _required(wrist.first_stage_ratio, "wrist.first_stage_ratio")[j]  # type: ignore[index]
    downstream = np.array(wrist.reduction, dtype=float)[:, j] * first
    column = tuple(float(v) for v in downstream / gearhead.ratio)
    return Transmission(
        axis,
        gearhead,
        gearhead.input_inertia_kg_m2 + wrist.downstream_inertia_kg_m2[j],
        wrist.friction_torque_nm[j],
        reduction_column=column,  # type: ignore[arg-type]
    )


def transmission_options(model: Model, catalog: Catalog, axis: int) -> list[Transmission]:
    """The catalog's parts the model allows on ``axis``, smallest first; the model's drive if none."""
    drives = model.spec.drives
    if axis < 3:
        lo_lead, hi_lead = drives.screws.lead_range_m
        lo_d, hi_d = drives.screws.nominal_diameter_range_m
        parts = [s for s in catalog.screws if lo_lead <= s.lead_m <= hi_lead and lo_d <= s.nominal_diameter_m <= hi_d]
        options = [screw_transmission(model, axis, s) for s in parts]
    else:
        lo, hi = drives.wrist.first_stage_ratio_range
        gearheads = [g for g in catalog.gearheads if lo <= g.ratio <= hi]
        options = [gearhead_transmission(model, axis, g) for g in gearheads]
    has_family = bool(catalog.screws) if axis < 3 else bool(catalog.gearheads)
    if not has_family:
        return [model_transmission(model, axis)]
    return options
