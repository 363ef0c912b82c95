"""Drift libraries: cleaned drifter tracks kept as one small ``.npz`` that runs read without xarray.

:func:`drop_stationary` removes stretches where a drifter was stranded or stopped, because
replaying a stranded drifter would give a "drifting" target that never moves (docs/design.md,
"Drift"). :func:`save_library` / :func:`load_library` keep the cleaned set; :func:`build_library`
does all three, as ``matsmi data build-library``.

Libraries are files matsmi reads, so they never run code: arrays only (``allow_pickle=False``),
a file holding Python objects is refused before anything in it is loaded, and every array is
checked against the layout before use. Libraries are files matsmi writes, so it writes only its
own: the output must end in ``.npz``, must not be the source, and an existing file is replaced
only when it is a matsmi library; the write is atomic (:func:`matsmi.files.atomic_write_bytes`).
"""

from __future__ import annotations

import io
import itertools
import json
import math
import os
import zipfile
from pathlib import Path

import numpy as np

from matsmi.errors import ConfigError, DataError
from matsmi.files import atomic_write_bytes, check_output_file
from matsmi.ocean.provenance import existing_file
from matsmi.ocean.tracks import TrackSet, read_tracks

WINDOW_S = 6 * 3600.0
MAX_GAP_S = 3 * 3600.0
LIBRARY_FORMAT = "matsmi-track-library"
LIBRARY_VERSION = 1
MAX_LIBRARY_BYTES = 2**30
"""Largest uncompressed library matsmi loads (the shipped one is 130 kB): a zip member can
claim any size, and loading it would exhaust memory before any check ran."""
_LIBRARY_KEYS = ("format_version", "track_ids", "offsets", "time_s", "xy_m", "provenance_json")
_ZIP_SIGNATURES = (b"PK\x03\x04", b"PK\x05\x06")
_NPY_SIGNATURE = b"\x93NUMPY"
_BUILD_HINT = "build one with `matsmi data build-library`"


# --------------------------------------------------------------------------------------------
# stationary stretches
# --------------------------------------------------------------------------------------------


def _check_stationary_options(min_speed_mps, window_s, max_gap_s) -> None:
    """Refuse thresholds that would silently change the result (NaN compares False everywhere)."""
    checks = (
        ("min_speed_mps", min_speed_mps, "a finite number >= 0 (m/s)", lambda v: 0 <= v < math.inf),
        ("window_s", window_s, "a finite number > 0 (s)", lambda v: 0 < v < math.inf),
        ("max_gap_s", max_gap_s, "a number > 0 (s; inf never splits)", lambda v: v > 0),
    )
    for name, value, want, ok in checks:
        try:
            number = float(value)
        except (TypeError, ValueError):
            number = math.nan
        if isinstance(value, bool) or not ok(number):
            raise ConfigError(f"{name} must be {want}, got {value!r}")


def _gap_segments(time_s: np.ndarray, max_gap_s: float) -> list[tuple[int, int]]:
    """``[start, stop)`` index ranges between time gaps longer than ``max_gap_s``."""
    cuts = np.flatnonzero(np.diff(time_s) > max_gap_s) + 1
    bounds = np.concatenate([[0], cuts, [time_s.size]])
    return [(int(a), int(b)) for a, b in itertools.pairwise(bounds)]


def _stationary_mask(time_s: np.ndarray, xy_m: np.ndarray, window_s: float, min_disp_m: float):
    """``[T]`` bool: fixes inside any window whose net displacement is below ``min_disp_m``.

    A window starts at every fix and ends ``window_s`` later (position interpolated); windows
    running past the segment's end are not judged. Removing every fix of every slow window
    guarantees that each window left inside a kept piece moves at least ``min_disp_m``.
    """
    end_s = time_s + window_s
    end_xy = np.column_stack([np.interp(end_s, time_s, xy_m[:, i]) for i in range(2)])  # [T, 2]
    slow = (end_s <= time_s[-1]) & (np.linalg.norm(end_xy - xy_m, axis=1) < min_disp_m)
    starts = np.flatnonzero(slow)
    stops = np.searchsorted(time_s, end_s[starts], side="right")
    cover = np.zeros(time_s.size + 1, dtype=np.int64)
    np.add.at(cover, starts, 1)
    np.add.at(cover, stops, -1)
    return np.cumsum(cover[:-1]) > 0


def _true_runs(mask: np.ndarray) -> list[tuple[int, int]]:
    """``[start, stop)`` ranges of consecutive True values."""
    edges = np.diff(np.concatenate([[0], mask.astype(np.int8), [0]]))
    return list(zip(np.flatnonzero(edges == 1), np.flatnonzero(edges == -1), strict=True))


def _split_track(time_s, xy_m, min_disp_m, window_s, max_gap_s) -> tuple[list, list]:
    """Kept ``(start, stop)`` index ranges of one track, and the dropped stretches with reasons."""
    kept, dropped = [], []
    for a, b in _gap_segments(time_s, max_gap_s):
        t, xy = time_s[a:b], xy_m[a:b]
        still = _stationary_mask(t, xy, window_s, min_disp_m)
        dropped += [(a + i, a + j - 1, "stationary") for i, j in _true_runs(still)]
        for i, j in _true_runs(~still):
            if t[j - 1] - t[i] >= window_s:
                kept.append((a + i, a + j))
            else:
                dropped.append((a + i, a + j - 1, "shorter than window"))
    return kept, dropped


def _piece_ids(tid: str, kept: list, n_fixes: int) -> list[str]:
    """A track kept whole keeps its id; pieces of an altered track are "<id>.0", "<id>.1", ..."""
    if kept == [(0, n_fixes)]:
        return [tid]
    return [f"{tid}.{k}" for k in range(len(kept))]


def drop_stationary(
    tracks: TrackSet,
    min_speed_mps: float = 0.02,
    window_s: float = WINDOW_S,
    *,
    max_gap_s: float = MAX_GAP_S,
) -> TrackSet:
    """Remove stretches where a drifter barely moves (stranded, grounded, picked up).

    A stretch is stationary when the net displacement over ``window_s`` is below
    ``min_speed_mps * window_s``; tracks are also split at time gaps longer than ``max_gap_s``
    (3 h), since interpolating across them would invent motion. With the 6 h default a few
    stretches of a drifting drifter whose tidal or inertial loop (12.4 h at 76°N) brings it back
    near where it was are dropped too; a one-day window would instead drop whole days of slow
    net drift (measured on the Barents file: 1 160 h kept instead of 1 354 h). Pieces shorter than
    ``window_s`` are dropped. Kept pieces restart their time at 0; their placement in the parent
    track and every dropped stretch are recorded in ``provenance["drop_stationary"]``.
    """
    _check_stationary_options(min_speed_mps, window_s, max_gap_s)
    ids, times, xys, pieces, dropped = [], [], [], {}, []
    for tid, t, xy in zip(tracks.track_ids, tracks.time_s, tracks.xy_m, strict=True):
        kept, gone = _split_track(t, xy, min_speed_mps * window_s, window_s, max_gap_s)
        for pid, (a, b) in zip(_piece_ids(tid, kept, t.size), kept, strict=True):
            ids.append(pid)
            times.append(t[a:b] - t[a])
            xys.append(xy[a:b])
            pieces[pid] = {"parent": tid, "start_s": float(t[a]), "end_s": float(t[b - 1])}
        dropped += [
            {"track_id": tid, "start_s": float(t[a]), "end_s": float(t[b]), "reason": why}
            for a, b, why in gone
        ]
    if not ids:
        raise DataError(
            f"drop_stationary: no moving stretch of at least {window_s:g} s is left "
            f"(min_speed_mps={min_speed_mps:g}) in {tracks.provenance.get('source', 'tracks')}"
        )
    record = {
        "min_speed_mps": float(min_speed_mps),
        "window_s": float(window_s),
        "max_gap_s": float(max_gap_s),
        "input_duration_s": float(sum(t[-1] for t in tracks.time_s)),
        "kept_duration_s": float(sum(t[-1] for t in times)),
        "pieces": pieces,
        "dropped": dropped,
    }
    if "drop_stationary" in tracks.provenance:
        record["previous"] = tracks.provenance["drop_stationary"]
    provenance = {**tracks.provenance, "drop_stationary": record}
    return TrackSet(tuple(ids), tuple(times), tuple(xys), provenance)


# --------------------------------------------------------------------------------------------
# reading library files
# --------------------------------------------------------------------------------------------


def _read_npz(path: Path) -> dict[str, np.ndarray]:
    """Every member of an ``.npz`` as an array, loading no Python object and no huge member."""
    not_library = f"{path.name}: not a matsmi track library .npz"
    with path.open("rb") as f:
        head = f.read(len(_NPY_SIGNATURE))
    if not head.startswith(_ZIP_SIGNATURES):
        what = "a single .npy array" if head == _NPY_SIGNATURE else "the file is not a zip archive"
        raise DataError(f"{not_library} ({what}); {_BUILD_HINT}")
    try:
        with zipfile.ZipFile(path) as archive:
            size = sum(member.file_size for member in archive.infolist())
        if size > MAX_LIBRARY_BYTES:
            raise DataError(
                f"{not_library}: its members hold {size:,} bytes uncompressed; matsmi loads "
                f"libraries up to {MAX_LIBRARY_BYTES:,} bytes"
            )
        data = {}
        with np.load(path, allow_pickle=False) as npz:
            for key in npz.files:
                try:
                    data[key] = npz[key]
                except ValueError as err:
                    if "allow_pickle" not in str(err):
                        raise
                    raise DataError(
                        f"{not_library}: member {key!r} holds Python objects (pickled data), "
                        "which matsmi never loads"
                    ) from None
    except DataError:
        raise
    except Exception as err:
        # zipfile, zlib and numpy's .npy header parser (ast, tokenize) each raise their own
        # types on damaged bytes; pickles are already off, so any failure here is the file's.
        raise DataError(f"{not_library} (damaged archive: {type(err).__name__}: {err})") from None
    return data


def _library_arrays(path: Path, data: dict[str, np.ndarray]) -> tuple:
    """The layout :func:`save_library` writes, checked array by array: (ids, offsets, time_s,
    xy_m, provenance). Anything else is a DataError naming the array."""
    damaged = f"{path.name}: damaged matsmi track library"
    if "matsmi_format" not in data or str(data["matsmi_format"]) != LIBRARY_FORMAT:
        raise DataError(
            f"{path.name}: not a matsmi track library .npz (no {LIBRARY_FORMAT!r} marker); "
            f"{_BUILD_HINT}"
        )
    missing = [k for k in _LIBRARY_KEYS if k not in data]
    if missing:
        raise DataError(f"{damaged} (missing {', '.join(missing)})")
    version, offsets, ids = data["format_version"], data["offsets"], data["track_ids"]
    time_s, xy_m, prov = data["time_s"], data["xy_m"], data["provenance_json"]
    if version.shape != () or version.dtype.kind not in "iu":
        raise DataError(f"{damaged} (format_version must be one integer)")
    if int(version) > LIBRARY_VERSION:
        raise DataError(
            f"{path.name}: library format {int(version)} is newer than this matsmi reads "
            f"({LIBRARY_VERSION})"
        )
    if time_s.ndim != 1 or time_s.dtype.kind != "f":
        raise DataError(f"{damaged} (time_s must be 1-D floats, got {time_s.dtype} {time_s.shape})")
    if xy_m.shape != (time_s.size, 2) or xy_m.dtype.kind != "f":
        raise DataError(f"{damaged} (xy_m must be [{time_s.size}, 2] floats, got {xy_m.shape})")
    if ids.ndim != 1 or ids.dtype.kind != "U":
        raise DataError(f"{damaged} (track_ids must be 1-D strings)")
    if (
        offsets.shape != (ids.size + 1,)
        or offsets.dtype.kind not in "iu"
        or offsets[0] != 0
        or offsets[-1] != time_s.size
        or (np.diff(offsets) < 0).any()
    ):
        raise DataError(f"{damaged} (offsets must run from 0 to {time_s.size}, one per track + 1)")
    try:
        provenance = json.loads(str(prov)) if prov.shape == () else None
    except ValueError:
        provenance = None
    if not isinstance(provenance, dict):
        raise DataError(f"{damaged} (provenance_json must be one JSON object)")
    return ids, offsets, time_s, xy_m, provenance


def load_library(path) -> TrackSet:
    """Read a library written by :func:`save_library` (positions come back as float64)."""
    path = existing_file(path, "track library")
    ids, offsets, time_s, xy_m, provenance = _library_arrays(path, _read_npz(path))
    bounds = offsets[1:-1]
    return TrackSet(
        track_ids=tuple(str(i) for i in ids),
        time_s=tuple(np.split(time_s.astype(np.float64), bounds)),
        xy_m=tuple(np.split(xy_m.astype(np.float64), bounds)),
        provenance=provenance,
    )


def is_library(path) -> bool:
    """Whether ``path`` is a file matsmi wrote as a track library (its marker is enough)."""
    try:
        data = _read_npz(Path(path))
    except (DataError, OSError):
        return False
    return str(data.get("matsmi_format", "")) == LIBRARY_FORMAT


# --------------------------------------------------------------------------------------------
# writing library files
# --------------------------------------------------------------------------------------------


def check_library_output(path, source=None) -> Path:
    """Refuse an output that is not a file matsmi may write: a directory, a name without
    ``.npz``, the source itself, or an existing file that is not a matsmi library. Called before
    any work, so a refusal costs nothing."""
    path = Path(path)
    if path.is_dir():
        raise DataError(
            f"library output {str(path)!r} is a directory; give a file name such as "
            f"{str(path / 'library.npz')!r}"
        )
    both_exist = source is not None and path.exists() and Path(source).exists()
    if both_exist and os.path.samefile(path, source):
        raise DataError(
            f"library output {str(path)!r} is the source file {str(source)!r}; matsmi never "
            "writes over its input: choose another name ending in .npz"
        )
    if path.suffix.lower() != ".npz":
        raise DataError(f"library output {path.name!r} must end in .npz (a matsmi track library)")
    if path.exists() and not is_library(path):
        raise DataError(
            f"library output {str(path)!r} exists and is not a matsmi track library; matsmi "
            "replaces only its own files: choose another name or remove it"
        )
    return check_output_file(path, "library output")  # under a file, read-only, /proc


def save_library(tracks: TrackSet, path) -> None:
    """Write a track set as one compressed ``.npz`` readable without pickle.

    Layout: ``time_s`` [N] float64 and ``xy_m`` [N, 2] float32 (all tracks concatenated),
    ``offsets`` [K+1] int64 (track k is rows ``offsets[k]:offsets[k+1]``), ``track_ids`` [K]
    unicode, ``provenance_json`` and a format marker. float32 keeps positions to ~1 cm at
    300 km from the reference, far below drifter GPS error, for half the size.
    """
    path = check_library_output(path)
    sizes = [t.size for t in tracks.time_s]
    arrays = {
        "matsmi_format": np.array(LIBRARY_FORMAT),
        "format_version": np.array(LIBRARY_VERSION),
        "track_ids": np.array(tracks.track_ids, dtype=np.str_),
        "offsets": np.concatenate([[0], np.cumsum(sizes)]).astype(np.int64),
        "time_s": np.concatenate(tracks.time_s) if sizes else np.zeros(0),
        "xy_m": (np.concatenate(tracks.xy_m) if sizes else np.zeros((0, 2))).astype(np.float32),
        "provenance_json": np.array(json.dumps(tracks.provenance)),
    }
    buffer = io.BytesIO()
    np.savez_compressed(buffer, **arrays)
    path.parent.mkdir(parents=True, exist_ok=True)
    atomic_write_bytes(path, buffer.getvalue())


def build_library(source, out, *, min_speed_mps: float = 0.02) -> TrackSet:
    """Read, clean and save a drift library; returns the set exactly as saved (float32 xy).

    The output and the threshold are checked before the source is read."""
    _check_stationary_options(min_speed_mps, WINDOW_S, MAX_GAP_S)
    check_library_output(out, source)
    save_library(drop_stationary(read_tracks(source), min_speed_mps=min_speed_mps), out)
    return load_library(out)
