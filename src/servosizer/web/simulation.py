"""The workbench's simulation view: the sized machine tracking its tasks under the page's controller
and gains, as ``servosizer simulate`` runs it (the compiled engine), and the numbers the page draws.

The sizing a simulation starts from is kept for the last few inputs: a gain edit simulates again
without sizing again.
"""

from __future__ import annotations

import hashlib
import math
from collections.abc import Callable
from concurrent.futures import ThreadPoolExecutor
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from servosizer.io.errors import InputError
from servosizer.io.recent import Recent
from servosizer.io.summaries import summary_record
from servosizer.motion.task_motion import TaskMotion
from servosizer.report.simulation_summary import simulation_summary
from servosizer.runtime import Friction, Machine
from servosizer.runtime.library import default_threads
from servosizer.sizing.selection import Sizing
from servosizer.studies.simulation.common import ControlSettings, Reference, SimulationError
from servosizer.studies.simulation.controllers import Gains
from servosizer.studies.simulation.simulate import SimulationResult, simulate

from .requests import SimulationRequest
from .service import Documents

#: The most points of one series the page is sent (the summary's figures use every sample).
MAX_POINTS = 800


@dataclass
class SizedMachine:
    """A sizing with its machine, and its tasks' references as the simulations build them (by task name)."""

    sizing: Sizing
    machine: Machine
    references: dict[str, Reference] = field(default_factory=dict)


class RecentSizings:
    """The sizings of the last ``size`` inputs (documents, options, pins), by a digest of them."""

    def __init__(self, size: int = 4) -> None:
        self._recent: Recent[SizedMachine] = Recent(size)

    def get(self, key_text: str, compute: Callable[[], tuple[Sizing, Machine]]) -> SizedMachine:
        return self._recent.get(_digest(key_text), lambda: SizedMachine(*compute()))[0]

    def kept(self, key_text: str) -> SizedMachine | None:
        """The sizing of these inputs if it is kept."""
        return self._recent.kept(_digest(key_text))

    def keep(self, key_text: str, sizing: Sizing, machine: Machine) -> SizedMachine:
        """Keep the sizing of these inputs (one computed in steps: see the streamed diagrams)."""
        sized = SizedMachine(sizing, machine)
        self._recent.keep(_digest(key_text), sized)
        return sized


def _digest(key_text: str) -> str:
    return hashlib.sha256(key_text.encode()).hexdigest()


def simulation_answer(sized: SizedMachine, documents: Documents, settings: SimulationRequest) -> dict[str, Any]:
    """``{"summary": simulate's summary.json, "plot": per task the series the page draws}``."""
    sizing, machine = sized.sizing, sized.machine
    missing = [s.axis for s in sizing.selections if s.chosen is None]
    if missing:
        raise InputError(
            f"no drive train passes on {', '.join(missing)}: there is no machine to simulate",
            file="request",
            field="simulation",
        )
    motors = [s.chosen.motor for s in sizing.selections]  # type: ignore[union-attr]
    friction = Friction.from_speed_scale(settings.friction_speed_scale_rad_s, zero_means="off")
    control = ControlSettings(
        discrete=True,
        sample_rate_hz=settings.sample_rate_hz,
        delay_samples=settings.delay_samples,
        current_loop_hz=settings.current_loop_hz,
    )
    gains = Gains(settings.bandwidth_hz, settings.damping)
    for dynamics in sizing.dynamics:
        if dynamics.task.name not in sized.references:
            sized.references[dynamics.task.name] = Reference.from_task(dynamics.task)

    run_settings = {
        "controller": settings.controller,
        "gains": gains,
        "drive": sizing.drive,
        "friction": friction,
        "control": control,
    }

    def run(task: TaskMotion) -> SimulationResult:
        try:
            return simulate(machine, task, motors, reference=sized.references[task.name], **run_settings)
        except SimulationError as error:
            raise InputError(f"the simulation of {task.name} stopped: {error}", field="simulation") from None

    with ThreadPoolExecutor(default_threads()) as pool:  # the tasks side by side (the engine frees the GIL)
        results = list(pool.map(run, [dynamics.task for dynamics in sizing.dynamics]))
    sources = {
        "model": documents.sources.model,
        "tasks": documents.sources.tasks,
        "motors": f"chosen by the sizing of these tasks against {sizing.catalog.source}",
    }
    summary = summary_record(simulation_summary(results, machine, sources, sizing.drive))
    return {"summary": summary, "plot": [_series(result) for result in results]}


def _series(result: SimulationResult) -> dict[str, Any]:
    """One task's series, every ``stride``-th sample (the last always): TCP error, applied torque, speed."""
    n = result.t.size
    stride = max(1, math.ceil(n / MAX_POINTS))
    rows = np.unique(np.concatenate([np.arange(0, n, stride), [n - 1]]))
    return {
        "task": result.task.name,
        "t_s": _rounded(result.t[rows], 1e-5),
        "tcp_error_mm": _rounded(1e3 * result.tcp_error_m[rows], 1e-6),
        "torque_nm": _rounded(result.torque_nm[rows].T, 1e-5),
        "command_nm": _rounded(result.torque_command_nm[rows].T, 1e-5),
        "speed_rad_s": _rounded(result.motor_speed_rad_s[rows].T, 1e-4),
        "saturation_events_s": [[list(event) for event in events] for events in result.saturation_events()],
    }


def _rounded(values: np.ndarray, resolution: float) -> list:
    """``values`` to ``resolution`` for drawing (short JSON numbers; the summary keeps every digit)."""
    return (np.round(values / resolution) * resolution).round(10).tolist()
