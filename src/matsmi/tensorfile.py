"""Files of tensors, numbers, strings and plain containers, and nothing else.

Policies and checkpoints are written with ``torch.save`` and read back with
``torch.load(..., weights_only=True)``, whose unpickler accepts only tensors, numbers, strings,
booleans, ``None`` and lists / tuples / dicts of them: a file that holds any other object (a
crafted ``__reduce__`` that would run code, a pickled world) is refused, never executed. numpy
arrays are stored as tensors (:func:`to_storable`); readers turn them back with ``np.asarray``.
"""

from __future__ import annotations

import io
import pickle
import re
from pathlib import Path
from typing import Any

import numpy as np
import torch

from matsmi.errors import DataError
from matsmi.files import atomic_write_bytes


def to_storable(obj: Any) -> Any:
    """``obj`` with numpy arrays as tensors and numpy scalars as Python numbers."""
    if isinstance(obj, np.ndarray):
        return torch.from_numpy(np.ascontiguousarray(obj))
    if isinstance(obj, np.generic):
        return obj.item()
    if isinstance(obj, dict):
        return {k: to_storable(v) for k, v in obj.items()}
    if isinstance(obj, list | tuple):
        return type(obj)(to_storable(v) for v in obj)
    return obj


def save(obj: Any, path: Path) -> None:
    """Write ``obj`` (see :func:`to_storable`) atomically to ``path``."""
    buffer = io.BytesIO()
    torch.save(to_storable(obj), buffer)
    atomic_write_bytes(Path(path), buffer.getvalue())


def load(path: Path, what: str) -> Any:
    """Read a file written by :func:`save`; anything else is a DataError naming ``what``."""
    try:
        return torch.load(Path(path), weights_only=True, map_location="cpu")
    except pickle.UnpicklingError as exc:
        found = re.search(r"unsupported (?:global:? )?GLOBAL ([\w.]+)", str(exc), re.IGNORECASE)
        if found is None:  # not a weights-only refusal: a garbled or truncated file
            raise DataError(f"{what} {str(path)!r} cannot be read (not a torch file)") from None
        raise DataError(
            f"{what} {str(path)!r} is refused: it holds objects other than tensors, numbers, "
            f"strings and plain containers ({found.group(1)}), and matsmi never loads code "
            "from a file"
        ) from None
    except Exception as exc:  # torch raises many kinds on a truncated or garbled file
        raise DataError(
            f"{what} {str(path)!r} cannot be read ({type(exc).__name__}: {str(exc)[:200]})"
        ) from None
