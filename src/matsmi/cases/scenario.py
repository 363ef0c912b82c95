"""The world that plays a search case: its frame, its square D, its vehicles (docs/cases.md).

A case's world is the paper's world (:mod:`matsmi.sim.world`) with three things taken from the
case instead of the paper: the targets are particles of the case's drift ensemble
(``drift=particles``, :mod:`matsmi.sim.particles`), the AUVs launch where the case says at the
search start, and D is sized to the drift:

- **the frame**: the tangent plane (:mod:`matsmi.ocean.projection`) about the centre of D;
- **D**: the smallest square holding the launch point and the central 99 % of the particles
  (0.5 % to 99.5 % quantiles east and north) over the whole search window, grown by
  ``D_MARGIN_M`` plus the sonar range on every side and rounded up to whole kilometres. D bounds
  the vehicles (the world keeps them inside it) and the planners' lattice; it is not the search
  area;
- **the search area** (the area handed to the crew, drawn on the exports): the case's
  ``search.area`` when given, else the smallest square about the ensemble's mean position at
  the search start holding 95 % of the particles then, grown by the sonar range on every side
  (``SEARCH_AREA_MASS``);
- **the vehicles**: ``count`` AUVs launched on a line east-west through the launch point,
  ``LAUNCH_SPACING_M`` apart (the world keeps a minimum separation between them), at the case's
  speed, with its sonar range; a step of :data:`STEP_M` at full speed and as many steps as the
  search window holds.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, replace
from pathlib import Path
from typing import Any

import numpy as np

from matsmi.config import ScenarioConfig, load_scenario
from matsmi.errors import ConfigError

D_MARGIN_M = 2_000.0
"""Water added around the drift and the launch on every side of D (besides the sonar range)."""
D_QUANTILE = 0.005
"""D holds the particles between this quantile and its complement, east and north."""
SEARCH_AREA_MASS = 0.95
"""The derived search area holds this share of the particles at the search start."""
LAUNCH_SPACING_M = 100.0
"""Distance between neighbouring AUVs at the launch."""
STEP_M = 480.0
"""How far a vehicle at full speed moves in one world step of a case: the paper's 4 m/s x 120 s.
A case's step is the time its vehicles take to cover it (240 s at 2 m/s), so the sonar's
sampling along a track and the optimiser's lattice (a third of a step) keep the paper's
geometry whatever the vehicles' speed."""


@dataclass(frozen=True)
class CaseWorld:
    """A case resolved into a scenario: what ``--case`` gives every command."""

    case: Any  # matsmi.cases.case_file.Case
    ensemble_path: Path
    config: ScenarioConfig
    center_lonlat: tuple[float, float]
    search_area_m: np.ndarray  # [4, 2] corners of the search area in D's frame, anticlockwise

    @property
    def area_m(self) -> float:
        return self.config.env.area_m

    def to_lonlat(self, xy_m: np.ndarray) -> np.ndarray:
        """[..., 2] metres in D's frame -> [..., 2] (lon, lat) degrees."""
        from matsmi.ocean.projection import local_m_to_lonlat

        return local_m_to_lonlat(np.asarray(xy_m) - self.area_m / 2.0, *self.center_lonlat)

    def to_world_m(self, lonlat: np.ndarray) -> np.ndarray:
        """[..., 2] (lon, lat) degrees -> [..., 2] metres in D's frame."""
        return world_m(lonlat, self.center_lonlat, self.area_m)


def world_m(lonlat: np.ndarray, center_lonlat: tuple[float, float], area_m: float) -> np.ndarray:
    """[..., 2] (lon, lat) degrees -> [..., 2] metres in the frame of a D of side ``area_m``
    centred on ``center_lonlat`` (the tangent plane about it, shifted by half a side)."""
    from matsmi.ocean.projection import lonlat_to_local_m

    lonlat = np.asarray(lonlat, dtype=np.float64)
    return lonlat_to_local_m(lonlat[..., 0], lonlat[..., 1], *center_lonlat) + area_m / 2.0


def cell_counts(points_m: np.ndarray, edges_m: np.ndarray) -> np.ndarray:
    """[C, C] points [K, 2] of D's frame per cell of the square grid on ``edges_m`` [C+1]
    (row: north index, column: east index; points outside the grid are in no cell)."""
    counts, _, _ = np.histogram2d(points_m[:, 1], points_m[:, 0], bins=[edges_m, edges_m])
    return counts


def step_s(speed_mps: float) -> float:
    """The world's step for vehicles of ``speed_mps``, seconds (:data:`STEP_M`)."""
    return STEP_M / speed_mps


def _square(center_m: np.ndarray, side_m: float) -> np.ndarray:
    h = side_m / 2.0
    return center_m + np.array([(-h, -h), (h, -h), (h, h), (-h, h)])


def launch_positions_m(launch_m: np.ndarray, count: int) -> np.ndarray:
    """[count, 2] the AUVs' starts: an east-west line through the launch point."""
    offsets = (np.arange(count) - (count - 1) / 2.0) * LAUNCH_SPACING_M
    return launch_m + np.stack([offsets, np.zeros(count)], axis=1)


def case_world(case: Any, *, progress: bool = True, **overrides: Any) -> CaseWorld:
    """The world of ``case`` (drifting it first when its ensemble is not cached), with
    ``overrides`` of any scenario field applied last (``--set``)."""
    from matsmi.cases.leeway import ensemble_path
    from matsmi.ocean.ensemble import lonlat_at_steps, read_ensemble
    from matsmi.ocean.projection import local_m_to_lonlat, lonlat_to_local_m, mean_lonlat

    path = ensemble_path(case, progress=progress)
    ensemble = read_ensemble(path)
    v, search = case.vehicles, case.search
    dt_s = step_s(v.speed_mps)
    steps = max(1, round(search.hours * 3600.0 / dt_s))
    lonlat = lonlat_at_steps(ensemble, start=search.start_utc, step_s=dt_s, num_steps=steps)
    lon0, lat0 = mean_lonlat(lonlat[:, 0, 0], lonlat[:, 0, 1])  # the drift at the search start
    tracks = lonlat_to_local_m(lonlat[..., 0], lonlat[..., 1], lon0, lat0).reshape(-1, 2)
    launch = lonlat_to_local_m(*v.launch_lonlat, lon0, lat0)
    low = np.minimum(np.quantile(tracks, D_QUANTILE, axis=0), launch)
    high = np.maximum(np.quantile(tracks, 1.0 - D_QUANTILE, axis=0), launch)
    margin_m = D_MARGIN_M + v.sonar_range_m
    side_m = 1_000.0 * math.ceil((float(np.max(high - low)) + 2.0 * margin_m) / 1_000.0)
    center = (low + high) / 2.0
    center_lonlat = tuple(float(c) for c in local_m_to_lonlat(center, lon0, lat0))
    world_launch = world_m(v.launch_lonlat, center_lonlat, side_m)
    values: dict[str, Any] = {
        "drift": "particles",
        "target_speed": None,
        "particles_path": str(path),
        "particles_center_lonlat": center_lonlat,
        "particles_start_utc": search.start_utc.strftime("%Y-%m-%dT%H:%M:%SZ"),
        "area_m": side_m,
        "num_agents": v.count,
        "start_positions_m": [list(p) for p in launch_positions_m(world_launch, v.count)],
        "max_speed_mps": v.speed_mps,
        "sonar_range_m": v.sonar_range_m,
        "step_s": dt_s,
        "max_steps": steps,
    }
    if overrides.get("current_error"):
        values.update(forecast_settings(case))
    values.update(overrides)
    config = load_scenario("paper", **values)
    config = _named(config, f"case-{case.name}")
    return recorded_world(case, config, world_m(lonlat[:, 0], center_lonlat, side_m))


def forecast_settings(case: Any) -> dict[str, Any]:
    """The scenario keys that make the case's currents file the forecast of ``current_error``
    (the measured currents in a case, docs/worlds-currents.md): its path; the error's lead, the
    delay from the end of the loss window to the search start (the forecast errs then too); and
    for ROMS native output (:data:`matsmi.cases.leeway.ROMS_MARKERS`, the rule the drift's
    reader follows) the surface ``u``/``v`` on the grid's axes and the grid's ``angle``."""
    from matsmi.cases.leeway import ROMS_MARKERS
    from matsmi.ocean import cf

    if len(case.currents) != 1:
        raise ConfigError(
            f"case {case.name!r} has {len(case.currents)} currents files: current_error reads "
            "one forecast file (give the case one currents file)"
        )
    path = case.currents[0]
    with cf.open_dataset(path) as ds:
        roms = all(m in ds.variables for m in ROMS_MARKERS)
    lead_s = (case.search.start_utc - case.datum.end_utc).total_seconds()
    values: dict[str, Any] = {"field_path": shipped_name(path), "current_error_lead_s": lead_s}
    if roms:
        values.update(field_u_var="u", field_v_var="v", field_angle_var="angle")
    return values


def shipped_name(path: Path) -> str:
    """A file's name in a scenario: a file matsmi ships as it lies in the repository
    (``src/matsmi/...``, which :meth:`matsmi.config.DriftConfig.field_file` finds in the
    installed package from any folder, so the record is the same everywhere), else its path."""
    from matsmi.config import SHIPPED_PREFIX, package_dir

    try:
        inside = Path(path).resolve().relative_to(package_dir().resolve())
    except ValueError:
        return str(path)
    return str(Path(*SHIPPED_PREFIX, inside))


def recorded_world(case: Any, config: ScenarioConfig, first_m: np.ndarray) -> CaseWorld:
    """The :class:`CaseWorld` of ``case`` played in ``config`` (a case's scenario, as built
    here or as an evaluation recorded it: its frame and D are read, not derived again), with the
    search area from the particles' positions ``first_m`` [K, 2] at the search start."""
    d = config.drift
    if d.particles_path is None or d.particles_center_lonlat is None:
        raise ConfigError(f"scenario {config.name!r} does not play a search case (drift={d.drift})")
    center = d.particles_center_lonlat
    search = _search_area(case, center, config.env.area_m, first_m)
    return CaseWorld(case, Path(d.particles_path), config, center, search)


def _search_area(
    case: Any, center_lonlat: tuple[float, float], area_m: float, first_m: np.ndarray
) -> np.ndarray:
    """[4, 2] the search area's corners in D's frame (see the module docstring)."""
    area = case.search.area
    if area is not None:
        return _square(world_m(area.center_lonlat, center_lonlat, area_m), area.side_m)
    center = first_m.mean(axis=0)
    half = float(np.quantile(np.abs(first_m - center).max(axis=1), SEARCH_AREA_MASS))
    return _square(center, 2.0 * (half + case.vehicles.sonar_range_m))


def _named(config: ScenarioConfig, name: str) -> ScenarioConfig:
    if not name:
        raise ConfigError("a case needs a name")
    return replace(config, name=name)
