"""What every catalog entry has: a unique name, its maker, its source; and the kinds of part a
transmission can be.

Each part carries its ``source`` (document title, address, page). A figure its source does not
publish is absent (``None``), and the check that needs it says so. Speeds are in rpm and inertias
in kg·m², as the entries give them.
"""

from __future__ import annotations

import hashlib
from functools import cached_property
from typing import TYPE_CHECKING, Annotated, Any, ClassVar

from pydantic import Field

from ...io.toml_input import StrictModel

if TYPE_CHECKING:
    from ...model import Model
    from ..transmission import Transmission

Positive = Annotated[float, Field(gt=0.0)]
Fraction = Annotated[float, Field(gt=0.0, le=1.0)]
Curve = Annotated[
    list[Annotated[list[float], Field(min_length=2, max_length=2)]],
    Field(min_length=2),
]


class Source(StrictModel):
    """Where an entry's figures come from."""

    title: str = Field(pattern=r"\S", description="the document's title (not blank)")
    address: str = ""
    page: str = ""

    def cite(self) -> str:
        """One line: title, page, address."""
        return ", ".join(part for part in (self.title, self.page, self.address) if part)


class Part(StrictModel):
    """What every catalog entry has: a unique name, its maker and its source."""

    name: str = Field(min_length=1)
    vendor: str = ""
    series: str = ""
    source: Source | Annotated[str, Field(pattern=r"\S")] = Field(
        description="a table {title, address, page}, or a short text (not blank: an entry without a source is refused)"
    )
    price: Positive | None = Field(default=None, description="in the catalog's currency, where published")
    notes: str = Field(default="", description="conditions, conversions and derived figures")

    @property
    def citation(self) -> str:
        return self.source if isinstance(self.source, str) else self.source.cite()

    @cached_property
    def digest(self) -> bytes:
        """Every figure of the entry, hashed: a check's result kept for it is found by it (made once)."""
        return hashlib.blake2b(f"{type(self).__name__}:{self.model_dump_json()}".encode(), digest_size=16).digest()

    @property
    def representative(self) -> bool:
        """True for an example entry that is no vendor's data."""
        return self.citation.lower().startswith("representative")


class TransmissionPart(Part):
    """A catalog part between a motor and its axis (a ball screw, a gearhead): what it does to the
    axis's drive parameters (:meth:`fit`), its checks (declared with ``part`` = its class) and its
    bill-of-materials figures (:meth:`figures`)."""

    #: Its catalog family: the TOML table, the key in summary.json's drive train.
    family: ClassVar[str]
    #: The kind of part, as a bill of materials says it.
    label: ClassVar[str]
    #: The axes (0..5) it may drive, and what the other axes are called.
    axes: ClassVar[tuple[int, ...]]
    elsewhere: ClassVar[str]

    @classmethod
    def absent_reason(cls, axis: int) -> str:
        """Why its checks are not made on ``axis``."""
        if axis not in cls.axes:
            return f"{cls.elsewhere} has no {cls.family}"
        return f"no catalog {cls.family}: the model's own drive"

    def allowed(self, model: Model) -> bool:
        """Whether the model's drive ranges admit it."""
        raise NotImplementedError

    def fit(self, model: Model, axis: int) -> Transmission:
        """The part on ``axis``: its lead or reduction, its inertia on the motor shaft, its friction."""
        raise NotImplementedError

    def figures(self, transmission: Transmission) -> dict[str, Any]:
        """The figures of its bill-of-materials line."""
        raise NotImplementedError

    def sort_key(self) -> tuple:
        raise NotImplementedError
