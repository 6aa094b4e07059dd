"""What the workbench's server keeps between requests: every answer is the one it would give without."""

from __future__ import annotations

from dataclasses import dataclass

from servosizer.motion.task_cache import SampledTasks
from servosizer.sizing.response_cache import ResponseCache

from .requests import SizingRequest
from .simulation import RecentSizings


@dataclass(frozen=True)
class Memory:
    """The responses of the tasks' stretches, the last sizings, the tasks sampled for them."""

    responses: ResponseCache
    sizings: RecentSizings
    tasks: SampledTasks  # the tasks sampled for them (an edit samples only the task it edits)


def sizing_key(body: SizingRequest) -> str:
    """What a request's sizing depends on: the body without its simulation's settings."""
    return body.model_dump_json(exclude={"simulation"})
