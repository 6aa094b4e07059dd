"""The command line: ``servosizer size | task | dynamics | kinematics | ik | generate | bench``."""

from __future__ import annotations

import sys
import time
from pathlib import Path

import click
import numpy as np
from rich.console import Console
from rich.table import Table as RichTable

from .checks import KinematicsError
from .library import StaleCodeError
from .machine import POSE_NAMES, Q_NAMES, Machine, default_code_dir
from .model import ModelError, load_model
from .tables import TableError, extend_table, read_table, write_table_atomically

EXPECTED_ERRORS = (ModelError, KinematicsError, StaleCodeError, TableError)
DEFAULT_GENERATED = Path("generated") / "reference"

model_option = click.option(
    "--model",
    "model_path",
    type=click.Path(dir_okay=False),
    default=None,
    help="Model file (default: the shipped reference model).",
)
code_dir_option = click.option(
    "--code-dir",
    type=click.Path(file_okay=False),
    default=None,
    help="Directory of the model's generated code (default: MODEL.generated beside the model file).",
)


def fail(message: str) -> None:
    click.echo(f"error: {message}", err=True)
    sys.exit(1)


def _row_message(error: KinematicsError, path: str) -> str:
    detail = str(error).removeprefix(f"sample {error.sample}: ")
    return f"{path}: row {error.sample + 1} (line {error.sample + 2}): {detail}"


@click.group()
@click.version_option(package_name="servosizer")
def main() -> None:
    """servosizer: size the servomotors of a serial-parallel manipulator."""


@main.command()
@model_option
@click.option(
    "--out", "out_dir", type=click.Path(file_okay=False), default=None, help="Directory for the generated code."
)
@click.option("--check", is_flag=True, help="Exit non-zero if the generated code is stale; write nothing.")
@click.option("--no-compile", is_flag=True, help="Write the C files but do not compile them.")
@click.option(
    "--functions",
    default=None,
    help="Comma-separated compiled functions to emit (default: all); a subset compiles faster.",
)
def generate(model_path: str | None, out_dir: str | None, check: bool, no_compile: bool, functions: str | None) -> None:
    """Derive the model's equations and write (and compile) its C code."""
    chosen = None if functions is None else [name.strip() for name in functions.split(",") if name.strip()]
    try:
        from servosizer_codegen import build
    except ImportError as error:  # pragma: no cover - depends on the install
        fail(f"the build step needs SymPy and CasADi: pip install 'servosizer[codegen]' ({error})")
    try:
        model = load_model(model_path)
        if out_dir is None:
            out_dir = str(DEFAULT_GENERATED if model_path is None else default_code_dir(Path(model_path)))
        target = Path(out_dir)
        build.check_versions()
        if check:
            generated = build.generate_sources(model, chosen)
            stale = build.stale_files(generated, target)
            if stale:
                fail(
                    f"generated code in {target} is stale for model '{model.name}' (hash {model.hash[:12]}…): "
                    f"{', '.join(stale)} differ; run: servosizer generate"
                    + (f" --model {model_path}" if model_path else "")
                    + f" --out {target}"
                )
            click.echo(f"{target}: up to date with model '{model.name}' (hash {model.hash[:12]}…)")
            return
        start = time.perf_counter()
        generated, timings = build.generate(model, target, build=not no_compile, functions=chosen)
        total = time.perf_counter() - start
    except (ModelError, build.GeneratorVersionError, RuntimeError, ValueError) as error:
        fail(str(error))
    ops = ", ".join(f"{s.name} {s.n_operations}" for s in generated.signatures)
    click.echo(f"generated {len(generated.files)} files for model '{model.name}' in {target}")
    click.echo(f"operations per sample: {ops}")
    detail = ", ".join(f"{k[:-2]} {v:.2f} s" for k, v in timings.items())
    click.echo(f"time: {total:.2f} s ({detail})")


def _load_machine(model_path: str | None, code_dir: str | None) -> Machine:
    try:
        return Machine.load(model_path, code_dir)
    except (ModelError, StaleCodeError) as error:
        fail(str(error))
        raise  # unreachable


@main.command()
@click.argument("states", type=click.Path(exists=True, dir_okay=False))
@click.option("-o", "--output", required=True, type=click.Path(dir_okay=False), help="Output CSV.")
@model_option
@code_dir_option
def kinematics(states: str, output: str, model_path: str | None, code_dir: str | None) -> None:
    """Direct kinematics of every row of STATES (columns q_s1 … q_th6)."""
    machine = _load_machine(model_path, code_dir)
    try:
        table = read_table(states)
        q = table.columns([f"q_{n}" for n in Q_NAMES])
        result = machine.direct_kinematics(q)
    except KinematicsError as error:
        fail(_row_message(error, states))
    except TableError as error:
        fail(str(error))
    names = ["theta1", "beta", "alpha", "psi", "phi1", "phi2", "phi3", *POSE_NAMES, "cond_arm", "cond_wrist"]
    values = np.stack([result[n] for n in names], axis=1)
    write_table_atomically(output, *extend_table(table, names, values))
    click.echo(f"wrote {len(table.rows)} rows to {output}")


@main.command()
@click.argument("poses", type=click.Path(exists=True, dir_okay=False))
@click.option("-o", "--output", required=True, type=click.Path(dir_okay=False), help="Output CSV.")
@model_option
@code_dir_option
def ik(poses: str, output: str, model_path: str | None, code_dir: str | None) -> None:
    """Inverse kinematics of every row of POSES (columns tcp_x, tcp_y, tcp_z, r11 … r33).

    Returns q on the model's branch: the arm's branch holds the home pose;
    of the wrist's two solutions the one whose theta5 has the sign of
    branches.wrist_theta5_sign (theta5 > 0 for the reference model), with
    theta4 and theta6 in (-180, 180] degrees.
    """
    machine = _load_machine(model_path, code_dir)
    try:
        table = read_table(poses)
        pose = table.columns(list(POSE_NAMES))
        result = machine.inverse_kinematics(pose)
    except KinematicsError as error:
        fail(_row_message(error, poses))
    except TableError as error:
        fail(str(error))
    names = [f"q_{n}" for n in Q_NAMES]
    values = np.stack([result[n] for n in Q_NAMES], axis=1)
    write_table_atomically(output, *extend_table(table, names, values))
    click.echo(f"wrote {len(table.rows)} rows to {output}")


DYNAMICS_COLUMNS = (
    *(f"M{i}" for i in range(1, 7)),
    *(f"Q{i}" for i in range(1, 7)),
    "fP_x",
    "fP_y",
    "fP_z",
    *(f"w{i}" for i in range(1, 7)),
    *(f"band{i}" for i in range(1, 7)),
    "M_column",
)


@main.command()
@click.argument("states", type=click.Path(exists=True, dir_okay=False))
@click.option("-o", "--output", required=True, type=click.Path(dir_okay=False), help="Output CSV.")
@model_option
@code_dir_option
@click.option(
    "--form",
    type=click.Choice(["exact", "paper"]),
    default="exact",
    show_default=True,
    help="exact, or the paper's eqs. (13), (15) as printed.",
)
@click.option(
    "--friction-speed-scale",
    type=float,
    default=0.0,
    show_default=True,
    help="rad/s; > 0 replaces the sign rule by Mt0 w / sqrt(w^2 + scale^2).",
)
def dynamics(
    states: str, output: str, model_path: str | None, code_dir: str | None, form: str, friction_speed_scale: float
) -> None:
    """Inverse dynamics of every row of STATES: motor torques and joint loads.

    Columns read: q_*, qd_*, qdd_* for s1, s2, s3, th4, th5, th6, and optionally payload_kg
    (default: the model's payload; its inertia scales with the mass) and friction (0/1,
    default 1). Columns added: M1..M6 (motor torques, N m), Q1..Q3 (screw forces, N), Q4..Q6
    (wrist joint moments, N m), fP_x, fP_y, fP_z (force of the actuator triangle on the
    outrigger at P, N, world), w1..w6 (motor speeds, rad/s), band1..band6 (half-width of the
    friction band of a drive at rest, N m) and M_column (the column moment, N m).
    """
    machine = _load_machine(model_path, code_dir)
    try:
        table = read_table(states)
        q = table.columns([f"q_{n}" for n in Q_NAMES])
        qd = table.columns([f"qd_{n}" for n in Q_NAMES])
        qdd = table.columns([f"qdd_{n}" for n in Q_NAMES])
        payload = table.columns(["payload_kg"])[:, 0] if "payload_kg" in table.header else None
        friction = table.columns(["friction"])[:, 0] if "friction" in table.header else True
        result = machine.inverse_dynamics(
            q,
            qd,
            qdd,
            payload_kg=payload,
            friction=friction,
            form=form,
            friction_speed_scale_rad_s=friction_speed_scale,
        )
    except KinematicsError as error:
        fail(_row_message(error, states))
    except (TableError, ValueError) as error:
        fail(str(error))
    values = np.stack([result[n] for n in DYNAMICS_COLUMNS], axis=1)
    write_table_atomically(output, *extend_table(table, DYNAMICS_COLUMNS, values))
    click.echo(f"wrote {len(table.rows)} rows to {output}")


@main.command()
@model_option
@code_dir_option
@click.option("--rate-hz", default=1000.0, show_default=True, help="Sample rate of the motion.")
def task(model_path: str | None, code_dir: str | None, rate_hz: float) -> None:
    """The reference task: each actuator's stroke, speed and acceleration, and its motor's speed and torque.

    Torques are the exact inverse dynamics with the model's payload and friction (the sign
    rule); RMS is over the move.
    """
    from .sizing.motor_checks import rms
    from .trajectory import reference_task

    machine = _load_machine(model_path, code_dir)
    console = Console()
    try:
        for name, move in reference_task().items():
            motion = move.actuator_motion(machine, rate_hz, check_ranges=False)
            for violation in machine.range_violations(motion.q):
                console.print(
                    f"[bold red]warning[/]: {name} profile leaves a range at t = {motion.t[violation.sample]:.3f} s: "
                    f"{violation}"
                )
            dynamics = machine.inverse_dynamics(motion.q, motion.qd, motion.qdd, check_ranges=False)
            motor_speed = dynamics.vector("w", tuple("123456"))
            motor_accel = dynamics.vector("wd", tuple("123456"))
            torque = dynamics.vector("M", tuple("123456"))
            profile = move.profile
            console.print(
                f"[bold]reference task, {name} profile[/]: {move.length_m:.3f} m in {profile.duration:.3f} s, "
                f"peak {profile.peak_speed:.3f} m/s at {move.acceleration_m_s2} m/s²"
            )
            actuators = RichTable(title="actuators (m, m/s, m/s² or rad, rad/s, rad/s²)", title_justify="left")
            for column in ("axis", "min", "max", "stroke", "peak |speed|", "peak |accel|"):
                actuators.add_column(column, justify="right")
            motors = RichTable(title="motors", title_justify="left")
            for column in ("motor", "peak |w| rad/s", "peak |w'| rad/s²", "peak |M| N·m", "RMS M N·m"):
                motors.add_column(column, justify="right")
            for k, q_name in enumerate(Q_NAMES):
                q = motion.q[:, k]
                actuators.add_row(
                    q_name,
                    f"{q.min():.4f}",
                    f"{q.max():.4f}",
                    f"{q.max() - q.min():.4f}",
                    f"{np.abs(motion.qd[:, k]).max():.4f}",
                    f"{np.abs(motion.qdd[:, k]).max():.4f}",
                )
                motors.add_row(
                    f"M{k + 1}",
                    f"{np.abs(motor_speed[:, k]).max():.1f}",
                    f"{np.abs(motor_accel[:, k]).max():.0f}",
                    f"{np.abs(torque[:, k]).max():.3f}",
                    f"{rms(motion.t, torque[:, k]):.3f}",
                )
            console.print(actuators)
            console.print(motors)
    except KinematicsError as error:
        fail(str(error))


@main.command()
@model_option
@code_dir_option
@click.option(
    "--task",
    "task_path",
    type=click.Path(dir_okay=False),
    default=None,
    help="Task file (default: the shipped reference task, trapezoidal and triangular).",
)
@click.option(
    "--catalog",
    "catalog_path",
    type=click.Path(dir_okay=False),
    default=None,
    help="Motor catalog (default: the shipped representative catalog).",
)
@click.option(
    "--out",
    "out_dir",
    type=click.Path(file_okay=False),
    default="servosizer-report",
    show_default=True,
    help="Report directory (replaced as a whole when the run succeeds).",
)
@click.option(
    "--inertia-ratio-max",
    default=10.0,
    show_default=True,
    type=float,
    help="Largest load inertia (reflected to the motor) over rotor inertia.",
)
@click.option(
    "--friction-speed-scale",
    default=0.0,
    show_default=True,
    type=float,
    help="0: the paper's sign rule; W > 0: smooth friction Mt0 w / sqrt(w^2 + W^2) (rad/s).",
)
def size(
    model_path: str | None,
    code_dir: str | None,
    task_path: str | None,
    catalog_path: str | None,
    out_dir: str,
    inertia_ratio_max: float,
    friction_speed_scale: float,
) -> None:
    """Choose every axis's motor for the tasks and write the report (HTML, figures, summary.json, samples.csv).

    Exit status: 0 when every axis has a motor, 3 when some axis has none that passes (the
    report is still written), 1 on bad input (nothing is written).
    """
    from rich.progress import BarColumn, Progress, TextColumn, TimeElapsedColumn

    from .report.bundle import report_files, write_directory_atomically
    from .report.summary import Sources
    from .sizing.catalog import CatalogError, load_catalog
    from .sizing.selection import SizingError, SizingOptions, select_motors
    from .sizing.tasks import TaskError, load_tasks, task_motions

    machine = _load_machine(model_path, code_dir)
    console = Console(stderr=True)
    try:
        options = SizingOptions(inertia_ratio_max=inertia_ratio_max, friction_speed_scale_rad_s=friction_speed_scale)
        catalog = load_catalog(catalog_path)
        task_file = load_tasks(task_path)
        with Progress(
            TextColumn("{task.description}"), BarColumn(), TimeElapsedColumn(), console=console, transient=True
        ) as progress:
            step = progress.add_task("sampling the tasks", total=None)
            tasks = task_motions(machine, task_file)
            progress.update(step, description="selecting motors (iteration 1)")
            sizing = select_motors(
                machine,
                tasks,
                catalog,
                options,
                on_iteration=lambda k, _: progress.update(step, description=f"selecting motors (iteration {k + 2})"),
            )
            figure_count = 1 + 6 + 2 * len(tasks)
            progress.update(step, description="drawing figures", total=figure_count, completed=0)
            files, summary = report_files(
                sizing,
                machine,
                Sources(model_path or machine.model.source, task_file.source, catalog.source),
                on_figure=lambda name: progress.advance(step),
            )
            progress.update(step, description="writing the report")
            target = write_directory_atomically(out_dir, files)
    except (CatalogError, TaskError, SizingError, ValueError) as error:
        fail(str(error))
        return
    _print_summary(Console(), summary)
    Console().print(f"report: {target / 'report.html'} (summary.json, samples.csv, figures/ beside it)")
    if not summary["complete"]:
        sys.exit(3)


@main.command()
@model_option
@code_dir_option
@click.option(
    "--task",
    "task_path",
    type=click.Path(dir_okay=False),
    default=None,
    help="Task file (default: the shipped reference task); every task in it is simulated.",
)
@click.option(
    "--controller",
    type=click.Choice(["computed-torque", "pd-ff", "pd"]),
    default="computed-torque",
    show_default=True,
    help="Computed torque, PD with inverse-dynamics feed-forward, or PD alone.",
)
@click.option("--bandwidth-hz", default=10.0, show_default=True, type=float, help="Closed-loop bandwidth.")
@click.option("--damping", default=1.0, show_default=True, type=float, help="Closed-loop damping ratio.")
@click.option(
    "--catalog",
    "catalog_path",
    type=click.Path(dir_okay=False),
    default=None,
    help="Motor catalog (default: the shipped one).",
)
@click.option(
    "--motors",
    default=None,
    help="Six catalog motor names M1,...,M6 (default: the motors `size` chooses for these tasks).",
)
@click.option(
    "--friction-speed-scale",
    default=0.5,
    show_default=True,
    type=float,
    help="v of the smooth friction Mt0 w / sqrt(w^2 + v^2) (rad/s); 0 switches friction off.",
)
@click.option(
    "--method",
    type=click.Choice(["Radau", "BDF", "LSODA", "DOP853", "RK45"]),
    default="Radau",
    show_default=True,
    help="scipy integrator.",
)
@click.option("--rtol", default=1e-8, show_default=True, type=float, help="Integrator relative tolerance.")
@click.option(
    "--out",
    "out_dir",
    type=click.Path(file_okay=False),
    default="servosizer-simulation",
    show_default=True,
    help="Report directory (replaced as a whole when the run succeeds).",
)
def simulate(
    model_path: str | None,
    code_dir: str | None,
    task_path: str | None,
    controller: str,
    bandwidth_hz: float,
    damping: float,
    catalog_path: str | None,
    motors: str | None,
    friction_speed_scale: float,
    method: str,
    rtol: float,
    out_dir: str,
) -> None:
    """Simulate the machine tracking the tasks under a controller, torques saturated by the motors.

    Writes report.html, figures/, summary.json (peak and RMS TCP tracking error in m, peak motor
    torques, saturation time per motor) and samples.csv.
    """
    from rich.progress import Progress, SpinnerColumn, TextColumn, TimeElapsedColumn

    from .report.bundle import simulation_files, write_directory_atomically
    from .simulation.controllers import Gains
    from .simulation.simulate import IntegratorSettings, SimulationError
    from .simulation.simulate import simulate as run_simulation
    from .sizing.catalog import CatalogError, load_catalog
    from .sizing.selection import SizingError, drive_for_motors
    from .sizing.tasks import TaskError, load_tasks, task_motions

    machine = _load_machine(model_path, code_dir)
    console = Console(stderr=True)
    try:
        gains = Gains(bandwidth_hz, damping)
        settings = IntegratorSettings(method=method, rtol=rtol)
        catalog = load_catalog(catalog_path)
        task_file = load_tasks(task_path)
        with Progress(
            SpinnerColumn(), TextColumn("{task.description}"), TimeElapsedColumn(), console=console, transient=True
        ) as progress:
            step = progress.add_task("sampling the tasks")
            tasks = task_motions(machine, task_file)
            progress.update(step, description="choosing the motors")
            chosen, motors_from = _choose_motors(machine, tasks, catalog, motors)
            drive = drive_for_motors(machine, chosen)
            results = []
            for task in tasks:
                progress.update(step, description=f"simulating {task.name} ({task.duration_s:.2f} s)")
                results.append(
                    run_simulation(
                        machine,
                        task,
                        chosen,
                        controller=controller,
                        gains=gains,
                        drive=drive,
                        friction=friction_speed_scale > 0,
                        friction_speed_scale_rad_s=friction_speed_scale if friction_speed_scale > 0 else 0.5,
                        integrator=settings,
                    )
                )
            progress.update(step, description="drawing figures")
            sources = {"model": model_path or machine.model.source, "tasks": task_file.source, "motors": motors_from}
            files, summary = simulation_files(results, machine, sources)
            target = write_directory_atomically(out_dir, files)
    except (CatalogError, TaskError, SizingError, SimulationError, ValueError) as error:
        fail(str(error))
        return
    out = Console()
    table = RichTable(title=f"simulation: {controller}, {bandwidth_hz:g} Hz", title_justify="left")
    for column in ("task", "TCP err peak mm", "TCP err RMS mm", "saturated s (M1..M6)", "sim s / wall s"):
        table.add_column(column, justify="left" if column == "task" else "right")
    for record in summary["tasks"]:
        table.add_row(
            record["task"],
            f"{1e3 * record['tcp_error_peak_m']:.3g}",
            f"{1e3 * record['tcp_error_rms_m']:.3g}",
            " ".join(f"{m['saturation_time_s']:.2f}" for m in record["motors"].values()),
            f"{record['simulated_s_per_wall_s']:.2f}",
        )
    out.print(table)
    out.print(f"report: {target / 'report.html'} (summary.json, samples.csv, figures/ beside it)")


@main.command()
@model_option
@code_dir_option
@click.option(
    "--task",
    "task_path",
    type=click.Path(dir_okay=False),
    default=None,
    help="Task file (default: the reference task). The timing study takes the first task's first "
    "linear move; the drive design uses every task.",
)
@click.option("--study", type=click.Choice(["both", "timing", "drives"]), default="both", show_default=True)
@click.option(
    "--catalog",
    "catalog_path",
    type=click.Path(dir_okay=False),
    default=None,
    help="Motor catalog (default: the shipped one).",
)
@click.option("--motors", default=None, help="Six catalog motor names M1,...,M6 (default: the motors `size` chooses).")
@click.option("--intervals", default=60, show_default=True, type=int, help="Path intervals of the timing NLP.")
@click.option(
    "--margin",
    default=0.97,
    show_default=True,
    type=float,
    help="Every limit of the timing NLP times this (the sizing checks then confirm the result).",
)
@click.option(
    "--out",
    "out_dir",
    type=click.Path(file_okay=False),
    default="servosizer-optimization",
    show_default=True,
    help="Report directory (replaced as a whole when the run succeeds).",
)
def optimize(
    model_path: str | None,
    code_dir: str | None,
    task_path: str | None,
    study: str,
    catalog_path: str | None,
    motors: str | None,
    intervals: int,
    margin: float,
    out_dir: str,
) -> None:
    """Fastest motion the motors allow along the task's path, and the drive design (screw leads,
    wrist ratios) that loads them least; IPOPT with the compiled Jacobians, confirmed by the
    sizing checks, a grid search and finite differences. Writes report.html, figures/, summary.json."""
    from rich.progress import Progress, SpinnerColumn, TextColumn, TimeElapsedColumn

    from .optimize.path import first_linear_move
    from .optimize.studies import design_study, timing_study
    from .optimize.timing import OptimizationError
    from .report.bundle import optimization_files, write_directory_atomically
    from .sizing.catalog import CatalogError, load_catalog
    from .sizing.selection import SizingError
    from .sizing.tasks import TaskError, load_tasks, task_motions

    machine = _load_machine(model_path, code_dir)
    console = Console(stderr=True)
    try:
        catalog = load_catalog(catalog_path)
        task_file = load_tasks(task_path)
        with Progress(
            SpinnerColumn(), TextColumn("{task.description}"), TimeElapsedColumn(), console=console, transient=True
        ) as progress:
            step = progress.add_task("sampling the tasks")
            tasks = task_motions(machine, task_file)
            progress.update(step, description="choosing the motors")
            chosen, motors_from = _choose_motors(machine, tasks, catalog, motors)
            timing = design = None
            if study in ("both", "timing"):
                found = first_linear_move(machine, task_file, tasks[0])
                if found is None:
                    raise ValueError(f"{task_file.source}: task {tasks[0].name!r} has no linear move to time")
                path, move = found
                progress.update(step, description="timing: fastest triangle, trapezoid, time-optimal, grid search")
                timing = timing_study(
                    machine,
                    tasks[0],
                    path,
                    (move.acceleration_m_s2, move.speed_m_s),
                    chosen,
                    intervals=intervals,
                    margin=margin,
                )
            if study in ("both", "drives"):
                progress.update(step, description="drive design: leads and wrist ratios")
                design = design_study(machine, tasks, catalog, chosen)
            progress.update(step, description="drawing figures")
            sources = {"model": model_path or machine.model.source, "tasks": task_file.source, "motors": motors_from}
            files, summary = optimization_files(timing, design, machine, sources)
            target = write_directory_atomically(out_dir, files)
    except (CatalogError, TaskError, SizingError, OptimizationError, ValueError) as error:
        fail(str(error))
        return
    out = Console()
    if summary["timing"]:
        t = summary["timing"]
        out.print(
            f"[bold]timing[/] ({', '.join(t['motors'])}): as given {t['given']['duration_s']:.3f} s, "
            f"fastest triangle {t['triangular']['duration_s']:.3f} s, "
            f"trapezoid {t['trapezoidal']['duration_s']:.3f} s, "
            f"time-optimal {t['time_optimal']['duration_s']:.3f} s "
            f"({100 * t['time_optimal_gain_over_best_profile']:.1f} % faster); grid best "
            f"{t['grid_search']['best_duration_s']:.3f} s"
        )
    if summary["drives"]:
        d = summary["drives"]
        out.print(
            f"[bold]drives[/]: summed RMS utilisation {d['start']['value']:.3f} -> {d['continuous']['value']:.3f} "
            f"(continuous) -> {d['snapped']['value']:.3f} (snapped: leads "
            f"{', '.join(f'{v:g}' for v in d['snapped']['design']['leads_mm'])} mm, wrist ratios "
            f"{', '.join(f'{v:.0f}' for v in d['snapped']['design']['wrist_first_stage_ratios'])}); motors "
            f"{', '.join(d['motors_before'])} -> {', '.join(str(m) for m in d['motors_after_with_snapped_design'])}"
        )
    out.print(f"report: {target / 'report.html'} (summary.json, figures/ beside it)")


@main.command()
@click.argument("sweep_path", type=click.Path(dir_okay=False))
@click.option("--scheduler", default=None, help="Address of a running Dask scheduler (default: a local cluster).")
@click.option("--workers", default=None, type=int, help="Local worker processes (default: one per core).")
@click.option(
    "--out",
    "out_dir",
    type=click.Path(file_okay=False),
    default="servosizer-sweep",
    show_default=True,
    help="Sweep directory: variants/ (one Parquet file per variant), cache/, results.parquet.",
)
def sweep(sweep_path: str, scheduler: str | None, workers: int | None, out_dir: str) -> None:
    """Size every variant of SWEEP_PATH (model parameters and their values) on Dask.

    Stored variants are skipped (an interrupted sweep resumes); infeasible ones are recorded with
    the reason. Writes results.parquet, pareto.png and summary.json in --out.
    """
    from rich.progress import BarColumn, MofNCompleteColumn, Progress, TextColumn, TimeElapsedColumn

    from .files import write_bytes_atomically
    from .report.html import png_bytes
    from .sweep.report import pareto_figure, write_summary
    from .sweep.run import run_sweep
    from .sweep.variants import SweepError, load_sweep

    try:
        spec = load_sweep(sweep_path)
        out = Path(out_dir)
        with Progress(
            TextColumn("{task.description}"),
            BarColumn(),
            MofNCompleteColumn(),
            TimeElapsedColumn(),
            console=Console(stderr=True),
            transient=True,
        ) as progress:
            step = progress.add_task(f"sweep {spec.spec.sweep.name}", total=None)

            def advance(row: dict, done: int, total: int) -> None:
                progress.update(
                    step,
                    total=total,
                    completed=done,
                    description=f"sweep {spec.spec.sweep.name}: {row['variant']} "
                    f"{'ok' if row['feasible'] else 'infeasible'}",
                )

            run = run_sweep(spec, out, scheduler=scheduler, workers=workers, on_result=advance)
        import pyarrow.parquet as pq

        table = pq.read_table(out / "results.parquet")
        write_bytes_atomically(out / "pareto.png", png_bytes(pareto_figure(table)))
        summary = write_summary(out, table, run, spec.spec.sweep.name)
    except (SweepError, ValueError, OSError) as error:
        fail(str(error))
        return
    console = Console()
    console.print(
        f"{summary['variants']} variants ({run['evaluated_now']} evaluated now, {run['skipped_as_stored']} stored), "
        f"{summary['feasible']} feasible, {len(summary['infeasible'])} infeasible; "
        + (f"{run['variants_per_minute']:.1f} variants/min" if run["variants_per_minute"] else "nothing to do")
    )
    console.print(f"results: {out / 'results.parquet'}, {out / 'pareto.png'}, {out / 'summary.json'}")


@main.command(name="map")
@model_option
@code_dir_option
@click.option("--z", "z_m", default=0.9, show_default=True, type=float, help="Height of the map's plane (m).")
@click.option("--x", "x_range", nargs=2, type=float, default=(0.3, 1.5), show_default=True, help="x range (m).")
@click.option("--y", "y_range", nargs=2, type=float, default=(-0.6, 1.2), show_default=True, help="y range (m).")
@click.option("--points", default=25, show_default=True, type=int, help="Grid points per axis.")
@click.option("--length", default=0.2, show_default=True, type=float, help="Length of the primitive moves (m).")
@click.option("--acceleration", default=4.0, show_default=True, type=float, help="m/s².")
@click.option("--speed", default=1.0, show_default=True, type=float, help="Cruise speed (m/s).")
@click.option("--payload", default=10.0, show_default=True, type=float, help="kg.")
@click.option("--out", "out_dir", type=click.Path(file_okay=False), default="servosizer-map", show_default=True)
def workspace_map_command(
    model_path: str | None,
    code_dir: str | None,
    z_m: float,
    x_range: tuple[float, float],
    y_range: tuple[float, float],
    points: int,
    length: float,
    acceleration: float,
    speed: float,
    payload: float,
    out_dir: str,
) -> None:
    """Peak and RMS torque of every motor for short moves along x, y and z, over a grid of TCP positions
    (tool down), with unreachable, singular and out-of-range points marked. Writes map.png, map.csv,
    summary.json."""
    from .report.bundle import write_directory_atomically
    from .sweep.workspace import Primitive, map_files, workspace_map

    if points < 2:
        fail("--points must be at least 2")
    machine = _load_machine(model_path, code_dir)
    primitive = Primitive(length_m=length, acceleration_m_s2=acceleration, speed_m_s=speed, payload_kg=payload)
    result = workspace_map(machine, np.linspace(*x_range, points), np.linspace(*y_range, points), z_m, primitive)
    files, counts = map_files(result)
    target = write_directory_atomically(out_dir, files)
    Console().print(f"{counts}; map: {target / 'map.png'}, {target / 'map.csv'}")


def _choose_motors(machine: Machine, tasks: list, catalog, motors: str | None) -> tuple[list, str]:
    """The six motors of a study: named by --motors, or those `servosizer size` chooses for the tasks."""
    from .sizing.selection import select_motors

    if motors is None:
        sizing = select_motors(machine, tasks, catalog)
        if not sizing.complete:
            raise ValueError("no catalog motor passes on some axis; name the motors with --motors")
        return [
            s.chosen.motor for s in sizing.selections
        ], f"chosen by the sizing of these tasks against {catalog.source}"
    names = [name.strip() for name in motors.split(",")]
    if len(names) != 6:
        raise ValueError(f"--motors takes six names M1,...,M6, got {len(names)}: {motors!r}")
    try:
        chosen = [catalog[name] for name in names]
    except KeyError as error:
        raise ValueError(f"--motors: {error.args[0]}") from None
    return chosen, f"given on the command line, from {catalog.source}"


def _print_summary(console: Console, summary: dict) -> None:
    from .sizing.motor_checks import CHECK_SHORT

    for task in summary["tasks"]:
        for warning in task["warnings"]:
            console.print(f"[bold yellow]warning[/] ({task['name']}): {warning}")
    table = RichTable(
        title=f"motor selection: {summary['model']['name']}, {summary['catalog']['name']}", title_justify="left"
    )
    for column in ("axis", "motor", "next", "binding check", "util.", "peak |M| N·m", "RMS N·m", "peak |ω| rad/s"):
        table.add_column(column, justify="left" if column in ("motor", "next", "binding check") else "right")
    for axis, record in summary["axes"].items():
        binding = record["binding"]
        table.add_row(
            axis,
            record["motor"] or "[red]none passes[/]",
            record["runner_up"] or "-",
            f"{CHECK_SHORT[binding['check']]} ({binding['task']})" if binding else "-",
            f"{100 * binding['utilisation']:.0f} %" if binding and binding["utilisation"] is not None else "-",
            f"{record['peak_torque_nm']:.3f}",
            f"{record['rms_torque_nm']:.3f}",
            f"{record['peak_speed_rad_s']:.1f}",
        )
    console.print(table)
    advisories = [
        f"{axis}: regenerated {rec['checks'][task]['regeneration']['demand']:.1f} J per "
        f"{'cycle' if any(t['repeat'] for t in summary['tasks'] if t['name'] == task) else 'run'} of {task} "
        f"(amplifier absorbs {rec['checks'][task]['regeneration']['capacity']:.0f} J): a braking resistor is needed"
        for axis, rec in summary["axes"].items()
        if rec.get("checks")
        for task in rec["checks"]
        if not rec["checks"][task]["regeneration"]["passed"]
    ]
    for line in advisories:
        console.print(f"[yellow]advice[/]: {line}")


@main.command()
@model_option
@code_dir_option
@click.option("--samples", default=1_000_000, show_default=True, help="Samples per timed call.")
@click.option("--repeats", default=3, show_default=True, help="Timed repetitions (the best is reported).")
@click.option(
    "--json", "json_path", type=click.Path(dir_okay=False), default=None, help="Also write the figures as JSON."
)
def bench(model_path: str | None, code_dir: str | None, samples: int, repeats: int, json_path: str | None) -> None:
    """Benchmark the compiled kinematics against NumPy-lambdified SymPy and CasADi's map, in one run."""
    try:
        from servosizer_codegen.bench import run_benchmark
    except ImportError as error:  # pragma: no cover - depends on the install
        fail(f"the benchmark needs SymPy and CasADi for its baselines: pip install 'servosizer[codegen]' ({error})")

    machine = _load_machine(model_path, code_dir)
    run_benchmark(machine, samples, repeats, json_path)


if __name__ == "__main__":  # pragma: no cover
    main()
