"""A program of named SymPy intermediates with exact time derivatives.

The derivation never builds one expanded formula: every step is an
assignment ``name = expression`` in terms of inputs, model parameters and
earlier names. Time derivatives are taken by the chain rule through the
assignments (forward mode), so each derivative is again a short named
expression. CasADi later eliminates common subexpressions and takes the
Jacobians.
"""

from __future__ import annotations

from collections.abc import Iterable, Sequence

import sympy as sp


def _by_name(symbols: Iterable[sp.Symbol]) -> list[sp.Symbol]:
    return sorted(symbols, key=lambda s: s.name)


class Chain:
    """An ordered list of assignments with inputs, parameters and derivatives."""

    def __init__(self, parametric: bool = False) -> None:
        self.parametric = parametric  # the model's numbers become inputs of the code (see functions.py)
        self.assignments: list[tuple[sp.Symbol, sp.Expr]] = []
        self.inputs: list[sp.Symbol] = []
        self.parameters: dict[sp.Symbol, float] = {}
        self._definition: dict[sp.Symbol, sp.Expr] = {}
        self._derivative: dict[sp.Symbol, sp.Expr] = {}
        self._names: set[str] = set()

    # -- declaration -------------------------------------------------------
    def _new_symbol(self, name: str) -> sp.Symbol:
        base, k = name, 1
        while name in self._names:
            k += 1
            name = f"{base}_{k}"
        self._names.add(name)
        return sp.Symbol(name, real=True)

    def input(self, name: str) -> sp.Symbol:
        """Declare an input; give it a derivative with :meth:`set_derivative`."""
        symbol = self._new_symbol(name)
        self.inputs.append(symbol)
        return symbol

    def inputs_vector(self, names: Sequence[str]) -> sp.Matrix:
        return sp.Matrix([self.input(n) for n in names])

    def motion_inputs(
        self, names: Sequence[str], rate_prefix: str, acceleration_prefix: str
    ) -> tuple[sp.Matrix, sp.Matrix, sp.Matrix]:
        """Inputs x, their rates and accelerations (named ``<prefix>_<name>``), linked as time derivatives."""
        x = self.inputs_vector(names)
        xd = self.inputs_vector([f"{rate_prefix}_{n}" for n in names])
        xdd = self.inputs_vector([f"{acceleration_prefix}_{n}" for n in names])
        for i in range(len(names)):
            self.set_derivative(x[i], xd[i])
            self.set_derivative(xd[i], xdd[i])
        return x, xd, xdd

    def parameter(self, name: str, value: float) -> sp.Symbol:
        """A model number: a symbol in the derivation, a constant in the baked code, an input in the
        parametric code. A name declared again (the three cylinders' inertia) is the same symbol."""
        for symbol, known in self.parameters.items():
            if symbol.name == name:
                if known != float(value):
                    raise ValueError(f"model number {name} declared twice with values {known} and {value}")
                return symbol
        symbol = self._new_symbol(name)
        self.parameters[symbol] = float(value)
        return symbol

    def parameter_vector(self, name: str, values: Sequence[float]) -> sp.Matrix:
        return sp.Matrix([self.parameter(f"{name}_{axis}", v) for axis, v in zip("xyz", values, strict=True)])

    def set_derivative(self, symbol: sp.Symbol, derivative: sp.Expr) -> None:
        self._derivative[symbol] = sp.sympify(derivative)

    # -- assignments -------------------------------------------------------
    def let(self, name: str, expr: sp.Expr) -> sp.Expr:
        """Assign ``expr`` to a new named intermediate (numbers and bare symbols pass through)."""
        expr = sp.sympify(expr)
        if expr.is_Number or expr.is_Symbol:
            return expr
        symbol = self._new_symbol(name)
        self.assignments.append((symbol, expr))
        self._definition[symbol] = expr
        return symbol

    def let_matrix(self, name: str, matrix: sp.Matrix) -> sp.Matrix:
        rows, cols = matrix.shape
        if cols == 1:
            return sp.Matrix([self.let(f"{name}_{i}", matrix[i]) for i in range(rows)])
        return sp.Matrix(rows, cols, lambda i, j: self.let(f"{name}_{i}{j}", matrix[i, j]))

    # -- differentiation ---------------------------------------------------
    def dt(self, expr: sp.Expr | sp.Matrix) -> sp.Expr | sp.Matrix:
        """Total time derivative, through the assignments."""
        if isinstance(expr, sp.MatrixBase):
            return expr.applyfunc(self.dt)
        expr = sp.sympify(expr)
        total = sp.Integer(0)
        for symbol in _by_name(expr.free_symbols):
            rate = self._rate(symbol)
            if rate != 0:
                total += sp.diff(expr, symbol) * rate
        return total

    def _rate(self, symbol: sp.Symbol) -> sp.Expr:
        if symbol in self._derivative:
            return self._derivative[symbol]
        if symbol in self.parameters:
            return sp.Integer(0)
        if symbol in self._definition:
            rate = self.let(f"d_{symbol.name}", self.dt(self._definition[symbol]))
            self._derivative[symbol] = rate
            return rate
        raise KeyError(f"input {symbol} has no time derivative")

    # -- inspection ----------------------------------------------------------
    def needed(self, outputs: Iterable[sp.Expr]) -> list[tuple[sp.Symbol, sp.Expr]]:
        """The assignments that the outputs depend on, in program order."""
        wanted: set[sp.Symbol] = set()
        stack = [s for e in outputs for s in sp.sympify(e).free_symbols]
        while stack:
            symbol = stack.pop()
            if symbol in wanted or symbol not in self._definition:
                continue
            wanted.add(symbol)
            stack.extend(self._definition[symbol].free_symbols)
        return [(s, e) for s, e in self.assignments if s in wanted]


def rot_x(c: sp.Expr, s: sp.Expr) -> sp.Matrix:
    return sp.Matrix([[1, 0, 0], [0, c, -s], [0, s, c]])


def rot_y(c: sp.Expr, s: sp.Expr) -> sp.Matrix:
    return sp.Matrix([[c, 0, s], [0, 1, 0], [-s, 0, c]])


def rot_z(c: sp.Expr, s: sp.Expr) -> sp.Matrix:
    return sp.Matrix([[c, -s, 0], [s, c, 0], [0, 0, 1]])
