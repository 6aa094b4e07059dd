"""One compiled dynamics function over the same samples for many drive variants (the sizing's transmissions)."""

from __future__ import annotations

import threading
from collections.abc import Callable, Iterable, Sequence
from concurrent.futures import ThreadPoolExecutor
from typing import TYPE_CHECKING

import numpy as np

from ..io.errors import InputError
from .drives import DriveParameters
from .library import CompiledFunction, default_threads
from .options import DynamicsOptions, friction_speeds, report_rest_speeds
from .result import Result

if TYPE_CHECKING:
    from .machine import Machine


#: The fewest sample evaluations (samples x variants) a call shares between threads: starting the
#: threads costs about as much as a thousand evaluations.
_SHARED_MIN_EVALUATIONS = 4_000


def per_drive(
    machine: Machine,
    function: CompiledFunction,
    state: tuple[np.ndarray, np.ndarray, np.ndarray],
    options: DynamicsOptions,
    drives: Sequence[DriveParameters],
    qdd_per_drive: Sequence[np.ndarray] | None = None,
    columns: Sequence[Sequence[str]] | None = None,
) -> list[Result]:
    """``function`` of the samples ``state`` (q, qd, qdd) for each of ``drives``.

    Each distinct drive runs on the shared samples (read in place, its drive row shared by every
    sample when the payload is one value), the drives spread over every core; identical drives
    are evaluated once (with ``qdd_per_drive``, those given the same array). ``qdd_per_drive``
    gives each drive its own accelerations (a direction probed per variant). ``columns`` names,
    per drive, the outputs to keep: each thread then evaluates into one buffer it reuses and only
    those columns are copied out (a result of every output per drive would touch fresh memory on
    every call).
    """
    q, qd, qdd = state
    qd, changed = friction_speeds(qd, options)
    n = q.shape[0]
    payload = options.payload_kg
    if payload is not None and np.ndim(payload) and n and np.all(payload == payload[0]):
        options = options.with_(payload_kg=float(payload[0]))  # one value: the drive row shared by every sample
    # A variant is its drive and, with accelerations of its own, the array they are in.
    accelerations_of = {} if qdd_per_drive is None else {id(a): a for a in qdd_per_drive}
    keys = [(drive, None if qdd_per_drive is None else id(qdd_per_drive[k])) for k, drive in enumerate(drives)]
    wanted: dict[tuple, set[str] | None] = {}
    for k, key in enumerate(keys):
        if columns is None:
            wanted[key] = None
        else:
            wanted.setdefault(key, set()).update(columns[k])  # type: ignore[union-attr]
    names = function.info.outputs
    inputs = [np.asfortranarray(x) for x in (q, qd, qdd)]  # read in place by the kernels
    friction_block = np.asfortranarray(options.friction_block(n))
    options.with_(drive=drives[0] if drives else None).drive_block(machine.model, n)  # the payload checked once
    shared_payload = options.payload_kg is None or np.ndim(options.payload_kg) == 0
    local = threading.local()
    rest_rows = np.flatnonzero(changed)  # the samples evaluated at the one-sided limit
    # after q, qd, qdd, the drive and the friction: the parametric code's model blocks, one row for all
    model_rows = function.rows_after(5, machine.model_inputs, n)
    plans = _column_plans(names, wanted.values())

    def drive_block(drive: DriveParameters) -> np.ndarray:
        if not shared_payload:
            return options.with_(drive=drive).drive_block(machine.model, n)
        vector = drive.checked_vector()
        if options.payload_kg is not None:
            vector[0] = float(options.payload_kg)  # type: ignore[arg-type]
        return np.broadcast_to(vector, (n, vector.size))

    def evaluate(key: tuple) -> Result:
        drive, index = key
        accelerations = inputs[2] if index is None else np.asfortranarray(accelerations_of[index], dtype=float)
        keep = wanted[key]
        if keep is None:
            array = machine.run(function, *inputs[:2], accelerations, drive_block(drive), friction_block, threads=1)
            report_rest_speeds(array, names, changed)
            return Result(array, names)
        out = getattr(local, "out", None)
        if out is None:
            out = local.out = np.empty((len(names), n)).T
        if accelerations.shape != (n, 6):
            variant = next(k for k, other in enumerate(keys) if other == key)
            raise InputError(f"{function.info.name}: the accelerations of variant {variant} must have shape ({n}, 6)")
        # The shared inputs were checked once above: each variant runs without the call's checks.
        function.run_prepared([*inputs[:2], accelerations, drive_block(drive), friction_block, *model_rows], out)
        kept, where = plans[frozenset(keep)]
        result = Result(out[:, where], kept)
        report_rest_speeds(result.array, kept, changed, rest_rows)
        return result

    results = _shared(evaluate, list(wanted), n)
    return [results[key] for key in keys]


def _column_plans(
    names: Sequence[str], wanted: Iterable[set[str] | None]
) -> dict[frozenset[str], tuple[tuple[str, ...], list[int]]]:
    """For each set of columns asked for: those columns in the function's order, and where they are."""
    plans: dict[frozenset[str], tuple[tuple[str, ...], list[int]]] = {}
    for keep in wanted:
        if keep is not None and frozenset(keep) not in plans:
            kept = tuple(name for name in names if name in keep)
            plans[frozenset(keep)] = (kept, [names.index(name) for name in kept])
    return plans


def _shared(evaluate: Callable[[tuple], Result], variants: list[tuple], n: int) -> dict[tuple, Result]:
    """``evaluate`` of every variant (of ``n`` samples each), the variants shared between the cores.

    One share per thread (round robin), each thread running through its own: a task per variant
    would hand the interpreter's lock between the threads at every one. Too little to share
    starts no threads.
    """
    threads = min(default_threads(), len(variants))
    if threads <= 1 or n * len(variants) < _SHARED_MIN_EVALUATIONS:
        return {key: evaluate(key) for key in variants}
    shares = [variants[k::threads] for k in range(threads)]
    done = _pool(threads).map(lambda share: [evaluate(key) for key in share], shares)
    return {
        key: result for share, made in zip(shares, done, strict=True) for key, result in zip(share, made, strict=True)
    }


_pools = threading.local()


def _pool(threads: int) -> ThreadPoolExecutor:
    """The calling thread's pool of ``threads`` workers, kept for its next calls (starting and joining
    threads on every call cost about a tenth of an edit's evaluations); two server requests computed
    at once each have their own."""
    kept = getattr(_pools, "pool", None)
    if kept is None or kept[0] != threads:
        if kept is not None:
            kept[1].shutdown(wait=False)
        kept = _pools.pool = (threads, ThreadPoolExecutor(threads, thread_name_prefix="servosizer-variants"))
    return kept[1]
