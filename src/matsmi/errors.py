"""Errors matsmi raises for bad input.

Both derive from ``ValueError`` so callers that only care about "bad value" can catch that; the
message always names the offending field (or file, track and row) and what is allowed.
"""


class ConfigError(ValueError):
    """A configuration value, preset or key that matsmi refuses."""


class DataError(ValueError):
    """An ocean-data file (tracks, drifter NetCDF, current field) that matsmi cannot use."""
