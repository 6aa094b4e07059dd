"""Benchmark: compiled kernels against the same SymPy chain in NumPy and CasADi's map, in one run."""

from __future__ import annotations

import json
import time
from collections.abc import Callable
from pathlib import Path

import numpy as np
from rich.console import Console
from rich.table import Table

from servosizer.machine import Machine

from .build import function_specs
from .numpy_baseline import numpy_function
from .to_casadi import chain_function

#: CasADi's map copies through DM matrices: timed on fewer samples and reported per sample.
MAP_SAMPLES = 100_000


def workspace_states(machine: Machine, n: int, seed: int = 1) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Random valid (q, qd, qdd): strokes and wrist angles drawn inside the ranges, bad samples redrawn."""
    rng = np.random.default_rng(seed)
    limits = machine.limits
    names = ("s1", "s2", "s3", "theta4", "theta5", "theta6")
    lo = np.array([limits[k][0] for k in names])
    hi = np.array([limits[k][1] for k in names])
    centre, half = (lo + hi) / 2, (hi - lo) / 2
    q = np.empty((0, 6))
    while q.shape[0] < n:
        candidate = centre + 0.6 * half * rng.uniform(-1, 1, (2 * n, 6))
        candidate[:, 4] = np.where(np.abs(candidate[:, 4]) < 0.3, 0.3, candidate[:, 4])
        result = machine.direct_kinematics(candidate, check=False)
        ok = np.ones(candidate.shape[0], dtype=bool)
        for name in ("theta1", "beta", "alpha"):
            ok &= (result[name] > limits[name][0]) & (result[name] < limits[name][1])
        ok &= np.isfinite(result.array).all(axis=1) & (result["cond_arm"] < 100)
        q = np.vstack([q, candidate[ok]])
    q = q[:n]
    return q, rng.uniform(-1, 1, (n, 6)), rng.uniform(-5, 5, (n, 6))


def best_time(call: Callable[[], object], repeats: int) -> float:
    times = []
    for _ in range(repeats):
        start = time.perf_counter()
        call()
        times.append(time.perf_counter() - start)
    return min(times)


def run_benchmark(machine: Machine, samples: int, repeats: int, json_path: str | None) -> dict:
    console = Console()
    console.print(f"preparing {samples:,} random workspace states …")
    q, qd, qdd = workspace_states(machine, samples)
    inputs_f = {"q": (np.asfortranarray(q),), "qd": (np.asfortranarray(qd),), "qdd": (np.asfortranarray(qdd),)}
    specs = {s.name: s for s in function_specs(machine.model)}
    figures: dict[str, dict[str, float]] = {}
    for name, blocks in (("direct_kinematics", ("q",)), ("body_motion", ("q", "qd", "qdd"))):
        function = machine.function(name)
        spec = specs[name]
        args_f = [inputs_f[b][0] for b in blocks]
        args_c = [np.ascontiguousarray(a) for a in args_f]
        row: dict[str, float] = {"operations_per_sample": function.info.operations}
        row["c_1core_ns"] = best_time(lambda f=function, a=args_f: f(*a, threads=1), repeats) / samples * 1e9
        row["c_2core_ns"] = best_time(lambda f=function, a=args_f: f(*a, threads=2), repeats) / samples * 1e9
        row["c_1core_rowmajor_in_ns"] = (
            best_time(lambda f=function, a=args_c: f(*a, threads=1), repeats) / samples * 1e9
        )
        row["casadi_c_per_sample_ns"] = (
            best_time(lambda f=function, a=args_f: f(*a, threads=1, scalar=True), repeats) / samples * 1e9
        )
        numpy_eval = numpy_function(spec)
        row["numpy_ns"] = best_time(lambda f=numpy_eval, a=args_c: f(*a), 1) / samples * 1e9
        sx = chain_function(name, spec.chain, spec.inputs, [e for _, e in spec.outputs])
        n_map = min(MAP_SAMPLES, samples)
        mapped = sx.map(n_map)
        map_args = [a[:n_map].T for a in args_c]
        row["casadi_map_ns"] = best_time(lambda m=mapped, a=map_args: np.asarray(m(*a)), 1) / n_map * 1e9
        row["speedup_vs_numpy"] = row["numpy_ns"] / row["c_1core_ns"]
        row["speedup_vs_casadi_map"] = row["casadi_map_ns"] / row["c_1core_ns"]
        row["gflops_1core"] = row["operations_per_sample"] / row["c_1core_ns"]
        row["output_bytes_per_sample"] = 8 * len(function.info.outputs)
        row["output_gb_s_1core"] = row["output_bytes_per_sample"] / row["c_1core_ns"]
        figures[name] = row
    table = Table(
        title=f"ns per sample, N = {samples:,} (best of {repeats}); CasADi map on {min(MAP_SAMPLES, samples):,}"
    )
    columns = list(next(iter(figures.values())).keys())
    table.add_column("function")
    for column in columns:
        table.add_column(column, justify="right")
    for name, row in figures.items():
        table.add_row(name, *[f"{row[c]:.3g}" for c in columns])
    console.print(table)
    if json_path:
        Path(json_path).write_text(json.dumps({"samples": samples, "figures": figures}, indent=2) + "\n")
    return figures
