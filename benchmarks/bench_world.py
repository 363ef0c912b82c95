"""Benchmark the batched world and the PettingZoo env against MPE (same as `matsmi bench`).

python benchmarks/bench_world.py [--quick] [--markdown docs/benchmarks.md]
"""

from __future__ import annotations

import argparse
from pathlib import Path

from matsmi.bench import run_benchmarks

if __name__ == "__main__":
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--quick", action="store_true", help="fewer steps, rougher figures")
    parser.add_argument("--json", type=Path, default=None, help="write the figures as JSON")
    parser.add_argument("--markdown", type=Path, default=None, help="append a dated section")
    args = parser.parse_args()
    run_benchmarks(quick=args.quick, json_path=args.json, markdown_path=args.markdown)
