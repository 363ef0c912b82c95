"""Where ocean data came from: the source file, its hash and the record every result carries.

Every track set, library and current field holds a JSON-serialisable ``provenance`` dict with at
least ``source`` (file basename, never a path: paths leak and do not travel), ``sha256``,
``reader``, ``options``, ``created_by`` ("matsmi <version>") and ``reference_lonlat_deg``
(``[lon, lat]`` or ``None``). Readers add their own keys (see :mod:`matsmi.ocean`).
"""

from __future__ import annotations

import importlib.metadata
import json
from pathlib import Path

from matsmi.errors import DataError
from matsmi.files import sha256_file


def matsmi_version() -> str:
    """Installed matsmi version, so a library or field can be traced to the code that made it."""
    try:
        return importlib.metadata.version("matsmi")
    except importlib.metadata.PackageNotFoundError:
        return "unknown"


def existing_file(path, what: str) -> Path:
    """The path as a file that exists, or a DataError (callers catch one error type for data)."""
    path = Path(path)
    if path.is_dir():
        raise DataError(f"{what} {path.name!r} is a directory, not a file ({path})")
    if not path.is_file():
        raise DataError(f"{what} {path.name!r}: no such file ({path})")
    return path


def base_provenance(path: Path, reader: str, options: dict) -> dict:
    """The provenance keys every reader records."""
    return {
        "source": path.name,
        "sha256": sha256_file(path),  # the library matched to the exact file it came from
        "reader": reader,
        "options": options,
        "created_by": f"matsmi {matsmi_version()}",
        "reference_lonlat_deg": None,
    }


def check_json(provenance: dict, what: str) -> None:
    """Refuse provenance that could not be written into a library or run record."""
    if not isinstance(provenance, dict):
        raise DataError(f"{what} provenance must be a dict, got {type(provenance).__name__}")
    try:
        json.dumps(provenance)
    except (TypeError, ValueError) as err:
        raise DataError(f"{what} provenance is not JSON-serialisable: {err}") from err
