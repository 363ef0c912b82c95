"""Drift tracks advected through a real current field, as a tracks CSV for ``--tracks``
(docs/results.md, "A plan made for one drift model, flown in another").

    python -m studies.advected_tracks FIELD.nc --out tracks.csv [--tracks 200] [--steps 1200]

Draws ``--tracks`` target futures of the ``drift=field`` scenario over ``FIELD.nc`` (native
speed, the paper's D centred on the field) through matsmi's public sampler
(:class:`matsmi.sim.futures.FutureSampler`) and writes them as ``track_id,time_s,x_m,y_m``.
Flown with ``--tracks tracks.csv`` they become a drift library like the drifter tracks: cut
into windows, scaled to the speed class and rotated at random, so what they carry over from
the field is the shape of its paths (curvature, speed changes along a track), not its
direction.
"""

from __future__ import annotations

import argparse
import csv
import io
from pathlib import Path

import numpy as np

from matsmi.config import load_scenario
from matsmi.files import atomic_write_text, check_output_file
from matsmi.sim.futures import FutureSampler


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("field", type=Path, help="CF NetCDF current field")
    parser.add_argument("--out", type=Path, required=True, help="tracks CSV to write")
    parser.add_argument("--tracks", type=int, default=200, help="tracks to draw")
    parser.add_argument("--steps", type=int, default=1200, help="steps per track")
    parser.add_argument("--seed", type=int, default=7, help="seed of the draw")
    args = parser.parse_args()
    check_output_file(args.out)
    scenario = load_scenario("paper", drift="field", field_path=str(args.field), target_speed=None)
    futures = FutureSampler(scenario).planning_sample(args.seed, args.tracks, args.steps)
    step_s = scenario.env.step_s
    text = io.StringIO()
    writer = csv.writer(text, lineterminator="\n")
    writer.writerow(["track_id", "time_s", "x_m", "y_m"])
    for k, track in enumerate(futures.track_m):  # [T+1, 2]
        for t, (x, y) in enumerate(track):
            writer.writerow([f"advected-{k}", f"{t * step_s:g}", f"{x:.2f}", f"{y:.2f}"])
    atomic_write_text(args.out, text.getvalue())
    step = np.diff(futures.track_m, axis=1)
    speed = np.hypot(step[..., 0], step[..., 1]).mean() / step_s
    print(
        f"wrote {args.tracks} tracks of {args.steps} steps to {args.out}; mean speed {speed:.3f} m/s"
    )


if __name__ == "__main__":
    main()
