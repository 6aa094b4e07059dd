"""Named columns over samples: what every compiled function returns."""

from __future__ import annotations

from collections.abc import Iterator, Mapping

import numpy as np

from ..io.errors import InputError
from ..model.names import ROTATION_NAMES, XYZ


class Result(Mapping[str, np.ndarray]):
    """Named columns over samples: ``result[name]`` is an (N,) array, ``array`` the (N, m) array."""

    def __init__(self, array: np.ndarray, names: tuple[str, ...]) -> None:
        self.array = array
        self.names = names
        self._index = {name: k for k, name in enumerate(names)}

    def __getitem__(self, name: str) -> np.ndarray:
        return self.array[..., self._index[name]]

    def __iter__(self) -> Iterator[str]:
        return iter(self.names)

    def __len__(self) -> int:
        return len(self.names)

    def vector(self, prefix: str, suffixes: tuple[str, ...] = XYZ) -> np.ndarray:
        """Stack ``prefix + suffix`` columns into an (N, k) array."""
        return np.stack([self[prefix + s] for s in suffixes], axis=-1)

    def rotation(self, prefix: str = "") -> np.ndarray:
        """The (N, 3, 3) rotation stored as ``prefix + r11 … r33``."""
        flat = np.stack([self[prefix + name] for name in ROTATION_NAMES], axis=-1)
        return flat.reshape(*flat.shape[:-1], 3, 3)


def as_samples(x: np.ndarray, width: int, name: str) -> np.ndarray:
    """``x`` as float64 samples (N, width); one sample may come as a vector."""
    a = np.asarray(x, dtype=np.float64)
    if a.ndim == 1:
        a = a[None, :]
    if a.ndim != 2 or a.shape[1] != width:
        raise InputError(f"{name} must have shape (N, {width}), got {np.shape(x)}")
    return a
