"""servosizer: servomotor sizing for a serial-parallel manipulator.

The public API (``docs/api.md``): :class:`Machine` (the compiled kinematics and dynamics, their
Jacobians), :func:`size` (the drive trains for the tasks), :func:`simulate` (the closed loop),
their typed results, and :class:`InputError`, the base of every input error. They are imported
when first used, so that the command line loads only what its command needs.
"""

from __future__ import annotations

from typing import Any

__version__ = "0.1.0"

#: The public names and the modules they come from.
_PUBLIC = {
    "Machine": "servosizer.runtime",
    "DynamicsOptions": "servosizer.runtime",
    "DriveParameters": "servosizer.runtime",
    "Friction": "servosizer.runtime",
    "size": "servosizer.api",
    "simulate": "servosizer.api",
    "SizingResult": "servosizer.api",
    "SimulationRun": "servosizer.api",
    "InputError": "servosizer.io.errors",
    "Location": "servosizer.io.errors",
}


def __getattr__(name: str) -> Any:
    if name in _PUBLIC:
        import importlib

        return getattr(importlib.import_module(_PUBLIC[name]), name)
    raise AttributeError(f"module 'servosizer' has no attribute {name!r}")


def __dir__() -> list[str]:
    return sorted([*globals(), *_PUBLIC])


__all__ = [
    "DriveParameters",
    "DynamicsOptions",
    "Friction",
    "InputError",
    "Location",
    "Machine",
    "SimulationRun",
    "SizingResult",
    "__version__",
    "simulate",
    "size",
]
