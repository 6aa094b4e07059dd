"""Workspace maps: the peak and RMS torque every motor needs for a motion primitive, over a grid of
TCP positions, with the unreachable, singular and range-limited points marked."""

from __future__ import annotations

import json
from dataclasses import dataclass

import matplotlib

matplotlib.use("Agg")

import matplotlib.pyplot as plt
import numpy as np
from matplotlib.figure import Figure

from ..checks import RangeLimitError, SingularityError, UnreachableError
from ..drives import DriveParameters
from ..machine import Machine
from ..report.html import png_bytes
from ..sizing.motor_checks import rms
from ..tables import csv_text
from ..trajectory import TOOL_DOWN, LinearMove

#: Status of a grid point.
OK, UNREACHABLE, SINGULAR, OUT_OF_RANGE = 0, 1, 2, 3
STATUS_NAMES = {OK: "ok", UNREACHABLE: "unreachable", SINGULAR: "singular", OUT_OF_RANGE: "out of range"}


@dataclass(frozen=True)
class Primitive:
    """A rectilinear move of ``length_m`` centred on the grid point, in each of ``directions``."""

    length_m: float = 0.2
    acceleration_m_s2: float = 4.0
    speed_m_s: float | None = 1.0
    payload_kg: float = 10.0
    directions: tuple[tuple[float, float, float], ...] = ((1, 0, 0), (0, 1, 0), (0, 0, 1))
    rotation: tuple[tuple[float, float, float], ...] = TOOL_DOWN
    rate_hz: float = 500.0

    def moves(self, centre: np.ndarray) -> list[LinearMove]:
        out = []
        for direction in self.directions:
            d = np.asarray(direction, dtype=float)
            d /= np.linalg.norm(d)
            half = 0.5 * self.length_m * d
            out.append(
                LinearMove(
                    tuple(centre - half), tuple(centre + half), self.rotation, self.acceleration_m_s2, self.speed_m_s
                )
            )
        return out


@dataclass
class WorkspaceMap:
    x_m: np.ndarray
    y_m: np.ndarray
    z_m: float
    peak_nm: np.ndarray  # (ny, nx, 6), NaN where not ok
    rms_nm: np.ndarray
    status: np.ndarray  # (ny, nx)
    primitive: Primitive


def evaluate_point(machine: Machine, primitive: Primitive, centre: np.ndarray, drive: DriveParameters | None = None):
    """(status, peak |M| (6), RMS M (6)) over the primitive's moves at one TCP position."""
    peak = np.zeros(6)
    rms_nm = np.zeros(6)
    for move in primitive.moves(centre):
        try:
            motion = move.actuator_motion(machine, primitive.rate_hz)
        except UnreachableError:
            return UNREACHABLE, None, None
        except SingularityError:
            return SINGULAR, None, None
        except RangeLimitError:
            return OUT_OF_RANGE, None, None
        torque = machine.motor_torques(
            motion.q, motion.qd, motion.qdd, drive=drive, payload_kg=primitive.payload_kg, check=False
        )
        peak = np.maximum(peak, np.abs(torque).max(axis=0))
        rms_nm = np.maximum(rms_nm, [rms(motion.t, torque[:, k]) for k in range(6)])
    return OK, peak, rms_nm


def workspace_map(
    machine: Machine,
    x_m: np.ndarray,
    y_m: np.ndarray,
    z_m: float,
    primitive: Primitive | None = None,
    drive: DriveParameters | None = None,
) -> WorkspaceMap:
    primitive = primitive or Primitive()
    x_m, y_m = np.asarray(x_m, dtype=float), np.asarray(y_m, dtype=float)
    peak = np.full((y_m.size, x_m.size, 6), np.nan)
    rms_grid = np.full_like(peak, np.nan)
    status = np.zeros((y_m.size, x_m.size), dtype=int)
    for i, y in enumerate(y_m):
        for j, x in enumerate(x_m):
            code, p, r = evaluate_point(machine, primitive, np.array([x, y, z_m]), drive)
            status[i, j] = code
            if code == OK:
                peak[i, j], rms_grid[i, j] = p, r
    return WorkspaceMap(x_m, y_m, z_m, peak, rms_grid, status, primitive)


def map_files(result: WorkspaceMap) -> tuple[dict[str, bytes], dict[str, int]]:
    """The map's files (map.csv, map.png, summary.json) by name, and the point count per status."""
    rows = [
        [repr(float(x)), repr(float(y)), repr(float(result.z_m)), STATUS_NAMES[int(result.status[i, j])]]
        + [repr(float(v)) for v in result.peak_nm[i, j]]
        + [repr(float(v)) for v in result.rms_nm[i, j]]
        for i, y in enumerate(result.y_m)
        for j, x in enumerate(result.x_m)
    ]
    header = ["x_m", "y_m", "z_m", "status", *(f"M{k}_peak_nm" for k in range(1, 7))]
    header += [f"M{k}_rms_nm" for k in range(1, 7)]
    counts = {name: int((result.status == code).sum()) for code, name in STATUS_NAMES.items()}
    peak_max = {f"M{k + 1}": float(np.nanmax(result.peak_nm[:, :, k])) for k in range(6)} if counts["ok"] else None
    summary = {"plane_z_m": result.z_m, "points": counts, "peak_torque_max_nm": peak_max}
    figure = map_figure(result)
    files = {
        "map.csv": csv_text(header, rows).encode(),
        "map.png": png_bytes(figure),
        "summary.json": (json.dumps(summary, indent=2) + "\n").encode(),
    }
    plt.close(figure)
    return files, counts


def map_figure(result: WorkspaceMap, limits_nm: list[float] | None = None) -> Figure:
    """Peak torque per motor over the grid; unreachable grey, singular red, out of range hatched."""
    fig, axes = plt.subplots(2, 3, figsize=(14, 8.5), sharex=True, sharey=True)
    extent = (result.x_m[0], result.x_m[-1], result.y_m[0], result.y_m[-1])
    for k, ax in enumerate(axes.flat):
        image = ax.imshow(result.peak_nm[:, :, k], origin="lower", extent=extent, aspect="equal", cmap="viridis")
        bar = fig.colorbar(image, ax=ax, shrink=0.8, label=f"peak |M{k + 1}| [N·m]")
        bar.formatter.set_useOffset(False)
        bar.update_ticks()
        for code, colour, label in (
            (UNREACHABLE, "0.75", "unreachable"),
            (SINGULAR, "tab:red", "singular"),
            (OUT_OF_RANGE, "0.45", "out of range"),
        ):
            mask = np.where(result.status == code, 1.0, np.nan)
            if np.isfinite(mask).any():
                ax.imshow(mask, origin="lower", extent=extent, aspect="equal", cmap=_solid(colour), vmin=0, vmax=1)
                ax.plot([], [], "s", color=colour, label=label)
        reachable = (result.status != UNREACHABLE).astype(float)
        if 0 < reachable.sum() < reachable.size:
            ax.contour(result.x_m, result.y_m, reachable, levels=[0.5], colors="k", linewidths=1.0)
        if limits_nm is not None and np.isfinite(result.peak_nm[:, :, k]).any():
            ax.contour(
                result.x_m,
                result.y_m,
                np.nan_to_num(result.peak_nm[:, :, k], nan=0.0),
                levels=[limits_nm[k]],
                colors="tab:orange",
                linewidths=1.2,
            )
        ax.set_title(f"M{k + 1}", fontsize=10)
        ax.set_xlabel("TCP x [m]")
        ax.set_ylabel("TCP y [m]")
        if k == 0:
            ax.legend(fontsize=7, loc="upper right")
    p = result.primitive
    fig.suptitle(
        f"peak motor torque for {p.length_m} m moves along x, y, z at {p.acceleration_m_s2} m/s², "
        f"{p.speed_m_s} m/s, {p.payload_kg} kg, centred at z = {result.z_m} m (black: reachable boundary"
        + (", orange: the chosen motor's peak torque" if limits_nm else "")
        + ")",
        fontsize=10,
    )
    fig.tight_layout()
    return fig


def _solid(colour: str):
    from matplotlib.colors import ListedColormap

    return ListedColormap([colour])
