"""The geometry study's design space: which coordinates of which points may move, how the
architecture's rules couple them, and the bounds of their displacements."""

from __future__ import annotations

import math

import numpy as np

from servosizer.model.parameters import POINT_PARAMETER_NAMES

from ...io.errors import InputError


class GeometryError(InputError):
    """A geometry study that cannot be set up (bad free points or bounds)."""


#: Each point's free coordinates: (label, {coordinate: share}) — a coordinate tied to it by the
#: architecture moves with it (A's x moves B's and P's x; D's x moves P's x back).
FREE_COORDINATES: dict[str, list[tuple[str, dict[str, float]]]] = {
    "E": [("E_x", {"E_x": 1.0}), ("E_y", {"E_y": 1.0}), ("E_z", {"E_z": 1.0, "L_z": 1.0})],
    "L": [("L_x", {"L_x": 1.0}), ("L_y", {"L_y": 1.0})],
    "A": [
        ("A_x", {"A_x": 1.0, "B_x": 1.0, "PO_x": 1.0}),
        ("A_y", {"A_y": 1.0}),
        ("A_z", {"A_z": 1.0, "B_z": 1.0}),
    ],
    "B": [("B_y", {"B_y": 1.0})],
    "D": [("D_x", {"D_x": 1.0, "PO_x": -1.0}), ("D_y", {"D_y": 1.0}), ("D_z", {"D_z": 1.0})],
    "P": [("PO_y", {"PO_y": 1.0}), ("PO_z", {"PO_z": 1.0})],
    "W": [("WO_x", {"WO_x": 1.0}), ("WO_y", {"WO_y": 1.0}), ("WO_z", {"WO_z": 1.0})],
}
DEFAULT_FREE = ("E", "A", "B", "P")
#: The default bound of every free coordinate's displacement (m).
DEFAULT_HALF_WIDTH_M = 0.05


def free_directions(free: list[str]) -> tuple[list[str], np.ndarray]:
    """The free coordinates' labels and their directions in the 24 point coordinates (24, n)."""
    unknown = [name for name in free if name not in FREE_COORDINATES]
    if unknown:
        raise GeometryError(
            f"no point {', '.join(unknown)}; the points are {', '.join(FREE_COORDINATES)}", field="free"
        )
    labels, columns = [], []
    for name in dict.fromkeys(free):
        for label, shares in FREE_COORDINATES[name]:
            column = np.zeros(len(POINT_PARAMETER_NAMES))
            for coordinate, share in shares.items():
                column[POINT_PARAMETER_NAMES.index(coordinate)] = share
            labels.append(label)
            columns.append(column)
    return labels, np.column_stack(columns)


def _point_of(label: str) -> str:
    """The point a free coordinate belongs to: "A" for "A_x", "P" for "PO_y"."""
    prefix = label.split("_")[0]
    return "P" if prefix == "PO" else prefix


def displacement_bounds(labels: list[str], bounds: dict[str, object] | None) -> tuple[np.ndarray, np.ndarray]:
    """Lower and upper displacement of each free coordinate (m): ``bounds`` maps a point ("A": half
    width) or a coordinate ("A_x": half width or [low, high]) to its range; the default ±5 cm."""
    bounds = bounds or {}
    known = set(labels) | {_point_of(label) for label in labels}
    unknown = sorted(set(bounds) - known)
    if unknown:
        raise GeometryError(f"bounds: {', '.join(unknown)} is not a free point or coordinate ({', '.join(labels)})")
    lower, upper = [], []
    for label in labels:
        point = _point_of(label)
        value = bounds.get(label, bounds.get(point, DEFAULT_HALF_WIDTH_M))
        if isinstance(value, int | float):
            low, high = -float(value), float(value)
        elif isinstance(value, list) and len(value) == 2 and all(isinstance(v, int | float) for v in value):
            low, high = float(value[0]), float(value[1])
        else:
            raise GeometryError(f"bounds.{label}: a half width (m) or [low, high] (m), got {value!r}")
        if not (math.isfinite(low) and math.isfinite(high) and low <= 0.0 <= high and low < high):
            raise GeometryError(f"bounds.{label}: [{low}, {high}] must be finite and contain 0 (the start)")
        lower.append(low)
        upper.append(high)
    return np.array(lower), np.array(upper)


__all__ = ["DEFAULT_FREE", "FREE_COORDINATES", "GeometryError", "displacement_bounds", "free_directions"]
