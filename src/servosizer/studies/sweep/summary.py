"""A finished sweep in numbers: its Pareto front of motor power against the fastest move, and summary.json."""

from __future__ import annotations

import json
from pathlib import Path
from typing import Any

import numpy as np
import pyarrow as pa

from servosizer.io.files import write_bytes_atomically
from servosizer.io.summaries import SweepSummary, summary_json, summary_record


def pareto_mask(cost: np.ndarray, time_s: np.ndarray, rtol: float = 1e-9) -> np.ndarray:
    """Points no other point beats in both (lower power and shorter time); values within ``rtol``
    are ties (variants that differ only in rounding are all on the front, not hidden behind each other)."""
    keep = np.ones(cost.size, dtype=bool)
    for i in range(cost.size):
        no_worse = (cost <= cost[i] + rtol * abs(cost[i])) & (time_s <= time_s[i] + rtol * abs(time_s[i]))
        better = (cost < cost[i] - rtol * abs(cost[i])) | (time_s < time_s[i] - rtol * abs(time_s[i]))
        keep[i] = not (no_worse & better).any()
    return keep


def write_summary(out: Path, table: pa.Table, run: dict[str, Any], sweep_name: str) -> dict[str, Any]:
    rows = table.to_pylist()
    feasible = [r for r in rows if r["feasible"]]
    timings = {key: float(np.sum([r[key] for r in rows])) for key in ("generate_s", "compile_s", "evaluate_s")}
    total = sum(timings.values())
    summary = {
        "sweep": sweep_name,
        "variants": len(rows),
        "feasible": len(feasible),
        "infeasible": [
            {"variant": r["variant"], "assignments": json.loads(r["assignments"]), "reason": r["reason"]}
            for r in rows
            if not r["feasible"]
        ],
        "run": run,
        "time_share": {k: (v / total if total > 0 else None) for k, v in timings.items()},
        "time_s": timings,
        "best_power": min(feasible, key=lambda r: r["total_rated_power_w"])["variant"] if feasible else None,
    }
    record = SweepSummary.model_validate(summary)
    write_bytes_atomically(out / "summary.json", summary_json(record))
    return summary_record(record)


def read_results(out: Path) -> pa.Table:
    """The sweep's combined results (results.parquet in ``out``)."""
    import pyarrow.parquet as pq

    return pq.read_table(out / "results.parquet")
