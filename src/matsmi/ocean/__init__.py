"""Real ocean data for the simulator: drifter tracks and surface current fields, in local metres.

The simulator works in a flat local frame, so everything read here is converted once, at load
time, into metres east (x) and north (y) of a reference point, with times in seconds. Two kinds
of input drive the target's motion (docs/design.md, "Drift"):

* **Drifter tracks** (:class:`TrackSet`): CSV or CF trajectory NetCDF, cleaned of stranded
  stretches and kept as a small ``.npz`` library that runs read without xarray.
* **Current fields** (:class:`CurrentField`): gridded u/v from HF radar, ocean models (ROMS) or
  anything CF-like, resampled onto a regular local grid with its gaps filled.

Modules, one idea each:

============== ====================================================================
projection     lon/lat -> local metres (equirectangular tangent plane)
provenance     the source file, its hash, and the record every result carries
tracks         :class:`TrackSet`, the CSV reader, :func:`read_tracks` (by suffix)
trajectory     CF trajectory NetCDF -> :class:`TrackSet`
library        :func:`drop_stationary`, ``.npz`` libraries (save, load, build)
cf             opening NetCDF; CF axes, coordinates and standard names (cf_xarray)
fields         :class:`CurrentField` and :func:`read_current_field`
regrid         regular local grid and nearest-value gap filling
============== ====================================================================

Conventions others rely on: points are ``[..., 2]`` arrays ordered ``(x east, y north)``;
gridded fields are ``[T, Y, X]`` (time, north, east) with ascending ``x_m`` / ``y_m``; track
times are seconds since that track's (or piece's) first fix, field times seconds since the first
frame; absolute start times, when the file has them, are in ``provenance``.

Nothing here is imported by :mod:`matsmi.sim` at import time: the drift models import the reader
they need when they are built, and the names below load their module on first use, so
``import matsmi.sim.world`` never loads xarray or pandas, and reading a CSV or a library never
loads xarray either.
"""

from __future__ import annotations

import importlib

_EXPORTS = {
    "EARTH_RADIUS_M": "projection",
    "lonlat_to_local_m": "projection",
    "TrackSet": "tracks",
    "read_tracks": "tracks",
    "read_tracks_csv": "tracks",
    "read_tracks_netcdf": "trajectory",
    "drop_stationary": "library",
    "save_library": "library",
    "load_library": "library",
    "build_library": "library",
    "CurrentField": "fields",
    "read_current_field": "fields",
}
__all__ = sorted(_EXPORTS)


def __getattr__(name: str):
    """Load the module that defines ``name`` on first use (PEP 562)."""
    if name not in _EXPORTS:
        raise AttributeError(f"module {__name__!r} has no attribute {name!r}")
    value = getattr(importlib.import_module(f"{__name__}.{_EXPORTS[name]}"), name)
    globals()[name] = value
    return value


def __dir__() -> list[str]:
    return sorted([*globals(), *_EXPORTS])
