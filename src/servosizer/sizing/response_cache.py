"""The axis responses of stretches of a task already evaluated, kept across sizings (a server's edits).

A task is cut after every sample at rest (every joint speed zero): each stretch from rest to rest
is evaluated on its own exactly as within its task (a stretch's first sample follows a rest, so the
friction's one-sided limit at a joint coming to rest never reaches back into another stretch). A
stretch is found again by its samples' bytes, whatever its place and time in the task: an edit of
one move evaluates that move's stretch, and the others come from the cache. A task's samples as
they are evaluated and keyed (:class:`TaskSamples`) are made here too.
"""

from __future__ import annotations

import hashlib
import itertools
import threading
from collections import OrderedDict
from collections.abc import Callable, Hashable
from dataclasses import dataclass
from functools import cached_property
from typing import TYPE_CHECKING

import numpy as np

from ..runtime import Result

if TYPE_CHECKING:
    from ..motion.task_motion import TaskMotion

#: What one request's figures on some rows are: named arrays (None where the axis has no such figure).
Figures = dict[str, np.ndarray | None]


@dataclass(frozen=True)
class RowState:
    """Samples (rows) of a task: joint positions, rates and accelerations, and the payload."""

    q: np.ndarray
    qd: np.ndarray
    qdd: np.ndarray
    payload_kg: np.ndarray

    def take(self, rows: np.ndarray | slice) -> RowState:
        return RowState(self.q[rows], self.qd[rows], self.qdd[rows], self.payload_kg[rows])

    def digest(self) -> bytes:
        """The samples' bytes, hashed."""
        digest = hashlib.blake2b(digest_size=16)
        for array in (self.q, self.qd, self.qdd, self.payload_kg):
            digest.update(np.ascontiguousarray(array, dtype=np.float64).tobytes())
        return digest.digest()

    @cached_property
    def stretch_digests(self) -> list[tuple[int, int, bytes]]:
        """Its stretches from rest to rest (:func:`stretches`), each with its samples' digest (made once)."""
        return [(a, b, self.take(slice(a, b)).digest()) for a, b in stretches(self.qd)]

    @cached_property
    def held_digest(self) -> bytes:
        """:meth:`digest`, made once (the held poses' key)."""
        return self.digest()


class ResponseCache:
    """Figures of task stretches by (context, samples), least recently used dropped beyond ``max_bytes``.

    A context is what one request's figures depend on besides the samples: the machine, the drive,
    the friction and the request (its transmission's lead or ratio and friction, and a rotor). Safe
    to share between threads.
    """

    def __init__(self, max_bytes: int = 256 * 2**20) -> None:
        self.max_bytes = max_bytes
        self._entries: OrderedDict[tuple, tuple[object, int]] = OrderedDict()
        self._bytes = 0
        self._lock = threading.Lock()
        self.hits = 0
        self.misses = 0

    def figures(
        self,
        contexts: list[Hashable],
        state: RowState,
        evaluate: Callable[[RowState, list[int]], list[Figures]],
    ) -> list[Figures]:
        """Each request's figures over every row of ``state`` (one context per request): the stretches
        held come from the cache, the others are evaluated in one call of ``evaluate`` on their rows for
        the requests that miss any (``evaluate(rows, requests)``: those requests' figures, in order)."""
        bounds = [(a, b) for a, b, _ in state.stretch_digests]
        digests = [digest for _, _, digest in state.stretch_digests]
        found = [[self._get((context, digest)) for digest in digests] for context in contexts]
        missing = [r for r, parts in enumerate(found) if any(part is None for part in parts)]
        if missing:
            gaps = [k for k in range(len(bounds)) if any(found[r][k] is None for r in missing)]
            rows = np.concatenate([np.arange(*bounds[k]) for k in gaps])
            for r, figures in zip(missing, evaluate(state.take(rows), missing), strict=True):
                offset = 0
                for k in gaps:
                    size = bounds[k][1] - bounds[k][0]
                    if found[r][k] is None:
                        part = found[r][k] = _slice(figures, offset, offset + size)
                        self._put((contexts[r], digests[k]), part, _size(part))
                    offset += size
        return [_join(parts) for parts in found]  # type: ignore[arg-type]

    def held(
        self, contexts: list[Hashable], state: RowState, evaluate: Callable[[list[int]], list[Result]]
    ) -> list[Result]:
        """Each request's results of the held poses, evaluated once per context and poses."""
        digest = state.held_digest
        found = [self._get(("held", context, digest)) for context in contexts]
        missing = [r for r, entry in enumerate(found) if entry is None]
        if missing:
            for r, result in zip(missing, evaluate(missing), strict=True):
                found[r] = result
                self._put(("held", contexts[r], digest), result, result.array.nbytes)
        return found  # type: ignore[return-value]

    def responses(self, contexts: list[Hashable], task_digest: bytes) -> list[object | None]:
        """Each request's response to a whole task (None where not held): a task left unedited gets back
        the very objects of the last sizing, with the figures they computed when first read."""
        return [self._get(("whole", context, task_digest)) for context in contexts]

    def keep_responses(
        self, contexts: list[Hashable], task_digest: bytes, responses: list[object], sizes: list[int]
    ) -> None:
        """Keep each request's response to a whole task (see :meth:`responses`)."""
        for context, response, size in zip(contexts, responses, sizes, strict=True):
            self._put(("whole", context, task_digest), response, size)

    def value(self, key: tuple, compute: Callable[[], object], size: Callable[[object], int]) -> object:
        """Any other figure by its key (all it depends on), computed and kept when not held."""
        found = self._get(("value", *key))
        if found is None:
            found = compute()
            self._put(("value", *key), found, size(found))
        return found

    def _get(self, key: tuple) -> object | None:
        with self._lock:
            entry = self._entries.get(key)
            if entry is None:
                self.misses += 1
                return None
            self._entries.move_to_end(key)
            self.hits += 1
            return entry[0]

    def _put(self, key: tuple, value: object, size: int) -> None:
        with self._lock:
            if key in self._entries:
                return
            self._entries[key] = (value, size)
            self._bytes += size
            while self._bytes > self.max_bytes and len(self._entries) > 1:
                _, (_, dropped) = self._entries.popitem(last=False)
                self._bytes -= dropped


def stretches(qd: np.ndarray) -> list[tuple[int, int]]:
    """The rows from rest to rest: a stretch ends after each row where every joint speed is zero."""
    n = qd.shape[0]
    ends = np.flatnonzero(np.all(qd == 0.0, axis=1)) + 1
    edges = [0, *(int(e) for e in ends if e < n), n]
    return [(a, b) for a, b in itertools.pairwise(edges) if b > a]


def _slice(figures: Figures, start: int, stop: int) -> Figures:
    return {name: None if x is None else x[start:stop].copy() for name, x in figures.items()}


def _join(parts: list[Figures]) -> Figures:
    if len(parts) == 1:
        return parts[0]
    return {name: None if x is None else np.concatenate([p[name] for p in parts]) for name, x in parts[0].items()}  # type: ignore[misc]


def _size(figures: Figures) -> int:
    return sum(x.nbytes for x in figures.values() if x is not None)


@dataclass(frozen=True)
class TaskSamples:
    """A task's samples as its responses are evaluated: the distinct rows (a dwell evaluated once), each
    sample's index among them, the start and end poses held, and the task's digest; made once per
    selection and read by each of its evaluations (their stretches' digests kept on ``state``)."""

    task: TaskMotion
    spread: np.ndarray
    state: RowState
    held_state: RowState

    @classmethod
    def of(cls, task: TaskMotion) -> TaskSamples:
        """The samples of ``task`` (read, never written: the digests made of them are kept)."""
        rows, spread = distinct_samples(task)
        ends = [0, -1]
        return cls(
            task,
            spread,
            RowState(task.q[rows], task.qd[rows], task.qdd[rows], task.payload_kg[rows]),
            RowState(task.q[ends], np.zeros((2, 6)), np.zeros((2, 6)), task.payload_kg[ends]),
        )

    @cached_property
    def digest(self) -> bytes:
        """What the task's responses read of it, hashed: its samples (the distinct rows by their
        stretches' digests, made for the cache anyway, and each sample's row), its times, name,
        repetition and required life."""
        digest = hashlib.blake2b(digest_size=16)
        for start, stop, stretch in self.state.stretch_digests:
            digest.update(repr((start, stop)).encode() + stretch)
        for array in (self.spread.astype(np.int64), np.asarray(self.task.t, dtype=np.float64)):
            digest.update(np.ascontiguousarray(array).tobytes())
        digest.update(repr((self.task.name, self.task.repeat, self.task.required_life_h)).encode())
        return digest.digest()


def distinct_samples(task: TaskMotion) -> tuple[np.ndarray, np.ndarray]:
    """The samples that differ from their predecessor (a dwell repeats one), and each sample's index among them."""
    inputs = np.column_stack([task.q, task.qd, task.qdd, task.payload_kg])
    fresh = np.ones(inputs.shape[0], dtype=bool)
    fresh[1:] = np.any(inputs[1:] != inputs[:-1], axis=1)
    return np.flatnonzero(fresh), np.cumsum(fresh) - 1
