"""Reading TOML input files into pydantic schemas, with errors that name the file and the field."""

from __future__ import annotations

import tomllib
from collections.abc import Callable
from pathlib import Path
from typing import Any, TypeVar

from pydantic import BaseModel, ValidationError

SchemaT = TypeVar("SchemaT", bound=BaseModel)


def read_toml(path: str | Path, error: type[ValueError], what: str) -> dict[str, Any]:
    """Parse a TOML file; unreadable or malformed files raise ``error`` naming the file."""
    source = str(path)
    try:
        text = Path(path).read_text()
    except OSError as exc:
        raise error(f"{source}: cannot read {what}: {exc.strerror}") from None
    return parse_toml(text, source, error)


def parse_toml(text: str, source: str, error: type[ValueError]) -> dict[str, Any]:
    try:
        return tomllib.loads(text)
    except tomllib.TOMLDecodeError as exc:
        raise error(f"{source}: not valid TOML: {exc}") from None


Locator = Callable[[tuple[Any, ...]], str]


def dotted(location: tuple[Any, ...]) -> str:
    return ".".join(str(part) for part in location) or "(top level)"


def format_validation_error(exc: ValidationError, source: str, what: str, locate: Locator = dotted) -> str:
    """One line per failing field, as ``dotted.path: reason`` (``locate`` may name list items better)."""
    lines = [f"{source}: invalid {what}"]
    for item in exc.errors():
        location = locate(tuple(item["loc"]))
        message = item["msg"]
        if item["type"] == "extra_forbidden":
            message = "unknown field"
        elif item["type"] == "missing":
            message = "missing field"
        lines.append(f"  {location}: {message}")
    return "\n".join(lines)


def validate(
    schema: type[SchemaT],
    data: dict[str, Any],
    source: str,
    what: str,
    error: type[ValueError],
    locate: Locator = dotted,
) -> SchemaT:
    """``schema.model_validate(data)``, its failure turned into ``error`` naming file and fields."""
    try:
        return schema.model_validate(data)
    except ValidationError as exc:
        raise error(format_validation_error(exc, source, what, locate)) from None


def list_item_locator(data: dict[str, Any], key: str, name_field: str = "name") -> Locator:
    """A locator that writes ``key[3] 'its name'`` for items of the list ``data[key]``."""

    def locate(location: tuple[Any, ...]) -> str:
        if len(location) >= 2 and location[0] == key and isinstance(location[1], int):
            items = data.get(key)
            name = ""
            if isinstance(items, list) and location[1] < len(items) and isinstance(items[location[1]], dict):
                label = items[location[1]].get(name_field)
                name = f" ({label!r})" if label is not None else ""
            rest = dotted(location[2:])
            return f"{key}[{location[1]}]{name}" + (f".{rest}" if location[2:] else "")
        return dotted(location)

    return locate
