"""Drifter tracks in the local frame: :class:`TrackSet`, the CSV reader and :func:`read_tracks`.

A CSV holds ``track_id,time_s,x_m,y_m`` (already local metres) or ``track_id,time_s,lon,lat``
(degrees, projected about the mean fix by :mod:`matsmi.ocean.projection`). CF trajectory NetCDF
is read by :mod:`matsmi.ocean.trajectory`, imported only when such a file is given, so reading a
CSV or a library never loads xarray. Track times are seconds since that track's first fix; the
file's own time of each first fix goes to ``provenance["track_start_time_s"]``.
"""

from __future__ import annotations

import csv
import io
import math
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from matsmi.errors import DataError
from matsmi.ocean.projection import EARTH_RADIUS_M, lonlat_to_local_m, mean_lonlat
from matsmi.ocean.provenance import base_provenance, check_json, existing_file

TRACK_SUFFIXES = (".csv", ".nc", ".nc4")
MAX_POSITION_M = 2.0 * math.pi * EARTH_RADIUS_M
"""No position in a local frame lies farther from its reference than the Earth's circumference
(about 40 030 km); beyond it a "metre" column holds something else, and float32 libraries and
drift windows would lose it (or overflow) without a word."""

_CSV_KEYS = ("track_id", "time_s")
_CSV_FORMS = (("x_m", "y_m"), ("lon", "lat"))
_TEXT_BOMS = {b"\xff\xfe": "UTF-16", b"\xfe\xff": "UTF-16"}


@dataclass(frozen=True)
class TrackSet:
    """Drifter tracks in a local tangent-plane frame.

    ``time_s[k]`` is ``[T_k]`` float64, strictly increasing, seconds since track k's first fix;
    ``xy_m[k]`` is ``[T_k, 2]`` float64 ``(x east, y north)`` metres from the set's reference
    point. Construction validates and coerces, so a TrackSet in hand is always usable.
    """

    track_ids: tuple[str, ...]
    time_s: tuple[np.ndarray, ...]
    xy_m: tuple[np.ndarray, ...]
    provenance: dict

    def __post_init__(self) -> None:
        object.__setattr__(self, "track_ids", tuple(str(i) for i in self.track_ids))
        object.__setattr__(
            self, "time_s", tuple(np.asarray(t, dtype=np.float64) for t in self.time_s)
        )
        object.__setattr__(self, "xy_m", tuple(np.asarray(a, dtype=np.float64) for a in self.xy_m))
        _check_tracks(self)


def _check_tracks(tracks: TrackSet) -> None:
    """The invariants the simulator assumes: matching lengths, unique ids, finite, increasing,
    positions on the globe."""
    check_json(tracks.provenance, "TrackSet")
    source = tracks.provenance.get("source")
    where = f"{source}: " if source else ""
    n = len(tracks.track_ids)
    if len(tracks.time_s) != n or len(tracks.xy_m) != n:
        raise DataError(
            f"{where}TrackSet has {n} ids, {len(tracks.time_s)} time arrays and "
            f"{len(tracks.xy_m)} position arrays; they must match"
        )
    if len(set(tracks.track_ids)) != n:
        raise DataError(f"{where}TrackSet track ids must be unique")
    for tid, t, xy in zip(tracks.track_ids, tracks.time_s, tracks.xy_m, strict=True):
        if t.ndim != 1 or t.size < 2 or xy.shape != (t.size, 2):
            raise DataError(
                f"{where}track {tid!r}: need time [T>=2] and xy [T, 2], got {t.shape} and "
                f"{xy.shape}"
            )
        if not (np.isfinite(t).all() and np.isfinite(xy).all()):
            raise DataError(f"{where}track {tid!r}: times and positions must be finite")
        if not (np.diff(t) > 0).all():
            raise DataError(f"{where}track {tid!r}: times must be strictly increasing")
        farthest_m = float(np.abs(xy).max())
        if farthest_m > MAX_POSITION_M:
            raise DataError(
                f"{where}track {tid!r}: a position lies {farthest_m:.3g} m from the reference, "
                f"farther than the Earth's circumference ({MAX_POSITION_M:.4g} m); x_m/y_m must "
                "be metres in a local frame"
            )


def _csv_text(path: Path) -> str:
    """The file as text, refusing binary and UTF-16 files with a message instead of garbage."""
    raw = path.read_bytes()
    encoding = next((name for bom, name in _TEXT_BOMS.items() if raw.startswith(bom)), None)
    if encoding is not None or b"\x00" in raw:
        kind = f"{encoding} text" if encoding else "binary data or UTF-16 text (it holds NUL bytes)"
        raise DataError(
            f"{path.name}: not a UTF-8 tracks CSV: the file is {kind}; save it as UTF-8"
        )
    try:
        return raw.decode("utf-8-sig")
    except UnicodeDecodeError as err:
        raise DataError(
            f"{path.name}: not a UTF-8 tracks CSV: byte {err.start} ({raw[err.start : err.start + 1]!r}) "
            "is not UTF-8 text; save it as UTF-8"
        ) from None


def _csv_columns(path: Path, header: list[str]) -> tuple[dict[str, int], tuple[str, str]]:
    """Column indices by name, and which position form (x_m/y_m or lon/lat) the file uses."""
    names = [h.strip().lower() for h in header]
    forms_missing = [[c for c in (*_CSV_KEYS, *form) if c not in names] for form in _CSV_FORMS]
    best = min(range(len(_CSV_FORMS)), key=lambda i: len(forms_missing[i]))
    if forms_missing[best]:
        accepted = " or ".join(f"'{','.join((*_CSV_KEYS, *f))}'" for f in _CSV_FORMS)
        raise DataError(
            f"{path.name}: missing column(s) {', '.join(forms_missing[best])}; the header must "
            f"be {accepted} (found: {','.join(h.strip() for h in header)!r})"
        )
    form = _CSV_FORMS[best]
    return {c: names.index(c) for c in (*_CSV_KEYS, *form)}, form


def _csv_number(path: Path, row: list[str], column: str, index: int, line: int, tid: str) -> float:
    """One numeric cell, or a DataError naming file, row, track and column."""
    raw = row[index].strip() if index < len(row) else ""
    where = f"{path.name}: row {line}, track {tid!r}, column {column!r}"
    try:
        value = float(raw)
    except ValueError:
        raise DataError(f"{where}: non-numeric value {raw!r}") from None
    if math.isnan(value):
        raise DataError(f"{where}: value is NaN")
    if math.isinf(value):
        raise DataError(f"{where}: value {raw!r} is not finite")
    return value


def _csv_fixes(path: Path, reader, cols: dict[str, int], form) -> dict[str, list]:
    """Fixes grouped by track id in order of first appearance: id -> [(row, t, a, b), ...]."""
    fixes: dict[str, list] = {}
    for row in reader:
        if not any(cell.strip() for cell in row):
            continue
        line = reader.line_num
        tid = row[cols["track_id"]].strip() if cols["track_id"] < len(row) else ""
        if not tid:
            raise DataError(f"{path.name}: row {line}: empty track_id")
        t, a, b = (_csv_number(path, row, c, cols[c], line, tid) for c in ("time_s", *form))
        track = fixes.setdefault(tid, [])
        if track and t <= track[-1][1]:
            raise DataError(
                f"{path.name}: track {tid!r}: time_s not strictly increasing at row {line} "
                f"({t:g} after {track[-1][1]:g} at row {track[-1][0]})"
            )
        track.append((line, t, a, b))
    return fixes


def _check_csv_tracks(path: Path, fixes: dict[str, list], form) -> None:
    """Whole-track checks: something to read, two fixes per track, positions on the globe."""
    if not fixes:
        raise DataError(f"{path.name}: file is empty (a header but no data rows)")
    for tid, track in fixes.items():
        if len(track) < 2:
            raise DataError(
                f"{path.name}: track {tid!r} has only 1 fix (row {track[0][0]}); "
                "each track needs at least 2"
            )
        if form == ("lon", "lat"):
            for line, _, lon, lat in track:
                if not -90.0 <= lat <= 90.0:
                    raise DataError(
                        f"{path.name}: row {line}, track {tid!r}: lat {lat:g} outside [-90, 90]"
                    )
                if not -180.0 <= lon < 360.0:
                    raise DataError(
                        f"{path.name}: row {line}, track {tid!r}: lon {lon:g} outside [-180, 360)"
                    )


def read_tracks_csv(path) -> TrackSet:
    """Read drifter tracks from CSV.

    Header either ``track_id,time_s,x_m,y_m`` (already local metres) or
    ``track_id,time_s,lon,lat`` (degrees; projected about the mean lon/lat of all fixes).
    Column names are case-insensitive, extra columns are ignored, blank lines are skipped.
    Rows of a track need not be contiguous, but its time must increase in file order. The file
    must be UTF-8 (a byte-order mark is fine); binary and UTF-16 files are refused.

    Row numbers in error messages are file line numbers: the header is row 1, the first data
    row is row 2, so a message can be followed straight to the line in an editor.
    """
    path = existing_file(path, "tracks CSV")
    reader = csv.reader(io.StringIO(_csv_text(path), newline=""))
    try:
        header = next((row for row in reader if any(c.strip() for c in row)), None)
        if header is None:
            raise DataError(f"{path.name}: file is empty (no header, no data rows)")
        cols, form = _csv_columns(path, header)
        fixes = _csv_fixes(path, reader, cols, form)
    except csv.Error as err:
        raise DataError(
            f"{path.name}: row {reader.line_num}: not readable as CSV ({err})"
        ) from None
    _check_csv_tracks(path, fixes, form)
    provenance = base_provenance(path, "read_tracks_csv", {"columns": ",".join(cols)})
    arrays = {tid: np.array([fix[1:] for fix in track]) for tid, track in fixes.items()}  # [T, 3]
    if form == ("lon", "lat"):
        every = np.concatenate(list(arrays.values()))  # [N, 3]
        lon0, lat0 = mean_lonlat(every[:, 1], every[:, 2])
        provenance["reference_lonlat_deg"] = [lon0, lat0]
        xy = {k: lonlat_to_local_m(a[:, 1], a[:, 2], lon0, lat0) for k, a in arrays.items()}
    else:
        xy = {k: a[:, 1:] for k, a in arrays.items()}
    provenance["track_start_time_s"] = {k: float(a[0, 0]) for k, a in arrays.items()}
    return TrackSet(
        track_ids=tuple(arrays),
        time_s=tuple(a[:, 0] - a[0, 0] for a in arrays.values()),
        xy_m=tuple(xy.values()),
        provenance=provenance,
    )


def read_tracks(path) -> TrackSet:
    """Read tracks from ``.csv`` or ``.nc``/``.nc4``, chosen by suffix."""
    path = Path(path)
    suffix = path.suffix.lower()
    if suffix == ".csv":
        return read_tracks_csv(path)
    if suffix in (".nc", ".nc4"):
        from matsmi.ocean.trajectory import read_tracks_netcdf

        return read_tracks_netcdf(path)
    raise DataError(
        f"tracks file {path.name!r} has suffix {suffix or '(none)'!r}; accepted: "
        f"{', '.join(TRACK_SUFFIXES)} (a saved .npz library is read with load_library)"
    )
