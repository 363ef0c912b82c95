"""Real ocean data for the simulator: drifter tracks and surface current fields, in local metres.

The simulator works in a flat local frame, so everything read here is converted once, at load
time, into metres east (x) and north (y) of a reference point, with times in seconds. Two kinds
of input drive the target's motion:

* **Drifter tracks** (:class:`TrackSet`): CSV (``track_id,time_s,x_m,y_m`` or
  ``track_id,time_s,lon,lat``) or CF trajectory NetCDF. :func:`drop_stationary` removes
  stretches where a drifter was stranded or stopped, because replaying a stranded drifter would
  give a "drifting" target that never moves. :func:`save_library` / :func:`load_library` keep the
  cleaned set as one small ``.npz`` so runs do not need xarray or the original file.
* **Current fields** (:class:`CurrentField`): gridded u/v from HF radar, ocean models (ROMS) or
  anything CF-like, resampled onto a regular local grid.

Conventions others rely on
--------------------------
* Projection: equirectangular tangent plane about a reference point (``lonlat_to_local_m``);
  x = R cos(lat0) dlon, y = R dlat, R = ``EARTH_RADIUS_M``. Distances are good to a fraction of a
  percent within ~50 km of the reference; far from it the east-west scale drifts with
  cos(lat)/cos(lat0).
* Points are ``[..., 2]`` arrays ordered ``(x east, y north)``; gridded fields are ``[T, Y, X]``
  (time, north, east) with ascending ``x_m`` / ``y_m``.
* Track times are seconds since that track's (or piece's) first fix; field times are seconds
  since the first frame. Absolute start times, when the file has them, are in ``provenance``.

Gaps in current fields
----------------------
Cells without a measurement (NaN, masked, land, outside radar coverage) are filled with the
value of the nearest cell that has one, frame by frame (``scipy.ndimage.distance_transform_edt``
with ``return_indices``). This keeps a drifting target moving with the closest measured current
instead of stopping dead at a coverage hole, and guarantees that NaN never reaches the
simulator. ``CurrentField.valid`` says where real data were, so callers can keep the search area
inside measured water if they want.

Provenance
----------
Every result carries a JSON-serialisable ``provenance`` dict with at least ``source`` (file
basename, never a path), ``sha256``, ``reader``, ``options``, ``created_by`` ("matsmi <version>")
and ``reference_lonlat_deg`` (``[lon, lat]`` or ``None``). Tracks add ``track_start_utc`` (NetCDF)
or ``track_start_time_s`` (CSV, the file's own time of each track's first fix) and, after
:func:`drop_stationary`, ``drop_stationary`` (pieces with their parent and span, dropped
stretches with reasons). Fields add ``reference_xy_m`` (projected files), ``variables``,
``components`` (coordinates, units, surface level and land mask used per variable),
``time_start_utc``, ``grid``, ``gap_fill`` and ``valid_fraction``.
"""

from __future__ import annotations

import csv
import hashlib
import importlib.metadata
import itertools
import json
import math
import zipfile
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import xarray as xr
from scipy import ndimage
from scipy.interpolate import griddata
from scipy.spatial import QhullError, cKDTree

from matsmi.errors import DataError

EARTH_RADIUS_M = 6_371_000.0
MAX_GAP_S = 3 * 3600.0
LIBRARY_FORMAT = "matsmi-track-library"
LIBRARY_VERSION = 1
_LIBRARY_KEYS = ("format_version", "track_ids", "offsets", "time_s", "xy_m", "provenance_json")

_TRACK_SUFFIXES = (".csv", ".nc", ".nc4")
_CSV_KEYS = ("track_id", "time_s")
_CSV_FORMS = (("x_m", "y_m"), ("lon", "lat"))

_VELOCITY_STANDARD_NAMES = (
    ("eastward_sea_water_velocity", "northward_sea_water_velocity"),
    ("surface_eastward_sea_water_velocity", "surface_northward_sea_water_velocity"),
    ("x_sea_water_velocity", "y_sea_water_velocity"),
    ("sea_water_x_velocity", "sea_water_y_velocity"),
    ("surface_sea_water_x_velocity", "surface_sea_water_y_velocity"),
)
_UNIT_TO_MPS = {
    "m s-1": 1.0,
    "m/s": 1.0,
    "meter second-1": 1.0,
    "metre second-1": 1.0,
    "meters second-1": 1.0,
    "metres second-1": 1.0,
    "m.s-1": 1.0,
    "cm s-1": 0.01,
    "cm/s": 0.01,
    "cm.s-1": 0.01,
    "centimeter second-1": 0.01,
}
_METRE_UNITS = {"m": 1.0, "meter": 1.0, "metre": 1.0, "meters": 1.0, "metres": 1.0, "km": 1000.0}
_LON_NAMES = ("longitude",)
_LAT_NAMES = ("latitude",)
_X_NAMES = ("projection_x_coordinate",)
_Y_NAMES = ("projection_y_coordinate",)
_VERTICAL_NAMES = {"z", "depth", "s_rho", "s_w", "lev", "level", "deptht", "depthu", "depthv"}
_TIME_NAMES = {"time", "ocean_time", "t"}


# --------------------------------------------------------------------------------------------
# shared helpers
# --------------------------------------------------------------------------------------------


def _matsmi_version() -> str:
    """Installed matsmi version, so a library or field can be traced to the code that made it."""
    try:
        return importlib.metadata.version("matsmi")
    except importlib.metadata.PackageNotFoundError:
        return "unknown"


def _file_sha256(path: Path) -> str:
    """Content hash of the source, so a library can be matched to the exact file it came from."""
    with path.open("rb") as f:
        return hashlib.file_digest(f, "sha256").hexdigest()


def _base_provenance(path: Path, reader: str, options: dict) -> dict:
    """The provenance keys every reader records (basename only: paths leak and do not travel)."""
    return {
        "source": path.name,
        "sha256": _file_sha256(path),
        "reader": reader,
        "options": options,
        "created_by": f"matsmi {_matsmi_version()}",
        "reference_lonlat_deg": None,
    }


def _existing_file(path, what: str) -> Path:
    """Turn a missing file into a DataError, so callers catch one error type for bad data."""
    path = Path(path)
    if not path.is_file():
        raise DataError(f"{what} {path.name!r}: no such file ({path})")
    return path


def _open_dataset(path: Path) -> xr.Dataset:
    """Open NetCDF with CF decoding (times, masks, scale factors), refusing unreadable files."""
    try:
        return xr.open_dataset(path)
    except (OSError, ValueError) as err:
        raise DataError(f"{path.name}: cannot be read as NetCDF ({err})") from err


def _check_json(provenance: dict, what: str) -> None:
    """Refuse provenance that could not be written into a library or run record."""
    try:
        json.dumps(provenance)
    except (TypeError, ValueError) as err:
        raise DataError(f"{what} provenance is not JSON-serialisable: {err}") from err


def _seconds_since_first(times: np.ndarray) -> np.ndarray:
    """Decoded datetime64 times -> float64 seconds since the first one."""
    return (times - times[0]) / np.timedelta64(1, "s")


def _iso(time: np.datetime64) -> str:
    """A datetime64 as an ISO-8601 UTC string to second precision (JSON-friendly)."""
    return str(np.datetime_as_string(time, unit="s")) + "Z"


# --------------------------------------------------------------------------------------------
# projection
# --------------------------------------------------------------------------------------------


def lonlat_to_local_m(lon_deg, lat_deg, lon0_deg, lat0_deg) -> np.ndarray:
    """Project lon/lat (degrees) to metres east/north of (lon0, lat0): ``[..., 2]``.

    Equirectangular tangent plane: x = R cos(lat0) dlon, y = R dlat (radians inside). It is
    simple, exactly invertible and regular-grid preserving, which is all a 20 km search area
    needs. Longitude differences are wrapped to [-180, 180) so the antimeridian is harmless.
    """
    lon = np.asarray(lon_deg, dtype=np.float64)
    lat = np.asarray(lat_deg, dtype=np.float64)
    dlon_deg = (lon - lon0_deg + 180.0) % 360.0 - 180.0
    x_m = EARTH_RADIUS_M * math.cos(math.radians(lat0_deg)) * np.radians(dlon_deg)
    y_m = EARTH_RADIUS_M * np.radians(lat - lat0_deg)
    return np.stack(np.broadcast_arrays(x_m, y_m), axis=-1)


def _mean_lonlat(lon_deg: np.ndarray, lat_deg: np.ndarray) -> tuple[float, float]:
    """Centroid of positions; longitudes averaged as offsets from the first so 180 is safe."""
    lon0 = float(lon_deg.flat[0])
    dlon = (lon_deg - lon0 + 180.0) % 360.0 - 180.0
    lon_mean = (lon0 + float(np.mean(dlon)) + 180.0) % 360.0 - 180.0
    return lon_mean, float(np.mean(lat_deg))


# --------------------------------------------------------------------------------------------
# tracks
# --------------------------------------------------------------------------------------------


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
    """The invariants the simulator assumes: matching lengths, unique ids, finite, increasing."""
    n = len(tracks.track_ids)
    if len(tracks.time_s) != n or len(tracks.xy_m) != n:
        raise DataError(
            f"TrackSet has {n} ids, {len(tracks.time_s)} time arrays and "
            f"{len(tracks.xy_m)} position arrays; they must match"
        )
    if len(set(tracks.track_ids)) != n:
        raise DataError("TrackSet track ids must be unique")
    for tid, t, xy in zip(tracks.track_ids, tracks.time_s, tracks.xy_m, strict=True):
        if t.ndim != 1 or t.size < 2 or xy.shape != (t.size, 2):
            raise DataError(
                f"track {tid!r}: need time [T>=2] and xy [T, 2], got {t.shape} and {xy.shape}"
            )
        if not (np.isfinite(t).all() and np.isfinite(xy).all()):
            raise DataError(f"track {tid!r}: times and positions must be finite")
        if not (np.diff(t) > 0).all():
            raise DataError(f"track {tid!r}: times must be strictly increasing")
    _check_json(tracks.provenance, "TrackSet")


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
    """Whole-track checks: something to read, two fixes per track, latitudes on the globe."""
    if not fixes:
        raise DataError(f"{path.name}: file is empty (a header but no data rows)")
    for tid, track in fixes.items():
        if len(track) < 2:
            raise DataError(
                f"{path.name}: track {tid!r} has only 1 fix (row {track[0][0]}); "
                "each track needs at least 2"
            )
        if form == ("lon", "lat"):
            for line, _, _, lat in track:
                if not -90.0 <= lat <= 90.0:
                    raise DataError(
                        f"{path.name}: row {line}, track {tid!r}: lat {lat:g} outside [-90, 90]"
                    )


def read_tracks_csv(path) -> TrackSet:
    """Read drifter tracks from CSV.

    Header either ``track_id,time_s,x_m,y_m`` (already local metres) or
    ``track_id,time_s,lon,lat`` (degrees; projected about the mean lon/lat of all fixes).
    Column names are case-insensitive, extra columns are ignored, blank lines are skipped.
    Rows of a track need not be contiguous, but its time must increase in file order.

    Row numbers in error messages are file line numbers: the header is row 1, the first data
    row is row 2, so a message can be followed straight to the line in an editor.
    """
    path = _existing_file(path, "tracks CSV")
    with path.open(newline="", encoding="utf-8-sig") as f:
        reader = csv.reader(f)
        header = next((row for row in reader if any(c.strip() for c in row)), None)
        if header is None:
            raise DataError(f"{path.name}: file is empty (no header, no data rows)")
        cols, form = _csv_columns(path, header)
        fixes = _csv_fixes(path, reader, cols, form)
    _check_csv_tracks(path, fixes, form)
    provenance = _base_provenance(path, "read_tracks_csv", {"columns": ",".join(cols)})
    arrays = {tid: np.array([fix[1:] for fix in track]) for tid, track in fixes.items()}  # [T, 3]
    if form == ("lon", "lat"):
        every = np.concatenate(list(arrays.values()))  # [N, 3]
        lon0, lat0 = _mean_lonlat(every[:, 1], every[:, 2])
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


def _has_standard_name(var: xr.DataArray, names) -> bool:
    """CF standard_name match (ignoring modifiers such as 'status_flag')."""
    return str(var.attrs.get("standard_name", "")).split(" ")[0] in names


def _find_standard_name(ds: xr.Dataset, names, path: Path, what: str) -> str:
    """Name of the first variable with the given standard_name, or a DataError listing all."""
    found = [str(k) for k, v in ds.variables.items() if _has_standard_name(v, names)]
    if not found:
        raise DataError(
            f"{path.name}: no {what} variable (standard_name {'/'.join(names)}); "
            f"variables: {', '.join(map(str, ds.variables))}"
        )
    return found[0]


def _trajectory_id_var(ds: xr.Dataset) -> str | None:
    """Name of the 1-D ``cf_role=trajectory_id`` variable, if the file has one."""
    for name, var in ds.variables.items():
        if var.attrs.get("cf_role") == "trajectory_id" and var.ndim == 1:
            return str(name)
    return None


def _trajectory_ids(ds: xr.Dataset, id_name: str | None, n: int) -> tuple[str, ...]:
    """Track ids from the trajectory_id variable (bytes or numbers welcome), else "0", "1", ..."""
    if id_name is None:
        return tuple(str(i) for i in range(n))
    ids = [v.decode() if isinstance(v, bytes) else str(v) for v in ds[id_name].values]
    return tuple(i.strip() for i in ids)


def _netcdf_track_arrays(ds: xr.Dataset, path: Path) -> dict:
    """lon, lat, time as [trajectory, obs] arrays plus the names and ids they came from."""
    feature = str(ds.attrs.get("featureType", "trajectory"))
    if feature.lower() != "trajectory":
        raise DataError(f"{path.name}: featureType is {feature!r}; only 'trajectory' is read")
    lon_name = _find_standard_name(ds, _LON_NAMES, path, "longitude")
    lat_name = _find_standard_name(ds, _LAT_NAMES, path, "latitude")
    time_name = _find_standard_name(ds, ("time",), path, "time")
    lon, lat, time = xr.broadcast(ds[lon_name], ds[lat_name], ds[time_name])
    if lon.ndim != 2:
        raise DataError(
            f"{path.name}: expected trajectory x obs arrays, got {lon_name} dims {lon.dims} "
            "(ragged arrays are not supported)"
        )
    id_name = _trajectory_id_var(ds)
    id_dim = ds[id_name].dims[0] if id_name else None
    traj_dim = id_dim if id_dim in lon.dims else lon.dims[0]
    obs_dim = next(d for d in lon.dims if d != traj_dim)
    time = time.transpose(traj_dim, obs_dim).values
    if not np.issubdtype(time.dtype, np.datetime64):
        raise DataError(f"{path.name}: time variable {time_name!r} has no decodable CF units")
    ids = _trajectory_ids(ds, id_name if id_dim == traj_dim else None, lon.sizes[traj_dim])
    return {
        "lon": lon.transpose(traj_dim, obs_dim).values.astype(np.float64),  # [K, N]
        "lat": lat.transpose(traj_dim, obs_dim).values.astype(np.float64),  # [K, N]
        "time": time,  # [K, N] datetime64
        "ids": ids,
        "names": {"lon": lon_name, "lat": lat_name, "time": time_name, "track_id": id_name},
    }


def read_tracks_netcdf(path) -> TrackSet:
    """Read CF ``featureType=trajectory`` NetCDF (dims trajectory x obs).

    lon/lat are found by standard_name, time is CF-decoded; fixes with a masked position or
    NaT time (padding past a track's end) are dropped. Tracks with fewer than two fixes left
    are skipped and listed in ``provenance["skipped_tracks"]``. Positions are projected about
    the mean lon/lat of all fixes; absolute start times go to ``provenance["track_start_utc"]``.
    """
    path = _existing_file(path, "tracks NetCDF")
    with _open_dataset(path) as ds:
        arrays = _netcdf_track_arrays(ds, path)
    ok = np.isfinite(arrays["lon"]) & np.isfinite(arrays["lat"]) & ~np.isnat(arrays["time"])
    keep = [k for k in range(len(arrays["ids"])) if ok[k].sum() >= 2]
    if not keep:
        raise DataError(f"{path.name}: no trajectory has two or more valid fixes")
    lon0, lat0 = _mean_lonlat(arrays["lon"][ok], arrays["lat"][ok])
    times, xys, starts = [], [], {}
    for k in keep:
        tid, stamps = arrays["ids"][k], arrays["time"][k][ok[k]]
        time_s = _seconds_since_first(stamps)
        bad = np.flatnonzero(np.diff(time_s) <= 0)
        if bad.size:
            raise DataError(
                f"{path.name}: track {tid!r}: time not strictly increasing at valid fix "
                f"{bad[0] + 1} ({_iso(stamps[bad[0] + 1])})"
            )
        times.append(time_s)
        xys.append(lonlat_to_local_m(arrays["lon"][k][ok[k]], arrays["lat"][k][ok[k]], lon0, lat0))
        starts[tid] = _iso(stamps[0])
    provenance = _base_provenance(path, "read_tracks_netcdf", {})
    provenance.update(
        reference_lonlat_deg=[lon0, lat0],
        variables=arrays["names"],
        track_start_utc=starts,
        skipped_tracks=[arrays["ids"][k] for k in range(len(arrays["ids"])) if k not in keep],
    )
    return TrackSet(tuple(starts), tuple(times), tuple(xys), provenance)


def read_tracks(path) -> TrackSet:
    """Read tracks from ``.csv`` or ``.nc``/``.nc4``, chosen by suffix."""
    path = Path(path)
    suffix = path.suffix.lower()
    if suffix == ".csv":
        return read_tracks_csv(path)
    if suffix in (".nc", ".nc4"):
        return read_tracks_netcdf(path)
    raise DataError(
        f"tracks file {path.name!r} has suffix {suffix or '(none)'!r}; accepted: "
        f"{', '.join(_TRACK_SUFFIXES)} (a saved .npz library is read with load_library)"
    )


# --------------------------------------------------------------------------------------------
# stationary stretches
# --------------------------------------------------------------------------------------------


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
    window_s: float = 6 * 3600,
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
    if min_speed_mps < 0 or window_s <= 0 or max_gap_s <= 0:
        raise DataError("drop_stationary needs min_speed_mps >= 0, window_s > 0, max_gap_s > 0")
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
# library files
# --------------------------------------------------------------------------------------------


def save_library(tracks: TrackSet, path) -> None:
    """Write a track set as one compressed ``.npz`` readable without pickle.

    Layout: ``time_s`` [N] float64 and ``xy_m`` [N, 2] float32 (all tracks concatenated),
    ``offsets`` [K+1] int64 (track k is rows ``offsets[k]:offsets[k+1]``), ``track_ids`` [K]
    unicode, ``provenance_json`` and a format marker. float32 keeps positions to ~1 cm at
    300 km from the reference, far below drifter GPS error, for half the size.
    """
    path = Path(path)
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
    path.parent.mkdir(parents=True, exist_ok=True)
    with path.open("wb") as f:
        np.savez_compressed(f, **arrays)


def load_library(path) -> TrackSet:
    """Read a library written by :func:`save_library` (positions come back as float64)."""
    path = _existing_file(path, "track library")
    not_library = f"{path.name}: not a matsmi track library"
    try:
        with np.load(path, allow_pickle=False) as npz:
            data = {k: npz[k] for k in npz.files}
    except (OSError, ValueError, zipfile.BadZipFile) as err:
        raise DataError(f"{not_library} (cannot be read as .npz: {err})") from err
    if "matsmi_format" not in data or str(data["matsmi_format"]) != LIBRARY_FORMAT:
        raise DataError(f"{not_library} (no {LIBRARY_FORMAT!r} marker; write it with save_library)")
    missing = [k for k in _LIBRARY_KEYS if k not in data]
    if missing:
        raise DataError(f"{not_library} (damaged: missing {', '.join(missing)})")
    if int(data["format_version"]) > LIBRARY_VERSION:
        raise DataError(
            f"{path.name}: library format {int(data['format_version'])} is newer than this "
            f"matsmi reads ({LIBRARY_VERSION})"
        )
    bounds = data["offsets"][1:-1]
    return TrackSet(
        track_ids=tuple(str(i) for i in data["track_ids"]),
        time_s=tuple(np.split(data["time_s"], bounds)),
        xy_m=tuple(np.split(data["xy_m"].astype(np.float64), bounds)),
        provenance=json.loads(str(data["provenance_json"])),
    )


def build_library(source, out, *, min_speed_mps: float = 0.02) -> TrackSet:
    """Read, clean and save a drift library; returns the set exactly as saved (float32 xy)."""
    save_library(drop_stationary(read_tracks(source), min_speed_mps=min_speed_mps), out)
    return load_library(out)


# --------------------------------------------------------------------------------------------
# current fields
# --------------------------------------------------------------------------------------------


@dataclass(frozen=True)
class CurrentField:
    """A surface current field on a regular local grid (metres), gaps filled.

    ``u_mps``/``v_mps`` are ``[T, Y, X]`` float64 east/north velocities, finite everywhere;
    ``x_m`` [X] and ``y_m`` [Y] are ascending and regularly spaced (metres from the reference
    point in ``provenance``); ``time_s`` [T] is seconds since the first frame; ``valid`` [Y, X]
    is True where the file had a measurement in any frame, before gap filling.
    """

    x_m: np.ndarray
    y_m: np.ndarray
    time_s: np.ndarray
    u_mps: np.ndarray
    v_mps: np.ndarray
    valid: np.ndarray
    provenance: dict

    def __post_init__(self) -> None:
        _check_field(self)


def _check_regular_axis(name: str, axis: np.ndarray) -> None:
    """An axis must be 1-D, ascending and evenly spaced (the simulator indexes by arithmetic)."""
    if axis.ndim != 1 or axis.size < 1:
        raise DataError(f"CurrentField.{name} must be a non-empty 1-D array")
    step = np.diff(axis)
    if step.size and (step.min() <= 0 or np.ptp(step) > 1e-6 * step.mean()):
        raise DataError(f"CurrentField.{name} must be ascending with regular spacing")


def _check_field(field: CurrentField) -> None:
    """Shapes agree and no NaN can reach the simulator."""
    for name in ("x_m", "y_m"):
        _check_regular_axis(name, getattr(field, name))
    if field.time_s.ndim != 1 or field.time_s.size < 1 or (np.diff(field.time_s) <= 0).any():
        raise DataError("CurrentField.time_s must be 1-D, non-empty and strictly increasing")
    shape = (field.time_s.size, field.y_m.size, field.x_m.size)
    for name in ("u_mps", "v_mps"):
        values = getattr(field, name)
        if values.shape != shape:
            raise DataError(f"CurrentField.{name} has shape {values.shape}, expected {shape}")
        if not np.isfinite(values).all():
            raise DataError(f"CurrentField.{name} must be finite everywhere")
    if field.valid.shape != shape[1:] or field.valid.dtype != bool:
        raise DataError(f"CurrentField.valid must be bool {shape[1:]}")
    _check_json(field.provenance, "CurrentField")


def _velocity_names(ds: xr.Dataset, path: Path, u_var, v_var) -> tuple[str, str]:
    """The u/v variable names: as given, or found by CF standard_name with a helpful refusal."""
    if (u_var is None) != (v_var is None):
        raise DataError(f"{path.name}: give both u_var and v_var, or neither")
    if u_var is not None:
        for name in (u_var, v_var):
            if name not in ds.variables:
                raise DataError(
                    f"{path.name}: no variable {name!r}; variables: "
                    f"{', '.join(map(str, ds.variables))}"
                )
        return u_var, v_var
    by_standard: dict[str, str] = {}
    for key, var in ds.data_vars.items():
        by_standard.setdefault(str(var.attrs.get("standard_name")), str(key))
    for east, north in _VELOCITY_STANDARD_NAMES:
        if east in by_standard and north in by_standard:
            return by_standard[east], by_standard[north]
    east_names = ", ".join(e for e, _ in _VELOCITY_STANDARD_NAMES)
    north_names = ", ".join(n for _, n in _VELOCITY_STANDARD_NAMES)
    wanted = [n for pair in _VELOCITY_STANDARD_NAMES for n in pair]
    halves = [f"{by_standard[n]!r} ({n})" for n in wanted if n in by_standard]
    unpaired = f" Only one half of a pair was found: {', '.join(halves)}." if halves else ""
    raise DataError(
        f"{path.name}: no current velocity variables found by CF standard_name.{unpaired} "
        "Looked for "
        f"eastward: {east_names}; northward: {north_names}. Variables in the file: "
        f"{', '.join(map(str, ds.variables))}. To fix, either add standard_name attributes to "
        "the velocity variables, or pass the variable names (matsmi config: "
        'field_u_var=..., field_v_var=...; for a ROMS file e.g. field_u_var="ubar", '
        'field_v_var="vbar", field_angle_var="angle"; in Python read_current_field(path, '
        "u_var=..., v_var=..., angle_var=...))."
    )


def _is_time_dim(ds: xr.Dataset, dim: str) -> bool:
    """Time axis by decoded dtype, CF attributes or common names."""
    if dim not in ds.variables:
        return dim in _TIME_NAMES
    var = ds[dim]
    return (
        np.issubdtype(var.dtype, np.datetime64)
        or var.attrs.get("axis") == "T"
        or _has_standard_name(var, ("time",))
        or dim in _TIME_NAMES
    )


def _is_vertical_dim(ds: xr.Dataset, dim: str) -> bool:
    """Vertical axis by CF attributes (axis Z, positive, depth/s-coordinate names) or name."""
    if dim not in ds.variables:
        return dim in _VERTICAL_NAMES
    attrs = ds[dim].attrs
    standard = str(attrs.get("standard_name", ""))
    return (
        attrs.get("axis") == "Z"
        or "positive" in attrs
        or standard in ("depth", "height", "altitude")
        or standard.startswith(("ocean_s_coordinate", "ocean_sigma"))
        or dim in _VERTICAL_NAMES
    )


def _surface_index(ds: xr.Dataset, dim: str, path: Path) -> int:
    """Index of the level nearest the surface (positive=up: largest; down: smallest; else |z|)."""
    if dim not in ds.variables:
        if ds.sizes[dim] == 1:
            return 0
        raise DataError(
            f"{path.name}: cannot tell which level of {dim!r} is the surface (no coordinate); "
            "select the level before reading"
        )
    levels = np.asarray(ds[dim].values, dtype=np.float64)
    positive = str(ds[dim].attrs.get("positive", "")).lower()
    if positive == "up":
        return int(np.argmax(levels))
    if positive == "down":
        return int(np.argmin(levels))
    return int(np.argmin(np.abs(levels)))


def _surface_slice(ds: xr.Dataset, name: str, path: Path) -> tuple[xr.DataArray, str | None, dict]:
    """The variable at its surface level: (array, time dim or None, levels chosen per dim)."""
    da = ds[name]
    time_dims = [d for d in da.dims if _is_time_dim(ds, str(d))]
    if len(time_dims) > 1:
        raise DataError(f"{path.name}: {name!r} has several time dims {time_dims}")
    levels = {}
    for dim in da.dims:
        if dim not in time_dims and _is_vertical_dim(ds, str(dim)):
            index = _surface_index(ds, str(dim), path)
            levels[str(dim)] = index
            da = da.isel({dim: index})
    return da, (str(time_dims[0]) if time_dims else None), levels


def _to_mps(da: xr.DataArray, name: str, path: Path) -> xr.DataArray:
    """Velocity in m/s as float64; cm/s is converted, any other unit is refused."""
    units = da.attrs.get("units")
    if units is None:
        raise DataError(f"{path.name}: velocity {name!r} has no units attribute (want m s-1)")
    factor = _UNIT_TO_MPS.get(" ".join(str(units).lower().split()))
    if factor is None:
        raise DataError(
            f"{path.name}: velocity {name!r} has unit {units!r}; accepted: m s-1, m/s, "
            "meter second-1, m.s-1 (metres per second) or cm s-1, cm/s (converted)"
        )
    return da.astype(np.float64) * factor


def _land_mask(ds: xr.Dataset, hdims: tuple[str, ...]) -> str | None:
    """Name of a land/water mask on the same horizontal dims (ROMS ``mask_u`` etc.), if any."""
    for name, var in ds.variables.items():
        if set(var.dims) != set(hdims) or var.ndim != len(hdims):
            continue
        if "land" in str(var.attrs.get("flag_meanings", "")) or str(name).startswith("mask"):
            return str(name)
    return None


def _land_value(var: xr.DataArray) -> float:
    """The flag value meaning land (CF flag_values/flag_meanings), 0 when not stated."""
    meanings = str(var.attrs.get("flag_meanings", "")).split()
    values = np.atleast_1d(var.attrs.get("flag_values", []))
    if "land" in meanings and len(values) == len(meanings):
        return float(values[meanings.index("land")])
    return 0.0


def _apply_land_mask(ds: xr.Dataset, da: xr.DataArray, hdims) -> tuple[xr.DataArray, str | None]:
    """Land cells to NaN: model files store a fill-free constant on land, not a missing value."""
    mask_name = _land_mask(ds, hdims)
    if mask_name is None:
        return da, None
    mask = ds[mask_name]
    return da.where(np.abs(mask - _land_value(mask)) >= 0.5), mask_name


def _coord_kind(var: xr.DataArray) -> str | None:
    """Which horizontal coordinate a variable is: 'lon', 'lat', 'x', 'y' or None."""
    for kind, names in (("lon", _LON_NAMES), ("lat", _LAT_NAMES), ("x", _X_NAMES), ("y", _Y_NAMES)):
        if _has_standard_name(var, names):
            return kind
    units = str(var.attrs.get("units", "")).lower()
    if units in ("degrees_east", "degree_east", "degrees_e", "degree_e"):
        return "lon"
    if units in ("degrees_north", "degree_north", "degrees_n", "degree_n"):
        return "lat"
    return None


def _usable(var: xr.DataArray) -> bool:
    """Coordinates that are finite and not constant (some subsets store zeros for lon_u etc.)."""
    values = np.asarray(var.values, dtype=np.float64)
    return bool(np.isfinite(values).all() and (values.size == 1 or np.ptp(values) > 0))


def _coord_pairs(ds: xr.Dataset, da: xr.DataArray, hdims: tuple[str, ...]):
    """Candidate (a, b, note) coordinate pairs for a variable, best first.

    Order: dimension coordinates, the variable's own ``coordinates``, any 2-D lon/lat on the
    same dims, then lon/lat of the same shape on other dims (ROMS subsets whose ``lon_u`` is
    blank but whose u shares the rho shape; positions then approximate to half a cell).
    """
    shape = tuple(ds.sizes[d] for d in hdims)
    names = [str(k) for k in ds.variables]
    pools = [
        ([ds[d] for d in hdims if d in ds.variables], "dimension coordinates"),
        ([da.coords[c] for c in da.coords if c not in da.dims], "variable coordinates"),
        ([ds[k] for k in names if set(ds[k].dims) == set(hdims)], "same dims"),
        ([ds[k] for k in names if ds[k].shape == shape and ds[k].ndim > 1], "same shape"),
    ]
    for pool, note in pools:
        kinds: dict[str, xr.DataArray] = {}
        for var in pool:
            kind = _coord_kind(var)
            if kind and kind not in kinds and _usable(var):
                kinds[kind] = var
        for a, b in (("lon", "lat"), ("x", "y")):
            if a in kinds and b in kinds and _pairable(kinds[a], kinds[b]):
                yield kinds[a], kinds[b], note


def _pairable(a: xr.DataArray, b: xr.DataArray) -> bool:
    """Two coordinates describe the same points: same dims, or two 1-D axes."""
    return a.dims == b.dims or a.ndim == b.ndim == 1


def _horizontal_coords(ds, da, hdims, lon_var, lat_var, name, path):
    """(a, b, kind, note): the horizontal coordinate variables to use for one field variable."""
    if lon_var is not None or lat_var is not None:
        if lon_var not in ds.variables or lat_var not in ds.variables:
            raise DataError(f"{path.name}: give lon_var and lat_var naming variables in the file")
        a, b = ds[lon_var], ds[lat_var]
        return a, b, "xy" if _coord_kind(a) == "x" else "lonlat", "given"
    for a, b, note in _coord_pairs(ds, da, hdims):
        return a, b, "xy" if _coord_kind(a) == "x" else "lonlat", note
    raise DataError(
        f"{path.name}: no usable horizontal coordinates for {name!r} (dims {hdims}); looked for "
        "lon/lat (standard_name longitude/latitude) or projection_x/y_coordinate variables; "
        "pass lon_var=..., lat_var=..."
    )


def _points(coord: xr.DataArray, hdims: tuple[str, ...], shape) -> np.ndarray:
    """A coordinate as ``[P]`` values in the variable's flattened horizontal order."""
    if set(coord.dims) <= set(hdims):
        full = coord.variable.set_dims(dict(zip(hdims, shape, strict=True)))
        return np.asarray(full.values, dtype=np.float64).ravel()
    if coord.shape == tuple(shape):
        return np.asarray(coord.values, dtype=np.float64).ravel()
    raise DataError(f"coordinate {coord.name!r} {coord.dims} does not fit dims {hdims}")


def _metres_factor(coord: xr.DataArray, path: Path) -> float:
    """Projected coordinates must be in metres (or km); anything else would scale the field."""
    units = str(coord.attrs.get("units", "m")).lower()
    if units not in _METRE_UNITS:
        raise DataError(f"{path.name}: coordinate {coord.name!r} has unit {units!r}; want m or km")
    return _METRE_UNITS[units]


@dataclass
class _Component:
    """One field variable flattened: values ``[T, P]`` at points ``a``/``b`` ``[P]``."""

    name: str
    values: np.ndarray  # [T, P]
    a: np.ndarray  # [P] lon (deg) or x (m)
    b: np.ndarray  # [P] lat (deg) or y (m)
    kind: str  # "lonlat" or "xy"
    shape: tuple[int, ...]  # native horizontal shape
    dims: tuple[str, ...]  # native horizontal dims (may not be coordinate names)
    info: dict


def _angle_to_rad(da: xr.DataArray, name: str, path: Path) -> xr.DataArray:
    """Grid angle in radians (ROMS stores radians; degrees are converted; no unit = radians)."""
    units = str(da.attrs.get("units", "radians")).lower()
    if units in ("radians", "radian", "rad"):
        return da.astype(np.float64)
    if units in ("degrees", "degree", "deg"):
        return np.radians(da.astype(np.float64))
    raise DataError(f"{path.name}: angle {name!r} has unit {units!r}; want radians or degrees")


def _component(ds, name, path, lon_var, lat_var, is_angle=False) -> tuple[_Component, str | None]:
    """Read one variable at the surface with its point coordinates.

    Velocities come back in m/s with land masked; the grid angle is geometry, defined on land
    too, so it is only converted to radians.
    """
    da, time_dim, levels = _surface_slice(ds, name, path)
    hdims = tuple(str(d) for d in da.dims if d != time_dim)
    if not 1 <= len(hdims) <= 2:
        raise DataError(f"{path.name}: {name!r} has horizontal dims {hdims}; want one or two")
    units = da.attrs.get("units")
    mask_name = None
    if is_angle:
        da = _angle_to_rad(da, name, path)
    else:
        da, mask_name = _apply_land_mask(ds, _to_mps(da, name, path), hdims)
    da = da.transpose(*([time_dim] if time_dim else []), *hdims)
    a, b, kind, note = _horizontal_coords(ds, da, hdims, lon_var, lat_var, name, path)
    shape = tuple(ds.sizes[d] for d in hdims)
    values = np.asarray(da.values, dtype=np.float64).reshape(-1, math.prod(shape))  # [T, P]
    a_pts, b_pts = _points(a, hdims, shape), _points(b, hdims, shape)
    if kind == "xy":
        a_pts, b_pts = a_pts * _metres_factor(a, path), b_pts * _metres_factor(b, path)
    info = {
        "coordinates": [str(a.name), str(b.name)],
        "coordinates_found_by": note,
        "units": units,
        "surface_level_index": levels,
        "land_mask": mask_name,
    }
    return _Component(name, values, a_pts, b_pts, kind, shape, hdims, info), time_dim


def _time_axis(ds: xr.Dataset, time_dim: str | None, n: int, path: Path):
    """(time_s [T], first time ISO or None), refusing times that do not increase."""
    stamps = ds[time_dim].values if time_dim is not None and time_dim in ds.variables else None
    if n == 1:
        is_time = stamps is not None and np.issubdtype(stamps.dtype, np.datetime64)
        return np.zeros(1), (_iso(stamps[0]) if is_time else None)
    if stamps is None or not np.issubdtype(stamps.dtype, np.datetime64):
        raise DataError(f"{path.name}: time {time_dim!r} has no decodable CF units")
    time_s = _seconds_since_first(stamps)
    if (np.diff(time_s) <= 0).any():
        raise DataError(f"{path.name}: time {time_dim!r} is not strictly increasing")
    return time_s, _iso(stamps[0])


def _regular_axis(values: np.ndarray) -> bool:
    """Evenly spaced to 1 % of the step (float32 coordinates jitter in the last digits)."""
    step = np.diff(values)
    return values.size >= 2 and step.min() > 0 and np.ptp(step) <= 0.01 * np.median(step)


def _grid_axes(c: _Component) -> tuple[np.ndarray, np.ndarray, bool] | None:
    """(a axis, b axis, transposed) when lon/x varies along one dim only and lat/y along the
    other (a rectilinear grid, however its coordinates are stored); None otherwise."""
    if len(c.shape) != 2:
        return None
    grid_a, grid_b = c.a.reshape(c.shape), c.b.reshape(c.shape)
    for transposed in (False, True):
        ga, gb = (grid_a.T, grid_b.T) if transposed else (grid_a, grid_b)
        a_axis, b_axis = ga[0, :], gb[:, 0]
        if (ga == a_axis[None, :]).all() and (gb == b_axis[:, None]).all():
            return a_axis, b_axis, transposed
    return None


def _is_regular_grid(u: _Component, v: _Component, angle: _Component | None) -> bool:
    """u, v (and angle) share one rectilinear grid whose axes are evenly spaced."""
    same = u.dims == v.dims and u.info["coordinates"] == v.info["coordinates"]
    if angle is not None:
        same = same and angle.dims == u.dims and angle.shape == u.shape
    axes = _grid_axes(u) if same else None
    if axes is None:
        return False
    a_axis, b_axis, _ = axes
    ascending_a, ascending_b = np.sort(a_axis), np.sort(b_axis)
    return _regular_axis(ascending_a) and _regular_axis(ascending_b)


def _valid_points(c: _Component) -> np.ndarray:
    """``[P]`` points with a finite value in any frame."""
    return np.isfinite(c.values).any(axis=0)


def _reference(u: _Component, v: _Component, path: Path) -> tuple[float, float]:
    """Centroid of the cells with data (lon/lat or x/y), the origin of the local frame."""
    ok_u, ok_v = _valid_points(u), _valid_points(v)
    if not (ok_u.any() and ok_v.any()):
        raise DataError(f"{path.name}: frame 0 has no valid current value (all NaN or masked)")
    a = np.concatenate([u.a[ok_u], v.a[ok_v]])
    b = np.concatenate([u.b[ok_u], v.b[ok_v]])
    if u.kind == "lonlat":
        return _mean_lonlat(a, b)
    return float(a.mean()), float(b.mean())


def _project(c: _Component, ref: tuple[float, float]) -> np.ndarray:
    """Component points in local metres ``[P, 2]``."""
    if c.kind == "lonlat":
        return lonlat_to_local_m(c.a, c.b, *ref)
    return np.column_stack([c.a - ref[0], c.b - ref[1]])


def _as_tyx(c: _Component, axes) -> np.ndarray:
    """A rectilinear component as ``[T, Y, X]`` with both axes ascending (a contiguous copy)."""
    a_axis, b_axis, transposed = axes
    values = c.values.reshape(-1, *c.shape)  # [T, d0, d1]
    if transposed:
        values = values.transpose(0, 2, 1)
    step_y = -1 if b_axis[0] > b_axis[-1] else 1
    step_x = -1 if a_axis[0] > a_axis[-1] else 1
    return np.ascontiguousarray(values[:, ::step_y, ::step_x])


def _regular_field(u: _Component, v: _Component, angle, ref) -> tuple:
    """Native regular grid: projection is linear in lon and lat, so only coordinates change."""
    axes = _grid_axes(u)
    grids = [None if c is None else _as_tyx(c, axes) for c in (u, v, angle)]
    a_axis, b_axis = np.sort(axes[0]), np.sort(axes[1])
    x_ends = _project_axis(u.kind, a_axis[[0, -1]], ref, along="x")
    y_ends = _project_axis(u.kind, b_axis[[0, -1]], ref, along="y")
    x_m = np.linspace(x_ends[0], x_ends[1], a_axis.size)
    y_m = np.linspace(y_ends[0], y_ends[1], b_axis.size)
    angle_rad = None if angle is None else grids[2][0]
    return x_m, y_m, grids[0], grids[1], angle_rad, "native regular grid (no interpolation)"


def _project_axis(kind: str, ends: np.ndarray, ref, along: str) -> np.ndarray:
    """Project the end values of a regular 1-D axis to local metres."""
    if kind == "xy":
        return ends - (ref[0] if along == "x" else ref[1])
    if along == "x":
        return lonlat_to_local_m(ends, ref[1], *ref)[:, 0]
    return lonlat_to_local_m(ref[0], ends, *ref)[:, 1]


def _native_spacing_m(points_m: np.ndarray) -> float:
    """Median nearest-neighbour distance: the native resolution of a curvilinear/scattered set."""
    distances, _ = cKDTree(points_m).query(points_m, k=2)
    return float(np.median(distances[:, 1]))


def _target_axes(u_m, v_m, ok_u, ok_v, spacing_m: float) -> tuple[np.ndarray, np.ndarray]:
    """Regular axes covering the bounding box of the valid points with the given spacing."""
    pts = np.concatenate([u_m[ok_u], v_m[ok_v]])  # [P, 2]
    lo, hi = pts.min(axis=0), pts.max(axis=0)
    n = np.ceil((hi - lo) / spacing_m - 1e-9).astype(int) + 1
    return lo[0] + spacing_m * np.arange(n[0]), lo[1] + spacing_m * np.arange(n[1])


def _interpolate(points_m: np.ndarray, values: np.ndarray, grid_xy, path: Path) -> np.ndarray:
    """Linear interpolation of ``[T, P]`` onto the grid -> ``[T, Y, X]``; NaN spreads to the
    triangles it touches, so holes stay holes and are filled later by nearest value."""
    try:
        out = griddata(points_m, values.T, grid_xy, method="linear")  # [Y, X, T]
    except (QhullError, ValueError) as err:
        raise DataError(f"{path.name}: cannot triangulate the field's points ({err})") from err
    return np.moveaxis(out.reshape(*grid_xy[0].shape, -1), -1, 0)


def _regridded_field(u, v, angle, ref, spacing_m, path) -> tuple:
    """Curvilinear or scattered points -> regular grid over the valid bounding box (griddata)."""
    u_m, v_m = _project(u, ref), _project(v, ref)
    spacing = spacing_m if spacing_m is not None else _native_spacing_m(u_m)
    if not spacing > 0:
        raise DataError(f"{path.name}: grid spacing must be > 0 m, got {spacing}")
    x_m, y_m = _target_axes(u_m, v_m, _valid_points(u), _valid_points(v), spacing)
    grid_xy = tuple(np.meshgrid(x_m, y_m))  # each [Y, X]
    u_grid = _interpolate(u_m, u.values, grid_xy, path)
    v_grid = _interpolate(v_m, v.values, grid_xy, path)
    angle_rad = None
    if angle is not None:
        trig = np.vstack([np.cos(angle.values[0]), np.sin(angle.values[0])])  # [2, P]
        cos_sin = _interpolate(_project(angle, ref), trig, grid_xy, path)  # [2, Y, X]
        angle_rad = np.arctan2(cos_sin[1], cos_sin[0])  # [Y, X], NaN outside the angle's hull
        if not np.isfinite(angle_rad).any():
            raise DataError(f"{path.name}: angle {angle.name!r} does not cover the velocity data")
        angle_rad = _nearest_fill(angle_rad, np.isfinite(angle_rad), _step(x_m), _step(y_m))
    return x_m, y_m, u_grid, v_grid, angle_rad, "scipy.interpolate.griddata linear"


def _rotate_to_east_north(u_grid, v_grid, angle_rad):
    """Grid-relative (xi, eta) velocities -> east/north; angle is from the xi axis to east."""
    cos_a, sin_a = np.cos(angle_rad), np.sin(angle_rad)
    return u_grid * cos_a - v_grid * sin_a, u_grid * sin_a + v_grid * cos_a


def _nearest_index(ok: np.ndarray, dx_m: float, dy_m: float) -> tuple[np.ndarray, np.ndarray]:
    """For every cell of a ``[Y, X]`` grid, the (row, col) of the nearest ok cell in metres."""
    iy, ix = ndimage.distance_transform_edt(
        ~ok, sampling=(dy_m, dx_m), return_distances=False, return_indices=True
    )
    return iy, ix


def _nearest_fill(values: np.ndarray, ok: np.ndarray, dx_m: float, dy_m: float) -> np.ndarray:
    """``[Y, X]`` values with every not-ok cell replaced by its nearest ok cell's value."""
    iy, ix = _nearest_index(ok, dx_m, dy_m)
    return values[iy, ix]


def _fill_gaps(u_grid, v_grid, dx_m, dy_m, path, start):
    """Fill each frame's gaps with the nearest valid cell (same source cell for u and v, so the
    filled vector is a real measured vector). Returns u, v and ``valid`` [Y, X]."""
    ok = np.isfinite(u_grid) & np.isfinite(v_grid)  # [T, Y, X]
    for t in range(ok.shape[0]):
        if not ok[t].any():
            when = f" (first frame at {start})" if start else ""
            raise DataError(f"{path.name}: frame {t}{when} has no valid current value")
        if not ok[t].all():
            iy, ix = _nearest_index(ok[t], dx_m, dy_m)
            u_grid[t], v_grid[t] = u_grid[t][iy, ix], v_grid[t][iy, ix]
    return u_grid, v_grid, ok.any(axis=0)


def _step(axis: np.ndarray) -> float:
    """Grid step of a regular axis (1.0 for a single cell so distances stay defined)."""
    return float(axis[1] - axis[0]) if axis.size > 1 else 1.0


def read_current_field(
    path,
    *,
    u_var: str | None = None,
    v_var: str | None = None,
    lon_var: str | None = None,
    lat_var: str | None = None,
    angle_var: str | None = None,
    grid_spacing_m: float | None = None,
) -> CurrentField:
    """Read a surface current field and put it on a regular local grid, gaps filled.

    Velocities are found by CF standard_name unless ``u_var``/``v_var`` are given; the level
    nearest the surface is taken; land masks (e.g. ROMS ``mask_u``) and missing values become
    gaps. With ``angle_var`` (ROMS ``angle``, radians from the grid's xi axis to east) the
    grid-relative u/v are interpolated to common points and rotated to east/north. Regular
    lon/lat or x/y grids keep their native cells (the projection is linear in lon and lat) and
    full extent; curvilinear or scattered data are interpolated linearly onto a regular grid
    over the bounding box of the valid data, ``grid_spacing_m`` apart (default: the median
    native spacing). Passing ``grid_spacing_m`` always regrids.
    """
    path = _existing_file(path, "current field")
    options = {
        "u_var": u_var,
        "v_var": v_var,
        "lon_var": lon_var,
        "lat_var": lat_var,
        "angle_var": angle_var,
        "grid_spacing_m": grid_spacing_m,
    }
    with _open_dataset(path) as ds:
        u_name, v_name = _velocity_names(ds, path, u_var, v_var)
        u, time_dim = _component(ds, u_name, path, lon_var, lat_var)
        v, v_time_dim = _component(ds, v_name, path, lon_var, lat_var)
        if time_dim != v_time_dim or u.values.shape[0] != v.values.shape[0]:
            raise DataError(f"{path.name}: {u_name!r} and {v_name!r} have different time axes")
        angle = None
        if angle_var is not None:
            if angle_var not in ds.variables:
                raise DataError(f"{path.name}: no angle variable {angle_var!r}")
            angle, _ = _component(ds, angle_var, path, lon_var, lat_var, is_angle=True)
        time_s, start = _time_axis(ds, time_dim, u.values.shape[0], path)
    ref = _reference(u, v, path)
    if grid_spacing_m is None and _is_regular_grid(u, v, angle):
        x_m, y_m, u_grid, v_grid, angle_rad, method = _regular_field(u, v, angle, ref)
    else:
        x_m, y_m, u_grid, v_grid, angle_rad, method = _regridded_field(
            u, v, angle, ref, grid_spacing_m, path
        )
    if angle_rad is not None:
        u_grid, v_grid = _rotate_to_east_north(u_grid, v_grid, angle_rad)
    u_grid, v_grid, valid = _fill_gaps(u_grid, v_grid, _step(x_m), _step(y_m), path, start)
    provenance = _base_provenance(path, "read_current_field", options)
    provenance.update(
        reference_lonlat_deg=list(ref) if u.kind == "lonlat" else None,
        reference_xy_m=list(ref) if u.kind == "xy" else None,
        variables={"u": u_name, "v": v_name, "angle": angle_var},
        components={"u": u.info, "v": v.info, **({"angle": angle.info} if angle else {})},
        time_start_utc=start,
        grid={
            "method": method,
            "dx_m": _step(x_m),
            "dy_m": _step(y_m),
            "shape": list(u_grid.shape),
        },
        gap_fill="nearest valid cell per frame (scipy.ndimage.distance_transform_edt)",
        valid_fraction=float(valid.mean()),
    )
    return CurrentField(x_m, y_m, time_s, u_grid, v_grid, valid, provenance)
