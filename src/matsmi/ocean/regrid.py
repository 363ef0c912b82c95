"""Putting a current field on the regular local grid the simulator indexes, and filling its gaps.

Input is one :class:`Component` per variable (values at points, as :mod:`matsmi.ocean.fields`
reads them); output is ``[T, Y, X]`` arrays on ascending, evenly spaced ``x_m`` / ``y_m`` axes.
Regular lon/lat or x/y grids keep their native cells (the projection is linear in lon and lat);
curvilinear or scattered points are interpolated linearly (``scipy.interpolate.griddata``).

Gaps (NaN, masked, land, outside radar coverage) are filled with the value of the nearest cell
that has one, frame by frame (``scipy.ndimage.distance_transform_edt`` with
``return_indices``), the same source cell for u and v so a filled vector is a measured vector.
This keeps a drifting target moving with the closest measured current instead of stopping dead
at a coverage hole, and guarantees that NaN never reaches the simulator.
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

import numpy as np
from scipy import ndimage
from scipy.interpolate import griddata
from scipy.spatial import QhullError, cKDTree

from matsmi.errors import DataError
from matsmi.ocean.projection import lonlat_to_local_m, mean_lonlat

MAX_GRID_VALUES = 2**27
"""Largest regridded field (frames x cells) matsmi builds: 1 GiB per float64 array, and
regridding holds several. A spacing far below the data's own would otherwise exhaust memory."""


@dataclass
class Component:
    """One field variable flattened: values ``[T, P]`` at points ``a``/``b`` ``[P]``."""

    name: str
    values: np.ndarray  # [T, P]
    a: np.ndarray  # [P] lon (deg) or x (m)
    b: np.ndarray  # [P] lat (deg) or y (m)
    kind: str  # "lonlat" or "xy"
    shape: tuple[int, ...]  # native horizontal shape
    dims: tuple[str, ...]  # native horizontal dims (may not be coordinate names)
    info: dict


def _regular_axis(values: np.ndarray) -> bool:
    """Evenly spaced to 1 % of the step (float32 coordinates jitter in the last digits)."""
    step = np.diff(values)
    return values.size >= 2 and step.min() > 0 and np.ptp(step) <= 0.01 * np.median(step)


def _grid_axes(c: Component) -> tuple[np.ndarray, np.ndarray, bool] | None:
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


def is_regular_grid(u: Component, v: Component, angle: Component | None) -> bool:
    """u, v (and angle) share one rectilinear grid whose axes are evenly spaced."""
    same = u.dims == v.dims and u.info["coordinates"] == v.info["coordinates"]
    if angle is not None:
        same = same and angle.dims == u.dims and angle.shape == u.shape
    axes = _grid_axes(u) if same else None
    if axes is None:
        return False
    a_axis, b_axis, _ = axes
    return _regular_axis(np.sort(a_axis)) and _regular_axis(np.sort(b_axis))


def _valid_points(c: Component) -> np.ndarray:
    """``[P]`` points with a finite value in any frame."""
    return np.isfinite(c.values).any(axis=0)


def reference(u: Component, v: Component, path: Path) -> tuple[float, float]:
    """Centroid of the cells with data (lon/lat or x/y), the origin of the local frame."""
    ok_u, ok_v = _valid_points(u), _valid_points(v)
    if not (ok_u.any() and ok_v.any()):
        raise DataError(f"{path.name}: frame 0 has no valid current value (all NaN or masked)")
    a = np.concatenate([u.a[ok_u], v.a[ok_v]])
    b = np.concatenate([u.b[ok_u], v.b[ok_v]])
    if u.kind == "lonlat":
        return mean_lonlat(a, b)
    return float(a.mean()), float(b.mean())


def _project(c: Component, ref: tuple[float, float]) -> np.ndarray:
    """Component points in local metres ``[P, 2]``."""
    if c.kind == "lonlat":
        return lonlat_to_local_m(c.a, c.b, *ref)
    return np.column_stack([c.a - ref[0], c.b - ref[1]])


def _as_tyx(c: Component, axes) -> np.ndarray:
    """A rectilinear component as ``[T, Y, X]`` with both axes ascending (a contiguous copy)."""
    a_axis, b_axis, transposed = axes
    values = c.values.reshape(-1, *c.shape)  # [T, d0, d1]
    if transposed:
        values = values.transpose(0, 2, 1)
    step_y = -1 if b_axis[0] > b_axis[-1] else 1
    step_x = -1 if a_axis[0] > a_axis[-1] else 1
    return np.ascontiguousarray(values[:, ::step_y, ::step_x])


def _project_axis(kind: str, ends: np.ndarray, ref, along: str) -> np.ndarray:
    """Project the end values of a regular 1-D axis to local metres."""
    if kind == "xy":
        return ends - (ref[0] if along == "x" else ref[1])
    if along == "x":
        return lonlat_to_local_m(ends, ref[1], *ref)[:, 0]
    return lonlat_to_local_m(ref[0], ends, *ref)[:, 1]


def regular_field(u: Component, v: Component, angle, ref) -> tuple:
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


def _native_spacing_m(points_m: np.ndarray) -> float:
    """Median nearest-neighbour distance: the native resolution of a curvilinear/scattered set."""
    distances, _ = cKDTree(points_m).query(points_m, k=2)
    return float(np.median(distances[:, 1]))


def _target_axes(u_m, v_m, ok_u, ok_v, spacing_m: float, frames: int, path: Path):
    """Regular axes covering the bounding box of the valid points with the given spacing."""
    pts = np.concatenate([u_m[ok_u], v_m[ok_v]])  # [P, 2]
    lo, hi = pts.min(axis=0), pts.max(axis=0)
    cells = np.ceil((hi - lo) / spacing_m - 1e-9) + 1  # [2] float: may exceed any int
    size = float(cells[0] * cells[1] * frames)
    if size > MAX_GRID_VALUES:
        raise DataError(
            f"{path.name}: a {spacing_m:g} m grid over {hi[0] - lo[0]:.0f} x {hi[1] - lo[1]:.0f} m "
            f"and {frames} frame(s) needs {size:.3g} values per array; matsmi builds at most "
            f"{MAX_GRID_VALUES:,}: use a larger grid spacing"
        )
    n = cells.astype(int)
    return lo[0] + spacing_m * np.arange(n[0]), lo[1] + spacing_m * np.arange(n[1])


def _interpolate(points_m: np.ndarray, values: np.ndarray, grid_xy, path: Path) -> np.ndarray:
    """Linear interpolation of ``[T, P]`` onto the grid -> ``[T, Y, X]``; NaN spreads to the
    triangles it touches, so holes stay holes and are filled later by nearest value."""
    try:
        out = griddata(points_m, values.T, grid_xy, method="linear")  # [Y, X, T]
    except (QhullError, ValueError) as err:
        raise DataError(f"{path.name}: cannot triangulate the field's points ({err})") from err
    return np.moveaxis(out.reshape(*grid_xy[0].shape, -1), -1, 0)


def regridded_field(u, v, angle, ref, spacing_m, path) -> tuple:
    """Curvilinear or scattered points -> regular grid over the valid bounding box (griddata)."""
    u_m, v_m = _project(u, ref), _project(v, ref)
    spacing = spacing_m if spacing_m is not None else _native_spacing_m(u_m)
    if not spacing > 0:
        raise DataError(f"{path.name}: grid spacing must be > 0 m, got {spacing}")
    frames = u.values.shape[0]
    x_m, y_m = _target_axes(u_m, v_m, _valid_points(u), _valid_points(v), spacing, frames, path)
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
        angle_rad = _nearest_fill(angle_rad, np.isfinite(angle_rad), step(x_m), step(y_m))
    return x_m, y_m, u_grid, v_grid, angle_rad, "scipy.interpolate.griddata linear"


def rotate_to_east_north(u_grid, v_grid, angle_rad):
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


def fill_gaps(u_grid, v_grid, dx_m, dy_m, path, start):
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


def step(axis: np.ndarray) -> float:
    """Grid step of a regular axis (1.0 for a single cell so distances stay defined)."""
    return float(axis[1] - axis[0]) if axis.size > 1 else 1.0
