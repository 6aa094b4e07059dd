"""``servosizer serve``: the sizing workbench in the browser (local by default)."""

from __future__ import annotations

import ipaddress
import socket

import click

from .common import fail
from .options import catalog_option, model_option, task_option


def is_local(host: str) -> bool:
    """True for a loopback address or ``localhost``."""
    if host == "localhost":
        return True
    try:
        return ipaddress.ip_address(host).is_loopback
    except ValueError:
        return False


@click.command()
@model_option
@task_option("Task file the page starts from (default: the shipped reference duty cycle).")
@catalog_option("Drive-train catalog (default: the shipped catalog of real parts).")
@click.option("--host", default="127.0.0.1", show_default=True, help="Address to bind; a non-local one warns.")
@click.option("--port", default=8050, show_default=True, type=click.IntRange(1, 65535), help="Port to listen on.")
def serve(model_path: str | None, task_path: str | None, catalog_path: str | None, host: str, port: int) -> None:
    """Serve the sizing workbench: edit the motion or the drive, watch the torque-speed diagrams and the checks.

    The page's JSON API: GET /api/health, POST /api/size (the body {"model", "task", "catalog"}, each
    optional, the files' TOML tables as JSON; the answer is size's summary.json), see docs/workbench.md.
    The files given here are read once, at start; the server reads no other path and writes nothing.
    """
    import uvicorn

    from servosizer.web.app import create_app, settle_collector
    from servosizer.web.service import read_documents, summary

    _check_address(host, port)
    defaults = read_documents(model_path, task_path, catalog_path)
    summary(defaults)  # refuse bad files now, before the page can ask for them (and warm the code)
    if not is_local(host):
        click.echo(
            f"warning: serving on {host}, reachable from other machines: the workbench has no authentication",
            err=True,
        )
    click.echo(f"servosizer workbench on http://{host}:{port}/ (Ctrl-C to stop)")
    app = create_app(defaults)
    settle_collector()
    uvicorn.run(app, host=host, port=port, log_level="warning")


def _check_address(host: str, port: int) -> None:
    """Refuse, before anything is printed, an address that does not resolve or cannot be bound."""
    try:
        family, kind, protocol, _, address = socket.getaddrinfo(host, port, type=socket.SOCK_STREAM)[0]
    except socket.gaierror as error:
        fail(f"--host {host}: the name does not resolve ({error.strerror})")
    with socket.socket(family, kind, protocol) as probe:
        probe.setsockopt(socket.SOL_SOCKET, socket.SO_REUSEADDR, 1)
        try:
            probe.bind(address)
        except OSError as error:
            fail(f"--host {host} --port {port}: cannot listen there ({error.strerror})")
