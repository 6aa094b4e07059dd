"""A sizing run's report directory: figures, HTML, summary.json and samples.csv, written as a whole.

Everything is computed first and written into a fresh directory beside the
target, which then takes the target's place: a failed run leaves the previous
report untouched and no partial one.
"""

from __future__ import annotations

from collections.abc import Callable
from typing import TYPE_CHECKING, Any

from servosizer.io.summaries import BatchSummary, OptimizationSummary, summary_json, summary_record
from servosizer.model.names import MOTOR_NAMES
from servosizer.runtime import DriveParameters, Machine
from servosizer.sizing.selection import Sizing

from .html import render, render_report
from .plot_data import motion_frames, plot_data
from .summary import Sources, drive_record, model_record, samples_csv, summary_dict

if TYPE_CHECKING:  # matplotlib and the simulation are imported where a report draws or simulates
    from servosizer.studies.simulation.simulate import SimulationResult


def report_files(
    sizing: Sizing,
    machine: Machine,
    sources: Sources,
    on_figure: Callable[[str], None] | None = None,
    png: bool = False,
) -> tuple[dict[str, bytes], dict[str, Any]]:
    """Every file of the report, by relative path, and the summary; ``png`` adds figures/*.png for print."""
    summary = summary_dict(sizing, machine, sources)
    figure_data = {
        "plot": plot_data(sizing, summary),
        "frames": motion_frames(machine, [d.task for d in sizing.dynamics]),
    }
    files: dict[str, bytes] = {}
    if png:
        from . import drawing, figures

        pictures: dict[str, Any] = {"utilisation": lambda: figures.utilisation_figure(sizing)}
        for axis, name in enumerate(MOTOR_NAMES):
            pictures[f"torque_speed_{name}"] = lambda axis=axis: figures.torque_speed_figure(sizing, axis)
        for index, dynamics in enumerate(sizing.dynamics):
            pictures[f"drawing_{index}"] = lambda task=dynamics.task: drawing.drawing_figure(machine, task)
            pictures[f"history_{index}"] = lambda index=index: figures.time_history_figure(sizing, index)
        files |= {f"figures/{name}.png": data for name, data in _render_figures(pictures, on_figure).items()}
    files["report.html"] = render_report(sizing, summary, figure_data).encode()
    files["summary.json"] = summary_json(summary)
    files["samples.csv"] = samples_csv(sizing).encode()
    return files, summary


def _render_figures(pictures: dict[str, Any], on_figure: Callable[[str], None] | None) -> dict[str, bytes]:
    import matplotlib.pyplot as plt

    from .html import png_bytes

    out: dict[str, bytes] = {}
    for name, make in pictures.items():
        if on_figure is not None:
            on_figure(name)
        figure = make()
        out[name] = png_bytes(figure)
        plt.close(figure)
    return out


def simulation_files(
    results: list[SimulationResult],
    machine: Machine,
    sources: dict[str, str],
    drive: DriveParameters,
    on_figure: Callable[[str], None] | None = None,
) -> tuple[dict[str, bytes], dict[str, Any]]:
    """Every file of a simulation report, by relative path, and the summary."""
    from .simulation_figures import torque_figure, tracking_figure
    from .simulation_summary import simulation_csv, simulation_summary

    pictures: dict[str, Any] = {}
    for index, result in enumerate(results):
        pictures[f"tracking_{index}"] = lambda r=result: tracking_figure(r)
        pictures[f"torques_{index}"] = lambda r=result: torque_figure(r)
    figures_png = _render_figures(pictures, on_figure)
    summary = summary_record(simulation_summary(results, machine, sources, drive))
    files = {f"figures/{name}.png": data for name, data in figures_png.items()}
    files["report.html"] = render("simulation.html.j2", figures_png, summary=summary).encode()
    files["summary.json"] = summary_json(summary)
    files["samples.csv"] = simulation_csv(results).encode()
    return files, summary


def batch_files(
    table, machine: Machine, sources: dict[str, str], settings: dict[str, Any]
) -> tuple[dict[str, bytes], dict[str, Any]]:
    """A batch of simulations: batch.parquet (a row per case, in order), the figure of the errors
    against the gains, report.html and summary.json."""
    import pyarrow as pa
    import pyarrow.parquet as pq

    from servosizer import __version__

    from .simulation_figures import batch_figure
    from .summary import model_record

    figures_png = _render_figures({"batch": lambda: batch_figure(table.rows)}, None)
    failed = [r for r in table.rows if r["failed"]]
    finite = [r for r in table.rows if not r["failed"]]
    best = sorted(finite, key=lambda r: r["tcp_error_peak_m"])[:10]
    record = {
        "servosizer_version": __version__,
        "model": model_record(machine, sources["model"]),
        "task_file": sources["tasks"],
        "motors_from": sources["motors"],
        "cases_file": sources["cases"],
        "cases": len(table.rows),
        "failed_cases": [r["case"] for r in failed],
        "settings": settings,
        "simulated_s_per_case": table.simulated_s,
        "steps_per_case": table.steps_per_case,
        "wall_time_s": table.wall_time_s,
        "best_cases": [
            {k: r[k] for k in ("case", "controller", "bandwidth_hz", "damping", "tcp_error_peak_m")} for r in best
        ],
    }
    summary = summary_record(BatchSummary.model_validate(record))
    buffer = pa.BufferOutputStream()
    pq.write_table(pa.Table.from_pylist(table.rows), buffer)
    files = {
        "batch.parquet": buffer.getvalue().to_pybytes(),
        "figures/batch.png": figures_png["batch"],
        "summary.json": summary_json(summary),
    }
    files["report.html"] = render("simulation_batch.html.j2", figures_png, summary=summary, best=best).encode()
    return files, summary


def optimization_files(
    timing, design, machine: Machine, sources: dict[str, str], drive: DriveParameters, geometry=None
) -> tuple[dict[str, bytes], dict[str, Any]]:
    """The optimisation report: HTML, figures and summary.json (any study may be None); the geometry
    study's optimised model as model.toml, the timing study's optima as motions/."""
    from servosizer import __version__
    from servosizer.studies.optimize.motions import motion_files

    from .optimization_figures import design_figure, geometry_figure, speed_profile_figure, torque_speed_comparison

    pictures: dict[str, Any] = {}
    if timing is not None:
        pictures["speed_profiles"] = lambda: speed_profile_figure(timing)
        for axis in range(6):
            pictures[f"torque_speed_M{axis + 1}"] = lambda axis=axis: torque_speed_comparison(timing, axis)
    if design is not None:
        pictures["design"] = lambda: design_figure(design)
    if geometry is not None:
        pictures["geometry"] = lambda: geometry_figure(geometry)
    figures_png = _render_figures(pictures, None)
    motions, motion_record = motion_files(timing) if timing is not None else ({}, None)
    record = {
        "servosizer_version": __version__,
        "model": model_record(machine, sources["model"]),
        "task_file": sources["tasks"],
        "motors_from": sources["motors"],
        "drive": drive_record(drive),
        "timing": timing.record() if timing is not None else None,
        "drives": design.record() if design is not None else None,
        "motions": motion_record,
        "geometry": geometry.record() if geometry is not None else None,
    }
    summary = summary_record(OptimizationSummary.model_validate(record))
    files = {f"figures/{name}.png": data for name, data in figures_png.items()} | motions
    if geometry is not None:
        files["model.toml"] = geometry.model_text.encode()
    files["report.html"] = render("optimization.html.j2", figures_png, summary=summary).encode()
    files["summary.json"] = summary_json(summary)
    return files, summary
