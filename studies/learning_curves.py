"""Learning curves against env-steps and wall-clock (Figure 3 style), any algorithms side by side.

    python -m studies.learning_curves RUN_DIR... --out docs/results/learning_curves_1mps.png

Each curve is the training policy's success (with its exploration noise) over the last
``--window`` finished episodes of one ``matsmi train`` run (drawn from the first whole window), from its ``metrics.csv``; x is
``env_steps`` in one panel and the wall-clock since the run was started in the other. Wall-clock
starts when ``config.yaml`` was written, so a warm start's planning and cloning count, and each
episode's time is read from the run's TensorBoard events (``charts/rolling_assr``, which
TensorBoard keeps a sample of: times between sampled episodes are interpolated). Wall-clock
depends on the machine and on what else ran beside it: the run directories' logs say.
"""

from __future__ import annotations

import argparse
from pathlib import Path

import numpy as np
from tensorboard.backend.event_processing.event_accumulator import EventAccumulator

from matsmi.evaluation.learning import read_run, rolling


def wall_clock_s(run_dir: Path, episodes: np.ndarray) -> np.ndarray:
    """Seconds from the run's start to the end of each episode in ``episodes`` [E]."""
    events = EventAccumulator(str(run_dir / "tb"))
    events.Reload()
    sampled = events.Scalars("charts/rolling_assr")
    steps = np.array([e.step for e in sampled], dtype=np.float64)
    times = np.array([e.wall_time for e in sampled])
    started = (run_dir / "config.yaml").stat().st_mtime
    return np.interp(episodes, steps, times) - started


def main() -> None:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("runs", type=Path, nargs="+")
    parser.add_argument("--out", type=Path, required=True, help="a .png file")
    parser.add_argument("--window", type=int, default=1000, help="episodes averaged")
    parser.add_argument("--labels", nargs="+", help="one per run (default: algo and speed)")
    args = parser.parse_args()
    if args.labels and len(args.labels) != len(args.runs):
        parser.error("--labels needs one label per run")
    fig, (by_steps, by_time) = plt.subplots(1, 2, figsize=(11, 4.2), sharey=True)
    for k, run in enumerate(args.runs):
        label, columns = read_run(run)
        label = args.labels[k] if args.labels else label
        success = rolling(columns["success"], args.window)
        full = columns["episode"] >= args.window  # whole windows only
        by_steps.plot(columns["env_steps"][full] / 1e6, 100 * success[full], label=label)
        minutes = wall_clock_s(run, columns["episode"]) / 60
        by_time.plot(minutes[full], 100 * success[full], label=label)
        print(
            f"{run}: {len(success)} episodes, {columns['env_steps'][-1]:.0f} env-steps, "
            f"{minutes[-1]:.1f} min, last {args.window}: {100 * success[-1]:.1f} %"
        )
    by_steps.set_xlabel("env-steps (millions)")
    by_time.set_xlabel("wall-clock since the run started (minutes)")
    by_steps.set_xlim(left=0)
    by_time.set_xlim(left=0)
    by_steps.set_ylabel(f"training success, last {args.window} episodes (%)")
    for ax in (by_steps, by_time):
        ax.grid(alpha=0.3)
    by_steps.legend(fontsize=8)
    fig.tight_layout()
    args.out.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(args.out, dpi=120)
    print(f"wrote {args.out}")


if __name__ == "__main__":
    main()
