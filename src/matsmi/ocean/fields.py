"""Surface current fields (HF radar, ROMS, anything CF-like) as a :class:`CurrentField`.

:func:`read_current_field` finds u/v by CF standard name (or takes them by name), takes the level
nearest the surface, masks land, converts to m/s, finds each variable's horizontal coordinates
(:mod:`matsmi.ocean.cf`), rotates grid-relative velocities to east/north and hands the result to
:mod:`matsmi.ocean.regrid`, which puts it on a regular local grid and fills its gaps. The drift
model maps the field's frame onto the search area D (``field_center_m``, :mod:`matsmi.sim.drift`).

Provenance adds ``reference_xy_m`` (projected files), ``variables``, ``components`` (coordinates,
units, surface level and land mask used per variable), ``time_start_utc``, ``grid``,
``gap_fill`` and ``valid_fraction``. ``CurrentField.valid`` says where real data were, so callers
can keep the search area inside measured water if they want.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import xarray as xr

from matsmi.errors import DataError
from matsmi.ocean import cf, regrid
from matsmi.ocean.provenance import base_provenance, check_json, existing_file
from matsmi.ocean.regrid import Component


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
    check_json(field.provenance, "CurrentField")


def _surface_slice(ds: xr.Dataset, name: str, path: Path) -> tuple[xr.DataArray, str | None, dict]:
    """The variable at its surface level: (array, time dim or None, levels chosen per dim)."""
    da = ds[name]
    time_dims, vertical_dims = cf.time_and_vertical_dims(ds, da.dims)
    if len(time_dims) > 1:
        raise DataError(f"{path.name}: {name!r} has several time dims {time_dims}")
    levels = {}
    for dim in vertical_dims:
        index = cf.surface_index(ds, dim, path)
        levels[dim] = index
        da = da.isel({dim: index})
    return da, (time_dims[0] if time_dims else None), levels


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


def _usable(var: xr.DataArray) -> bool:
    """Coordinates that are finite and not constant (some subsets store zeros for lon_u etc.)."""
    values = np.asarray(var.values, dtype=np.float64)
    return bool(np.isfinite(values).all() and (values.size == 1 or np.ptp(values) > 0))


def _pairable(a: xr.DataArray, b: xr.DataArray) -> bool:
    """Two coordinates describe the same points: same dims, or two 1-D axes."""
    return a.dims == b.dims or a.ndim == b.ndim == 1


def _coord_pairs(ds: xr.Dataset, da: xr.DataArray, hdims: tuple[str, ...], kinds: dict):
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
        found: dict[str, xr.DataArray] = {}
        for var in pool:
            kind = kinds.get(str(var.name))
            if kind and kind not in found and _usable(var):
                found[kind] = var
        for a, b in (("lon", "lat"), ("x", "y")):
            if a in found and b in found and _pairable(found[a], found[b]):
                yield found[a], found[b], note


def _horizontal_coords(ds, da, hdims, names, path, kinds):
    """(a, b, kind, note): the horizontal coordinate variables to use for one field variable;
    ``names`` is (variable, lon_var, lat_var)."""
    name, lon_var, lat_var = names
    if lon_var is not None or lat_var is not None:
        if lon_var not in ds.variables or lat_var not in ds.variables:
            raise DataError(f"{path.name}: give lon_var and lat_var naming variables in the file")
        return ds[lon_var], ds[lat_var], "xy" if kinds.get(lon_var) == "x" else "lonlat", "given"
    for a, b, note in _coord_pairs(ds, da, hdims, kinds):
        return a, b, "xy" if kinds.get(str(a.name)) == "x" else "lonlat", note
    raise DataError(
        f"{path.name}: no usable horizontal coordinates for {name!r} (dims {hdims}); looked for "
        "lon/lat (standard_name longitude/latitude) or projection_x/y_coordinate variables; "
        "pass lon_var=..., lat_var=..."
    )


def _points(coord: xr.DataArray, hdims: tuple[str, ...], shape, path: Path) -> np.ndarray:
    """A coordinate as ``[P]`` values in the variable's flattened horizontal order."""
    if set(coord.dims) <= set(hdims):
        full = coord.variable.set_dims(dict(zip(hdims, shape, strict=True)))
        return np.asarray(full.values, dtype=np.float64).ravel()
    if coord.shape == tuple(shape):
        return np.asarray(coord.values, dtype=np.float64).ravel()
    raise DataError(
        f"{path.name}: coordinate {coord.name!r} {coord.dims} does not fit dims {hdims}"
    )


def _component(
    ds, name, path, lon_var, lat_var, kinds, is_angle=False
) -> tuple[Component, str | None]:
    """Read one variable at the surface with its point coordinates.

    Velocities come back in m/s with land masked; the grid angle is geometry, defined on land
    too, so it is only converted to radians.
    """
    da, time_dim, levels = _surface_slice(ds, name, path)
    cf.check_read_bytes(
        path, {repr(name): dict(da.sizes)}, 32.0
    )  # read, masked, float64, the [T, P] copy
    hdims = tuple(str(d) for d in da.dims if d != time_dim)
    if not 1 <= len(hdims) <= 2:
        raise DataError(f"{path.name}: {name!r} has horizontal dims {hdims}; want one or two")
    units = da.attrs.get("units")
    mask_name = None
    if is_angle:
        da = cf.angle_to_rad(da, name, path)
    else:
        da, mask_name = _apply_land_mask(ds, cf.to_mps(da, name, path), hdims)
    da = da.transpose(*([time_dim] if time_dim else []), *hdims)
    a, b, kind, note = _horizontal_coords(ds, da, hdims, (name, lon_var, lat_var), path, kinds)
    shape = tuple(ds.sizes[d] for d in hdims)
    values = np.asarray(da.values, dtype=np.float64).reshape(-1, math.prod(shape))  # [T, P]
    a_pts, b_pts = _points(a, hdims, shape, path), _points(b, hdims, shape, path)
    if kind == "xy":
        a_pts, b_pts = a_pts * cf.metres_factor(a, path), b_pts * cf.metres_factor(b, path)
    info = {
        "coordinates": [str(a.name), str(b.name)],
        "coordinates_found_by": note,
        "units": units,
        "surface_level_index": levels,
        "land_mask": mask_name,
    }
    return Component(name, values, a_pts, b_pts, kind, shape, hdims, info), time_dim


def _time_axis(ds: xr.Dataset, time_dim: str | None, n: int, path: Path):
    """(time_s [T], first time ISO or None), refusing times that do not increase."""
    stamps = ds[time_dim].values if time_dim is not None and time_dim in ds.variables else None
    if n == 1:
        is_time = stamps is not None and np.issubdtype(stamps.dtype, np.datetime64)
        return np.zeros(1), (cf.iso(stamps[0]) if is_time else None)
    if stamps is None or not np.issubdtype(stamps.dtype, np.datetime64):
        raise DataError(f"{path.name}: time {time_dim!r} has no decodable CF units")
    time_s = cf.seconds_since_first(stamps)
    if not (np.diff(time_s) > 0).all():
        raise DataError(f"{path.name}: time {time_dim!r} is not strictly increasing")
    return time_s, cf.iso(stamps[0])


def _read_components(ds, path, options) -> tuple:
    """(u, v, angle or None, time_s, first time) read from an open dataset."""
    u_name, v_name = cf.velocity_names(ds, path, options["u_var"], options["v_var"])
    kinds = cf.coordinate_kinds(ds)
    where = (path, options["lon_var"], options["lat_var"], kinds)
    u, time_dim = _component(ds, u_name, *where)
    v, v_time_dim = _component(ds, v_name, *where)
    if time_dim != v_time_dim or u.values.shape[0] != v.values.shape[0]:
        raise DataError(f"{path.name}: {u_name!r} and {v_name!r} have different time axes")
    angle = None
    angle_var = options["angle_var"]
    if angle_var is not None:
        if angle_var not in ds.variables:
            raise DataError(f"{path.name}: no angle variable {angle_var!r}")
        angle, _ = _component(ds, angle_var, *where, is_angle=True)
    time_s, start = _time_axis(ds, time_dim, u.values.shape[0], path)
    return u, v, angle, time_s, start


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
    path = existing_file(path, "current field")
    options = {
        "u_var": u_var,
        "v_var": v_var,
        "lon_var": lon_var,
        "lat_var": lat_var,
        "angle_var": angle_var,
        "grid_spacing_m": grid_spacing_m,
    }
    with cf.open_dataset(path) as ds:
        u, v, angle, time_s, start = _read_components(ds, path, options)
    ref = regrid.reference(u, v, path)
    if grid_spacing_m is None and regrid.is_regular_grid(u, v, angle):
        x_m, y_m, u_grid, v_grid, angle_rad, method = regrid.regular_field(u, v, angle, ref)
    else:
        x_m, y_m, u_grid, v_grid, angle_rad, method = regrid.regridded_field(
            u, v, angle, ref, grid_spacing_m, path
        )
    if angle_rad is not None:
        u_grid, v_grid = regrid.rotate_to_east_north(u_grid, v_grid, angle_rad)
    dx_m, dy_m = regrid.step(x_m), regrid.step(y_m)
    u_grid, v_grid, valid = regrid.fill_gaps(u_grid, v_grid, dx_m, dy_m, path, start)
    provenance = base_provenance(path, "read_current_field", options)
    provenance.update(
        reference_lonlat_deg=list(ref) if u.kind == "lonlat" else None,
        reference_xy_m=list(ref) if u.kind == "xy" else None,
        variables={"u": u.name, "v": v.name, "angle": angle_var},
        components={"u": u.info, "v": v.info, **({"angle": angle.info} if angle else {})},
        time_start_utc=start,
        grid={"method": method, "dx_m": dx_m, "dy_m": dy_m, "shape": list(u_grid.shape)},
        gap_fill="nearest valid cell per frame (scipy.ndimage.distance_transform_edt)",
        valid_fraction=float(valid.mean()),
    )
    return CurrentField(x_m, y_m, time_s, u_grid, v_grid, valid, provenance)
