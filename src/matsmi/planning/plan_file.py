"""Plan files: a search plan as JSON a person and a program can both read.

A plan file holds the routes (per AUV, waypoints ``[step, x_m, y_m]`` in metres in D's frame,
origin at a corner), the AUV starts, the predicted POD curve and expected search time (on the
validation sample, with the POD on the optimisation sample and the spiral's beside them), the
sample size and seed, the optimiser's settings, the resolved scenario and the matsmi version, and, when the drift comes from a geographic current field, the routes
as lon/lat GeoJSON (``geojson``: one LineString per AUV, RFC 7946 order ``[lon, lat]``). A
SHA-256 checksum over the rest makes a damaged or edited file detectable.

Loading checks the file against the scenario it is to be flown in: a corrupt file, another
number of AUVs, or another world (area, starts, step, speeds, separation, sonar, time limit) is
refused with a :class:`~matsmi.errors.DataError` naming the problem. Another *drift* (model,
speed class, tracks) is allowed, because flying a plan made for one drift model in another is
how its robustness is measured (docs/results/plans.md); :func:`drift_differences` lists what differs
so the caller can say so.
"""

from __future__ import annotations

import hashlib
import json
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np

from matsmi import __version__
from matsmi.config import (
    OBSERVATION_FIELDS,
    ScenarioConfig,
    check_int,
    check_seed,
    check_steps,
    is_number,
    value_text,
)
from matsmi.errors import DataError
from matsmi.files import atomic_write_text
from matsmi.planning.routes import SearchPlan, plan_from_json, routes_json

FORMAT = "matsmi-search-plan"
FORMAT_VERSION = 1
FLIGHT_FREE_FIELDS = (
    *OBSERVATION_FIELDS,
    "position_noise_m",
    "start_spread_m",
    "current_noise_mps",
)
"""World fields a plan does not depend on: it is flown open-loop, reading no observation (nor
the AUVs' current measurements), and planned from the scenario's nominal starts (a start
spread shifts the flown routes)."""
_REQUIRED = ("format", "format_version", "scenario", "starts_m", "routes", "sample", "predicted")


@dataclass(frozen=True)
class PlanFile:
    """A plan with what it was made from and what it predicts."""

    plan: SearchPlan
    scenario: dict[str, Any]  # ScenarioConfig.to_dict() of the scenario it was planned for
    samples: int
    seed: int
    settings: dict[str, Any]
    predicted: dict[str, Any]  # pod, expected_search_time, pod_curve on the sample
    start: dict[str, Any] = field(default_factory=dict)  # the plan the ascent started from
    history: list[dict] = field(default_factory=list)
    geojson: dict[str, Any] | None = None
    matsmi_version: str = __version__
    source: str = ""  # where it was loaded from, for messages

    def document(self) -> dict[str, Any]:
        """The JSON document, checksum included."""
        doc = {
            "format": FORMAT,
            "format_version": FORMAT_VERSION,
            "matsmi_version": self.matsmi_version,
            "units": "metres in D's frame (origin at a corner, x east, y north); steps of step_s",
            "scenario": self.scenario,
            "sample": {"tracks": self.samples, "seed": self.seed},
            "optimizer": self.settings,
            "start": self.start,
            "predicted": self.predicted,
            "starts_m": np.asarray(self.plan.starts_m).tolist(),
            "routes": routes_json(self.plan),
            "geojson": self.geojson,
            "history": self.history,
        }
        doc["checksum"] = _checksum(doc)
        return doc


def _checksum(doc: dict[str, Any]) -> str:
    body = {k: v for k, v in doc.items() if k != "checksum"}
    text = json.dumps(body, sort_keys=True, separators=(",", ":"), allow_nan=False)
    return "sha256:" + hashlib.sha256(text.encode("utf-8")).hexdigest()


def save_plan(plan_file: PlanFile, path: Path) -> Path:
    """Write the plan file atomically (a kill leaves the old file or the new one)."""
    return atomic_write_text(Path(path), json.dumps(plan_file.document(), indent=1) + "\n")


def read_plan(path: Path) -> PlanFile:
    """Read a plan file, refusing a corrupt one (DataError naming the problem)."""
    path = Path(path)
    where = f"plan file {str(path)!r}"
    try:
        text = path.read_text(encoding="utf-8")
    except FileNotFoundError:
        raise DataError(f"{where} does not exist") from None
    except (OSError, UnicodeDecodeError) as exc:
        raise DataError(f"{where} cannot be read as text: {exc}") from None
    doc = _parse_json(text, where)
    if not isinstance(doc, dict) or doc.get("format") != FORMAT:
        raise DataError(f"{where} is not a matsmi search plan (no format {FORMAT!r})")
    if doc.get("format_version") != FORMAT_VERSION:
        raise DataError(
            f"{where} has format_version={doc.get('format_version')!r}; this matsmi reads "
            f"version {FORMAT_VERSION}"
        )
    missing = [k for k in (*_REQUIRED, "checksum") if k not in doc]
    if missing:
        raise DataError(f"{where} is corrupt: it has no {missing[0]!r}")
    if doc["checksum"] != _checksum(doc):
        raise DataError(
            f"{where} is corrupt: its checksum does not match its contents (edited or damaged)"
        )
    try:
        scenario = doc["scenario"]
        env = scenario["env"]
        max_move_m = float(env["max_speed_mps"]) * float(env["step_s"])
        plan = plan_from_json(doc["routes"], doc["starts_m"], max_move_m, float(env["area_m"]))
        sample = doc["sample"]
        max_steps = env["max_steps"]
        check_steps("max_steps", max_steps)
        check_int("sample tracks", sample["tracks"])
        return PlanFile(
            plan=plan,
            scenario=scenario,
            samples=sample["tracks"],
            seed=check_seed("sample seed", sample["seed"]),
            settings=dict(doc.get("optimizer") or {}),
            predicted=_check_predicted(doc["predicted"], max_steps),
            start=dict(doc.get("start") or {}),
            history=list(doc.get("history") or []),
            geojson=doc.get("geojson"),
            matsmi_version=str(doc.get("matsmi_version", "")),
            source=str(path),
        )
    except (KeyError, TypeError, ValueError, OverflowError) as exc:
        raise DataError(f"{where} is corrupt: {exc}") from None


def _refuse_constant(name: str) -> None:
    raise ValueError(f"{name} is not a number a plan file holds (numbers must be finite)")


def _parse_json(text: str, where: str) -> Any:
    """The JSON document of a plan file: NaN and Infinity refused, and so are documents nested
    too deeply for the decoder or integers too long to read (DataError, one line)."""
    try:
        return json.loads(text, parse_constant=_refuse_constant)
    except json.JSONDecodeError as exc:
        raise DataError(
            f"{where} is corrupt: not valid JSON ({exc.msg} at line {exc.lineno})"
        ) from None
    except RecursionError:
        raise DataError(f"{where} is corrupt: nested too deeply to be a plan file") from None
    except ValueError as exc:  # NaN / Infinity, or an integer of thousands of digits
        raise DataError(f"{where} is corrupt: {exc}") from None


def _check_predicted(predicted: Any, max_steps: int) -> dict[str, Any]:
    """The plan's prediction: the PODs (its own, the classical plan's it is compared with: the
    spiral's, or in a search case the best IAMSAR pattern's ``reference_pod``, on the
    optimisation sample) in
    [0, 1], an expected search time in [0, max_steps], and a POD curve of one fraction per step
    0..max_steps (ValueError naming what is wrong): every number `matsmi plan` prints."""
    if not isinstance(predicted, dict):
        raise ValueError("'predicted' must be a mapping")
    reference = "spiral_pod" if "reference_pod" not in predicted else "reference_pod"
    for key, most in (
        ("pod", 1.0),
        (reference, 1.0),
        ("optimisation_pod", 1.0),
        ("expected_search_time", float(max_steps)),
    ):
        value = predicted.get(key)
        if not (is_number(value) and 0.0 <= value <= most):
            raise ValueError(
                f"predicted {key}={value_text(value)} must be a number in [0, {most:g}]"
            )
    curve = predicted.get("pod_curve")
    if not isinstance(curve, list) or len(curve) != max_steps + 1:
        size = len(curve) if isinstance(curve, list) else "no list"
        raise ValueError(
            f"predicted pod_curve has {size} points; a scenario of max_steps={max_steps} has "
            f"{max_steps + 1} (steps 0 to {max_steps})"
        )
    if not all(is_number(v) and 0.0 <= v <= 1.0 for v in curve):
        raise ValueError("predicted pod_curve must hold fractions in [0, 1]")
    return dict(predicted)


def check_plan(plan_file: PlanFile, config: ScenarioConfig) -> list[str]:
    """Refuse a plan the scenario cannot fly (DataError); return the drift fields that differ
    (``name: planned -> here``), empty when it was planned for this drift."""
    where = f"plan file {plan_file.source!r}" if plan_file.source else "the plan"
    planned_env = _scenario_section(plan_file, "env", where)
    here = config.to_dict()
    if planned_env.get("num_agents") != config.env.num_agents:
        raise DataError(
            f"{where} was made for num_agents={planned_env.get('num_agents')!r}, this scenario "
            f"has num_agents={config.env.num_agents}"
        )
    for key, value in here["env"].items():
        if key in FLIGHT_FREE_FIELDS:
            continue
        if planned_env.get(key) != value:
            raise DataError(
                f"{where} was made for another scenario ({plan_file.scenario.get('name')!r}): "
                f"{key}={planned_env.get(key)!r} in the plan, {value!r} here"
            )
    try:
        plan_file.plan.check(config)
    except DataError as exc:
        raise DataError(f"{where}: {exc}") from None
    planned_drift = _scenario_section(plan_file, "drift", where)
    return [
        f"{key}: {planned_drift.get(key)!r} -> {value!r}"
        for key, value in here["drift"].items()
        if planned_drift.get(key) != value
    ]


def _scenario_section(plan_file: PlanFile, name: str, where: str) -> dict:
    """The plan's recorded scenario section ``name`` (empty when absent), refused (DataError)
    when it is not a mapping: an edited file's ``"drift": null`` is bad input, not a crash."""
    section = plan_file.scenario.get(name, {})
    if not isinstance(section, dict):
        raise DataError(
            f"{where}: its scenario's {name!r} is {type(section).__name__}, not a mapping"
        )
    return section


def load_plan(path: Path, config: ScenarioConfig) -> tuple[PlanFile, list[str]]:
    """:func:`read_plan` then :func:`check_plan`."""
    plan_file = read_plan(path)
    return plan_file, check_plan(plan_file, config)


# ------------------------------------------------------------------------ GeoJSON


def _field_reference(config: ScenarioConfig) -> tuple[float, float] | None:
    """(lon0, lat0) of a geographic current field's local frame, or None."""
    d = config.drift
    if d.drift != "field" or d.field_path is None:
        return None
    from matsmi.sim.file_cache import read_field

    current = read_field(d.field_file(), **d.field_options())
    ref = current.provenance.get("reference_lonlat_deg")
    return None if ref is None else (float(ref[0]), float(ref[1]))


def routes_geojson(plan: SearchPlan, config: ScenarioConfig) -> dict[str, Any] | None:
    """The routes as a GeoJSON FeatureCollection of lon/lat LineStrings, or None when the
    drift is not tied to the Earth (library windows and synthetic drift are placed and turned
    at random, so D has no geographic position).

    D's frame maps to the field's as the drift model maps it (``field_center_m`` is where D's
    centre sits, matsmi.sim.drift); the field's frame is the equirectangular plane about its
    reference point (matsmi.ocean.projection), inverted here."""
    ref = _field_reference(config)
    if ref is None:
        return None
    from matsmi.ocean.projection import local_m_to_lonlat

    offset = np.asarray(config.drift.field_center_m) - config.env.area_m / 2.0
    features = []
    for i, (start, route) in enumerate(zip(plan.starts_m, plan.waypoints, strict=True)):
        xy = np.vstack([start, route[:, 1:]]) + offset  # [W + 1, 2] field frame, metres
        lonlat = local_m_to_lonlat(xy, *ref)  # [W + 1, 2]
        features.append(
            {
                "type": "Feature",
                "properties": {"auv": i, "steps": [0, *route[:, 0].astype(int).tolist()]},
                "geometry": {
                    "type": "LineString",
                    "coordinates": np.round(lonlat, 7).tolist(),
                },
            }
        )
    return {"type": "FeatureCollection", "features": features}
