"""Reading CF NetCDF: opening files, and finding variables and axes by their CF attributes.

Detection of longitude, latitude, the time and vertical axes, standard names and trajectory ids
is done by ``cf_xarray`` (``ds.cf.coordinates``, ``ds.cf.axes``, ``ds.cf.standard_names``,
``ds.cf.cf_roles``) over every variable of the file, coordinates and data variables alike: many
trajectory files store lon/lat as data variables. What cf_xarray does not know is kept here: the
pairs of east/north velocity standard names matsmi accepts, the velocity and length units it
converts, and the dimension names ROMS and NEMO files use without attributes.

Every reader opens files through :func:`open_dataset`, so a file that is not NetCDF, or whose data
cannot be read back (a damaged or truncated file fails only when its values are read), ends in one
:class:`~matsmi.errors.DataError` naming the file.
"""

from __future__ import annotations

import contextlib
import math
from collections.abc import Iterator
from pathlib import Path

import cf_xarray  # noqa: F401  (registers the ``.cf`` accessor)
import numpy as np
import xarray as xr

from matsmi.errors import ConfigError, DataError
from matsmi.memory import check_fits

VELOCITY_STANDARD_NAMES = (
    ("eastward_sea_water_velocity", "northward_sea_water_velocity"),
    ("surface_eastward_sea_water_velocity", "surface_northward_sea_water_velocity"),
    ("x_sea_water_velocity", "y_sea_water_velocity"),
    ("sea_water_x_velocity", "sea_water_y_velocity"),
    ("surface_sea_water_x_velocity", "surface_sea_water_y_velocity"),
)
UNIT_TO_MPS = {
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
METRE_UNITS = {"m": 1.0, "meter": 1.0, "metre": 1.0, "meters": 1.0, "metres": 1.0, "km": 1000.0}
# Dimensions that often carry no coordinate variable (or one without CF attributes).
VERTICAL_DIM_NAMES = {"z", "depth", "s_rho", "s_w", "lev", "level", "deptht", "depthu", "depthv"}
TIME_DIM_NAMES = {"time", "ocean_time", "t"}
# NetCDF-3 classic / 64-bit offset / CDF-5, and NetCDF-4 (HDF5, signature at 0 or after a
# user block of 512 * 2**k bytes).
_NETCDF3_SIGNATURES = (b"CDF\x01", b"CDF\x02", b"CDF\x05")
_HDF5_SIGNATURE = b"\x89HDF\r\n\x1a\n"
_HDF5_OFFSETS = (0, 512, 1024, 2048, 4096, 8192)


def _is_netcdf(path: Path) -> bool:
    """The file starts like NetCDF-3 or carries the HDF5 signature where HDF5 puts it."""
    with path.open("rb") as f:
        head = f.read(_HDF5_OFFSETS[-1] + len(_HDF5_SIGNATURE))
    if head.startswith(_NETCDF3_SIGNATURES):
        return True
    return any(head[k : k + len(_HDF5_SIGNATURE)] == _HDF5_SIGNATURE for k in _HDF5_OFFSETS)


# What the NetCDF libraries raise on a damaged header (netCDF4 reports HDF5 attribute errors as
# AttributeError, scipy's NetCDF-3 reader a damaged header as TypeError or IndexError).
_OPEN_ERRORS = (
    OSError,
    ValueError,
    RuntimeError,
    OverflowError,
    AttributeError,
    TypeError,
    KeyError,
    IndexError,
)


@contextlib.contextmanager
def open_dataset(path: Path) -> Iterator[xr.Dataset]:
    """Open NetCDF with CF decoding (times, masks, scale factors), refusing unreadable files.

    Nothing in the ``with`` block runs before the header was read, so every error of opening is
    about the file. Values are read lazily, so the errors of damaged data (the NetCDF library's
    OSError or RuntimeError) surface inside the block; they are turned into a DataError too.
    """
    if not _is_netcdf(path):
        raise DataError(
            f"{path.name}: not a NetCDF file (no NetCDF-3 or NetCDF-4/HDF5 signature at its start)"
        )
    try:
        ds = xr.open_dataset(path)
    except _OPEN_ERRORS as err:
        raise DataError(f"{path.name}: cannot be read as NetCDF ({err})") from err
    with ds:
        try:
            yield ds
        except DataError:
            raise
        except (OSError, RuntimeError, OverflowError) as err:
            raise DataError(
                f"{path.name}: damaged NetCDF: reading its data failed ({err})"
            ) from err


def check_read_bytes(path: Path, arrays: dict[str, dict], bytes_per_value: float) -> None:
    """Refuse, before reading them, arrays (name -> their dimension sizes) whose declared sizes
    cannot fit in memory.

    A NetCDF header declares its dimensions; a file of a few kB may declare 10**10 values (an
    HDF5 dataset with no chunk written reads as fill values). ``bytes_per_value`` counts every
    copy the reader makes of a value (float64 conversion, projections, masks)."""
    parts = {
        f"{name} ({', '.join(f'{d}={n}' for d, n in sizes.items())})": (
            float(math.prod(sizes.values())) * bytes_per_value,
            "the sizes the file declares (a smaller file, or a subset of it)",
        )
        for name, sizes in arrays.items()
    }
    try:
        check_fits(parts, f"{path.name}: reading it")
    except ConfigError as exc:
        raise DataError(str(exc)) from None


def _every_variable_as_coordinate(ds: xr.Dataset) -> xr.Dataset:
    """cf_xarray looks for coordinates among coordinate variables only; promote every variable
    (metadata only, no data is read) so lon/lat stored as data variables are found too."""
    return ds.set_coords([name for name in ds.data_vars])


def standard_names(ds: xr.Dataset) -> dict[str, list[str]]:
    """CF standard_name -> names of the variables carrying it (modifiers kept in the key)."""
    return {key: [str(n) for n in names] for key, names in ds.cf.standard_names.items()}


def find_standard_name(ds: xr.Dataset, name: str, path: Path, what: str) -> str:
    """Name of the first variable with the given standard_name, or a DataError listing all."""
    found = standard_names(ds).get(name, [])
    if not found:
        raise DataError(
            f"{path.name}: no {what} variable (standard_name {name}); "
            f"variables: {', '.join(map(str, ds.variables))}"
        )
    return sorted(found, key=list(map(str, ds.variables)).index)[0]


def trajectory_id_var(ds: xr.Dataset) -> str | None:
    """Name of the 1-D ``cf_role=trajectory_id`` variable, if the file has one."""
    for name in ds.cf.cf_roles.get("trajectory_id", []):
        if ds[name].ndim == 1:
            return str(name)
    return None


def coordinate_kinds(ds: xr.Dataset) -> dict[str, str]:
    """Variable name -> 'lon', 'lat', 'x' or 'y' for every horizontal coordinate in the file.

    lon/lat as cf_xarray finds them (standard_name, ``degrees_east``/``degrees_north`` units,
    ``_CoordinateAxisType``); x/y by standard_name ``projection_x/y_coordinate`` only (a bare
    ``axis: X`` may sit on a longitude or on a cell index, which are not metres).
    """
    every = _every_variable_as_coordinate(ds)
    kinds: dict[str, str] = {}
    names = standard_names(every)
    for kind, key in (("x", "projection_x_coordinate"), ("y", "projection_y_coordinate")):
        kinds.update(dict.fromkeys(names.get(key, []), kind))
    found = every.cf.coordinates
    for kind, key in (("lon", "longitude"), ("lat", "latitude")):
        kinds.update(dict.fromkeys(map(str, found.get(key, [])), kind))
    return kinds


def time_and_vertical_dims(ds: xr.Dataset, dims) -> tuple[list[str], list[str]]:
    """Which of ``dims`` are time axes and which vertical, by CF attributes (cf_xarray ``T``;
    ``Z`` and ``vertical``: axis, ``positive``, depth and s-coordinate standard names), decoded
    datetime values, or the usual dimension names when a dimension has no variable."""
    every = _every_variable_as_coordinate(ds)
    axes, coords = every.cf.axes, every.cf.coordinates
    t_names = set(map(str, axes.get("T", []) + coords.get("time", [])))
    z_names = set(map(str, axes.get("Z", []) + coords.get("vertical", [])))
    times, verticals = [], []
    for dim in map(str, dims):
        is_datetime = dim in ds.variables and np.issubdtype(ds[dim].dtype, np.datetime64)
        if is_datetime or dim in t_names or dim in TIME_DIM_NAMES:
            times.append(dim)
        elif dim in z_names or dim in VERTICAL_DIM_NAMES:
            verticals.append(dim)
    return times, verticals


def surface_index(ds: xr.Dataset, dim: str, path: Path) -> int:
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


def velocity_names(ds: xr.Dataset, path: Path, u_var, v_var) -> tuple[str, str]:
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
    order = list(map(str, ds.data_vars))
    by_standard = {
        key: min((n for n in names if n in order), key=order.index)
        for key, names in standard_names(ds).items()
        if any(n in order for n in names)
    }
    for east, north in VELOCITY_STANDARD_NAMES:
        if east in by_standard and north in by_standard:
            return by_standard[east], by_standard[north]
    east_names = ", ".join(e for e, _ in VELOCITY_STANDARD_NAMES)
    north_names = ", ".join(n for _, n in VELOCITY_STANDARD_NAMES)
    wanted = [n for pair in VELOCITY_STANDARD_NAMES for n in pair]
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


def current_field_variables(ds: xr.Dataset) -> list[str]:
    """Variables that make the file look like a gridded current field rather than tracks: a
    velocity standard name, or a velocity unit on an array of three or more dimensions (time
    and a horizontal grid; drifter velocities are [trajectory, obs])."""
    velocity_names = {n for pair in VELOCITY_STANDARD_NAMES for n in pair}
    found = []
    for name, var in ds.data_vars.items():
        standard = str(var.attrs.get("standard_name", ""))
        units = " ".join(str(var.attrs.get("units", "")).lower().split())
        if standard in velocity_names or (units in UNIT_TO_MPS and var.ndim >= 3):
            found.append(str(name))
    return found


def to_mps(da: xr.DataArray, name: str, path: Path) -> xr.DataArray:
    """Velocity in m/s as float64; cm/s is converted, any other unit is refused."""
    units = da.attrs.get("units")
    if units is None:
        raise DataError(f"{path.name}: velocity {name!r} has no units attribute (want m s-1)")
    factor = UNIT_TO_MPS.get(" ".join(str(units).lower().split()))
    if factor is None:
        raise DataError(
            f"{path.name}: velocity {name!r} has unit {units!r}; accepted: m s-1, m/s, "
            "meter second-1, m.s-1 (metres per second) or cm s-1, cm/s (converted)"
        )
    return da.astype(np.float64) * factor


def metres_factor(coord: xr.DataArray, path: Path) -> float:
    """Projected coordinates must be in metres (or km); anything else would scale the field."""
    units = str(coord.attrs.get("units", "m")).lower()
    if units not in METRE_UNITS:
        raise DataError(f"{path.name}: coordinate {coord.name!r} has unit {units!r}; want m or km")
    return METRE_UNITS[units]


def angle_to_rad(da: xr.DataArray, name: str, path: Path) -> xr.DataArray:
    """Grid angle in radians (ROMS stores radians; degrees are converted; no unit = radians)."""
    units = str(da.attrs.get("units", "radians")).lower()
    if units in ("radians", "radian", "rad"):
        return da.astype(np.float64)
    if units in ("degrees", "degree", "deg"):
        return np.radians(da.astype(np.float64))
    raise DataError(f"{path.name}: angle {name!r} has unit {units!r}; want radians or degrees")


def seconds_since_first(times: np.ndarray) -> np.ndarray:
    """Decoded datetime64 times -> float64 seconds since the first one."""
    return (times - times[0]) / np.timedelta64(1, "s")


def iso(time: np.datetime64) -> str:
    """A datetime64 as an ISO-8601 UTC string to second precision (JSON-friendly)."""
    return str(np.datetime_as_string(time, unit="s")) + "Z"
