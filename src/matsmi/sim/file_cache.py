"""Reading a data file once per process and file version.

Every world of a run builds its drift from the same files (one world per policy evaluated, per
evaluation during training, per planning sample, per test), and reading them (the currents
file, its error maps, the drift ensemble put on the world's steps) was nearly all of building a
world in a search case. :func:`per_file_version` keeps what a reader returned for a file, keyed
by the file's version (modification time, size, inode: a file written anew is read anew) and the
reader's options, and makes the arrays in it read-only, since every world that asks shares them.
"""

from __future__ import annotations

import dataclasses
import functools
import os
from collections.abc import Callable
from pathlib import Path
from typing import TypeVar

import numpy as np

T = TypeVar("T")


def file_version(path: str | Path) -> tuple[int, int, int] | None:
    """(modification time ns, size, inode) of ``path``; None where it cannot be read."""
    try:
        st = os.stat(path)
    except OSError:
        return None
    return (st.st_mtime_ns, st.st_size, st.st_ino)


def read_only(value: T) -> T:
    """``value`` with every numpy array in it (itself, or in a tuple, list, dict or
    dataclass) made read-only, in place."""
    if isinstance(value, np.ndarray):
        value.flags.writeable = False
    elif isinstance(value, tuple | list):
        for item in value:
            read_only(item)
    elif isinstance(value, dict):
        for item in value.values():
            read_only(item)
    elif dataclasses.is_dataclass(value) and not isinstance(value, type):
        for field in dataclasses.fields(value):
            read_only(getattr(value, field.name))
    return value


def per_file_version(maxsize: int = 8) -> Callable[[Callable[..., T]], Callable[..., T]]:
    """Decorate ``read(path, **options)`` to return, for the same file version and options,
    the same read-only result (the last ``maxsize`` kept). A file that cannot be stat'ed is
    handed to ``read`` uncached, which names what is wrong; a read that raises keeps nothing."""

    def decorate(read: Callable[..., T]) -> Callable[..., T]:
        @functools.lru_cache(maxsize=maxsize)
        def cached(path: str, version: tuple, options: tuple) -> T:
            return read_only(read(path, **dict(options)))

        @functools.wraps(read)
        def reader(path: str | Path, **options) -> T:
            version = file_version(path)
            if version is None:
                return read(path, **options)
            return cached(str(path), version, tuple(sorted(options.items())))

        return reader

    return decorate


@per_file_version(maxsize=4)
def read_field(path: str | Path, **options):
    """:func:`matsmi.ocean.fields.read_current_field` once per process and file version (its
    arrays read-only): every world of a run with a currents file shares the one reading."""
    from matsmi.ocean.fields import read_current_field

    return read_current_field(path, **options)


@per_file_version(maxsize=4)
def field_error_std_mps(path: str | Path, **options) -> np.ndarray:
    """[2, Y, X] :func:`matsmi.sim.current_error.file_error_std_mps` of the field
    :func:`read_field` reads with ``options``, once per process and file version."""
    from matsmi.sim.current_error import file_error_std_mps

    return file_error_std_mps(path, read_field(path, **options))
