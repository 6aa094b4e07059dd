"""Figures of a closed-loop simulation: tracking errors, motor torques against their limits, speeds."""

from __future__ import annotations

import matplotlib

matplotlib.use("Agg")

import matplotlib.pyplot as plt
import numpy as np
from matplotlib.figure import Figure
from matplotlib.ticker import NullFormatter, ScalarFormatter

from servosizer.model.names import Q_NAMES
from servosizer.studies.simulation.simulate import SimulationResult

UNITS = ("m", "m", "m", "rad", "rad", "rad")


def tracking_figure(result: SimulationResult) -> Figure:
    """TCP position and orientation error, and each coordinate's error, against time."""
    fig, axes = plt.subplots(4, 2, figsize=(11, 9.5), sharex=True)
    t = result.t
    top = axes[0]
    top[0].plot(t, result.tcp_error_m * 1e3, color="tab:blue")
    top[0].set_ylabel("TCP position error [mm]")
    top[1].plot(t, np.degrees(result.orientation_error_rad), color="tab:purple")
    top[1].set_ylabel("TCP orientation error [deg]")
    error = result.q_ref - result.q
    for k, name in enumerate(Q_NAMES):
        ax = axes[1 + k // 2][k % 2]
        scale, unit = (1e3, "mm") if UNITS[k] == "m" else (180.0 / np.pi, "deg")
        ax.plot(t, error[:, k] * scale, color="tab:green")
        ax.set_ylabel(f"{name} error [{unit}]")
    for ax in axes.flat:
        ax.grid(True, alpha=0.3)
        ax.axhline(0.0, color="0.7", lw=0.6)
        ax.ticklabel_format(axis="y", style="sci", scilimits=(-3, 3))
    axes[-1][0].set_xlabel("time t [s]")
    axes[-1][1].set_xlabel("time t [s]")
    fig.suptitle(
        f"{result.task.name}: tracking error (reference − simulated) under {result.controller['controller']}",
        fontsize=11,
    )
    fig.tight_layout()
    return fig


def torque_figure(result: SimulationResult) -> Figure:
    """Motor torques (commanded and applied) within the motors' peak envelopes, and motor speeds."""
    fig, axes = plt.subplots(6, 2, figsize=(11, 12), sharex=True)
    t = result.t
    saturated = result.saturated
    for k in range(6):
        ax_torque, ax_speed = axes[k]
        ax_torque.plot(t, result.torque_command_nm[:, k], color="tab:orange", lw=1.0, label="commanded")
        ax_torque.plot(t, result.torque_nm[:, k], color="tab:blue", lw=1.2, label="applied")
        ax_torque.plot(t, result.torque_limit_nm[:, k], "--", color="0.4", lw=0.8, label="peak at the speed")
        ax_torque.plot(t, -result.torque_limit_nm[:, k], "--", color="0.4", lw=0.8)
        if saturated[:, k].any():
            ax_torque.fill_between(
                t,
                0,
                1,
                where=saturated[:, k],
                color="tab:red",
                alpha=0.15,
                transform=ax_torque.get_xaxis_transform(),
                label="saturated",
            )
        peak = max(np.abs(result.torque_nm[:, k]).max(), 1e-6)
        ax_torque.set_ylim(-1.4 * peak, 1.4 * peak)
        ax_torque.set_ylabel(f"M{k + 1} [N·m]\n({result.motors[k]})", fontsize=9)
        ax_speed.plot(t, result.motor_speed_rad_s[:, k], color="tab:green", lw=1.2)
        ax_speed.set_ylabel(f"ω{k + 1} [rad/s]", fontsize=9)
        for ax in (ax_torque, ax_speed):
            ax.grid(True, alpha=0.3)
            ax.axhline(0.0, color="0.7", lw=0.6)
        if k == 0:
            ax_torque.legend(fontsize=7, loc="upper right")
            ax_torque.set_title("motor torque", fontsize=10)
            ax_speed.set_title("motor speed", fontsize=10)
    axes[-1][0].set_xlabel("time t [s]")
    axes[-1][1].set_xlabel("time t [s]")
    fig.suptitle(f"{result.task.name}: motor torques and speeds under {result.controller['controller']}", fontsize=11)
    fig.tight_layout()
    return fig


def batch_figure(rows: list[dict]) -> Figure:
    """Peak and RMS TCP error of every case against its bandwidth, a line per controller (its style)
    and damping (its colour); hollow markers: a motor saturated; crosses at the top: the case left the
    workspace."""
    fig, axes = plt.subplots(1, 2, figsize=(12, 4.8), sharex=True)
    groups: dict[tuple[str, float], list[dict]] = {}
    for row in rows:
        groups.setdefault((row["controller"], row["damping"]), []).append(row)
    dampings = sorted({key[1] for key in groups})
    colour_of = {z: plt.get_cmap("viridis")(k / max(1, len(dampings) - 1) * 0.9) for k, z in enumerate(dampings)}
    style_of = {"computed-torque": "-", "pd-ff": "--", "pd": ":"}
    finite = [r["tcp_error_peak_m"] for r in rows if np.isfinite(r["tcp_error_peak_m"])]
    top = 1e3 * max(finite) * 2 if finite else 1.0
    for (controller, damping), members in sorted(groups.items()):
        colour = colour_of[damping]
        members = sorted(members, key=lambda r: r["bandwidth_hz"])
        bandwidth = np.array([r["bandwidth_hz"] for r in members])
        saturated = np.array([any(r[f"M{k}_saturation_s"] > 0 for k in range(1, 7)) for r in members])
        failed = np.array([r["failed"] for r in members])
        for ax, key in zip(axes, ("tcp_error_peak_m", "tcp_error_rms_m"), strict=True):
            error_mm = 1e3 * np.array([r[key] for r in members])
            ok = ~failed
            style = style_of.get(controller, "-")
            ax.plot(bandwidth[ok], error_mm[ok], style, color=colour, lw=1.2, label=f"{controller}, ζ = {damping:g}")
            ax.plot(bandwidth[ok & ~saturated], error_mm[ok & ~saturated], "o", color=colour, ms=3)
            ax.plot(bandwidth[ok & saturated], error_mm[ok & saturated], "o", mfc="none", color=colour, ms=5)
            if failed.any():
                ax.plot(bandwidth[failed], np.full(failed.sum(), top), "x", color=colour, ms=7)
    for ax, title in zip(axes, ("peak TCP error", "RMS TCP error"), strict=True):
        ax.set_yscale("log")
        ax.set_xscale("log")
        lo, hi = min(r["bandwidth_hz"] for r in rows), max(r["bandwidth_hz"] for r in rows)
        ax.set_xticks([t for t in (1, 2, 5, 10, 20, 50, 100, 200, 500) if lo <= t <= hi] or [lo, hi])
        ax.xaxis.set_major_formatter(ScalarFormatter())
        ax.xaxis.set_minor_formatter(NullFormatter())
        ax.set_xlabel("closed-loop bandwidth [Hz]")
        ax.set_ylabel(f"{title} [mm]")
        ax.grid(True, which="both", alpha=0.3)
    axes[1].legend(fontsize=7, loc="upper right", ncol=2, title="line: controller; colour: damping", title_fontsize=7)
    fig.suptitle(
        f"{len(rows)} simulations: tracking error against the gains (hollow: a motor saturated; ×: left the workspace)",
        fontsize=11,
    )
    fig.tight_layout()
    return fig
