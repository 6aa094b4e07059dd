"""Drive-train catalogs: the file format, its validation and lookups.

A catalog is a TOML file with a ``[catalog]`` table and ``[[motor]]``, ``[[amplifier]]``,
``[[screw]]``, ``[[gearhead]]`` and ``[[resistor]]`` tables (only motors are required; the
format is ``docs/catalog-format.md``). The shipped default is ``data/catalog.toml``, real
parts with their sources; ``data/motors-representative.toml`` is an example of the format.
"""

from __future__ import annotations

from importlib import resources
from pathlib import Path

from pydantic import Field, model_validator

from ..io.errors import InputError
from ..io.toml_input import StrictModel, item_locator, parse_toml, read_toml, validate
from .parts import Amplifier, Gearhead, Motor, Resistor, Screw

#: The shipped default catalog (real parts) and the example of the format.
DEFAULT_CATALOG = "catalog.toml"
EXAMPLE_CATALOG = "motors-representative.toml"


class CatalogError(InputError):
    """A catalog file that cannot be used, naming the file, the entry and the field."""


class CatalogMeta(StrictModel):
    name: str = Field(min_length=1)
    description: str = ""


class CatalogSpec(StrictModel):
    catalog: CatalogMeta
    motor: list[Motor] = Field(min_length=1)
    amplifier: list[Amplifier] = Field(default_factory=list)
    screw: list[Screw] = Field(default_factory=list)
    gearhead: list[Gearhead] = Field(default_factory=list)
    resistor: list[Resistor] = Field(default_factory=list)

    @model_validator(mode="after")
    def _unique(self) -> CatalogSpec:
        for family in ("motor", "amplifier", "screw", "gearhead", "resistor"):
            seen: set[str] = set()
            for k, part in enumerate(getattr(self, family)):
                if part.name in seen:
                    raise ValueError(f"{family}[{k}]: name {part.name!r} appears twice")
                seen.add(part.name)
        motors = {m.name for m in self.motor}
        for k, amplifier in enumerate(self.amplifier):
            unknown = [name for name in amplifier.motors if name not in motors]
            if unknown:
                raise ValueError(f"amplifier[{k}] ({amplifier.name!r}).motors: no motor named {unknown[0]!r}")
        return self


class Catalog:
    """Parts ordered from the smallest, by each family's documented order (``sort_key``)."""

    def __init__(self, spec: CatalogSpec, source: str) -> None:
        self.name = spec.catalog.name
        self.description = spec.catalog.description
        self.source = source
        self.motors: tuple[Motor, ...] = tuple(sorted(spec.motor, key=Motor.sort_key))
        self.amplifiers: tuple[Amplifier, ...] = tuple(sorted(spec.amplifier, key=Amplifier.sort_key))
        self.screws: tuple[Screw, ...] = tuple(sorted(spec.screw, key=Screw.sort_key))
        self.gearheads: tuple[Gearhead, ...] = tuple(sorted(spec.gearhead, key=Gearhead.sort_key))
        self.resistors: tuple[Resistor, ...] = tuple(sorted(spec.resistor, key=Resistor.sort_key))

    def __getitem__(self, name: str) -> Motor:
        for motor in self.motors:
            if motor.name == name:
                return motor
        raise KeyError(f"no motor {name!r} in catalog {self.name!r}")

    def __len__(self) -> int:
        return len(self.motors)

    def amplifiers_for(self, motor: Motor) -> tuple[Amplifier, ...]:
        """The amplifiers its vendor pairs with ``motor``, smallest first."""
        return tuple(a for a in self.amplifiers if motor.name in a.motors)

    def counts(self) -> dict[str, int]:
        return {
            "motors": len(self.motors),
            "amplifiers": len(self.amplifiers),
            "screws": len(self.screws),
            "gearheads": len(self.gearheads),
            "resistors": len(self.resistors),
        }


def parse_catalog(data: dict, source: str) -> Catalog:
    """Validate a catalog given as a nested dict (as read from TOML); errors name the entry."""
    return Catalog(validate(CatalogSpec, data, source, "catalog", CatalogError, item_locator(data)), source)


def shipped_catalog_text(name: str = DEFAULT_CATALOG) -> str:
    return resources.files("servosizer.data").joinpath(name).read_text()


def load_catalog(path: str | Path | None = None) -> Catalog:
    """A catalog file, or the shipped default (``None``)."""
    if path is None:
        source = f"{DEFAULT_CATALOG} (shipped)"
        return parse_catalog(parse_toml(shipped_catalog_text(), source, CatalogError), source)
    return parse_catalog(read_toml(path, CatalogError, "catalog"), str(path))
