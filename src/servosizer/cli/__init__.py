"""The command line: thin commands over the library, sharing their options (``options``) and
their handling of input, progress and output (``common``)."""

from __future__ import annotations

import importlib
import signal

import click

from servosizer.io.errors import InputError
from servosizer.io.files import Terminated, request_stop

from .common import error_line

#: Every command, imported when it runs (or is listed): ``size`` need not load the optimiser, the
#: integrators, the cluster or the build step.
COMMANDS = {
    "generate": "build:generate",
    "kinematics": "evaluate:kinematics",
    "ik": "evaluate:ik",
    "dynamics": "evaluate:dynamics",
    "task": "evaluate:task",
    "size": "size:size",
    "serve": "serve:serve",
    "simulate": "studies:simulate_command",
    "optimize": "studies:optimize",
    "sweep": "sweeps:sweep",
    "map": "sweeps:workspace_map_command",
    "schema": "build:schema",
    "bench": "build:bench",
}


class Commands(click.Group):
    """The command group: a named error is one line on stderr and exit 1, never a traceback; SIGINT
    ends with 130 and SIGTERM with 143, as shells expect, after the command's cleanup has run
    (SIGTERM at the command's next safe point: a progress step, a chunk, a final rename).
    Commands are imported on demand (:data:`COMMANDS`)."""

    def list_commands(self, ctx: click.Context) -> list[str]:
        return list(COMMANDS)

    def get_command(self, ctx: click.Context, cmd_name: str) -> click.Command | None:
        if cmd_name not in COMMANDS:
            return None
        module, attribute = COMMANDS[cmd_name].split(":")
        return getattr(importlib.import_module(f"{__name__}.{module}"), attribute)

    def invoke(self, ctx: click.Context):
        signal.signal(signal.SIGTERM, _stop)
        try:
            return super().invoke(ctx)
        except InputError as error:
            click.echo(f"error: {error_line(error)}", err=True)
            ctx.exit(1)
        except KeyboardInterrupt:
            click.echo("interrupted: the output in progress was not written, no partial file is left", err=True)
            ctx.exit(130)
        except Terminated:
            click.echo("terminated: the output in progress was not written, no partial file is left", err=True)
            ctx.exit(143)


def _stop(signum: int, frame: object) -> None:
    request_stop(signum)  # the command stops at its next safe point (io.files.check_stop)


@click.group(cls=Commands)
@click.version_option(package_name="servosizer")
def main() -> None:
    """servosizer: size the servomotors of a serial-parallel manipulator."""


__all__ = ["main"]
