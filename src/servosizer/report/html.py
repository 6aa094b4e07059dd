"""The self-contained HTML report: every figure embedded as PNG, no external resources."""

from __future__ import annotations

import base64
import contextlib
import functools
import importlib.util
import io
import json
import math
import os
from importlib import resources
from pathlib import Path
from typing import TYPE_CHECKING, Any

from jinja2 import Environment, FileSystemBytecodeCache, PackageLoader, StrictUndefined, select_autoescape
from jinja2.bccache import Bucket

from servosizer.model.names import MOTOR_NAMES
from servosizer.sizing.kinds import CHECKS, TRANSMISSION_KINDS, completing
from servosizer.sizing.selection import Candidate, Sizing

from .plot_data import check_labels
from .rows import selection_rows
from .summary import worst_checks

if TYPE_CHECKING:
    from matplotlib.figure import Figure


def png_bytes(figure: Figure, dpi: int = 100) -> bytes:
    """A figure as PNG bytes (deterministic metadata)."""
    buffer = io.BytesIO()
    figure.savefig(buffer, format="png", dpi=dpi, metadata={"Software": None})
    return buffer.getvalue()


def _percent(value: float | None) -> str:
    return "∞" if value is None or not math.isfinite(value) else f"{100.0 * value:.0f} %"


def _number(value: float | None) -> str:
    return "∞" if value is None or not math.isfinite(value) else f"{value:.3g}"


def candidate_rows(sizing: Sizing) -> dict[str, list[dict[str, Any]]]:
    """Per axis, every motor tried, on its best transmission, with its worst utilisation per check over the tasks."""
    out: dict[str, list[dict[str, Any]]] = {}
    for selection in sizing.selections:
        chosen = selection.chosen
        by_motor: dict[str, list[Candidate]] = {}
        for candidate in selection.candidates:
            by_motor.setdefault(candidate.motor.name, []).append(candidate)
        rows = []
        for tried in by_motor.values():
            best = next((c for c in tried if c is chosen), None) or min(tried, key=_worst)
            utilisation = {}
            for check, (_, worst) in worst_checks(best).items():
                value = worst.utilisation if worst.checked else None
                utilisation[check] = {"value": value, "fail": not worst.passed and not worst.advisory}
            rows.append(
                {
                    "name": best.motor.name,
                    "power": f"{best.motor.rated_power_w:g}",
                    "torque": best.motor.rated_torque_nm,
                    "inertia": best.motor.rotor_inertia_kg_m2,
                    "transmission": best.drivetrain.transmission.name,
                    "tried": len(tried),
                    "chosen": best is chosen,
                    "utilisation": utilisation,
                }
            )
        out[selection.axis] = rows
    return out


def _worst(candidate: Candidate) -> float:
    """The highest utilisation of the checks made (advisory ones left out)."""
    return max(
        (
            r.utilisation
            for results in candidate.checks.values()
            for r in results.values()
            if r.checked and not r.advisory
        ),
        default=0.0,
    )


def render(template_name: str, figures_png: dict[str, bytes], **context: Any) -> str:
    """A template of ``templates/`` rendered with the figures embedded as base64 PNG."""
    figures = {name: base64.b64encode(data).decode("ascii") for name, data in figures_png.items()}
    return _environment().get_template(template_name).render(figures=figures, **context)


class _QuietBytecodeCache(FileSystemBytecodeCache):
    """Jinja's bytecode cache of compiled templates, which a directory it cannot write to leaves unused."""

    def dump_bytecode(self, bucket: Bucket) -> None:
        with contextlib.suppress(OSError):
            super().dump_bytecode(bucket)


@functools.cache
def _environment() -> Environment:
    """The templates' environment, made once per process; their compiled code kept by Jinja in the
    user's cache directory ($XDG_CACHE_HOME or ~/.cache, servosizer/templates: the report's template
    compiles in some 40-70 ms on first use in a process), keyed by each template's text."""
    cache = None
    with contextlib.suppress(OSError, RuntimeError):
        root = Path(os.environ.get("XDG_CACHE_HOME") or Path.home() / ".cache") / "servosizer" / "templates"
        root.mkdir(parents=True, exist_ok=True)
        cache = _QuietBytecodeCache(str(root))
    return Environment(
        loader=PackageLoader("servosizer.report", "templates"),
        autoescape=select_autoescape(["html", "j2"]),
        undefined=StrictUndefined,
        trim_blocks=True,
        lstrip_blocks=True,
        bytecode_cache=cache,
    )


def render_report(sizing: Sizing, summary: dict[str, Any], figure_data: dict[str, Any]) -> str:
    """The sizing report as one HTML string: interactive figures (plotly.js and their numbers inside)."""
    return render(
        "report.html.j2",
        {},
        summary=summary,
        **check_labels(),
        checks=list(CHECKS),
        selection=selection_rows(summary),
        part_keys=["motor", *(kind.family for kind in TRANSMISSION_KINDS), *(kind.family for kind in completing())],
        axes=MOTOR_NAMES,
        candidates=candidate_rows(sizing),
        catalog_description=sizing.catalog.description,
        pct=_percent,
        num=_number,
        plotly_js=plotly_js(),
        figures_js=figures_js(),
        data_json=script_json(figure_data),
    )


def figures_js() -> str:
    """The interactive figures' script (shared with the workbench's page)."""
    return resources.files("servosizer.report").joinpath("static/figures.js").read_text()


def plotly_js() -> str:
    """plotly.js as the installed plotly package ships it (found without importing plotly's Python side)."""
    spec = importlib.util.find_spec("plotly")
    if spec is None or not spec.submodule_search_locations:
        raise RuntimeError("the plotly package is not installed: its plotly.min.js draws the report's figures")
    return (Path(spec.submodule_search_locations[0]) / "package_data" / "plotly.min.js").read_text()


def script_json(data: Any) -> str:
    """JSON safe inside a <script> element ("</" cannot end it)."""
    return json.dumps(data, allow_nan=False, separators=(",", ":")).replace("</", "<\\/")
