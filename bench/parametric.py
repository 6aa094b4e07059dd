"""Benchmark of the parametric code: its kernels against the baked ones, and geometry sweeps against
runtime-only sweeps, in the same run.

The parametric kernels take the model's numbers as inputs (one row shared by every sample, as
the drive parameters); the baked kernels have them as constants that the compiler folds. The
sweeps evaluate their variants one after the other in this process (no cluster start-up in the
figure): lead variants of the shipped geometry (baked code), and pivot variants (new geometries
on the parametric code).
"""

from __future__ import annotations

import tempfile
import time
from pathlib import Path

import numpy as np
from rich.console import Console
from rich.table import Table

from servosizer.runtime import DynamicsOptions, Machine
from servosizer.studies.sweep.evaluate import evaluate_variant
from servosizer.studies.sweep.variants import load_sweep

#: The kernels compared (those a variant's sizing spends its time in, and the geometry Jacobian).
COMPARED = ("inverse_kinematics_motion", "inverse_dynamics", "motor_torques", "motor_torques_jacobian_rates")

_LEADS = """[sweep]
name = "bench-leads"
[[parameter]]
path = "drives.screws.lead_m"
values = [[0.005, 0.005, 0.005], [0.008, 0.008, 0.008], [0.010, 0.010, 0.010], [0.012, 0.012, 0.012]]
"""
_PIVOTS = """[sweep]
name = "bench-pivots"
[[parameter]]
path = "points.E_world_m"
values = [[0.0, -0.655, 0.25], [0.0, -0.66, 0.25], [0.005, -0.665, 0.25], [0.01, -0.67, 0.25]]
"""


def kernel_figures(machine: Machine, parametric: Machine, samples: int, repeats: int, best_time) -> dict:
    """ns per sample and operations of each compared kernel, baked and parametric, on one core."""
    q = machine.random_states(samples, seed=7)
    rng = np.random.default_rng(7)
    qd, qdd = rng.uniform(-1, 1, q.shape), rng.uniform(-4, 4, q.shape)
    dk = machine.direct_kinematics(q)
    pose = np.column_stack([dk[n] for n in ("tcp_x", "tcp_y", "tcp_z", *(f"r{i}{j}" for i in "123" for j in "123"))])
    drive, friction = DynamicsOptions(payload_kg=10.0).input_blocks(machine.model, samples)
    blocks = {
        "q": q,
        "qd": qd,
        "qdd": qdd,
        "drive": drive,
        "friction": friction,
        "pose": pose,
        "twist": rng.uniform(-0.5, 0.5, (samples, 6)),
        "twist_rate": rng.uniform(-2, 2, (samples, 6)),
    }
    blocks = {k: v if v.strides[0] == 0 else np.asfortranarray(v) for k, v in blocks.items()}
    figures: dict[str, dict[str, float]] = {}
    for name in (*COMPARED, "motor_torques_jacobian_points"):
        row: dict[str, float] = {}
        for label, m in (("baked", machine), ("parametric", parametric)):
            if name not in m.library.functions:
                continue
            function = m.function(name)
            inputs = [blocks[block] for block, _ in function.info.inputs if block in blocks]
            out = np.empty((len(function.info.outputs), samples)).T
            row[f"{label}_ns"] = (
                best_time(lambda f=function, a=inputs, o=out, m=m: m.run(f, *a, threads=1), repeats) / samples * 1e9
            )
            row[f"{label}_operations"] = function.info.operations
        if "baked_ns" in row:
            row["ratio"] = row["parametric_ns"] / row["baked_ns"]
        figures[name] = row
    return figures


def sweep_figures(console: Console) -> dict[str, float]:
    """Variants per minute of a runtime-only sweep and of a geometry sweep (4 variants each)."""
    out: dict[str, float] = {}
    with tempfile.TemporaryDirectory() as directory:
        for label, text in (("runtime_only", _LEADS), ("geometry", _PIVOTS)):
            console.print(f"sweep of 4 {label.replace('_', '-')} variants …")
            path = Path(directory) / f"{label}.toml"
            path.write_text(text)
            rows = []
            start = time.perf_counter()
            for variant in load_sweep(path).variants():
                rows.append(evaluate_variant(variant, None, None, str(Path(directory) / label)))
            elapsed = time.perf_counter() - start
            assert all(r["feasible"] for r in rows), [r["reason"] for r in rows]
            out[f"{label}_variants_per_minute"] = 60.0 * len(rows) / elapsed
            out[f"{label}_compile_s"] = sum(r["compile_s"] for r in rows)
    out["ratio"] = out["geometry_variants_per_minute"] / out["runtime_only_variants_per_minute"]
    return out


def parametric_benchmark(machine: Machine, samples: int, repeats: int, best_time, console: Console) -> dict:
    console.print("timing the parametric code against the baked code …")
    parametric = Machine(machine.model, Machine.load(parametric=True).library)
    kernels = kernel_figures(machine, parametric, min(samples, 200_000), repeats, best_time)
    table = Table(title="parametric against baked kernels, 1 core: ns per sample (operations)", title_justify="left")
    for column in ("function", "baked", "parametric", "ratio"):
        table.add_column(column, justify="left" if column == "function" else "right")
    for name, row in kernels.items():
        baked = f"{row['baked_ns']:,.0f} ({row['baked_operations']:,})" if "baked_ns" in row else "n/a"
        ratio = f"{row['ratio']:.2f}×" if "ratio" in row else "n/a"
        table.add_row(name, baked, f"{row['parametric_ns']:,.0f} ({row['parametric_operations']:,})", ratio)
    console.print(table)
    sweeps = sweep_figures(console)
    console.print(
        f"sweeps, in this process: runtime-only {sweeps['runtime_only_variants_per_minute']:.1f} variants/min, "
        f"geometry {sweeps['geometry_variants_per_minute']:.1f} variants/min ({sweeps['ratio']:.2f}×, "
        f"compile {sweeps['geometry_compile_s']:.0f} s)"
    )
    return {"kernels": kernels, "sweeps": sweeps}
