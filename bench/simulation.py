"""Benchmark of the simulation engines: one simulation of the reference task on the compiled engine
against the scipy engine, a batch of simulations on one core, and both against the forward-dynamics
kernel's floor (evaluations x ns per evaluation, the kernel timed in C), in one run."""

from __future__ import annotations

import time

import numpy as np
from rich.console import Console
from rich.table import Table

from servosizer.motion.task_file import load_tasks
from servosizer.motion.task_motion import task_motions
from servosizer.runtime import DynamicsOptions, Friction, Machine
from servosizer.runtime.closed_loop import kernel_ns
from servosizer.sizing.catalog import load_catalog
from servosizer.sizing.selection import select_drivetrains
from servosizer.studies.simulation.compiled import Case, Nominal, run_cases
from servosizer.studies.simulation.controllers import Gains
from servosizer.studies.simulation.simulate import ControlSettings, simulate

CONTROLLERS = ("computed-torque", "pd-ff", "pd")


def _forward_ns(machine: Machine, q0: np.ndarray, drive, n: int) -> float:
    """ns per sample of the forward-dynamics kernel called on n samples at once."""
    options = DynamicsOptions(drive=drive, payload_kg=drive.payload_kg, friction=Friction.smooth(0.5))
    drive_block, friction_block = options.input_blocks(machine.model, n)
    q = np.tile(q0, (n, 1))
    inputs = [q, np.full((n, 6), 0.01), np.full((n, 6), 0.1), np.asarray(drive_block), friction_block]
    calls = max(20, 200_000 // n)
    return kernel_ns(machine.function("forward_dynamics"), inputs, calls) / n


def simulation_benchmark(machine: Machine, console: Console, batch: int = 10_000) -> dict:
    """Single runs (each controller, compiled discrete and continuous, scipy), a batch on one core, floors."""
    console.print("simulation engines: choosing the motors …")
    tasks = task_motions(machine, load_tasks())
    task = tasks[0]
    sizing = select_drivetrains(machine, tasks, load_catalog())
    motors = [s.chosen.motor for s in sizing.selections]
    drive = sizing.drive
    # This VM's speed drifts by tens of percent over minutes: each floor is timed right before and
    # right after the runs it divides, and the mean taken.
    single: dict[str, dict[str, float]] = {}
    floors_single = []
    for controller in CONTROLLERS:
        floor_single_ns = _forward_ns(machine, task.q[0], drive, 1)
        console.print(f"simulating the reference task ({task.name}, {task.duration_s:.2f} s) under {controller} …")
        row: dict[str, float] = {}
        for label, control in (("discrete", ControlSettings()), ("continuous", ControlSettings(discrete=False))):
            walls = []
            for _ in range(3):
                result = simulate(machine, task, motors, controller=controller, drive=drive, control=control)
                walls.append(result.wall_time_s)
            wall = min(walls)
            evaluations = result.integrator["rhs_evaluations"]
            row[f"compiled_{label}_sim_s_per_wall_s"] = task.duration_s / wall
            row[f"compiled_{label}_floor_ratio"] = wall / (evaluations * floor_single_ns * 1e-9)
            row[f"compiled_{label}_substeps"] = result.integrator["substeps"]
        after = _forward_ns(machine, task.q[0], drive, 1)
        for label in ("discrete", "continuous"):
            row[f"compiled_{label}_floor_ratio"] *= floor_single_ns / (0.5 * (floor_single_ns + after))
        floors_single.append(0.5 * (floor_single_ns + after))
        scipy = simulate(
            machine, task, motors, controller=controller, drive=drive, engine="scipy",
            control=ControlSettings(discrete=False),
        )  # fmt: skip
        row["scipy_continuous_sim_s_per_wall_s"] = task.duration_s / scipy.wall_time_s
        for label in ("discrete", "continuous"):
            row[f"compiled_{label}_over_scipy"] = (
                row[f"compiled_{label}_sim_s_per_wall_s"] / row["scipy_continuous_sim_s_per_wall_s"]
            )
        single[controller] = row
    console.print(f"a batch of {batch:,} simulations of {task.name} on one core …")
    rng = np.random.default_rng(7)
    cases = [
        Case(bandwidth_hz=float(b), damping=float(z))
        for b, z in zip(rng.uniform(2.0, 40.0, batch), rng.uniform(0.5, 1.5, batch), strict=True)
    ]
    nominal = Nominal("pd-ff", Gains(), motors, drive, Friction.smooth(0.5))
    before = _forward_ns(machine, task.q[0], drive, 512)
    started = time.perf_counter()
    run = run_cases(machine, task, nominal, cases, ControlSettings(), threads=1)
    wall = time.perf_counter() - started
    floor_batch_ns = 0.5 * (before + _forward_ns(machine, task.q[0], drive, 512))
    periods = run.ticks.size - 1
    steps = periods * int(run.substeps.max())
    out = {
        "task": task.name,
        "duration_s": task.duration_s,
        "forward_kernel_ns_single_sample": float(np.mean(floors_single)),
        "forward_kernel_ns_per_sample_batched": floor_batch_ns,
        "single": single,
        "batch": {
            "simulations": batch,
            "controller": "pd-ff, random bandwidth 2-40 Hz and damping 0.5-1.5, discrete 1 kHz",
            "wall_s": wall,
            "engine_wall_s": run.wall_time_s,
            "control_periods_per_s_per_core": batch * periods / run.wall_time_s,
            "rk4_steps_per_s_per_core": batch * steps / run.wall_time_s,
            "simulated_s_per_wall_s_per_core": batch * task.duration_s / run.wall_time_s,
            "floor_ratio": run.wall_time_s / (batch * run.result.evaluations * floor_batch_ns * 1e-9),
            "failed": int((run.result.failed_tick >= 0).sum()),
        },
    }
    console.print(simulation_table(out))
    return out


def simulation_table(figures: dict) -> Table:
    table = Table(
        title=(
            f"simulation of {figures['task']} ({figures['duration_s']:.2f} s), one core: simulated s per wall s; "
            f"forward dynamics {figures['forward_kernel_ns_single_sample']:.0f} ns alone, "
            f"{figures['forward_kernel_ns_per_sample_batched']:.0f} ns per sample batched"
        ),
        title_justify="left",
    )
    for column in (
        "run",
        "compiled discrete",
        "× scipy",
        "/ floor",
        "compiled continuous",
        "× scipy",
        "/ floor",
        "scipy",
    ):
        table.add_column(column, justify="left" if column == "run" else "right")
    for controller, row in figures["single"].items():
        table.add_row(
            controller,
            f"{row['compiled_discrete_sim_s_per_wall_s']:.0f}",
            f"{row['compiled_discrete_over_scipy']:.0f}",
            f"{row['compiled_discrete_floor_ratio']:.2f}",
            f"{row['compiled_continuous_sim_s_per_wall_s']:.0f}",
            f"{row['compiled_continuous_over_scipy']:.0f}",
            f"{row['compiled_continuous_floor_ratio']:.2f}",
            f"{row['scipy_continuous_sim_s_per_wall_s']:.2f}",
        )
    b = figures["batch"]
    table.add_row(
        f"batch of {b['simulations']:,} (pd-ff)",
        f"{b['simulated_s_per_wall_s_per_core']:.0f}",
        f"{b['simulated_s_per_wall_s_per_core'] / figures['single']['pd-ff']['scipy_continuous_sim_s_per_wall_s']:.0f}",
        f"{b['floor_ratio']:.2f}",
        f"{b['rk4_steps_per_s_per_core']:.3g} RK4 steps/s",
        "",
        "",
        "",
    )
    return table
