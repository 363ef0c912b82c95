"""Reading and writing files safely: what matsmi reads never runs code, what it writes is whole.

* YAML (scenarios, grids, a run's ``config.yaml``, ``--set`` values) is read by one loader,
  :func:`parse_yaml`: PyYAML's safe loader (plain data only: no tags that build objects), which
  also refuses a key given twice in one mapping (YAML would keep the last silently) and reads
  an exponent without a dot or sign (``1e9``) as the number a user means, not as a string
  (YAML 1.1 needs ``1.0e+9``). Bytes that are not UTF-8 or UTF-16 text, and any YAML error,
  raise :class:`~matsmi.errors.ConfigError` naming the file.
* Output paths are checked before any work starts (:func:`check_output_file`,
  :func:`check_output_dir`), so a long evaluation never ends in "cannot write".
* Files are written to a temporary file beside the target and renamed over it
  (:func:`atomic_write_bytes`): a kill at any moment leaves the old file or the new one.
"""

from __future__ import annotations

import os
import re
import tempfile
from pathlib import Path
from typing import Any

import yaml

from matsmi.errors import ConfigError


def atomic_write_bytes(path: Path, data: bytes) -> Path:
    """Write ``data`` to a temporary file beside ``path`` (creating the parent directory),
    flush it to disk, then rename it over ``path``: a kill at any moment leaves the old file
    or the new one, never a mix."""
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    tmp = path.with_name(path.name + ".tmp")
    with tmp.open("wb") as fh:
        fh.write(data)
        fh.flush()
        os.fsync(fh.fileno())
    os.replace(tmp, path)
    return path


def atomic_write_text(path: Path, text: str) -> Path:
    """:func:`atomic_write_bytes` of UTF-8 text."""
    return atomic_write_bytes(path, text.encode("utf-8"))


# ----------------------------------------------------------------------------- YAML


class _DuplicateKey(yaml.constructor.ConstructorError):
    """A mapping that names one key twice."""

    def __init__(self, key: Any, first: yaml.Mark, again: yaml.Mark) -> None:
        super().__init__(None, None, f"key {key!r} given twice", again)
        self.key, self.first_line, self.again_line = key, first.line + 1, again.line + 1


class Loader(yaml.SafeLoader):
    """The safe loader with two changes (module docstring): duplicate keys are refused and
    ``1e9`` is a float."""

    def construct_mapping(self, node: yaml.MappingNode, deep: bool = False) -> dict:
        seen: dict[Any, yaml.Mark] = {}
        for key_node, _ in node.value:
            if key_node.tag == "tag:yaml.org,2002:merge":
                continue  # `<<: *base` may be overridden by the keys that follow it
            key = self.construct_object(key_node, deep=True)
            try:
                first = seen.get(key)
            except TypeError:
                continue  # an unhashable key: the safe constructor refuses it below
            if first is not None:
                raise _DuplicateKey(key, first, key_node.start_mark)
            seen[key] = key_node.start_mark
        return super().construct_mapping(node, deep=deep)


Loader.add_implicit_resolver(
    "tag:yaml.org,2002:float",
    re.compile(r"^[-+]?[0-9][0-9_]*(?:\.[0-9_]*)?[eE][-+]?[0-9]+$"),
    list("-+0123456789"),
)


def parse_yaml(data: str | bytes, where: str) -> Any:
    """The plain data in one YAML document; ``where`` names it in every error message."""
    try:
        loader = Loader(data)  # derives from SafeLoader: plain data only, never objects
        try:
            return loader.get_single_data()
        finally:
            loader.dispose()
    except _DuplicateKey as exc:
        raise ConfigError(
            f"{where}: key {exc.key!r} is given twice (lines {exc.first_line} and "
            f"{exc.again_line}): give each key once"
        ) from None
    except yaml.reader.ReaderError as exc:
        raise ConfigError(
            f"{where}: not a YAML text file (it must be UTF-8 or UTF-16 text): {exc}"
        ) from None
    except yaml.YAMLError as exc:
        raise ConfigError(f"{where}: not valid YAML: {exc}") from None
    except RecursionError:
        raise ConfigError(f"{where}: not valid YAML: nested too deeply") from None


def read_yaml(path: Path, where: str | None = None) -> Any:
    """:func:`parse_yaml` of a file; a file that cannot be read is a ConfigError too."""
    where = where or str(path)
    try:
        data = Path(path).read_bytes()
    except OSError as exc:
        raise ConfigError(f"{where}: cannot be read ({exc.strerror or exc})") from None
    return parse_yaml(data, where)


# ------------------------------------------------------------------------ output paths


def _probe_writable(folder: Path, what: str, target: Path) -> None:
    """The nearest existing folder at or above ``folder`` must be a directory we can create a
    file in; the probe file is removed at once, so nothing is left behind."""
    existing = Path(os.path.abspath(folder))
    while not existing.exists() and existing != existing.parent:
        existing = existing.parent
    if not existing.is_dir():
        raise ConfigError(
            f"{what} {str(target)!r} cannot be written: {str(existing)!r} is a file, "
            "not a directory"
        )
    try:
        fd, probe = tempfile.mkstemp(dir=existing, prefix=".matsmi-write-check-")
    except OSError as exc:
        raise ConfigError(
            f"{what} {str(target)!r} cannot be written: {str(existing)!r} is not writable "
            f"({exc.strerror or exc})"
        ) from None
    os.close(fd)
    os.unlink(probe)


def check_output_file(path: Path, what: str = "--out") -> Path:
    """Refuse, before any work, an output file matsmi could not write: a directory in its
    place, or no writable directory to hold it. Creates nothing."""
    path = Path(path)
    if path.is_dir():
        raise ConfigError(f"{what} {str(path)!r} is a directory: give the path of a file")
    if path.exists() and not path.is_file():
        raise ConfigError(f"{what} {str(path)!r} is not a regular file")
    if path.is_file() and not os.access(path, os.W_OK):
        raise ConfigError(f"{what} {str(path)!r} cannot be written: the file is read-only")
    _probe_writable(path.parent, what, path)
    return path


def check_output_dir(path: Path, what: str = "--out") -> Path:
    """Refuse, before any work, an output directory matsmi could not write into: a file in
    its place, or no writable directory at or above it. Creates nothing."""
    path = Path(path)
    if path.exists() and not path.is_dir():
        raise ConfigError(f"{what} {str(path)!r} is a file: give the path of a directory")
    _probe_writable(path, what, path)
    return path
