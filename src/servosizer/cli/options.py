"""Option decorators the commands share: one definition of each option's name, default and help."""

from __future__ import annotations

import math
from collections.abc import Callable

import click

from servosizer.motion.task_motion import MAX_SAMPLES

Decorator = Callable[[Callable], Callable]


class FiniteNumber(click.ParamType):
    """A finite float within optional bounds: NaN, infinity and values out of range are usage errors."""

    name = "number"

    def __init__(self, above: float | None = None, at_least: float | None = None, at_most: float | None = None):
        self.above, self.at_least, self.at_most = above, at_least, at_most

    def convert(self, value: object, param: click.Parameter | None, ctx: click.Context | None) -> float:
        try:
            number = float(value)  # type: ignore[arg-type]
        except (TypeError, ValueError):
            self.fail(f"{value!r} is not a number", param, ctx)
        if not math.isfinite(number):
            self.fail(f"{value!r} is not a finite number", param, ctx)
        if self.above is not None and not number > self.above:
            self.fail(f"{number:g} must be > {self.above:g}", param, ctx)
        if self.at_least is not None and not number >= self.at_least:
            self.fail(f"{number:g} must be >= {self.at_least:g}", param, ctx)
        if self.at_most is not None and not number <= self.at_most:
            self.fail(f"{number:g} must be <= {self.at_most:g}", param, ctx)
        return number


FINITE = FiniteNumber()
POSITIVE = FiniteNumber(above=0.0)
NON_NEGATIVE = FiniteNumber(at_least=0.0)

model_option = click.option(
    "--model",
    "model_path",
    type=click.Path(dir_okay=False),
    default=None,
    help="Model file (default: the shipped reference model).",
)
_code_dir = click.option(
    "--code-dir",
    type=click.Path(file_okay=False),
    default=None,
    help="Directory of the model's generated code (default: MODEL.generated beside the model file).",
)
_parametric = click.option(
    "--parametric",
    is_flag=True,
    help="Evaluate with the shipped parametric code (the model's points, mass properties and branch signs "
    "as inputs): any geometry without generating or compiling; --code-dir then names a parametric build.",
)


def code_dir_option(function: Callable) -> Callable:
    """``--code-dir`` and ``--parametric``: which compiled code evaluates the model."""
    return _code_dir(_parametric(function))


output_option = click.option("-o", "--output", required=True, type=click.Path(dir_okay=False), help="Output CSV.")
friction_speed_scale_help = "0: the paper's sign rule; W > 0: smooth friction Mt0 w / sqrt(w^2 + W^2) (rad/s)."


def task_option(help_text: str = "Task file (default: the shipped reference task).") -> Decorator:
    return click.option("--task", "task_path", type=click.Path(dir_okay=False), default=None, help=help_text)


def catalog_option(help_text: str = "Drive-train catalog (default: the shipped catalog of real parts).") -> Decorator:
    return click.option("--catalog", "catalog_path", type=click.Path(dir_okay=False), default=None, help=help_text)


def out_dir_option(
    default: str, help_text: str = "Report directory (replaced as a whole when the run succeeds)."
) -> Decorator:
    return click.option(
        "--out", "out_dir", type=click.Path(file_okay=False), default=default, show_default=True, help=help_text
    )


def motors_option(
    help_text: str = "Six catalog motor names M1,...,M6 (default: the motors `size` chooses).",
) -> Decorator:
    return click.option("--motors", default=None, help=help_text)


def friction_speed_scale_option(default: float, help_text: str = friction_speed_scale_help) -> Decorator:
    return click.option("--friction-speed-scale", default=default, show_default=True, type=NON_NEGATIVE, help=help_text)


def max_samples_option() -> Decorator:
    return click.option(
        "--max-samples",
        default=MAX_SAMPLES,
        show_default=True,
        type=click.IntRange(min=1),
        help="Most samples of all tasks together (a sizing needs several kB per sample).",
    )


def choice_option(flag: str, choices: list[str], help_text: str, default: str | None = None) -> Decorator:
    """An option taking one of ``choices`` (the first, unless ``default`` says otherwise)."""
    return click.option(
        flag, type=click.Choice(choices), default=default or choices[0], show_default=True, help=help_text
    )


def count_option(flag: str, default: int, help_text: str, minimum: int = 0) -> Decorator:
    """A whole number of at least ``minimum``."""
    return click.option(flag, default=default, show_default=True, type=click.IntRange(min=minimum), help=help_text)


def number_option(flag: str, default: float, kind: click.ParamType, help_text: str) -> Decorator:
    """A number of the given kind (finite, within its bounds), its default shown."""
    return click.option(flag, default=default, show_default=True, type=kind, help=help_text)
