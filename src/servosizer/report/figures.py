"""The report's figures: torque-speed diagrams (the paper's Fig. 2), time histories, utilisation.

Every function returns a matplotlib Figure (Agg backend, no screen needed).
"""

from __future__ import annotations

import math

import matplotlib

matplotlib.use("Agg")

import matplotlib.pyplot as plt
import numpy as np
from matplotlib.figure import Figure

from servosizer.model.names import MOTOR_NAMES
from servosizer.sizing.catalog import Motor
from servosizer.sizing.demand import TaskDynamics
from servosizer.sizing.envelope import RPM
from servosizer.sizing.kinds import CHECKS
from servosizer.sizing.selection import Sizing

from .summary import worst_checks

TASK_COLOURS = ("tab:blue", "tab:red", "tab:green", "tab:purple", "tab:orange", "tab:brown")


def time_step_for_labels(duration_s: float, labels: int = 10) -> float:
    """A round time step (0.05, 0.1, 0.2, 0.5, 1, 2 … s) that gives about ``labels`` stamps."""
    raw = max(duration_s, 1e-9) / labels
    exponent = math.floor(math.log10(raw))
    for mantissa in (1.0, 2.0, 5.0, 10.0):
        step = mantissa * 10.0**exponent
        if step >= raw:
            return step
    return 10.0 ** (exponent + 1)


def draw_envelope(ax, motor: Motor, alpha: float = 1.0) -> None:
    """The motor's S1 and peak curves in all four quadrants."""
    derived = "" if motor.curves_published else " (from ratings)"
    for field, style, label in (
        ("continuous_points_rpm_nm", "-", f"S1 (continuous){derived}"),
        ("peak_points_rpm_nm", "--", f"peak{derived}"),
    ):
        points = np.asarray(getattr(motor, field), dtype=float)
        speed = np.concatenate([points[:, 0], [points[-1, 0]]]) * RPM
        torque = np.concatenate([points[:, 1], [0.0]])
        for sx, sy in ((1, 1), (-1, 1), (1, -1), (-1, -1)):
            ax.plot(
                sx * speed,
                sy * torque,
                style,
                color="0.25",
                lw=1.2,
                alpha=alpha,
                label=label if (sx, sy) == (1, 1) else None,
            )


def torque_speed_figure(sizing: Sizing, axis: int) -> Figure:
    """One axis's operating curves over its chosen motor's envelopes, one panel per task, time stamped."""
    selection = sizing.selections[axis]
    chosen = selection.chosen
    tasks = sizing.dynamics
    fig, axes = plt.subplots(1, len(tasks), figsize=(5.6 * len(tasks), 4.6), squeeze=False, sharex=True, sharey=True)
    for panel, (ax, dynamics) in enumerate(zip(axes[0], tasks, strict=True)):
        _operating_curve(ax, dynamics, axis, TASK_COLOURS[panel % len(TASK_COLOURS)])
        if chosen is not None:
            draw_envelope(ax, chosen.motor)
        ax.set_title(f"{dynamics.task.name}", fontsize=10)
        ax.set_xlabel("motor speed ω [rad/s]")
        ax.axhline(0.0, color="0.7", lw=0.6)
        ax.axvline(0.0, color="0.7", lw=0.6)
        ax.grid(True, alpha=0.3)
        top = ax.secondary_xaxis("top", functions=(lambda w: w / RPM, lambda n: n * RPM))
        top.set_xlabel("[rpm]", fontsize=8)
        top.tick_params(labelsize=7)
        if panel == 0:
            ax.set_ylabel("motor torque M [N·m]")
        _zoom(ax, dynamics, axis, chosen.motor if chosen else None)
    motor_name = chosen.motor.name if chosen else "no catalog motor passes"
    fig.suptitle(
        f"{MOTOR_NAMES[axis]}: torque-speed diagram over {motor_name} (numbers: time from the start, s)", fontsize=11
    )
    handles, labels = axes[0][0].get_legend_handles_labels()
    fig.legend(handles, labels, loc="lower center", ncol=len(labels), fontsize=8, frameon=False)
    fig.tight_layout(rect=(0, 0.06, 1, 1))
    return fig


def _operating_curve(ax, dynamics: TaskDynamics, axis: int, colour: str) -> None:
    n = str(axis + 1)
    t = dynamics.task.t
    speed = dynamics.result[f"w{n}"]
    torque = dynamics.result[f"M{n}"]
    band = dynamics.result[f"band{n}"]
    ax.plot(speed, torque, color=colour, lw=1.6, label="operating curve")
    rest = band > 0
    if rest.any():
        every = max(1, int(rest.sum()) // 20)  # about 20 bars
        ax.errorbar(
            speed[rest][::every],
            torque[rest][::every],
            yerr=band[rest][::every],
            fmt="none",
            ecolor=colour,
            alpha=0.4,
            lw=0.8,
            label="friction band at rest",
        )
    step = time_step_for_labels(float(t[-1] - t[0]))
    stamps = np.arange(t[0], t[-1] + 0.5 * step, step)
    index = np.clip(np.searchsorted(t, stamps), 0, t.size - 1)
    ax.plot(speed[index], torque[index], "o", color=colour, ms=3.5)
    scale = np.array([max(np.abs(speed).max(), 1e-9), max(np.abs(torque).max(), 1e-12)])
    labelled: list[np.ndarray] = []
    for stamp, k in zip(stamps, index, strict=True):
        point = np.array([speed[k], torque[k]])
        if any(np.linalg.norm((point - other) / scale) < 0.08 for other in labelled):
            continue  # too close to a stamp already written (a pause, or the slow end of a move)
        ax.annotate(
            f"{stamp:.2f}".rstrip("0").rstrip("."),
            point,
            textcoords="offset points",
            xytext=(4, 4),
            fontsize=7,
            color=colour,
        )
        labelled.append(point)


def _zoom(ax, dynamics: TaskDynamics, axis: int, motor: Motor | None) -> None:
    """Frame the operating curve; show the envelope where it is near, name it where it is off scale."""
    n = str(axis + 1)
    speed = float(np.abs(dynamics.result[f"w{n}"]).max())
    torque = max(float((np.abs(dynamics.result[f"M{n}"]) + dynamics.result[f"band{n}"]).max()), 1e-6)
    speed_shown, torque_shown = 1.3 * speed, 1.3 * torque
    if speed < 1e-3 * (motor.max_speed_rad_s if motor else 1e3):
        ax.text(
            0.5,
            0.9,
            "the motor does not turn in this task: it only holds",
            transform=ax.transAxes,
            ha="center",
            fontsize=8,
            color="0.3",
        )
        speed_shown = 0.05 * motor.max_speed_rad_s if motor else 1.0
    if motor is not None:
        s1_stall = float(motor.continuous_torque_at(np.zeros(1))[0])
        if s1_stall <= 4.0 * torque:
            torque_shown = max(torque_shown, 1.15 * s1_stall)
        if motor.peak_torque_nm <= 1.6 * torque_shown:
            torque_shown = max(torque_shown, 1.08 * motor.peak_torque_nm)
        if motor.max_speed_rad_s <= 2.0 * speed_shown:
            speed_shown = max(speed_shown, 1.05 * motor.max_speed_rad_s)
        off = []
        if s1_stall > torque_shown:
            off.append(f"S1 {s1_stall:.3g} N·m")
        if motor.peak_torque_nm > torque_shown:
            off.append(f"peak {motor.peak_torque_nm:.3g} N·m")
        if motor.max_speed_rad_s > speed_shown:
            off.append(f"max speed {motor.max_speed_rad_s:.0f} rad/s")
        if off:
            ax.text(0.02, 0.02, "off scale: " + ", ".join(off), transform=ax.transAxes, fontsize=7, color="0.3")
    ax.set_xlim(-speed_shown, speed_shown)
    ax.set_ylim(-torque_shown, torque_shown)


def time_history_figure(sizing: Sizing, task_index: int) -> Figure:
    """Torque and speed of every motor against time over one task, with the chosen motors' limits."""
    dynamics = sizing.dynamics[task_index]
    t = dynamics.task.t
    fig, axes = plt.subplots(6, 2, figsize=(11, 12), sharex=True)
    for axis in range(6):
        n = str(axis + 1)
        chosen = sizing.selections[axis].chosen
        ax_torque, ax_speed = axes[axis]
        torque = dynamics.result[f"M{n}"]
        speed = dynamics.result[f"w{n}"]
        ax_torque.plot(t, torque, color="tab:blue", lw=1.2, label="M")
        band = dynamics.result[f"band{n}"]
        if (band > 0).any():
            ax_torque.fill_between(
                t,
                torque - band,
                torque + band,
                where=band > 0,
                color="tab:blue",
                alpha=0.2,
                label="friction band at rest",
            )
        ax_speed.plot(t, speed, color="tab:green", lw=1.2)
        if chosen is not None:
            motor = chosen.motor
            s1 = motor.continuous_torque_at(speed)
            peak = motor.peak_torque_at(speed)
            for sign in (1, -1):
                ax_torque.plot(t, sign * s1, "-", color="0.4", lw=0.8, label="S1 at the speed" if sign > 0 else None)
                ax_torque.plot(
                    t, sign * peak, "--", color="0.4", lw=0.8, label="peak at the speed" if sign > 0 else None
                )
                ax_speed.axhline(sign * motor.max_speed_rad_s, color="0.4", ls="--", lw=0.8)
            margin = 1.15 * max(np.abs(torque).max() + band.max(), 1e-6)
            ax_torque.set_ylim(-max(margin, 0.5 * motor.peak_torque_nm), max(margin, 0.5 * motor.peak_torque_nm))
            top = 1.15 * max(np.abs(speed).max(), 0.3 * motor.max_speed_rad_s)
            ax_speed.set_ylim(-min(top, 1.1 * motor.max_speed_rad_s), min(top, 1.1 * motor.max_speed_rad_s))
        name = chosen.motor.name if chosen else "none"
        ax_torque.set_ylabel(f"{MOTOR_NAMES[axis]} [N·m]\n({name})", fontsize=9)
        ax_speed.set_ylabel(f"ω{n} [rad/s]", fontsize=9)
        for ax in (ax_torque, ax_speed):
            ax.grid(True, alpha=0.3)
            ax.axhline(0.0, color="0.7", lw=0.6)
            for segment in dynamics.task.segments[1:]:
                ax.axvline(segment.start_s, color="0.6", lw=0.6, ls=":")
        if axis == 0:
            ax_torque.set_title("motor torque M", fontsize=10)
            ax_speed.set_title("motor speed ω", fontsize=10)
            ax_torque.legend(fontsize=7, loc="upper right")
    axes[-1][0].set_xlabel("time t [s]")
    axes[-1][1].set_xlabel("time t [s]")
    fig.suptitle(f"task {dynamics.task.name!r}: motor torques and speeds (dotted: move boundaries)", fontsize=11)
    fig.tight_layout()
    return fig


def utilisation_figure(sizing: Sizing) -> Figure:
    """Per axis and check, the chosen drive train's worst utilisation over the tasks (%), as a heat map;
    checks not made (not published, or not for this axis) in grey."""
    data = np.full((6, len(CHECKS)), np.nan)
    for axis, selection in enumerate(sizing.selections):
        if selection.chosen is None:
            continue
        worst = worst_checks(selection.chosen)
        for j, check in enumerate(CHECKS):
            result = worst[check][1]
            if result.checked:
                data[axis, j] = 100.0 * min(result.utilisation, 1e6)
    fig, ax = plt.subplots(figsize=(11, 3.8))
    cmap = plt.get_cmap("RdYlGn_r").with_extremes(bad="0.85")
    image = ax.imshow(np.ma.masked_invalid(np.clip(data, 0, 150)), cmap=cmap, vmin=0, vmax=150, aspect="auto")
    labels = [c.short + (" (advisory)" if c.advisory else "") for c in CHECKS.values()]
    ax.set_xticks(range(len(CHECKS)), labels, rotation=25, ha="right", fontsize=8)
    ax.set_yticks(
        range(6),
        [f"{MOTOR_NAMES[a]} {s.chosen.motor.name if s.chosen else '(none)'}" for a, s in enumerate(sizing.selections)],
        fontsize=8,
    )
    for i in range(6):
        for j in range(len(CHECKS)):
            text = "n/c" if np.isnan(data[i, j]) else f"{data[i, j]:.0f} %"
            ax.text(j, i, text, ha="center", va="center", fontsize=8, color="0.4" if text == "n/c" else "black")
    fig.colorbar(image, ax=ax, label="utilisation [%] (100 % = at the limit)")
    ax.set_title("utilisation of the chosen drive trains, worst task (n/c: not checked, see the table)", fontsize=10)
    fig.tight_layout()
    return fig
