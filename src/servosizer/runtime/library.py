"""Loading a compiled model library and calling its batched functions.

A library is the shared object built from ``generated/<model>/``: the
shipped reference model's is compiled at ``pip install`` into the package;
a user's model is generated and compiled into a directory of the user's
choice. Every library carries its manifest (functions, input and output
names, the model hash); loading checks that hash against the model.
"""

from __future__ import annotations

import contextlib
import ctypes
import json
import os
import shlex
import threading
from collections.abc import Iterator, Mapping
from concurrent.futures import ThreadPoolExecutor
from dataclasses import dataclass
from importlib import util
from pathlib import Path

import numpy as np

from ..io.errors import InputError
from ..model import Model

LIBRARY_NAME = "libservosizer_model.so"
BUNDLED_MODULE = "servosizer._reference_lib"
#: The parametric code (the model's numbers as inputs), compiled at install beside the baked one.
BUNDLED_PARAMETRIC_MODULE = "servosizer._parametric_lib"
#: Below this many samples a call stays on one thread.
PARALLEL_MIN_SAMPLES = 20_000
#: Samples per block of the generated kernels (codegen.emit_c.BLOCK).
ALIGN = 64

_c_long_p = ctypes.POINTER(ctypes.c_long)
_c_double_p = ctypes.POINTER(ctypes.c_double)


class StaleCodeError(InputError, RuntimeError):
    """The compiled code was generated from another model (or is missing)."""


@dataclass(frozen=True)
class FunctionInfo:
    name: str
    doc: str
    inputs: tuple[tuple[str, tuple[str, ...]], ...]
    outputs: tuple[str, ...]
    operations: int

    @property
    def input_sizes(self) -> tuple[int, ...]:
        return tuple(len(elements) for _, elements in self.inputs)


_calling = threading.local()  # the calling thread's own count (kernel_threads)


def default_threads() -> int:
    """Worker threads for large batches: every core this process may use (or the count the calling
    thread set with :func:`kernel_threads`)."""
    own = getattr(_calling, "threads", None)
    if own is not None:
        return own
    try:
        return max(1, len(os.sched_getaffinity(0)))
    except AttributeError:  # pragma: no cover - non-Linux
        return max(1, os.cpu_count() or 1)


@contextlib.contextmanager
def kernel_threads(count: int) -> Iterator[None]:
    """The calling thread's kernels run on ``count`` threads inside the block (work that shares the
    machine with another, e.g. a server's answer computed while a browser on the same machine draws)."""
    saved = getattr(_calling, "threads", None)
    _calling.threads = max(1, count)
    try:
        yield
    finally:
        _calling.threads = saved


class CompiledFunction:
    """One generated function, evaluated over (N, k) arrays in C."""

    def __init__(self, library: ctypes.CDLL, info: FunctionInfo) -> None:
        self.info = info
        self._batch = self._bind(library, f"ss_{info.name}")
        self._scalar = self._bind(library, f"ss_{info.name}_scalar")
        self._isa = getattr(library, f"ss_{info.name}_isa", None)
        if self._isa is not None:
            self._isa.restype, self._isa.argtypes = ctypes.c_char_p, []

    @property
    def instruction_set(self) -> str:
        """What the batched entry runs with on this CPU: ``x86-64-v4 (AVX-512)``, ``x86-64-v3 (AVX2)``,
        ``x86-64 baseline``, ``CasADi scalar`` (a large kernel without AVX2) or ``portable C``."""
        return "not reported (older code)" if self._isa is None else self._isa().decode()

    @staticmethod
    def _bind(library: ctypes.CDLL, symbol: str) -> ctypes._CFuncPtr:
        function = getattr(library, symbol)
        function.restype = ctypes.c_int
        function.argtypes = [
            ctypes.POINTER(ctypes.c_void_p),
            _c_long_p,
            _c_long_p,
            ctypes.c_void_p,
            ctypes.c_long,
            ctypes.c_long,
            ctypes.c_long,
        ]
        return function

    @property
    def address(self) -> int:
        """The batched C function's address, for C code that calls it (the simulation engine)."""
        return int(ctypes.cast(self._batch, ctypes.c_void_p).value)

    def __call__(
        self, *inputs: np.ndarray, threads: int | None = None, scalar: bool = False, out: np.ndarray | None = None
    ) -> np.ndarray:
        """Evaluate over N samples: each input is (N, k) (or (k,) for one sample); returns (N, m).

        Inputs of any memory layout are accepted; column-major (N, k) arrays
        are read in place. The result is a column-major (N, m) array, or ``out``
        (any float64 (N, m) array, reused across calls to save the allocation).
        """
        info = self.info
        if len(inputs) != len(info.inputs):
            raise TypeError(
                f"{info.name} takes {len(info.inputs)} input arrays ({', '.join(n for n, _ in info.inputs)})"
            )
        single = all(np.ndim(x) == 1 for x in inputs)
        arrays = []
        for (block, elements), x in zip(info.inputs, inputs, strict=True):
            a = np.asarray(x, dtype=np.float64)
            if a.ndim == 1:
                a = a[None, :]
            if a.ndim != 2 or a.shape[1] != len(elements):
                raise InputError(
                    f"{info.name}: input '{block}' must have shape (N, {len(elements)}), got {np.shape(x)}"
                )
            if a.strides[0] % 8 or a.strides[1] % 8:
                a = np.ascontiguousarray(a)
            arrays.append(a)
        n = arrays[0].shape[0]
        if any(a.shape[0] != n for a in arrays):
            raise InputError(f"{info.name}: inputs have different numbers of samples {[a.shape[0] for a in arrays]}")
        shape = (n, len(info.outputs))
        if out is None:
            out = np.empty(shape[::-1], dtype=np.float64).T
        elif out.shape != shape or out.dtype != np.float64 or not out.flags.writeable or out.strides[0] % 8:
            raise InputError(f"{info.name}: out must be a writable float64 array of shape {shape}")
        if n:
            self._run(arrays, out, n, threads, scalar)
        return out[0] if single else out

    def rows_after(self, given: int, values: Mapping[str, np.ndarray], n: int | None) -> list[np.ndarray]:
        """The input blocks after the first ``given`` (the parametric code's model blocks) from ``values``,
        one row shared by ``n`` samples (None: the rows of one sample)."""
        rows = [values[block] for block, _ in self.info.inputs[given:]]
        return rows if n is None else [np.broadcast_to(row, (n, row.size)) for row in rows]

    def run_prepared(self, arrays: list[np.ndarray], out: np.ndarray) -> None:
        """Evaluate into ``out`` (N, m) on one core, the inputs already as :meth:`__call__` leaves them
        (one float64 (N, k) array per input block, strides of whole elements): for a caller that runs
        the function many times on arrays it has checked once."""
        if out.shape[0]:
            self._run(arrays, out, out.shape[0], 1, False)

    def _run(self, arrays: list[np.ndarray], out: np.ndarray, n: int, threads: int | None, scalar: bool) -> None:
        function = self._scalar if scalar else self._batch
        k = len(arrays)
        sample_strides = (ctypes.c_long * k)(*[a.strides[0] // 8 for a in arrays])
        elem_strides = (ctypes.c_long * k)(*[a.strides[1] // 8 for a in arrays])
        out_sample, out_elem = out.strides[0] // 8, out.strides[1] // 8
        bases = [a.ctypes.data for a in arrays]

        def run(start: int, stop: int) -> int:
            pointers = (ctypes.c_void_p * k)(*[b + 8 * start * s for b, s in zip(bases, sample_strides, strict=True)])
            return function(
                pointers,
                sample_strides,
                elem_strides,
                out.ctypes.data + 8 * start * out_sample,
                out_sample,
                out_elem,
                stop - start,
            )

        threads = default_threads() if threads is None else threads
        if threads <= 1 or n < PARALLEL_MIN_SAMPLES:
            status = [run(0, n)]
        else:
            # Split on multiples of the kernels' block so that every sample meets the same
            # vector lanes whatever the thread count: results are bitwise independent of it.
            edges = [min(n, int(e) // ALIGN * ALIGN) for e in np.linspace(0, n, threads + 1)]
            edges[-1] = n
            with ThreadPoolExecutor(threads) as pool:
                status = list(pool.map(run, edges[:-1], edges[1:]))
        if any(status):
            raise MemoryError(f"{self.info.name}: the C kernel could not allocate its block buffer")


class ModelLibrary:
    """A loaded library: its manifest and its functions by name."""

    def __init__(self, path: Path) -> None:
        self.path = path
        self._cdll = ctypes.CDLL(str(path))
        manifest_text = self._cdll.ss_manifest
        manifest_text.restype = ctypes.c_char_p
        self.manifest = json.loads(manifest_text().decode())
        self.functions = {
            f["name"]: CompiledFunction(
                self._cdll,
                FunctionInfo(
                    f["name"],
                    f["doc"],
                    tuple((b["name"], tuple(b["elements"])) for b in f["inputs"]),
                    tuple(f["outputs"]),
                    f["operations"],
                ),
            )
            for f in self.manifest["functions"]
        }

    @property
    def model_hash(self) -> str:
        return self.manifest["model_hash"]

    @property
    def parametric(self) -> bool:
        """The points, mass properties and branch signs are inputs: the code serves any geometry."""
        return bool(self.manifest.get("parametric", False))

    def __getitem__(self, name: str) -> CompiledFunction:
        try:
            return self.functions[name]
        except KeyError:
            if self.parametric:
                raise StaleCodeError(
                    f"the parametric code has no function '{name}' (it has {', '.join(sorted(self.functions))}): "
                    "evaluate it on the model's own generated code (parametric=False)",
                    field="parametric",
                ) from None
            raise StaleCodeError(
                f"{self.path}: the compiled code has no function '{name}'; regenerate it with "
                "'servosizer generate' (and reinstall for the shipped model)"
            ) from None


def bundled_library_path(module: str = BUNDLED_MODULE) -> Path | None:
    spec = util.find_spec(module)
    return Path(spec.origin) if spec and spec.origin else None


def regenerate_hint(model: Model, code_dir: Path | None) -> str:
    if code_dir is None:
        return "reinstall the package (pip install .) to rebuild the shipped model's code"
    model_arg = "" if model.source.endswith("(shipped)") else f" --model {shlex.quote(model.source)}"
    return f"run: servosizer generate{model_arg} --out {shlex.quote(str(code_dir))}"


#: The libraries this process has opened, by file and its state on disk: the one cache of compiled code.
_OPENED: dict[tuple[str, int, int], ModelLibrary] = {}


def opened_library(path: Path) -> ModelLibrary:
    """The compiled library at ``path``, opened once per process (again if the file changed on disk)."""
    status = path.stat()
    key = (str(path.resolve()), status.st_mtime_ns, status.st_size)
    if key not in _OPENED:
        _OPENED[key] = ModelLibrary(path)
    return _OPENED[key]


def load_library(model: Model, code_dir: str | Path | None = None) -> ModelLibrary:
    """The compiled library for ``model``: from ``code_dir``, else the one shipped in the package."""
    if code_dir is not None:
        code_dir = Path(code_dir)
        path = code_dir / LIBRARY_NAME
    else:
        path = bundled_library_path()
    if path is None or not path.exists():
        where = str(path) if path else BUNDLED_MODULE
        raise StaleCodeError(
            f"no compiled code for model '{model.name}' at {where}; {regenerate_hint(model, code_dir)}"
        )
    try:
        library = opened_library(path)
    except (OSError, AttributeError, ValueError, KeyError) as error:  # not a library, or not one of ours
        raise StaleCodeError(
            f"{path}: not a usable compiled model library ({str(error).splitlines()[0][:200]}); "
            f"{regenerate_hint(model, code_dir)}"
        ) from None
    if library.model_hash != model.hash:
        raise StaleCodeError(
            f"the compiled code at {path} was generated from model hash {library.model_hash[:12]}…, "
            f"but model '{model.name}' ({model.source}) has hash {model.hash[:12]}…: the code is stale; "
            f"{regenerate_hint(model, code_dir)}"
        )
    return library


def load_parametric_library(code_dir: str | Path | None = None) -> ModelLibrary:
    """The parametric library: from ``code_dir``, else the one shipped in the package.

    It serves every model of the architecture; its model blocks must be named as this runtime
    names the model's numbers (:mod:`servosizer.model.parameters`), else it is stale.
    """
    from ..model.parameters import BRANCH_PARAMETER_NAMES, MASS_PARAMETER_NAMES, POINT_PARAMETER_NAMES

    hint = (
        "reinstall the package (pip install .)"
        if code_dir is None
        else f"run: servosizer generate --parametric --out {shlex.quote(str(code_dir))}"
    )
    path = Path(code_dir) / LIBRARY_NAME if code_dir is not None else bundled_library_path(BUNDLED_PARAMETRIC_MODULE)
    if path is None or not path.exists():
        raise StaleCodeError(f"no parametric compiled code at {path or BUNDLED_PARAMETRIC_MODULE}; {hint}")
    try:
        library = opened_library(path)
    except (OSError, AttributeError, ValueError, KeyError) as error:
        raise StaleCodeError(
            f"{path}: not a usable compiled library ({str(error).splitlines()[0][:200]}); {hint}"
        ) from None
    if not library.parametric:
        raise StaleCodeError(f"{path}: a model's baked code, not the parametric code; {hint}")
    expected = {"points": POINT_PARAMETER_NAMES, "mass": MASS_PARAMETER_NAMES, "branches": BRANCH_PARAMETER_NAMES}
    for function in library.functions.values():
        blocks = dict(function.info.inputs)
        if any(blocks.get(block) != names for block, names in expected.items()):
            raise StaleCodeError(
                f"{path}: {function.info.name} takes other model numbers than this servosizer names; {hint}"
            )
    return library
