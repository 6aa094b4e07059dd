"""servosizer_codegen: the build step (SymPy derivation, CasADi code generation).

Only this package imports SymPy and CasADi; the runtime needs neither.
"""
