"""Checks of the JSON files matsmi writes, for the readers of its outputs.

A results file is plain data, so a reader checks each value it uses before using it: every
number finite (JSON has no NaN or Infinity, Python's reader takes them anyway), each key there
and of the documented kind, the matsmi version the one reading it. A refusal is one
:class:`~matsmi.errors.DataError` that names the file, the key and the value, and says how to
write the file again (``rerun``). Used by :mod:`matsmi.evaluation.outputs` (``results.json``)
and by the web report's reproduce reader (:mod:`matsmi.webreport.sources`).
"""

from __future__ import annotations

import json
import math
from pathlib import Path
from typing import Any

from matsmi import __version__
from matsmi.config import ScenarioConfig, is_number, load_scenario
from matsmi.errors import ConfigError, DataError


def non_finite_key(doc: Any) -> str | None:
    """Where the first NaN or infinite number in plain data sits (``results[0].assr``), or
    None; iterative, so data nested as deep as a reader allows is walked too."""
    stack: list[tuple[str, Any]] = [("", doc)]
    while stack:
        where, value = stack.pop()
        if isinstance(value, float) and not math.isfinite(value):
            return f"{where or 'the top level'} ({value})"
        if isinstance(value, dict):
            items = [(f"{where}.{k}" if where else str(k), v) for k, v in value.items()]
        elif isinstance(value, list):
            items = [(f"{where}[{i}]", v) for i, v in enumerate(value)]
        else:
            continue
        stack.extend(reversed(items))
    return None


def read_json_data(path: Path, rerun: str) -> Any:
    """The plain data of a JSON file matsmi wrote, every number in it finite."""
    try:
        doc = json.loads(path.read_bytes())
    except OSError as exc:
        raise DataError(f"{str(path)!r} cannot be read ({exc.strerror or exc})") from None
    except (ValueError, RecursionError) as exc:
        reason = "nested too deeply" if isinstance(exc, RecursionError) else str(exc)
        raise DataError(f"{str(path)!r} cannot be read as JSON ({reason}); {rerun}") from None
    refuse_non_finite(doc, str(path), rerun)
    return doc


def refuse_non_finite(doc: Any, where: str, rerun: str) -> None:
    bad = non_finite_key(doc)
    if bad is not None:
        raise DataError(
            f"{where!r}: {bad} is not a finite number (JSON has no NaN or infinity); {rerun}"
        )


def shown(value: Any) -> str:
    """A value for an error line: short, and never a deep structure printed whole."""
    if isinstance(value, dict | list):
        return f"a {'mapping' if isinstance(value, dict) else 'list'} of {len(value)}"
    text = repr(value)
    return text if len(text) <= 60 else text[:57] + "..."


def take(doc: dict, key: str, where: str, rerun: str, ok, wanted: str) -> Any:
    """``doc[key]`` if ``ok`` accepts it, else a DataError naming where, the key and the value."""
    if key not in doc:
        raise DataError(f"{where} has no {key!r}; {rerun}")
    value = doc[key]
    if not ok(value):
        raise DataError(f"{where}: {key} is {shown(value)}, not {wanted}; {rerun}")
    return value


def within(lo: float, hi: float):
    return lambda v: is_number(v) and lo <= v <= hi


def interval(inside):
    return lambda v: (
        isinstance(v, list) and len(v) == 2 and all(inside(x) for x in v) and v[0] <= v[1]
    )


def curve_of(length: int):
    fraction = within(0.0, 1.0)
    return lambda v: isinstance(v, list) and len(v) == length and all(fraction(x) for x in v)


def is_text(v: Any) -> bool:
    return isinstance(v, str) and v != ""


def is_digest(v: Any) -> bool:
    return isinstance(v, str) and len(v) == 64 and all(c in "0123456789abcdef" for c in v)


def check_summary(summary: Any, where: str, rerun: str, max_steps: int) -> dict[str, Any]:
    """An evaluation summary's numbers as Table 1 shows them: ASSR and its interval in
    [0, 1], AST and its interval in [0, max_steps] steps, AST of successes or null (nothing
    found), the fraction of failures that left D."""
    if not isinstance(summary, dict):
        raise DataError(f"{where}: the summary is {shown(summary)}, not a mapping; {rerun}")
    fraction, steps = within(0.0, 1.0), within(0.0, float(max_steps))
    ranges = f"a number of steps in [0, {max_steps}]"
    take(summary, "assr", where, rerun, fraction, "a number in [0, 1]")
    take(summary, "assr_ci95", where, rerun, interval(fraction), "an interval [lo, hi] in [0, 1]")
    take(summary, "ast", where, rerun, steps, ranges)
    take(summary, "ast_ci95", where, rerun, interval(steps), f"an interval [lo, hi] of {ranges}")
    if summary.get("ast_success_only") is not None:
        take(summary, "ast_success_only", where, rerun, steps, f"null or {ranges}")
    take(summary, "failures_left_area", where, rerun, fraction, "a number in [0, 1]")
    return summary


def check_version(version: Any, path: Path, rerun: str) -> None:
    if version != __version__:
        raise DataError(
            f"{str(path)!r} was written by matsmi {version or '(unknown version)'}, this is "
            f"matsmi {__version__}: its numbers may not match this version's world; {rerun} "
            "with this version"
        )


def scenario_from_dict(saved: dict[str, Any], where: str) -> ScenarioConfig:
    """A scenario rebuilt from ``ScenarioConfig.to_dict()`` (as results files store it)."""
    try:
        flat = {
            f"{s}.{k}": v for s in ("env", "drift", "map", "reward") for k, v in saved[s].items()
        }
        return load_scenario("paper", name=saved["name"], **flat)
    except (KeyError, TypeError, AttributeError, ConfigError) as exc:
        raise DataError(f"{where}: the stored scenario cannot be rebuilt ({exc})") from None
