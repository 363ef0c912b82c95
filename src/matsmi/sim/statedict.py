"""Saving and restoring the simulator's state as plain arrays.

Checkpoints must hold no pickled objects (a file matsmi reads never runs code), so every stateful
part of the world (the world itself, its drift model, its exploration map) names the arrays that
change while it runs, and saves and restores only those, checking each one's shape.
"""

from __future__ import annotations

from typing import Any

import numpy as np

from matsmi.errors import DataError


def array_like(state: dict[str, Any], name: str, like: np.ndarray) -> np.ndarray:
    """``state[name]`` as a fresh array of ``like``'s shape and dtype, or a DataError."""
    if name not in state:
        raise DataError(f"state has no {name!r}")
    value = np.asarray(state[name])
    if value.shape != like.shape:
        raise DataError(f"state {name!r} has shape {value.shape}, expected {like.shape}")
    return value.astype(like.dtype, copy=True)


def save_arrays(owner: object, names: tuple[str, ...]) -> dict[str, np.ndarray]:
    """Copies of ``owner``'s arrays ``names``."""
    return {name: np.array(getattr(owner, name), copy=True) for name in names}


def load_arrays(owner: object, state: dict[str, Any], names: tuple[str, ...]) -> None:
    """Check every array of ``names`` in ``state`` first, then set them all on ``owner``."""
    if not isinstance(state, dict):
        raise DataError(f"state must be a dict of arrays, not {type(state).__name__}")
    arrays = {name: array_like(state, name, getattr(owner, name)) for name in names}
    for name, value in arrays.items():
        setattr(owner, name, value)
