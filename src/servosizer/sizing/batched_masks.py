"""Which catalog motors pass every batched check, per transmission and task, as lists read by a motor's
index: the selection's fastest verdict on a candidate (a motor a mask rejects needs nothing more).

The masks of the tasks whose responses are at hand are kept together per transmission until
responses are evaluated again (a deciding pass reads them for every motor in turn).
"""

from __future__ import annotations

from collections.abc import Callable

import numpy as np

from .transmission import Transmission


class BatchedMasks:
    """Masks by transmission and task. ``mask(transmission, task)``: the motors passing every batched
    check on that response (evaluating it if it is not at hand); ``at_hand(transmission)``: per task,
    whether its response is at hand; ``generation()``: a count that changes when responses are evaluated."""

    def __init__(
        self,
        mask: Callable[[Transmission, int], np.ndarray],
        at_hand: Callable[[Transmission], list[bool]],
        generation: Callable[[], int],
    ) -> None:
        self._mask, self._at_hand, self._generation = mask, at_hand, generation
        self._lists: dict[tuple[int, str, int], tuple[Transmission, list[bool]]] = {}
        self._hand: dict[int, list] = {}  # by id(transmission): see _at_hand_entry

    def passing(self, transmission: Transmission, task: int) -> list[bool]:
        """Per motor, whether it passes every batched check on task ``task`` with ``transmission``."""
        key = (transmission.axis, transmission.name, task)
        kept = self._lists.get(key)
        if kept is None or not (kept[0] is transmission or kept[0] == transmission):
            kept = self._lists[key] = (transmission, self._mask(transmission, task).tolist())
        return kept[1]

    def rejects_at_hand(self, transmission: Transmission, index: int, free_fails: Callable[[], bool]) -> bool:
        """Whether motor ``index`` fails a batched check on some task whose response is at hand, or (for a
        motor they pass) ``free_fails()`` says the transmission fails its motor-free checks there
        (asked once per transmission until responses are evaluated again)."""
        kept = self._at_hand_entry(transmission)
        if kept[2] is not None and kept[2][index]:
            return True
        if kept[3] is None:
            kept[3] = free_fails()
        return kept[3]

    def _at_hand_entry(self, transmission: Transmission) -> list:
        """[transmission, generation, per motor whether a mask at hand rejects it (None: no mask at hand), the
        motor-free verdict (None: not asked yet)]."""
        generation = self._generation()
        kept = self._hand.get(id(transmission))
        if kept is None or kept[0] is not transmission or kept[1] != generation:
            hand = self._at_hand(transmission)
            masks = [self.passing(transmission, task) for task, ready in enumerate(hand) if ready]
            rejected = [not all(passes) for passes in zip(*masks, strict=True)] if masks else None
            kept = self._hand[id(transmission)] = [transmission, generation, rejected, None]
        return kept
