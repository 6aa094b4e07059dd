"""The compiled closed-loop engine: N simulations of one task in lockstep, in C, no Python per step.

The engine (``engine/closed_loop.c``, compiled at install as ``servosizer._simulation_lib``)
calls the model library's forward dynamics, motor torques and direct kinematics through function
pointers, so it serves the shipped model and any generated one. This module lays the inputs out
as the C reads them (element j of simulation i at ``[j, i]``, simulations fastest), runs chunks of
simulations on threads, and hands back the histories and per-simulation figures.
"""

from __future__ import annotations

import ctypes
from concurrent.futures import ThreadPoolExecutor
from dataclasses import dataclass
from functools import cache
from importlib import util
from pathlib import Path

import numpy as np

from ..io.errors import InputError
from .library import ALIGN, ModelLibrary, default_threads

ENGINE_MODULE = "servosizer._simulation_lib"
#: Controller codes of the engine (its enum).
CONTROLLER_CODES = {"pd": 0, "pd-ff": 1, "computed-torque": 2, "unpowered": 3}
#: Simulations per engine call: a multiple of the kernels' block whose working set stays in cache.
CHUNK_LANES = 4 * ALIGN
#: The history's fields, each (ticks + 1, 6, n).
HISTORY_FIELDS = ("q", "qd", "command_nm", "torque_nm", "limit_nm", "motor_speed_rad_s")

_p = ctypes.c_void_p


class _Simulation(ctypes.Structure):
    """The engine's ``ss_simulation``, field for field."""

    _fields_ = [
        ("forward_dynamics", _p),
        ("motor_torques", _p),
        ("direct_kinematics", _p),
        ("dk_outputs", ctypes.c_long),
        ("dk_tcp", ctypes.c_long * 3),
        ("model_blocks", ctypes.c_long),
        ("model_block", _p * 4),
        ("n", ctypes.c_long),
        ("ticks", ctypes.c_long),
        ("substeps", ctypes.c_long),
        ("discrete", ctypes.c_int),
        ("delay", ctypes.c_int),
        *((name, _p) for name in ("tick_s", "q_ref", "qd_ref", "qdd_ref", "payload_ref_kg", "tcp_ref_m")),
        *(
            (name, _p)
            for name in (
                "controller",
                "kp",
                "kd",
                "motor_from_actuator",
                "plant_drive",
                "plant_payload_kg",
                "plant_friction",
                "model_drive",
                "model_friction",
                "current_lag_s",
            )
        ),
        ("curve_points", ctypes.c_long),
        *(
            (name, _p)
            for name in (
                "curve_speed_rad_s",
                "curve_torque_nm",
                "curve_slope",
                "saturate",
                "q0",
                "qd0",
                "history",
                "tcp_error_peak_m",
                "tcp_error_square_integral",
                "saturated_s",
                "torque_peak_nm",
                "failed_tick",
            )
        ),
        ("evaluations", ctypes.c_long),
    ]


class EngineError(RuntimeError):
    """The engine is missing or a kernel could not allocate its buffers."""


@cache
def engine_library() -> ctypes.CDLL:
    """The compiled engine shipped in the package."""
    spec = util.find_spec(ENGINE_MODULE)
    path = Path(spec.origin) if spec and spec.origin else None
    if path is None or not path.exists():
        raise EngineError(f"the compiled simulation engine ({ENGINE_MODULE}) is missing: reinstall (pip install .)")
    library = ctypes.CDLL(str(path))
    library.ss_simulate.restype = ctypes.c_int
    library.ss_simulate.argtypes = [ctypes.POINTER(_Simulation)]
    library.ss_kernel_ns.restype = ctypes.c_double
    library.ss_kernel_ns.argtypes = [_p, ctypes.POINTER(ctypes.c_void_p), *(ctypes.c_long,) * 4, _p]
    return library


@dataclass
class Grid:
    """The task's times: the ticks (control periods) and the reference on the stage grid.

    ``q_ref``, ``qd_ref``, ``qdd_ref`` (2 ticks substeps + 1, 6) and ``payload_kg`` (same length) at the
    start, middle and end of every Runge-Kutta substep; ``tcp_ref_m`` (ticks + 1, 3) at the ticks.
    """

    tick_s: np.ndarray
    substeps: int
    q_ref: np.ndarray
    qd_ref: np.ndarray
    qdd_ref: np.ndarray
    payload_kg: np.ndarray
    tcp_ref_m: np.ndarray

    @property
    def ticks(self) -> int:
        return self.tick_s.size - 1

    @staticmethod
    def stage_times(tick_s: np.ndarray, substeps: int) -> np.ndarray:
        """The stage grid's times for these ticks."""
        fractions = np.arange(2 * substeps) / (2 * substeps)
        inner = (tick_s[:-1, None] + np.diff(tick_s)[:, None] * fractions[None, :]).ravel()
        return np.append(inner, tick_s[-1])


@dataclass
class Cases:
    """Per simulation (leading axis n): controller, gains, the plant's and the model's drive, limits."""

    controller: np.ndarray  # (n,) codes of CONTROLLER_CODES
    kp: np.ndarray  # (n, 6)
    kd: np.ndarray  # (n, 6)
    motor_from_actuator: np.ndarray  # (n, 6, 6)
    plant_drive: np.ndarray  # (n, 28)
    plant_payload_kg: np.ndarray  # (n,), NaN for the task's payload
    plant_friction: np.ndarray  # (n, 2)
    model_drive: np.ndarray  # (n, 28)
    model_friction: np.ndarray  # (n, 2)
    current_lag_s: np.ndarray  # (n,)
    curve_speed_rad_s: np.ndarray  # (n, 6, points)
    curve_torque_nm: np.ndarray  # (n, 6, points)
    saturate: np.ndarray  # (n,) bool
    q0: np.ndarray  # (n, 6)
    qd0: np.ndarray  # (n, 6)

    @property
    def n(self) -> int:
        return int(self.controller.size)

    def chunk(self, start: int, stop: int) -> Cases:
        return Cases(**{name: value[start:stop] for name, value in vars(self).items()})


@dataclass
class EngineResult:
    """What the engine returns for n simulations."""

    history: dict[str, np.ndarray] | None  # HISTORY_FIELDS -> (ticks + 1, n, 6)
    tcp_error_peak_m: np.ndarray  # (n,)
    tcp_error_square_integral: np.ndarray  # (n,) m^2 s
    saturated_s: np.ndarray  # (n, 6)
    torque_peak_nm: np.ndarray  # (n, 6)
    failed_tick: np.ndarray  # (n,) -1 or the period where the state left the workspace
    evaluations: int  # forward-dynamics evaluations per simulation


def _lane_major(array: np.ndarray, n: int) -> np.ndarray:
    """(n, ...) -> (elements, n) contiguous: element j of simulation i at [j, i]."""
    return np.ascontiguousarray(np.asarray(array, dtype=float).reshape(n, -1).T)


def _run_chunk(
    library: ModelLibrary,
    model_inputs: dict[str, np.ndarray],
    grid: Grid,
    cases: Cases,
    discrete: bool,
    delay: int,
    history: bool,
):
    n = cases.n
    keep: list[np.ndarray] = []

    def address(array: np.ndarray) -> int:
        keep.append(array)
        return array.ctypes.data

    dk = library["direct_kinematics"]
    outputs = {
        "tcp_error_peak_m": np.zeros(n),
        "tcp_error_square_integral": np.zeros(n),
        "saturated_s": np.zeros((6, n)),
        "torque_peak_nm": np.zeros((6, n)),
        "failed_tick": np.full(n, -1, dtype=np.int64),
    }
    trace = np.zeros((grid.ticks + 1, 6, 6, n)) if history else None
    s = _Simulation()
    s.forward_dynamics = library["forward_dynamics"].address
    s.motor_torques = library["motor_torques"].address
    s.direct_kinematics = dk.address
    s.dk_outputs = len(dk.info.outputs)
    for a, name in enumerate(("tcp_x", "tcp_y", "tcp_z")):
        s.dk_tcp[a] = dk.info.outputs.index(name)
    # The parametric code's model blocks follow each function's own inputs, in the same order in all.
    blocks = [block for block, _ in library["forward_dynamics"].info.inputs[5:]]
    for name, function in (("motor_torques", 5), ("direct_kinematics", 1)):
        if [b for b, _ in library[name].info.inputs[function:]] != blocks:
            raise EngineError(f"{name} takes other model blocks than forward_dynamics: {library[name].info.inputs}")
    s.model_blocks = len(blocks)
    for m, block in enumerate(blocks):
        s.model_block[m] = address(np.ascontiguousarray(model_inputs[block], dtype=float))
    s.n, s.ticks, s.substeps = n, grid.ticks, grid.substeps
    s.discrete, s.delay = int(discrete), int(delay)
    for name in ("tick_s", "q_ref", "qd_ref", "qdd_ref", "payload_kg", "tcp_ref_m"):
        value = np.ascontiguousarray(getattr(grid, name), dtype=float)
        setattr(s, "payload_ref_kg" if name == "payload_kg" else name, address(value))
    s.controller = address(np.ascontiguousarray(cases.controller, dtype=np.int32))
    s.saturate = address(np.ascontiguousarray(cases.saturate, dtype=np.int32))
    for name in ("kp", "kd", "motor_from_actuator", "plant_drive", "plant_friction", "model_drive", "model_friction"):
        setattr(s, name, address(_lane_major(getattr(cases, name), n)))
    for name in ("q0", "qd0"):
        setattr(s, name, address(_lane_major(getattr(cases, name), n)))
    s.plant_payload_kg = address(np.ascontiguousarray(cases.plant_payload_kg, dtype=float))
    s.current_lag_s = address(np.ascontiguousarray(cases.current_lag_s, dtype=float))
    speed, torque = (np.asarray(a, dtype=float) for a in (cases.curve_speed_rad_s, cases.curve_torque_nm))
    rise, run = np.diff(torque, axis=2), np.diff(speed, axis=2)
    slope = np.zeros_like(speed)
    np.divide(rise, run, out=slope[:, :, :-1], where=run > 0)
    s.curve_points = speed.shape[2]
    for name, value in (("curve_speed_rad_s", speed), ("curve_torque_nm", torque), ("curve_slope", slope)):
        setattr(s, name, address(np.ascontiguousarray(value.transpose(1, 2, 0))))
    s.history = trace.ctypes.data if trace is not None else None
    for name, array in outputs.items():
        setattr(s, name, array.ctypes.data)
    status = engine_library().ss_simulate(ctypes.byref(s))
    if status:
        raise EngineError("the simulation engine could not allocate its buffers")
    histories = None
    if trace is not None:
        histories = {name: trace[:, f].transpose(0, 2, 1) for f, name in enumerate(HISTORY_FIELDS)}
    return histories, outputs, int(s.evaluations)


def run_engine(
    library: ModelLibrary,
    grid: Grid,
    cases: Cases,
    *,
    discrete: bool,
    delay: int = 1,
    history: bool = False,
    threads: int | None = None,
    model_inputs: dict[str, np.ndarray] | None = None,
) -> EngineResult:
    """Run every case over the grid; ``threads`` chunks of simulations run at once (default: every core).

    ``model_inputs``: the parametric code's model blocks by name (``Machine.model_inputs``)."""
    if delay not in (0, 1):
        raise InputError(f"the control delay must be 0 or 1 sample, got {delay}")
    n = cases.n
    threads = default_threads() if threads is None else max(1, threads)
    # Chunks of at most CHUNK_LANES simulations keep a chunk's state and work arrays in cache (a
    # 10 000-lane chunk streams ~10 MB per kernel call); they are shared out over the threads.
    chunks = [(start, min(n, start + CHUNK_LANES)) for start in range(0, n, CHUNK_LANES)]
    with ThreadPoolExecutor(min(threads, len(chunks))) as pool:
        parts = list(
            pool.map(
                lambda c: _run_chunk(library, model_inputs or {}, grid, cases.chunk(*c), discrete, delay, history),
                chunks,
            )
        )
    histories = None
    if history:
        histories = {name: np.concatenate([p[0][name] for p in parts], axis=1) for name in HISTORY_FIELDS}

    def joined(name: str) -> np.ndarray:
        return np.concatenate([p[1][name] for p in parts], axis=-1)

    return EngineResult(
        history=histories,
        tcp_error_peak_m=joined("tcp_error_peak_m"),
        tcp_error_square_integral=joined("tcp_error_square_integral"),
        saturated_s=joined("saturated_s").T,
        torque_peak_nm=joined("torque_peak_nm").T,
        failed_tick=joined("failed_tick"),
        evaluations=parts[0][2],
    )


def kernel_ns(function, inputs: list[np.ndarray], calls: int, repeats: int = 5) -> float:
    """ns per call of a compiled function on these (n, k) inputs, timed in C (no ctypes overhead)."""
    n = inputs[0].shape[0]
    lanes = [np.ascontiguousarray(np.asarray(x, dtype=float).T) for x in inputs]
    pointers = (ctypes.c_void_p * len(lanes))(*[a.ctypes.data for a in lanes])
    out = np.empty((len(function.info.outputs), n))
    return float(
        engine_library().ss_kernel_ns(function.address, pointers, len(lanes), n, calls, repeats, out.ctypes.data)
    )
