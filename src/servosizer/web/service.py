"""The workbench's computation: a sizing from JSON documents, and the data its page draws.

A request holds the model, task file and catalog as JSON (the TOML tables as objects); a
missing one is the server's default (the files ``servosizer serve`` was started with, read once
at start). Nothing here reads a path a request names, and nothing is written.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass
from typing import Any, TypeVar

from servosizer.io.errors import InputError
from servosizer.io.toml_input import parse_toml, read_toml
from servosizer.model.names import MOTOR_NAMES
from servosizer.model.schema import ModelError, parse_model
from servosizer.motion.task_cache import SampledTasks
from servosizer.motion.task_file import TaskError, parse_tasks
from servosizer.motion.task_motion import TaskMotion, task_motions
from servosizer.report.plot_data import motion_frames
from servosizer.report.summary import Sources, summary_dict
from servosizer.runtime import Machine
from servosizer.runtime.library import load_library
from servosizer.sizing.catalog import DEFAULT_CATALOG, Catalog, CatalogError, parse_catalog
from servosizer.sizing.kinds import transmission_options
from servosizer.sizing.response_cache import ResponseCache
from servosizer.sizing.selection import Pin, Settled, Sizing, SizingOptions, settle_drivetrains

T = TypeVar("T")
#: What a bad request raises: answered 422 with the message and its location.
INPUT_ERRORS = (InputError,)
#: The most work one request may ask for (the command line's limits are larger: a request at these
#: limits takes about 10 s on two cores while a small one is answered beside it): samples in all
#: (the reference duty cycle has 7 134), tasks and moves.
MAX_REQUEST_SAMPLES = 60_000
MAX_REQUEST_TASKS = 16
MAX_REQUEST_MOVES = 256


@dataclass(frozen=True)
class Documents:
    """The three inputs as nested dicts, with the labels their sources go by."""

    model: dict[str, Any]
    task: dict[str, Any]
    catalog: dict[str, Any]
    sources: Sources


def read_documents(model_path: str | None, task_path: str | None, catalog_path: str | None) -> Documents:
    """The server's defaults: the files given at start, or the shipped ones (read once, here)."""
    from importlib import resources

    shipped = resources.files("servosizer.data")

    def document(path: str | None, shipped_name: str, error: type[ValueError], what: str) -> tuple[dict, str]:
        if path is None:
            source = f"{shipped_name} (shipped)"
            return parse_toml(shipped.joinpath(shipped_name).read_text(), source, error), source
        return read_toml(path, error, what), path

    model, model_source = document(model_path, "reference.toml", ModelError, "model file")
    task, task_source = document(task_path, "reference-task.toml", TaskError, "task file")
    catalog, catalog_source = document(catalog_path, DEFAULT_CATALOG, CatalogError, "catalog")
    return Documents(model, task, catalog, Sources(model_source, task_source, catalog_source))


class _LastParsed:
    """Per kind of document, the last one parsed and what it gave, found again by the document object
    itself: a server's default document is one object, read once at start, in every request that
    leaves it out (parsed once); a request's own document is a new object each time, parsed anew.
    Documents are never changed in place."""

    def __init__(self) -> None:
        self._kept: dict[str, tuple[object, str, Any]] = {}

    def get(self, kind: str, document: dict[str, Any], source: str, parse: Callable[[dict[str, Any], str], T]) -> T:
        kept = self._kept.get(kind)
        if kept is not None and kept[0] is document and kept[1] == source:
            return kept[2]
        value = parse(document, source)
        self._kept[kind] = (document, source, value)  # one tuple swapped in: safe between threads
        return value


_PARSED = _LastParsed()


def machine_for(model_data: dict[str, Any], source: str) -> Machine:
    """The machine of a model document, on its compiled code (opened once per process by the runtime)."""

    def machine(data: dict[str, Any], label: str) -> Machine:
        model = parse_model(data, label)
        return Machine(model, load_library(model))

    return _PARSED.get("model", model_data, source, machine)


def catalog_for(catalog_data: dict[str, Any], source: str) -> Catalog:
    """The catalog of a catalog document."""
    return _PARSED.get("catalog", catalog_data, source, parse_catalog)


def size(
    documents: Documents,
    options: SizingOptions | None = None,
    pinned: dict[int, Pin] | None = None,
    cache: ResponseCache | None = None,
    tasks_cache: SampledTasks | None = None,
) -> tuple[Sizing, Machine]:
    """The sizing of the documents, as ``servosizer size`` does it (``pinned``: parts fixed per axis;
    ``cache``: the responses of earlier requests, of which the stretches of the task left unedited are used;
    ``tasks_cache``: the tasks sampled for them, of which those left unedited are used)."""
    settled, machine = settle(documents, options, pinned, cache, tasks_cache)
    return settled.completed(), machine


def settle(
    documents: Documents,
    options: SizingOptions | None = None,
    pinned: dict[int, Pin] | None = None,
    cache: ResponseCache | None = None,
    tasks_cache: SampledTasks | None = None,
    keep_tried: bool = True,
) -> tuple[Settled, Machine]:
    """:func:`size` up to the settled selection and its evaluation: the runner-ups (and, unless
    ``keep_tried``, the candidates tried) follow from :meth:`Settled.completed` (the page's diagrams
    are drawn meanwhile)."""
    machine = machine_for(documents.model, documents.sources.model)
    catalog = catalog_for(documents.catalog, documents.sources.catalog)
    tasks = sampled_tasks(machine, documents, tasks_cache)
    settled = settle_drivetrains(machine, tasks, catalog, options, pinned=pinned, cache=cache, keep_tried=keep_tried)
    return settled, machine


def sampled_tasks(machine: Machine, documents: Documents, cache: SampledTasks | None = None) -> list[TaskMotion]:
    """The request's tasks sampled, within the request's limits of tasks, moves and samples (``cache``:
    tasks sampled before, taken where unedited)."""
    task_file = parse_tasks(documents.task, documents.sources.tasks, max_samples=MAX_REQUEST_SAMPLES)
    specs = task_file.spec.task
    moves = sum(len(task.move) for task in specs)
    for count, limit, what in ((len(specs), MAX_REQUEST_TASKS, "tasks"), (moves, MAX_REQUEST_MOVES, "moves")):
        if count > limit:
            raise TaskError(
                f"{documents.sources.tasks}: {count:,} {what}, more than the {limit:,} one request may hold; "
                "size this task file with the command line",
                file=documents.sources.tasks,
            )
    return task_motions(machine, task_file, MAX_REQUEST_SAMPLES, cache)


def task_frames(documents: Documents, cache: SampledTasks | None = None) -> list[dict[str, Any]]:
    """The manipulator's bodies along each task (the 3D view's frames): the tasks alone, no sizing."""
    machine = machine_for(documents.model, documents.sources.model)
    return motion_frames(machine, sampled_tasks(machine, documents, cache))


def choices(documents: Documents) -> dict[str, dict[str, list[str]]]:
    """Per axis, the motors and the transmissions the page may pin (the catalog's, within the model)."""
    machine = machine_for(documents.model, documents.sources.model)
    catalog = catalog_for(documents.catalog, documents.sources.catalog)
    return {
        name: {
            "motors": [m.name for m in catalog.motors],
            "transmissions": [t.name for t in transmission_options(machine.model, catalog, axis)],
        }
        for axis, name in enumerate(MOTOR_NAMES)
    }


def summary(documents: Documents, options: SizingOptions | None = None) -> dict[str, Any]:
    """The summary.json of ``servosizer size`` for the documents."""
    sizing, machine = size(documents, options)
    return summary_dict(sizing, machine, documents.sources)
