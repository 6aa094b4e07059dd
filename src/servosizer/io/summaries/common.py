"""What every summary.json shares: the model it came from, a part's record, the drive parameters."""

from __future__ import annotations

from typing import Literal

from pydantic import BaseModel, ConfigDict


class Record(BaseModel):
    """A part of a summary: every key declared (none other is accepted), values as JSON has them."""

    model_config = ConfigDict(extra="forbid", allow_inf_nan=False)


class ModelRecord(Record):
    """The model a result came from, and the code that evaluated it (baked: its own generated code)."""

    name: str
    source: str
    sha256: str
    code: Literal["baked", "parametric"]


class SourceRecord(Record):
    """Where a part's figures come from."""

    title: str
    address: str = ""
    page: str = ""


class PartRecord(Record):
    """A bill-of-materials line: the part, its maker, its source; the figures of its kind besides."""

    model_config = ConfigDict(extra="allow")
    __pydantic_extra__: dict[str, float | str | None]

    kind: str
    name: str
    vendor: str
    series: str
    source: SourceRecord | str
    notes: str


class DriveRecord(Record):
    """The effective drive parameters the dynamics used: enough to recompute every torque."""

    lead_m: list[float]
    wrist_reduction: list[list[float]]
    shaft_inertia_kg_m2: list[float]
    friction_torque_nm: list[float]


__all__ = ["DriveRecord", "ModelRecord", "PartRecord", "Record", "SourceRecord"]
