"""Files of tensors, numbers, strings and plain containers, and nothing else.

Policies and checkpoints are written with ``torch.save`` and read back with
``torch.load(..., weights_only=True)``, whose unpickler accepts only tensors, numbers, strings,
booleans, ``None`` and lists / tuples / dicts of them: a file that holds any other object (a
crafted ``__reduce__`` that would run code, a pickled world) is refused, never executed. numpy
arrays are stored as tensors (:func:`to_storable`); readers turn them back with ``np.asarray``.

What such a file holds is then checked before it is used (:func:`check_int`,
:func:`check_tensor`, :func:`check_module_state`, :func:`check_optimizer_state`, the generator
states): an edited or damaged value is a DataError naming the file and its key.
"""

from __future__ import annotations

import io
import math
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


# ------------------------------------------------------------------ checks of what was read
# A file read back (a checkpoint above all) is checked number by number before anything uses
# it: an edited or damaged file is one DataError naming ``where`` (the file) and the key (a
# dotted path such as ``learner.actors.net.weights.0``), never a traceback, and never a value
# that a run would then cut its files to or run on.


def shown(value: Any, width: int = 40) -> str:
    """``repr(value)`` cut to ``width`` characters, for a message about an edited value (a
    600-digit integer or a huge list is named, not printed)."""
    text = repr(value)
    return text if len(text) <= width else text[: width - 3] + "..."


def entry(state: Any, key: str, where: str, path: str = "") -> Any:
    """``state[key]``, where ``state`` must be a mapping that holds ``key``."""
    if not isinstance(state, dict):
        raise DataError(f"{where}: {path.rstrip('.') or 'the file'} is not a mapping")
    if key not in state:
        raise DataError(f"{where} lacks {path}{key}")
    return state[key]


def check_int(value: Any, key: str, where: str, lo: int, hi: int) -> int:
    """An integer (not a bool, not a float) in lo..hi."""
    if isinstance(value, bool) or not isinstance(value, int):
        raise DataError(f"{where}: {key} is {shown(value)}, not an integer")
    if not lo <= value <= hi:
        raise DataError(f"{where}: {key}={shown(value)} is outside {lo}..{hi}")
    return value


def check_real(value: Any, key: str, where: str, lo: float, hi: float) -> float:
    """A finite number in [lo, hi] (an int is accepted where a float is stored)."""
    if isinstance(value, bool) or not isinstance(value, int | float):
        raise DataError(f"{where}: {key} is {shown(value)}, not a finite number")
    if isinstance(value, float) and not math.isfinite(value):  # an int is always finite
        raise DataError(f"{where}: {key} is {value!r}, not a finite number")
    if not lo <= value <= hi:
        raise DataError(f"{where}: {key}={shown(value)} is outside [{lo}, {hi}]")
    return float(value)


def check_tensor(
    value: Any,
    key: str,
    where: str,
    shape: tuple[int, ...],
    dtype: torch.dtype = torch.float32,
    finite: bool = True,
) -> torch.Tensor:
    """A tensor of ``shape`` and ``dtype``; with ``finite``, no NaN or infinity in it."""
    if not isinstance(value, torch.Tensor):
        raise DataError(f"{where}: {key} is a {type(value).__name__}, not a tensor")
    if tuple(value.shape) != tuple(shape) or value.dtype != dtype:
        raise DataError(
            f"{where}: {key} is a {value.dtype} tensor of shape {tuple(value.shape)}, where "
            f"this run has {dtype} of shape {tuple(shape)}"
        )
    if finite and value.is_floating_point() and not torch.isfinite(value).all():
        raise DataError(f"{where}: {key} holds non-finite values (NaN or infinity)")
    return value


def check_module_state(saved: Any, module: torch.nn.Module, key: str, where: str) -> None:
    """``saved`` holds exactly ``module``'s weights, each of its shape and finite: what
    ``load_state_dict`` would take without a mis-shaped or poisoned network."""
    own = module.state_dict()
    if not isinstance(saved, dict):
        raise DataError(f"{where}: {key} is not a mapping of weights")
    unexpected = sorted(str(k) for k in set(saved) - set(own))
    if unexpected:
        raise DataError(f"{where}: {key} holds weights this run's network has not: {unexpected}")
    for name, tensor in own.items():
        value = entry(saved, name, where, f"{key}.")
        check_tensor(value, f"{key}.{name}", where, tuple(tensor.shape), tensor.dtype)


def _same(a: Any, b: Any) -> bool:
    """Equal values of one type (a tensor equals only a tensor), without ever asking a tensor
    for its truth."""
    if isinstance(a, list | tuple) and isinstance(b, list | tuple):
        return len(a) == len(b) and all(_same(x, y) for x, y in zip(a, b, strict=True))
    if isinstance(a, torch.Tensor) or isinstance(b, torch.Tensor):
        both = isinstance(a, torch.Tensor) and isinstance(b, torch.Tensor)
        return both and a.shape == b.shape and bool(torch.equal(a, b))
    return type(a) is type(b) and a == b


def check_optimizer_state(saved: Any, optimizer: torch.optim.Optimizer, key: str, where: str):
    """``saved`` is a state of ``optimizer`` (Adam): the same parameter groups and settings
    (an edited learning rate would silently override the run's config), and per parameter
    moments of that parameter's shape, finite, with a step count that is a count."""
    own = optimizer.state_dict()
    groups = entry(saved, "param_groups", where, f"{key}.")
    if not isinstance(groups, list) or len(groups) != len(own["param_groups"]):
        raise DataError(f"{where}: {key}.param_groups is not this run's optimizer's")
    for i, (group, mine) in enumerate(zip(groups, own["param_groups"], strict=True)):
        if not isinstance(group, dict):
            raise DataError(f"{where}: {key}.param_groups.{i} is not a mapping")
        for name in set(group) & set(mine):
            if not _same(group[name], mine[name]):
                raise DataError(
                    f"{where}: {key}.param_groups.{i}.{name} is {shown(group[name])}, this "
                    f"run's config gives {mine[name]!r}"
                )
    params = [p for g in optimizer.param_groups for p in g["params"]]
    moments = entry(saved, "state", where, f"{key}.")
    if not isinstance(moments, dict):
        raise DataError(f"{where}: {key}.state is not a mapping")
    for index, state in moments.items():
        here = f"{key}.state.{index}"
        if isinstance(index, bool) or not isinstance(index, int) or not 0 <= index < len(params):
            raise DataError(f"{where}: {here} names no parameter of this run's optimizer")
        shape = tuple(params[index].shape)
        for name in ("exp_avg", "exp_avg_sq"):
            check_tensor(entry(state, name, where, f"{here}."), f"{here}.{name}", where, shape)
        if (state["exp_avg_sq"] < 0).any():
            raise DataError(f"{where}: {here}.exp_avg_sq holds negative values")
        step = entry(state, "step", where, f"{here}.")
        step = float(step) if isinstance(step, torch.Tensor) and step.numel() == 1 else step
        check_real(step, f"{here}.step", where, 0.0, float(2**53))


def check_torch_generator_state(value: Any, key: str, where: str) -> torch.Tensor:
    """A CPU generator's state (``torch.Generator.get_state``) that torch accepts."""
    like = torch.Generator().get_state()
    check_tensor(value, key, where, tuple(like.shape), like.dtype)
    try:
        torch.Generator().set_state(value)
    except (RuntimeError, ValueError, TypeError) as exc:
        raise DataError(f"{where}: {key} is not a generator state ({exc})") from None
    return value


def check_numpy_generator_state(value: Any, key: str, where: str, like: dict) -> dict:
    """A numpy bit generator's state of the same kind as ``like`` that numpy accepts."""
    kind = like["bit_generator"]
    if not isinstance(value, dict) or value.get("bit_generator") != kind:
        raise DataError(f"{where}: {key} is not a {kind} generator state")
    try:
        np.random.Generator(getattr(np.random, kind)()).bit_generator.state = value
    except (TypeError, ValueError, OverflowError, KeyError) as exc:
        raise DataError(f"{where}: {key} is not a {kind} generator state ({exc})") from None
    return value
