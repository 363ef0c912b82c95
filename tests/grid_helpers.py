"""Grids for the ``matsmi reproduce`` tests: the smoke preset with some keys changed, and the
times at which a grid's trials finished."""

from __future__ import annotations

from pathlib import Path

import yaml

from matsmi.config import preset_dir


def result_times(out: Path) -> dict[str, int]:
    return {p.parent.name: p.stat().st_mtime_ns for p in (out / "trials").glob("*/result.json")}


def grid_file(tmp_path: Path, **values) -> Path:
    base = yaml.safe_load((preset_dir() / "grids" / "smoke.yaml").read_text())
    base.update(values)
    path = tmp_path / "grid.yaml"
    path.write_text(yaml.safe_dump(base))
    return path
