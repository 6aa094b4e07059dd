"""The workbench's HTTP application (FastAPI): the page, its data API and the scripts' sizing API.

Every request carries its whole input (model, task file, catalog as JSON; a missing one is the
server's default), so two browser sessions never see each other's edits: the server keeps no
session state. It serves no file a request names: the page, plotly.js from the installed plotly
package, and computed JSON.
"""

from __future__ import annotations

import asyncio
import datetime
import gc
import io
import json
import math
import zipfile
from collections.abc import AsyncIterator
from importlib import resources
from typing import Annotated, Any

import orjson
from fastapi import Body, FastAPI, Request
from fastapi.exception_handlers import http_exception_handler
from fastapi.exceptions import RequestValidationError
from fastapi.openapi.utils import get_openapi
from fastapi.responses import HTMLResponse, JSONResponse, Response, StreamingResponse
from pydantic import BaseModel, Field
from starlette.exceptions import HTTPException as StarletteHTTPException

from servosizer import __version__
from servosizer.io.summaries import SizingSummary
from servosizer.io.toml_input import leaves, parse_toml
from servosizer.model.names import MOTOR_NAMES
from servosizer.motion.task_cache import SampledTasks
from servosizer.motion.task_file import TaskError
from servosizer.report.bundle import report_files
from servosizer.report.html import figures_js, plotly_js
from servosizer.report.plot_data import motion_frames, plot_data
from servosizer.report.summary import samples_csv
from servosizer.sizing.response_cache import ResponseCache
from servosizer.sizing.selection import Pin, SizingOptions

from ..io.errors import InputError
from . import service
from .limits import BodyLimit
from .memory import Memory, sizing_key
from .parts import PARTS, Parts, diagram_parts
from .requests import OptionsRequest, RequestError, SimulationRequest, SizingRequest, request_error
from .simulation import RecentSizings, simulation_answer

#: The computing endpoints and what each answers (see _run).
COMPUTATIONS = {
    "/api/size": "summary",
    "/api/workbench": "workbench",
    "/api/diagrams": "diagrams",
    "/api/frames": "frames",
    "/api/samples": "samples",
    "/api/report": "report",
    "/api/simulate": "simulation",
}


def _documents(request: SizingRequest, defaults: service.Documents) -> service.Documents:
    sources = defaults.sources
    return service.Documents(
        model=request.model if request.model is not None else defaults.model,
        task=request.task if request.task is not None else defaults.task,
        catalog=request.catalog if request.catalog is not None else defaults.catalog,
        sources=service.Sources(
            "request: model" if request.model is not None else sources.model,
            "request: task" if request.task is not None else sources.tasks,
            "request: catalog" if request.catalog is not None else sources.catalog,
        ),
    )


def _options(request: SizingRequest) -> SizingOptions:
    options = request.options or OptionsRequest()
    return SizingOptions(inertia_ratio_max=options.inertia_ratio_max, losses=options.losses)


def _pins(request: SizingRequest) -> dict[int, Pin]:
    """``"pinned": {"M1": {"motor": name, "transmission": name}, ...}`` (either part may be left out)."""
    return {MOTOR_NAMES.index(axis): Pin(pin.motor, pin.transmission) for axis, pin in (request.pinned or {}).items()}


def _schema_ref(name: str) -> dict[str, str]:
    return {"$ref": f"#/components/schemas/{name}"}


def _documented(what: str) -> dict[str, Any]:
    """A computing endpoint's answers, for /openapi.json (its body is the :class:`SizingRequest` parameter)."""
    answer = {"application/json": {"schema": _schema_ref("SizingSummary")}} if what == "summary" else {}
    if what == "diagrams":  # asked for with Accept: application/x-ndjson, the answer in parts
        answer = {
            "application/json": {"schema": {"type": "object", "required": ["summary", "plot"]}},
            PARTS: {
                "schema": {"type": "string"},
                "example": '{"plot": {...}, "choice": [...]}\n{"summary": {...}, "selection": [...]}\n',
            },
        }
    error = {"application/json": {"schema": _schema_ref("ErrorAnswer")}}
    return {
        "responses": {
            "200": {"description": f"the {what}", **({"content": answer} if answer else {})},
            "400": {"description": "a request that cannot be used", "content": error},
            "422": {"description": "input that cannot be sized, named by its location", "content": error},
        },
    }


class ErrorAnswer(BaseModel):
    """What a refused request answers: the message and where the bad input is."""

    error: str
    location: dict[str, str | int] = Field(description="file, entry, field, row: the parts that are known")


def _openapi(app: FastAPI) -> dict[str, Any]:
    """The OpenAPI document with the request, the sizing summary and the error answer as components."""
    if app.openapi_schema is None:
        schema = get_openapi(title=app.title, version=app.version, routes=app.routes)
        components = schema.setdefault("components", {}).setdefault("schemas", {})
        for model in (SizingSummary, ErrorAnswer):
            definition = model.model_json_schema(ref_template="#/components/schemas/{model}")
            components.update(definition.pop("$defs", {}))
            components[model.__name__] = definition
        app.openapi_schema = schema
    return app.openapi_schema


async def _refused_request(request: Request, error: RequestValidationError) -> JSONResponse:
    """A body that is not JSON or not a :class:`SizingRequest`, answered 400 naming the member."""
    return _error(request_error(error.errors()), 400)


async def _unparsable_body(request: Request, error: StarletteHTTPException) -> Response:
    """FastAPI's own refusal of a body its JSON reader gives up on, answered 400 as every refusal is."""
    if error.status_code != 400 or error.detail != "There was an error parsing the body":
        return await http_exception_handler(request, error)
    try:
        json.loads(await request.body())
        reason = "it cannot be read"
    except RecursionError:
        reason = "it is nested too deeply"
    except ValueError as parse_error:  # e.g. an integer of thousands of digits
        reason = str(parse_error).split(";")[0]
    return _error(RequestError(f"the request body is not JSON this server reads: {reason}", file="request"), 400)


#: How many computations run at once (each in a thread; the compiled kernels share the cores).
COMPUTING_SLOTS = 2


def _error(error: InputError, status: int = 422) -> JSONResponse:
    """``{"error": message, "location": {file, entry, field, row}}``: the page places the message by its location."""
    return JSONResponse(error.record(), status_code=status)


def _add_page(app: FastAPI) -> None:
    """The page and its scripts, read once from the package: no path a request names is read."""
    page = resources.files("servosizer.web").joinpath("static/workbench.html").read_text()
    static = resources.files("servosizer.web").joinpath("static")
    script = static.joinpath("workbench.js").read_text()
    modules = {
        entry.name.removesuffix(".js"): entry.read_text()
        for entry in static.joinpath("js").iterdir()
        if entry.name.endswith(".js")
    }
    figures = figures_js()
    plotly = plotly_js()

    @app.get("/", response_class=HTMLResponse)
    async def index() -> str:
        return page

    @app.get("/workbench.js")
    async def workbench_js() -> Response:
        return Response(script, media_type="text/javascript")

    @app.get("/js/{name}.js")
    async def workbench_module(name: str) -> Response:
        """One of the page's modules (by view), from the package: no path a request names is read."""
        if name not in modules:
            return Response(status_code=404)
        return Response(modules[name], media_type="text/javascript")

    @app.get("/figures.js")
    async def figures_script() -> Response:
        return Response(figures, media_type="text/javascript")

    @app.get("/plotly.min.js")
    async def plotly_min_js() -> Response:
        return Response(plotly, media_type="text/javascript", headers={"Cache-Control": "max-age=86400"})


def create_app(defaults: service.Documents) -> FastAPI:
    """The application, its defaults read once (the files ``serve`` was given, or the shipped ones)."""
    app = FastAPI(title="servosizer workbench", version=__version__, docs_url="/docs", redoc_url=None)
    app.openapi = lambda: _openapi(app)  # type: ignore[method-assign]
    app.add_middleware(BodyLimit)
    app.add_exception_handler(RequestValidationError, _refused_request)  # type: ignore[arg-type]
    app.add_exception_handler(StarletteHTTPException, _unparsable_body)  # type: ignore[arg-type]
    _add_page(app)
    # Computations run in threads, COMPUTING_SLOTS at once: a request at the limits (service's
    # MAX_REQUEST_*) holds one slot and a small request is computed beside it, not behind it.
    slots = asyncio.Semaphore(COMPUTING_SLOTS)
    # The responses of the tasks' stretches (rest to rest) already evaluated: an edit of one move
    # evaluates that move again, a repeated request nothing (the answers are those without it); and
    # the last sizings, which a gain edit of the simulation view simulates again without sizing.
    memory = Memory(ResponseCache(), RecentSizings(), SampledTasks())

    async def compute(body: SizingRequest | None, what: str) -> Response:
        """Run ``what`` on the request's documents: JSON back, or the file of a download."""
        body = body or SizingRequest()
        try:
            documents = _documents(body, defaults)
            options, pinned = _options(body), _pins(body)
            async with slots:
                result = await asyncio.to_thread(_run, what, body, documents, options, pinned, memory)
        except RequestError as error:
            return _error(error, 400)
        except service.INPUT_ERRORS as error:
            return _error(error)
        if isinstance(result, Response):
            return result
        if isinstance(result, Parts):
            return StreamingResponse(parts(result), media_type=PARTS)
        return _Answer(result)

    async def parts(answer: Parts) -> AsyncIterator[bytes]:
        """The parts of an answer, a line each; an input error found after the first is the last line.
        The rest is computed once the first is sent (a thread started sooner would share the
        interpreter's lock with the first's encoding and sending)."""
        yield orjson.dumps(answer.first, option=orjson.OPT_NON_STR_KEYS) + b"\n"
        try:
            async with slots:
                rest = await asyncio.to_thread(answer.rest)
        except service.INPUT_ERRORS as error:
            rest = error.record()
        yield orjson.dumps(rest, option=orjson.OPT_NON_STR_KEYS) + b"\n"

    @app.get("/api/health")
    async def health() -> dict[str, str]:
        return {"status": "ok", "servosizer_version": __version__}

    choices = service.choices(defaults)

    @app.get("/api/defaults")
    async def default_documents() -> dict[str, Any]:
        return {"model": defaults.model, "task": defaults.task, "catalog": defaults.catalog, "choices": choices}

    def endpoint(what: str):
        async def answer(request: Request, body: Annotated[SizingRequest | None, Body()] = None) -> Response:
            if what == "diagrams" and PARTS in request.headers.get("accept", ""):
                return await compute(body, "diagram parts")  # the page's: see web/parts.py
            return await compute(body, what)

        return answer

    for path, what in COMPUTATIONS.items():
        app.add_api_route(path, endpoint(what), methods=["POST"], name=what, openapi_extra=_documented(what))

    @app.post("/api/toml")
    async def toml_to_json(request: Request) -> Response:
        """An uploaded TOML file as JSON (the page's upload; validated when it is next sized)."""
        raw = await request.body()  # at most MAX_BODY_BYTES: BodyLimit refuses more, unread
        try:
            return JSONResponse(_json_values(parse_toml(raw.decode("utf-8-sig"), "upload", TaskError)))
        except (TaskError, RequestError) as error:
            return _error(error, 400)
        except UnicodeDecodeError as error:
            return _error(RequestError(f"the upload is not UTF-8 text: {error}", field="upload"), 400)

    return app


def settle_collector() -> None:
    """Tune the cyclic garbage collector for a server that has started (call it once, before serving).

    What exists now (the modules, the compiled library, the defaults) lives as long as the server:
    it is frozen out of the collector's passes, which otherwise walk it on every full collection
    (about 17 ms of a sizing request). A sizing makes some hundred thousand short-lived objects
    (check results, candidates): at the default threshold (700) the youngest generation is
    collected ~30 times a request (15-20 ms measured), at 50 000 about once (under 1 ms); the few
    cycles wait a little longer.
    """
    gc.collect()
    gc.freeze()
    gc.set_threshold(50_000, 20, 10)


def _json_values(data: dict[str, Any]) -> dict[str, Any]:
    """An upload's tables as JSON holds them: a NaN, an infinity or a TOML date has no JSON form and no
    place in servosizer's inputs, and is refused naming its key."""
    for path, value in leaves(data):
        if isinstance(value, float) and not math.isfinite(value):
            problem = f"is {value}: every number must be finite"
        elif isinstance(value, datetime.date | datetime.time):
            problem = f"is a date or time ({value}), which no input of servosizer takes"
        else:
            continue
        where = ".".join(str(part) for part in path)
        raise RequestError(f"upload: {where} {problem}", file="upload", field=where)
    return data


class _Answer(JSONResponse):
    """A computed answer as JSON, encoded by orjson: the diagrams' half megabyte in 1.5 ms against the
    standard encoder's 15 ms. Every number in an answer is finite (the summary's are checked)."""

    def render(self, content: Any) -> bytes:
        return orjson.dumps(content, option=orjson.OPT_NON_STR_KEYS)


def _run(
    what: str,
    body: SizingRequest,
    documents: service.Documents,
    options: SizingOptions,
    pinned: dict[int, Pin],
    memory: Memory,
) -> dict[str, Any] | Response | Parts:
    if what == "frames":  # the tasks alone: no sizing
        return {"frames": service.task_frames(documents, memory.tasks)}
    if what == "diagram parts":
        return diagram_parts(body, documents, options, pinned, memory)
    # The sizing of these documents, options and pins: the last few are kept (a simulation after the
    # diagrams, a gain edit, a download of what is on screen size nothing again).
    key = sizing_key(body)
    sized = memory.sizings.get(key, lambda: service.size(documents, options, pinned, memory.responses, memory.tasks))
    if what == "simulation":
        return simulation_answer(sized, documents, body.simulation or SimulationRequest())
    sizing, machine = sized.sizing, sized.machine
    if what == "samples":
        return Response(samples_csv(sizing), media_type="text/csv")
    if what == "report":
        files, _ = report_files(sizing, machine, documents.sources)
        buffer = io.BytesIO()
        with zipfile.ZipFile(buffer, "w", zipfile.ZIP_DEFLATED) as archive:
            for name, data in sorted(files.items()):
                archive.writestr(f"servosizer-report/{name}", data)
        return Response(buffer.getvalue(), media_type="application/zip")
    record = service.summary_dict(sizing, machine, documents.sources)
    if what == "summary":
        return record
    answer = {"summary": record, "plot": plot_data(sizing, record, histories=False)}
    if what == "workbench":
        answer["frames"] = motion_frames(machine, [d.task for d in sizing.dynamics])
    return answer
