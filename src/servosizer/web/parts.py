"""/api/diagrams in parts, as the page asks for it (``Accept: application/x-ndjson``): the diagrams,
checks and selection table of the settled choice first (``plot`` and ``choice``: all the page shows),
then the summary and the selection table's full rows once the candidates tried and the runner-ups
are found. Put together they are the JSON answer of /api/diagrams (``plot`` with ``selection``, and
``summary``; ``choice`` is the part of ``selection`` the choice decides)."""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass
from typing import Any

from servosizer.report.plot_data import diagram_data
from servosizer.report.rows import choice_rows, selection_rows
from servosizer.report.summary import choice_records
from servosizer.runtime import Machine
from servosizer.runtime.library import kernel_threads
from servosizer.sizing.selection import Pin, Sizing, SizingOptions

from . import service
from .memory import Memory, sizing_key
from .requests import SizingRequest

#: The media type of an answer sent in parts, one JSON document a line.
PARTS = "application/x-ndjson"


@dataclass(frozen=True)
class Parts:
    """An answer in two parts: ``first`` computed, ``rest()`` to compute once ``first`` is sent."""

    first: dict[str, Any]
    rest: Callable[[], dict[str, Any]]


def diagram_parts(
    body: SizingRequest,
    documents: service.Documents,
    options: SizingOptions,
    pinned: dict[int, Pin],
    memory: Memory,
) -> Parts:
    """The parts of /api/diagrams' answer for this request (a sizing kept answers both at once)."""
    key = sizing_key(body)
    kept = memory.sizings.kept(key)
    if kept is not None:
        return Parts(
            _first(kept.sizing),
            lambda: _summary_and_rows(kept.sizing, kept.machine, documents),
        )
    # the choice only, decided (the candidates that fail it are found with the runner-ups)
    settled, machine = service.settle(documents, options, pinned, memory.responses, memory.tasks, keep_tried=False)

    def rest() -> dict[str, Any]:
        # computed while the page draws the first part: on one core, the other left to a browser on
        # this machine (the kernels' share of the rest is small; two threads made it no sooner)
        with kernel_threads(1):
            sized = memory.sizings.keep(key, settled.completed(), machine)
        return _summary_and_rows(sized.sizing, machine, documents)

    return Parts(_first(settled.sizing), rest)


def _first(sizing: Sizing) -> dict[str, Any]:
    """The first part: the choice's diagrams and checks, and its rows of the selection table."""
    rows = choice_rows(choice_records(sizing))
    return {"plot": diagram_data(sizing, histories=False), "choice": [row.model_dump() for row in rows]}


def _summary_and_rows(sizing: Sizing, machine: Machine, documents: service.Documents) -> dict[str, Any]:
    record = service.summary_dict(sizing, machine, documents.sources)
    return {"summary": record, "selection": [row.model_dump() for row in selection_rows(record)]}
