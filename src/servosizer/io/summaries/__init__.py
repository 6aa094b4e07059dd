"""The results the commands write as summary.json, as typed models with a published JSON Schema.

Every summary is built as one of these models and written by :func:`summary_json`, the one
JSON writer; ``docs/schema/`` holds their schemas (``servosizer schema`` writes them, and
``servosizer schema --check`` fails when they are stale).
"""

from __future__ import annotations

import json
from typing import Any

from pydantic import BaseModel

from .common import DriveRecord, ModelRecord, PartRecord, SourceRecord
from .sizing import AxisRecord, CheckRecord, DrivetrainRecord, SizingSummary
from .studies import BatchSummary, OptimizationSummary, SimulationSummary, SweepSummary

#: The published schemas: file name in docs/schema/ -> model.
SCHEMAS: dict[str, type[BaseModel]] = {
    "sizing-summary.json": SizingSummary,
    "simulation-summary.json": SimulationSummary,
    "simulation-batch-summary.json": BatchSummary,
    "optimization-summary.json": OptimizationSummary,
    "sweep-summary.json": SweepSummary,
}


def _plain(value: Any) -> Any:
    """numpy scalars and arrays as JSON numbers and lists; anything else JSON lacks is a bug, refused."""
    tolist = getattr(value, "tolist", None)
    if callable(tolist):
        return tolist()
    raise TypeError(f"a summary holds a {type(value).__name__}, which JSON cannot hold")


#: The summaries whose every field is typed (no free-form ``dict[str, Any]``): validated as they are
#: built, every number finite (Record: ``allow_inf_nan=False``), so pydantic's JSON mode dumps them as
#: they are (a test keeps the list true).
TYPED_SUMMARIES: tuple[type[BaseModel], ...] = (SizingSummary,)


def summary_record(summary: BaseModel) -> dict[str, Any]:
    """The summary as plain JSON data: the keys that were set (a key absent by design stays absent).

    A typed summary is dumped by pydantic's JSON mode (a quarter of the time); one with free-form
    fields goes through the standard encoder, which refuses a NaN in them and holds numpy values.
    """
    if type(summary) in TYPED_SUMMARIES:
        return summary.model_dump(mode="json", exclude_unset=True)
    return json.loads(json.dumps(summary.model_dump(exclude_unset=True), allow_nan=False, default=_plain))


def summary_json(summary: BaseModel | dict[str, Any]) -> bytes:
    """summary.json's bytes: indented, no NaN (an unbounded figure is null), newline-terminated."""
    data = summary.model_dump(exclude_unset=True) if isinstance(summary, BaseModel) else summary
    return (json.dumps(data, indent=2, allow_nan=False, default=_plain) + "\n").encode()


def schema_text(model: type[BaseModel]) -> str:
    """A model's JSON Schema as the committed file has it."""
    return json.dumps(model.model_json_schema(mode="serialization"), indent=2, sort_keys=True) + "\n"


__all__ = [
    "SCHEMAS",
    "TYPED_SUMMARIES",
    "AxisRecord",
    "BatchSummary",
    "CheckRecord",
    "DriveRecord",
    "DrivetrainRecord",
    "ModelRecord",
    "OptimizationSummary",
    "PartRecord",
    "SimulationSummary",
    "SizingSummary",
    "SourceRecord",
    "SweepSummary",
    "schema_text",
    "summary_json",
    "summary_record",
]
