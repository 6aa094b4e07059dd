"""The one base of every input error, and where in the input the error is.

Bad input (a file, an entry, a field, a row, a sample) raises an :class:`InputError` or a
subclass: the command line prints it in one line and exits 1, the web API answers
``{"error": message, "location": {...}}`` with 422. Any other exception is a bug and keeps
its traceback.
"""

from __future__ import annotations

from dataclasses import asdict, dataclass, replace
from typing import Any


@dataclass(frozen=True)
class Location:
    """Where bad input is: the file (or request member), the entry in it, the field, the row or sample."""

    file: str | None = None
    entry: str | None = None
    field: str | None = None
    row: int | None = None

    def record(self) -> dict[str, Any]:
        """The parts that are known, for JSON."""
        return {key: value for key, value in asdict(self).items() if value is not None}


class InputError(ValueError):
    """Input that cannot be used; ``location`` names where (the message names it too, for people)."""

    def __init__(self, message: str, location: Location | None = None, **where: Any) -> None:
        super().__init__(message)
        self.location = replace(location or Location(), **where) if where else (location or Location())

    @property
    def message(self) -> str:
        return str(self.args[0]) if self.args else ""

    def record(self) -> dict[str, Any]:
        """``{"error": message, "location": {file, entry, field, row}}`` (the API's error body)."""
        return {"error": self.message, "location": self.location.record()}


__all__ = ["InputError", "Location"]
