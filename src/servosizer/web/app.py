"""The workbench's HTTP application (FastAPI): the page, its data API and the scripts' sizing API.

Every request carries its whole input (model, task file, catalog as JSON; a missing one is the
server's default), so two browser sessions never see each other's edits: the server keeps no
session state. It serves no file a request names: the page, plotly.js from the installed plotly
package, and computed JSON.
"""

from __future__ import annotations

import asyncio
import io
import json
import zipfile
from importlib import resources
from typing import Any

from fastapi import FastAPI, Request
from fastapi.responses import HTMLResponse, JSONResponse, Response

from servosizer import __version__
from servosizer.io.toml_input import parse_toml
from servosizer.model.names import MOTOR_NAMES
from servosizer.motion.task_file import TaskError
from servosizer.report.bundle import report_files
from servosizer.report.html import figures_js, plotly_js
from servosizer.report.plot_data import motion_frames, plot_data
from servosizer.report.summary import samples_csv
from servosizer.sizing.selection import Pin, SizingOptions

from ..io.errors import InputError
from . import service

#: The largest request body accepted (a task file, a model and a catalog as JSON fit many times).
MAX_BODY_BYTES = 2_000_000
_MEMBERS = ("model", "task", "catalog")


#: The computing endpoints and what each answers (see _run).
COMPUTATIONS = {
    "/api/size": "summary",
    "/api/workbench": "workbench",
    "/api/diagrams": "diagrams",
    "/api/frames": "frames",
    "/api/samples": "samples",
    "/api/report": "report",
}


class RequestError(InputError):
    """A request that cannot be used: not JSON, too large, or an unknown member."""


def _documents(body: Any, defaults: service.Documents) -> service.Documents:
    if not isinstance(body, dict):
        raise RequestError('the request body must be a JSON object {"model": …, "task": …, "catalog": …}')
    unknown = sorted(set(body) - {*_MEMBERS, "options", "pinned"})
    if unknown:
        raise RequestError(f"unknown member(s) {unknown}: the body takes {list(_MEMBERS)}, 'options' and 'pinned'")
    for member in _MEMBERS:
        if member in body and not isinstance(body[member], dict):
            raise RequestError(f"member {member!r} must be a JSON object (the file's TOML tables)")
    sources = defaults.sources
    return service.Documents(
        model=body.get("model", defaults.model),
        task=body.get("task", defaults.task),
        catalog=body.get("catalog", defaults.catalog),
        sources=service.Sources(
            "request: model" if "model" in body else sources.model,
            "request: task" if "task" in body else sources.tasks,
            "request: catalog" if "catalog" in body else sources.catalog,
        ),
    )


def _options(body: dict) -> SizingOptions:
    options = body.get("options") or {}
    if not isinstance(options, dict) or set(options) - {"losses", "inertia_ratio_max"}:
        raise RequestError("'options' takes 'losses' (preload | efficiency) and 'inertia_ratio_max'")
    return SizingOptions(
        inertia_ratio_max=float(options.get("inertia_ratio_max", 10.0)), losses=options.get("losses", "preload")
    )


def _pins(body: dict) -> dict[int, Pin]:
    """``"pinned": {"M1": {"motor": name, "transmission": name}, ...}`` (either part may be left out)."""
    pinned = body.get("pinned") or {}
    if not isinstance(pinned, dict):
        raise RequestError('\'pinned\' must be an object {"M1": {"motor": …, "transmission": …}, …}')
    out = {}
    for axis, pin in pinned.items():
        if axis not in MOTOR_NAMES:
            raise RequestError(f"'pinned': no axis {axis!r} (the axes are {', '.join(MOTOR_NAMES)})")
        if (
            not isinstance(pin, dict)
            or set(pin) - {"motor", "transmission"}
            or not all(isinstance(v, str | None) for v in pin.values())
        ):
            raise RequestError(f"'pinned'.{axis} takes 'motor' and 'transmission', each a name or null")
        out[MOTOR_NAMES.index(axis)] = Pin(pin.get("motor"), pin.get("transmission"))
    return out


async def _body(request: Request) -> Any:
    length = request.headers.get("content-length")
    if length is not None and int(length) > MAX_BODY_BYTES:
        raise RequestError(f"the request body exceeds {MAX_BODY_BYTES} bytes")
    raw = await request.body()
    if len(raw) > MAX_BODY_BYTES:
        raise RequestError(f"the request body exceeds {MAX_BODY_BYTES} bytes")
    if not raw.strip():
        return {}
    try:
        return json.loads(raw)
    except (json.JSONDecodeError, UnicodeDecodeError) as error:
        raise RequestError(f"the request body is not JSON: {error}") from None


def _error(error: InputError, status: int = 422) -> JSONResponse:
    """``{"error": message, "location": {file, entry, field, row}}``: the page places the message by its location."""
    return JSONResponse(error.record(), status_code=status)


def create_app(defaults: service.Documents) -> FastAPI:
    """The application, its defaults read once (the files ``serve`` was given, or the shipped ones)."""
    app = FastAPI(title="servosizer workbench", version=__version__, docs_url=None, redoc_url=None)
    page = resources.files("servosizer.web").joinpath("static/workbench.html").read_text()
    script = resources.files("servosizer.web").joinpath("static/workbench.js").read_text()
    figures = figures_js()
    plotly = plotly_js()
    lock = asyncio.Lock()  # the compiled kernels use every core: one computation at a time

    async def compute(request: Request, what: str) -> Response:
        """Run ``what`` on the request's documents: JSON back, or the file of a download."""
        try:
            body = await _body(request)
            documents = _documents(body, defaults)
            options, pinned = _options(body), _pins(body)
            async with lock:
                result = await asyncio.to_thread(_run, what, documents, options, pinned)
        except RequestError as error:
            return _error(error, 400)
        except service.INPUT_ERRORS as error:
            return _error(error)
        if isinstance(result, Response):
            return result
        return JSONResponse(result)

    @app.get("/", response_class=HTMLResponse)
    async def index() -> str:
        return page

    @app.get("/workbench.js")
    async def workbench_js() -> Response:
        return Response(script, media_type="text/javascript")

    @app.get("/figures.js")
    async def figures_script() -> Response:
        return Response(figures, media_type="text/javascript")

    @app.get("/plotly.min.js")
    async def plotly_min_js() -> Response:
        return Response(plotly, media_type="text/javascript", headers={"Cache-Control": "max-age=86400"})

    @app.get("/api/health")
    async def health() -> dict[str, str]:
        return {"status": "ok", "servosizer_version": __version__}

    choices = service.choices(defaults)

    @app.get("/api/defaults")
    async def default_documents() -> dict[str, Any]:
        return {"model": defaults.model, "task": defaults.task, "catalog": defaults.catalog, "choices": choices}

    def endpoint(what: str):
        async def answer(request: Request) -> Response:
            return await compute(request, what)

        return answer

    for path, what in COMPUTATIONS.items():
        app.add_api_route(path, endpoint(what), methods=["POST"], name=what)

    @app.post("/api/toml")
    async def toml_to_json(request: Request) -> Response:
        """An uploaded TOML file as JSON (the page's upload; validated when it is next sized)."""
        raw = await request.body()
        if len(raw) > MAX_BODY_BYTES:
            return _error(RequestError(f"the upload exceeds {MAX_BODY_BYTES} bytes"), 400)
        try:
            return JSONResponse(parse_toml(raw.decode("utf-8-sig"), "upload", TaskError))
        except TaskError as error:
            return _error(error, 400)
        except UnicodeDecodeError as error:
            return _error(RequestError(f"the upload is not UTF-8 text: {error}", field="upload"), 400)

    return app


def _run(
    what: str, documents: service.Documents, options: SizingOptions, pinned: dict[int, Pin]
) -> dict[str, Any] | Response:
    if what == "frames":  # the tasks alone: no sizing
        return {"frames": service.task_frames(documents)}
    sizing, machine = service.size(documents, options, pinned)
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
