"""A sweep's results for people: the Pareto front of motor power against the fastest cycle, and summary.json."""

from __future__ import annotations

import json
import math
from pathlib import Path
from typing import Any

import matplotlib

matplotlib.use("Agg")

import matplotlib.pyplot as plt
import numpy as np
import pyarrow as pa
from matplotlib.figure import Figure

from ..files import write_text_atomically


def pareto_mask(cost: np.ndarray, time_s: np.ndarray, rtol: float = 1e-9) -> np.ndarray:
    """Points no other point beats in both (lower power and shorter time); values within ``rtol``
    are ties (variants that differ only in rounding are all on the front, not hidden behind each other)."""
    keep = np.ones(cost.size, dtype=bool)
    for i in range(cost.size):
        no_worse = (cost <= cost[i] + rtol * abs(cost[i])) & (time_s <= time_s[i] + rtol * abs(time_s[i]))
        better = (cost < cost[i] - rtol * abs(cost[i])) | (time_s < time_s[i] - rtol * abs(time_s[i]))
        keep[i] = not (no_worse & better).any()
    return keep


def pareto_figure(table: pa.Table) -> Figure:
    rows = table.to_pylist()
    feasible = [r for r in rows if r["feasible"] and math.isfinite(r.get("fastest_time_s", math.nan))]
    fig, ax = plt.subplots(figsize=(8, 5))
    if feasible:
        power = np.array([r["total_rated_power_w"] for r in feasible])
        fastest = np.array([r["fastest_time_s"] for r in feasible])
        front = pareto_mask(power, fastest)
        if not front.all():
            ax.scatter(fastest[~front], power[~front], color="0.6", s=25, label="variant off the front")
        order = np.argsort(fastest[front])
        ax.plot(fastest[front][order], power[front][order], "o-", color="tab:red", label="Pareto front")
        labels: dict[tuple[float, float], list[str]] = {}
        for r, t, w in zip(np.array(feasible, dtype=object)[front], fastest[front], power[front], strict=True):
            labels.setdefault((round(float(t), 6), float(w)), []).append(r["variant"][:6])
        for (t, w), names in labels.items():
            ax.annotate(", ".join(names), (t, w), textcoords="offset points", xytext=(4, 4), fontsize=7)
    infeasible = len(rows) - len([r for r in rows if r["feasible"]])
    ax.set_xlabel("fastest move the chosen motors allow [s]")
    ax.set_ylabel("total rated power of the six motors [W]")
    ax.set_title(f"{len(rows)} variants, {infeasible} infeasible (labels: variant ids in results.parquet)", fontsize=10)
    ax.grid(True, alpha=0.3)
    ax.legend(fontsize=8)
    fig.tight_layout()
    return fig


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
    write_text_atomically(out / "summary.json", json.dumps(summary, indent=2, allow_nan=False, default=str) + "\n")
    return summary
