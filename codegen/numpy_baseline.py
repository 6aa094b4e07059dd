"""The same SymPy chain lambdified to NumPy: the reference the C is tested against, and a benchmark baseline."""

from __future__ import annotations

import functools
from collections.abc import Callable

import numpy as np
from sympy.printing.numpy import NumPyPrinter

from .functions import FunctionSpec

#: Samples per NumPy pass: keeps every intermediate array in cache-sized pieces.
CHUNK = 16_384


def numpy_source(spec: FunctionSpec) -> str:
    """Python source of ``f(*blocks) -> (N, m)`` evaluating the chain with NumPy."""
    printer = NumPyPrinter({"fully_qualified_modules": True})
    outputs = [expr for _, expr in spec.outputs]
    lines = [f"def {spec.name}({', '.join(f'in{b}' for b in range(len(spec.inputs)))}):"]
    for b, (_, symbols) in enumerate(spec.inputs):
        for k, symbol in enumerate(symbols):
            lines.append(f"    {symbol.name} = in{b}[:, {k}]")
    for symbol, value in sorted(spec.chain.parameters.items(), key=lambda item: item[0].name):
        lines.append(f"    {symbol.name} = {value!r}")
    for symbol, expr in spec.chain.needed(outputs):
        lines.append(f"    {symbol.name} = {printer.doprint(expr)}")
    stacked = ", ".join(f"numpy.broadcast_to({printer.doprint(e)}, in0.shape[:1])" for e in outputs)
    lines.append(f"    return numpy.stack([{stacked}], axis=1)")
    return "\n".join(lines) + "\n"


def numpy_function(spec: FunctionSpec) -> Callable[..., np.ndarray]:
    """Compile the NumPy source; the returned callable works through the samples in chunks."""
    namespace: dict[str, object] = {"numpy": np, "functools": functools}
    exec(compile(numpy_source(spec), f"<numpy:{spec.name}>", "exec"), namespace)
    kernel = namespace[spec.name]

    def evaluate(*blocks: np.ndarray) -> np.ndarray:
        n = blocks[0].shape[0]
        out = np.empty((n, len(spec.outputs)))
        with np.errstate(invalid="ignore", divide="ignore"):
            for start in range(0, n, CHUNK):
                out[start : start + CHUNK] = kernel(*(b[start : start + CHUNK] for b in blocks))
        return out

    return evaluate
