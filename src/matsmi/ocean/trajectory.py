"""CF trajectory NetCDF (``featureType=trajectory``, dims trajectory x obs) as a :class:`TrackSet`.

lon/lat/time are found by CF standard name and track ids by ``cf_role=trajectory_id``
(:mod:`matsmi.ocean.cf`); times are CF-decoded; positions are projected about the mean of all
fixes (:mod:`matsmi.ocean.projection`). A gridded current field given where tracks belong is
recognised and pointed to ``drift=field``.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
import xarray as xr

from matsmi.errors import DataError
from matsmi.ocean import cf
from matsmi.ocean.projection import lonlat_to_local_m, mean_lonlat
from matsmi.ocean.provenance import base_provenance, existing_file
from matsmi.ocean.tracks import TrackSet


def _current_field_refusal(path: Path, why: str) -> DataError:
    """The message for a gridded current field read as tracks: say what it is and where it goes."""
    return DataError(
        f"{path.name} is a gridded current field ({why}), not drifter tracks; to drift the target "
        f"through it use --set drift=field --set field_path={path}"
    )


def _trajectory_ids(ds: xr.Dataset, id_name: str | None, n: int) -> tuple[str, ...]:
    """Track ids from the trajectory_id variable (bytes or numbers welcome), else "0", "1", ..."""
    if id_name is None:
        return tuple(str(i) for i in range(n))
    ids = [
        v.decode(errors="replace") if isinstance(v, bytes) else str(v) for v in ds[id_name].values
    ]
    return tuple(i.strip() for i in ids)


def _check_feature_type(ds: xr.Dataset, path: Path) -> None:
    """Only trajectories are read (a file without featureType is tried as one); a current field
    is named as one."""
    feature = ds.attrs.get("featureType")
    if str(feature).lower() == "trajectory":
        return
    velocities = cf.current_field_variables(ds)
    if velocities:
        raise _current_field_refusal(path, f"velocity variables {', '.join(velocities[:4])}")
    if feature is not None:
        raise DataError(f"{path.name}: featureType is {feature!r}; only 'trajectory' is read")


def _netcdf_track_arrays(ds: xr.Dataset, path: Path) -> dict:
    """lon, lat, time as [trajectory, obs] arrays plus the names and ids they came from."""
    _check_feature_type(ds, path)
    lon_name = cf.find_standard_name(ds, "longitude", path, "longitude")
    lat_name = cf.find_standard_name(ds, "latitude", path, "latitude")
    time_name = cf.find_standard_name(ds, "time", path, "time")
    if ds[lon_name].ndim == 1 and ds[lat_name].ndim == 1 and ds[lon_name].dims != ds[lat_name].dims:
        velocities = cf.current_field_variables(ds)
        why = f"velocity variables {', '.join(velocities[:4])}" if velocities else ""
        axes = f"{lon_name} and {lat_name} are the axes of a grid"
        raise _current_field_refusal(path, f"{why}; {axes}" if why else axes)
    # Each [trajectory, obs] value is read, converted to float64, projected and masked: about
    # 64 bytes of arrays at the peak of building a library.
    names = (lon_name, lat_name, time_name)
    dims = {str(d): ds.sizes[d] for n in names for d in ds[n].dims}  # the broadcast's
    cf.check_read_bytes(path, {f"{', '.join(names)}": dims}, 64.0)
    lon, lat, time = xr.broadcast(ds[lon_name], ds[lat_name], ds[time_name])
    if lon.ndim != 2:
        raise DataError(
            f"{path.name}: expected trajectory x obs arrays, got {lon_name} dims {lon.dims} "
            "(ragged arrays are not supported)"
        )
    id_name = cf.trajectory_id_var(ds)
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


def _check_on_the_globe(path: Path, arrays: dict, ok: np.ndarray) -> None:
    """Valid fixes must have lat in [-90, 90] and lon in [-180, 360), as in CSV files."""
    for name, low, high, closed in (("lat", -90.0, 90.0, True), ("lon", -180.0, 360.0, False)):
        values = arrays[name]
        bad = ok & ~((values >= low) & ((values <= high) if closed else (values < high)))
        if bad.any():
            k, i = (int(j) for j in np.argwhere(bad)[0])
            bounds = f"[{low:g}, {high:g}{']' if closed else ')'}"
            raise DataError(
                f"{path.name}: track {arrays['ids'][k]!r}, fix {i}: {name} {values[k, i]:g} "
                f"outside {bounds}"
            )


def read_tracks_netcdf(path) -> TrackSet:
    """Read CF ``featureType=trajectory`` NetCDF (dims trajectory x obs).

    lon/lat are found by standard_name, time is CF-decoded; fixes with a masked position or
    NaT time (padding past a track's end) are dropped. Tracks with fewer than two fixes left
    are skipped and listed in ``provenance["skipped_tracks"]``. Positions are projected about
    the mean lon/lat of all fixes; absolute start times go to ``provenance["track_start_utc"]``.
    """
    path = existing_file(path, "tracks NetCDF")
    with cf.open_dataset(path) as ds:
        arrays = _netcdf_track_arrays(ds, path)
    ok = np.isfinite(arrays["lon"]) & np.isfinite(arrays["lat"]) & ~np.isnat(arrays["time"])
    _check_on_the_globe(path, arrays, ok)
    keep = [k for k in range(len(arrays["ids"])) if ok[k].sum() >= 2]
    if not keep:
        raise DataError(f"{path.name}: no trajectory has two or more valid fixes")
    lon0, lat0 = mean_lonlat(arrays["lon"][ok], arrays["lat"][ok])
    times, xys, starts = [], [], {}
    for k in keep:
        tid, stamps = arrays["ids"][k], arrays["time"][k][ok[k]]
        time_s = cf.seconds_since_first(stamps)
        bad = np.flatnonzero(np.diff(time_s) <= 0)
        if bad.size:
            raise DataError(
                f"{path.name}: track {tid!r}: time not strictly increasing at valid fix "
                f"{bad[0] + 1} ({cf.iso(stamps[bad[0] + 1])})"
            )
        times.append(time_s)
        xys.append(lonlat_to_local_m(arrays["lon"][k][ok[k]], arrays["lat"][k][ok[k]], lon0, lat0))
        starts[tid] = cf.iso(stamps[0])
    if len(starts) != len(keep):
        raise DataError(f"{path.name}: track ids must be unique")
    provenance = base_provenance(path, "read_tracks_netcdf", {})
    provenance.update(
        reference_lonlat_deg=[lon0, lat0],
        variables=arrays["names"],
        track_start_utc=starts,
        skipped_tracks=[arrays["ids"][k] for k in range(len(arrays["ids"])) if k not in keep],
    )
    return TrackSet(tuple(starts), tuple(times), tuple(xys), provenance)
