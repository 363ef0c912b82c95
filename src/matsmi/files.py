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
  (:func:`atomic_write_bytes`): a kill at any moment leaves the old file or the new one. The
  temporary name is unique per writer, so two writers of one file never share it and a user's
  file is never taken for one.
* Output folders are matsmi's own (:class:`OutputDir`): matsmi writes only into a folder that
  is new, empty, or marked as its own by a marker file (:data:`MARKER`, naming the kind of
  output and the matsmi version), so a folder of the user's is refused before any work and
  nothing in it changes. An output written all at once (``evaluate --out``, ``report --out``,
  ``simulate --out``, ``plot --out``) is built in a fresh sibling folder and swapped in whole
  (:meth:`OutputDir.replace`), so an interrupted run leaves the old output or the new one.
"""

from __future__ import annotations

import ctypes
import ctypes.util
import datetime as _dt
import hashlib
import json
import os
import re
import shutil
import tempfile
from collections.abc import Callable, Iterable, Iterator
from contextlib import contextmanager
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import yaml

from matsmi.errors import ConfigError

_UMASK = os.umask(0o022)
os.umask(_UMASK)  # read once: os.umask can only be read by setting it


def _temporary_beside(path: Path) -> tuple[int, Path]:
    """A new, uniquely named file beside ``path`` (same folder, so a rename is atomic), with
    the permissions a plain ``open(path, "w")`` would give: ``mkstemp`` makes it 0600."""
    fd, tmp = tempfile.mkstemp(dir=path.parent, prefix=f".{path.name}.", suffix=".matsmi-tmp")
    os.fchmod(fd, 0o666 & ~_UMASK)
    return fd, Path(tmp)


def atomic_write_bytes(path: Path, data: bytes) -> Path:
    """Write ``data`` to a temporary file beside ``path`` (creating the parent directory),
    flush it to disk, then rename it over ``path``: a kill at any moment leaves the old file
    or the new one, never a mix. The temporary name is unique (``mkstemp``), so two writers of
    one file each rename a whole file of their own and the last one wins."""
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    fd, tmp = _temporary_beside(path)
    try:
        with os.fdopen(fd, "wb") as fh:
            fh.write(data)
            fh.flush()
            os.fsync(fh.fileno())
        os.replace(tmp, path)
    except BaseException:
        tmp.unlink(missing_ok=True)
        raise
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


MAX_YAML_BYTES = 10_000_000
"""Largest YAML text matsmi reads (its scenario, grid and run files are a few kB)."""
MAX_YAML_NODES = 1_000_000
"""Most values (scalars, lists, mappings) a YAML document may expand to, every alias counted
as the copy of what it names: a "billion laughs" of nine levels of anchors is under 1 kB of
text and 10**9 values once expanded."""


def _short(value: Any, most: int = 200) -> str:
    """``repr(value)`` cut to ``most`` characters, for messages."""
    text = repr(value)
    return text if len(text) <= most else f"{text[: most - 30]}... ({len(text)} characters)"


def _children(node: yaml.Node) -> list[yaml.Node]:
    if isinstance(node, yaml.SequenceNode):
        return list(node.value)
    if isinstance(node, yaml.MappingNode):
        return [part for pair in node.value for part in pair]
    return []


def _check_expansion(root: yaml.Node, where: str) -> None:
    """Refuse a composed document that expands to more than MAX_YAML_NODES values, or whose
    alias names a node that holds it (a cycle). Composing shares aliased nodes, so this walk
    visits each node once (no recursion: depth is bounded by the composer)."""
    sizes: dict[int, int] = {}
    on_path = {id(root)}
    stack = [(root, iter(_children(root)))]
    while stack:
        node, pending = stack[-1]
        for child in pending:
            if id(child) in sizes:
                continue
            if id(child) in on_path:
                raise ConfigError(f"{where}: an alias refers to a value that holds it (a cycle)")
            on_path.add(id(child))
            stack.append((child, iter(_children(child))))
            break
        else:
            stack.pop()
            on_path.discard(id(node))
            size = 1 + sum(sizes[id(c)] for c in _children(node))
            if size > MAX_YAML_NODES:
                raise ConfigError(
                    f"{where}: expands to more than {MAX_YAML_NODES:,} values (anchors and "
                    "aliases repeat what they name): write the values out, far fewer of them"
                )
            sizes[id(node)] = size


def parse_yaml(data: str | bytes, where: str) -> Any:
    """The plain data in one YAML document; ``where`` names it in every error message.

    The text is at most MAX_YAML_BYTES and its expansion at most MAX_YAML_NODES values
    (checked on the composed document, before any value is built)."""
    if len(data) > MAX_YAML_BYTES:
        raise ConfigError(f"{where}: {len(data):,} bytes of YAML, more than {MAX_YAML_BYTES:,}")
    try:
        loader = Loader(data)  # derives from SafeLoader: plain data only, never objects
        try:
            node = loader.get_single_node()
            if node is None:
                return None
            _check_expansion(node, where)
            return loader.construct_document(node)
        finally:
            loader.dispose()
    except _DuplicateKey as exc:
        raise ConfigError(
            f"{where}: key {_short(exc.key)} is given twice (lines {exc.first_line} and "
            f"{exc.again_line}): give each key once"
        ) from None
    except yaml.reader.ReaderError as exc:
        raise ConfigError(
            f"{where}: not a YAML text file (it must be UTF-8 or UTF-16 text): {exc}"
        ) from None
    except yaml.YAMLError as exc:
        raise ConfigError(f"{where}: not valid YAML: {' '.join(str(exc).split())}") from None
    except RecursionError:
        raise ConfigError(f"{where}: not valid YAML: nested too deeply") from None


def read_config_bytes(path: Path, where: str | None = None) -> bytes:
    """The bytes of a config file; a file that cannot be read is a ConfigError naming ``where``."""
    try:
        return Path(path).read_bytes()
    except OSError as exc:
        raise ConfigError(f"{where or path}: cannot be read ({exc.strerror or exc})") from None


def read_yaml(path: Path, where: str | None = None) -> Any:
    """:func:`parse_yaml` of a file; a file that cannot be read is a ConfigError too."""
    where = where or str(path)
    return parse_yaml(read_config_bytes(path, where), where)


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


def check_outputs_apart(file: Path, file_what: str, folder: Path, folder_what: str) -> None:
    """Refuse an output file that lies inside an output folder of the same command (e.g.
    ``--json D/results.json`` with ``--out D``): one would overwrite the other."""
    inner, outer = Path(os.path.abspath(file)), Path(os.path.abspath(folder))
    if inner == outer or outer in inner.parents:
        raise ConfigError(
            f"{file_what} {str(file)!r} lies inside {folder_what} {str(folder)!r}, which matsmi "
            f"writes whole: give {file_what} a path outside it"
        )


# ----------------------------------------------------------------------- output folders


def read_json_head(path: Path, max_bytes: int = 64 << 20) -> Any:
    """The JSON value in ``path``, or None where it is missing, larger than ``max_bytes``, or
    not JSON: for recognising a file matsmi wrote, never for reading its data."""
    try:
        if Path(path).stat().st_size > max_bytes:
            return None
        return json.loads(Path(path).read_bytes())
    except (OSError, ValueError, RecursionError):
        return None


MARKER = "matsmi-output.json"
"""The file that marks a folder as a matsmi output: ``{"format": MARKER_FORMAT, "kind": ...,
"matsmi_version": ..., "created_utc": ...}``, and for a folder written whole the sha256 of
each file in it (``"files"``)."""
MARKER_FORMAT = "matsmi-output/1"
_SHOWN = 4  # foreign entries named in a refusal


def sha256_file(path: Path) -> str:
    """The sha256 of a file's bytes, as hex: how matsmi names the exact file it read or
    wrote (output markers, evaluated runs and plans, library sources)."""
    with Path(path).open("rb") as fh:
        return hashlib.file_digest(fh, "sha256").hexdigest()


def _libc_exchange() -> Callable[[Path, Path], bool]:
    """``renameat2(RENAME_EXCHANGE)`` (Linux 3.15+, glibc 2.28+): swaps two paths in one
    step, so a reader sees the old folder or the new one, never neither. Returns a function
    that reports False where the call is not available (another OS, an old kernel, or a
    filesystem without it), and the caller falls back to two renames."""
    name = ctypes.util.find_library("c")
    libc = ctypes.CDLL(name, use_errno=True) if name else None
    call = getattr(libc, "renameat2", None)
    if call is None:
        return lambda _a, _b: False
    at_fdcwd, rename_exchange = -100, 2

    def exchange(a: Path, b: Path) -> bool:
        done = call(at_fdcwd, os.fsencode(a), at_fdcwd, os.fsencode(b), rename_exchange)
        if done == 0:
            return True
        errno = ctypes.get_errno()
        if errno in (22, 38, 95):  # EINVAL, ENOSYS, EOPNOTSUPP: not here; use two renames
            return False
        raise OSError(errno, os.strerror(errno), str(b))

    return exchange


_exchange = _libc_exchange()


@dataclass(frozen=True)
class OutputDir:
    """A folder that one kind of matsmi output owns (module docstring: "Output folders").

    ``kind`` names the output (``"evaluate"``, ``"train"``, ...); ``what`` the option that named
    the folder, for messages; ``files`` the names (relative to the folder) that the output
    writes, checked before any work. ``legacy`` recognises a folder that an earlier matsmi wrote
    before folders were marked (its run or grid files): such a folder is accepted and marked.

    The rules: a folder is writable when it is new, empty, or holds a :data:`MARKER` of the same
    kind (or is ``legacy``); a folder written whole (:meth:`replace`) must in addition hold
    nothing but the files its marker lists, so a file the user put there is never swapped away.
    """

    path: Path
    kind: str
    what: str = "--out"
    legacy: Callable[[Path], bool] | None = None
    files: tuple[str, ...] = ()

    def marker(self) -> dict | None:
        """The folder's marker, or None where there is none; a marker that is not one is a
        ConfigError (the folder is then not matsmi's to write)."""
        path = Path(self.path) / MARKER
        if not path.exists():
            return None
        try:
            doc = json.loads(path.read_bytes())
        except (OSError, ValueError, RecursionError):
            doc = None
        if not (isinstance(doc, dict) and doc.get("format") == MARKER_FORMAT):
            raise ConfigError(
                f"{self.what} {str(self.path)!r}: {MARKER} is not a matsmi marker "
                f"(format {MARKER_FORMAT!r}): choose another {self.what}"
            )
        if not isinstance(doc.get("kind"), str) or not isinstance(doc.get("files", {}), dict):
            raise ConfigError(
                f"{self.what} {str(self.path)!r}: {MARKER} is damaged (no kind, or files that "
                f"are not a mapping): choose another {self.what}"
            )
        return doc

    def _foreign(self, entries: list[str], listed: Iterable[str]) -> list[str]:
        """The entries of a folder written whole that matsmi did not write: any not listed,
        and a listed name that is now a folder (its outputs are files only)."""
        known = {MARKER, *listed}
        folder = Path(self.path)
        return [e for e in entries if e not in known or not (folder / e).is_file()]

    def check(self, files: Iterable[str] = (), whole: bool = False) -> OutputDir:
        """Refuse, before any work, a folder this output may not be written into (a file in
        its place, no writable folder at or above it, a folder of the user's or of another kind
        of output), or one where a file this output writes (:attr:`files`, and ``files``: names
        relative to it) would meet a directory or something that is not a file. With
        ``whole``, the folder is to be replaced (:meth:`replace`): it must hold only what its
        marker lists. Creates nothing."""
        path = Path(self.path)
        files = [*self.files, *files]
        check_output_dir(path, self.what)
        entries = sorted(e.name for e in path.iterdir()) if path.is_dir() else []
        if entries:
            marker = self.marker()
            if marker is None and not (self.legacy is not None and self.legacy(path)):
                shown = ", ".join(entries[:_SHOWN]) + (", ..." if len(entries) > _SHOWN else "")
                raise ConfigError(
                    f"{self.what} {str(path)!r} holds files matsmi did not write ({shown}); "
                    f"matsmi writes only into a new or empty folder or one it wrote: choose "
                    f"another {self.what}"
                )
            if marker is not None and marker["kind"] != self.kind:
                raise ConfigError(
                    f"{self.what} {str(path)!r} holds a matsmi {marker['kind']} output, not "
                    f"a {self.kind} one: choose another {self.what}"
                )
            if whole:  # an unmarked (legacy) folder may hold the files this output writes
                listed = marker.get("files", {}) if marker is not None else files
                foreign = self._foreign(entries, listed)
                if foreign:
                    shown = ", ".join(foreign[:_SHOWN]) + ("..." if len(foreign) > _SHOWN else "")
                    raise ConfigError(
                        f"{self.what} {str(path)!r} holds files matsmi did not write ({shown}) "
                        f"beside its {self.kind} output, which is replaced whole: move them "
                        f"or choose another {self.what}"
                    )
        for name in files:
            target = path / name
            if whole:
                continue  # the folder is rebuilt from nothing: what it holds now is replaced
            if target.is_dir():
                raise ConfigError(
                    f"{self.what} {str(path)!r}: {str(target)!r} is a directory where matsmi "
                    f"writes a file: remove it or choose another {self.what}"
                )
            if target.exists() and not target.is_file():
                raise ConfigError(
                    f"{self.what} {str(path)!r}: {str(target)!r} is not a regular file: "
                    f"remove it or choose another {self.what}"
                )
            for parent in target.relative_to(path).parents:
                if (path / parent).exists() and not (path / parent).is_dir():
                    raise ConfigError(
                        f"{self.what} {str(path)!r}: {str(path / parent)!r} is a file where "
                        f"matsmi makes a folder: remove it or choose another {self.what}"
                    )
        return self

    def _marker_text(self, files: dict[str, str] | None = None) -> str:
        from matsmi import __version__

        doc: dict[str, Any] = {
            "format": MARKER_FORMAT,
            "kind": self.kind,
            "matsmi_version": __version__,
            "created_utc": _dt.datetime.now(_dt.UTC).strftime("%Y-%m-%dT%H:%M:%SZ"),
        }
        if files is not None:
            doc["files"] = files
        return json.dumps(doc, indent=2) + "\n"

    def claim(self) -> Path:
        """Make the folder (checked again: it may have changed since :meth:`check`) and mark
        it as this kind's, for an output written file by file (a training run, a grid)."""
        self.check()
        path = Path(self.path)
        path.mkdir(parents=True, exist_ok=True)
        if self.marker() is None:
            atomic_write_text(path / MARKER, self._marker_text())
        return path

    @contextmanager
    def replace(self) -> Iterator[Path]:
        """Build the folder's new contents in a fresh sibling folder (the context's value) and
        swap it in whole when the block ends: an interruption at any moment leaves the old
        output or the new one, never a mix. The new folder's marker lists the sha256 of every
        file in it. A block that raises leaves the old folder as it was."""
        path = Path(os.path.abspath(self.path))
        self.check(whole=True)
        path.parent.mkdir(parents=True, exist_ok=True)
        staging = Path(tempfile.mkdtemp(dir=path.parent, prefix=f".{path.name}.matsmi-new-"))
        os.chmod(staging, 0o777 & ~_UMASK)
        try:
            yield staging
            files = {
                str(p.relative_to(staging)): sha256_file(p)
                for p in sorted(staging.rglob("*"))
                if p.is_file()
            }
            atomic_write_text(staging / MARKER, self._marker_text(files))
            self.check(whole=True)  # again: the folder may have changed during the work
            if path.is_dir() and _exchange(staging, path):
                shutil.rmtree(staging, ignore_errors=True)  # it now holds the old output
            else:
                self._swap_by_renames(staging, path)
        except BaseException:
            shutil.rmtree(staging, ignore_errors=True)
            raise

    @staticmethod
    def _swap_by_renames(staging: Path, path: Path) -> None:
        """Where paths cannot be exchanged in one step: the old folder is renamed aside, the
        new one into place, the old one removed."""
        if not path.exists():
            os.rename(staging, path)
            return
        old = Path(tempfile.mkdtemp(dir=path.parent, prefix=f".{path.name}.matsmi-old-"))
        os.rename(path, old / path.name)
        os.rename(staging, path)
        shutil.rmtree(old, ignore_errors=True)

    def manifest_problems(self) -> list[str]:
        """For a reader: the files of a folder written whole that do not match its marker
        (changed, missing), as messages; empty for an intact folder or an unmarked one."""
        marker = self.marker()
        if marker is None:
            return []
        problems = []
        for name, digest in marker.get("files", {}).items():
            target = Path(self.path) / name
            if not target.is_file():
                problems.append(f"{name} is missing")
            elif sha256_file(target) != digest:
                problems.append(f"{name} was changed after matsmi wrote it")
        return problems
