"""The selection table's rows, built once from a sizing summary: the command line, report.html and the
workbench render the same rows. A choice's rows (the settled drive trains, before their runner-ups
are looked for) hold the columns the workbench shows, read from the same records."""

from __future__ import annotations

from typing import Any

from pydantic import BaseModel

from servosizer.sizing.kinds import CHECKS, TRANSMISSION_KINDS, completing

MODEL_DRIVE = "the model's drive"


class ChoiceRow(BaseModel):
    """One axis of the choice: its parts, the check that decides it and its figures."""

    axis: str
    motor: str | None
    transmission: str | None
    transmission_part: str | None  # the catalog part's name; None for the model's own drive
    completion: dict[str, str | None]  # each completing kind's column (amplifier, resistor) -> the part's name
    binding_check: str | None
    binding_title: str | None
    binding_short: str | None
    binding_task: str | None
    utilisation: float | None
    peak_torque_nm: float
    rms_torque_nm: float
    peak_speed_rad_s: float


class SelectionRow(ChoiceRow):
    """One axis of the selection: a :class:`ChoiceRow` with the next motor and what the smaller ones fail."""

    runner_up: str | None
    rejected: str


def _transmission_part(train: dict[str, Any]) -> str | None:
    parts = (train.get(kind.family) for kind in TRANSMISSION_KINDS)
    return next((part["name"] for part in parts if part), None)


def _rejected(record: dict[str, Any]) -> str:
    """What the candidate before the chosen one fails, and how many smaller ones fail too."""
    rejected = record["rejected_smaller"]
    if not rejected:
        return "— (the smallest passes)"
    last = rejected[-1]
    text = f"{last['motor']} + {last['transmission']}: " + ", ".join(CHECKS[c].short for c in last["fails"])
    if len(rejected) > 1:
        text += f" ({len(rejected) - 1} smaller combinations fail too, of {record['combinations']})"
    return text


def selection_rows(summary: dict[str, Any]) -> list[SelectionRow]:
    """Every axis's row, in axis order."""
    return [
        SelectionRow(**_choice_fields(axis, record), runner_up=record["runner_up"], rejected=_rejected(record))
        for axis, record in summary["axes"].items()
    ]


def choice_rows(choices: dict[str, dict[str, Any]]) -> list[ChoiceRow]:
    """Every axis's row of a choice, in axis order, from its records by axis
    (:func:`~servosizer.report.summary.choice_records`: a summary's axes without what the runner-up
    search finds)."""
    return [ChoiceRow(**_choice_fields(axis, record)) for axis, record in choices.items()]


def _choice_fields(axis: str, record: dict[str, Any]) -> dict[str, Any]:
    train, binding = record["drivetrain"], record["binding"]
    check = CHECKS[binding["check"]] if binding else None
    return {
        "axis": axis,
        "motor": record["motor"],
        "transmission": (_transmission_part(train) or MODEL_DRIVE) if train else None,
        "transmission_part": _transmission_part(train) if train else None,
        "completion": {
            kind.column: train[kind.family]["name"] if train and train.get(kind.family) else None
            for kind in completing()
        },
        "binding_check": check.name if check else None,
        "binding_title": check.title if check else None,
        "binding_short": check.short if check else None,
        "binding_task": binding["task"] if binding else None,
        "utilisation": binding["utilisation"] if binding else None,
        "peak_torque_nm": record["peak_torque_nm"],
        "rms_torque_nm": record["rms_torque_nm"],
        "peak_speed_rad_s": record["peak_speed_rad_s"],
    }


__all__ = ["ChoiceRow", "SelectionRow", "choice_rows", "selection_rows"]
