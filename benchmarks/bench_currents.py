"""The measured-currents world's figures (docs/worlds-currents.md, "Measured").

Prints, for the ``measured-currents`` preset at seed 0: the error's rms against the forecast's
speed over D (a 41 x 41 grid, ``--episodes`` episodes at t = 0) and over the file's measured
cells; how far apart the truth's and the forecast's target positions are after 100 and 400
steps (mean over ``--episodes`` episodes, the same starts); the world's env-steps/s without the
error, with it, and with the measurements too (``matsmi.bench.world_rate``, best of 3, random
actions); and the filter's predict + update time per step. With ``--case CASE`` (a shipped
search case, its currents file's own error maps, ``measure_currents``) it prints instead the
seconds ``optimized`` takes for ``--case-episodes`` episodes in ``--case-envs`` environments, each episode's lead
(the error from the end of the loss window to the search start) run at its reset, with the
leads of the next episodes run in the same batch (the default) and without (``LEAD_AHEAD`` 0),
alternately, best of 2, then how long a world of the case takes to build once its files are read
(:mod:`matsmi.sim.file_cache`) against reading them. Never asserted in the tests; run from the repository root (the
preset's field path is relative to it): ``.venv/bin/python benchmarks/bench_currents.py``.
"""

from __future__ import annotations

import argparse
import math
import time

import numpy as np

from matsmi.bench import world_rate
from matsmi.config import load_scenario
from matsmi.sim.current_error import CurrentErrorFilter, file_error_std_mps
from matsmi.sim.futures import FutureSampler
from matsmi.sim.world import World


def error_against_forecast(episodes: int) -> None:
    """rms |error| over D and the file, against the forecast's mean speed there."""
    config = load_scenario("measured-currents")
    world = World(config, episodes, seed=0)
    world.reset()
    drift = world.drift
    axis = np.linspace(0.0, config.env.area_m, 41)
    points = np.stack(np.meshgrid(axis, axis), -1).reshape(-1, 2)  # [P, 2]
    pos = np.broadcast_to(points, (episodes, len(points), 2))  # [B, P, 2]
    error = drift.error.field_error(drift.coeffs, pos)  # [B, P, 2]
    forecast = drift.forecast_current(points, np.zeros(len(points)))  # [P, 2]
    rms = math.sqrt((error**2).sum(-1).mean())
    speed = float(np.hypot(forecast[:, 0], forecast[:, 1]).mean())
    print(
        f"D, {episodes} episodes at t = 0: rms |error| {rms:.3f} m/s, forecast mean speed "
        f"{speed:.3f} m/s (scaled by {drift.scale:.3f}): ratio {rms / speed:.2f}"
    )
    field = drift.field
    std = file_error_std_mps(config.drift.field_path, field)  # [2, Y, X], native
    valid = field.valid
    rms_file = math.sqrt((std[0][valid] ** 2 + std[1][valid] ** 2).mean())
    speed_file = float(np.hypot(field.u_mps, field.v_mps)[:, valid].mean())
    print(
        f"the file's measured cells, native: rms |error| {rms_file:.3f} m/s, mean speed "
        f"{speed_file:.3f} m/s: ratio {rms_file / speed_file:.2f}"
    )


def truth_against_forecast(episodes: int) -> None:
    """Mean distance, km, between the truth's and the forecast's target after 100, 400 steps."""
    truth = load_scenario("measured-currents")
    forecast = truth.replace(current_error=False, measure_currents=False)
    ids = np.arange(episodes)
    tracks = [
        FutureSampler(c, chunk=min(episodes, 4096)).sample(0, ids, num_steps=400).track_m
        for c in (truth, forecast)
    ]
    for t in (100, 400):
        apart_km = np.hypot(*(tracks[0][:, t] - tracks[1][:, t]).T) / 1_000.0
        moved_km = np.hypot(*(tracks[1][:, t] - tracks[1][:, 0]).T) / 1_000.0
        print(
            f"step {t}: truth and forecast {apart_km.mean():.2f} km apart (median "
            f"{np.median(apart_km):.2f}); the forecast moved {moved_km.mean():.2f} km"
        )


def step_cost(num_envs: int, steps: int) -> None:
    """env-steps/s of the field world, with the error, with the error and the measurements,
    and with the belief features the measurements move (``observe_belief``,
    :mod:`matsmi.sim.current_belief`)."""
    field = load_scenario("measured-currents").drift.field_path
    common = {"drift": "field", "field_path": field, "target_speed": 1.0}
    measured = {"current_error": True, "measure_currents": True, **common}
    base = world_rate(num_envs, steps, 3, **common)
    error = world_rate(num_envs, steps, 3, current_error=True, **common)
    both = world_rate(num_envs, steps, 3, **measured)
    belief = world_rate(num_envs, steps, 3, observe_belief=True, **measured)
    print(
        f"{num_envs} envs: field {base:,.0f} env-steps/s; + error {error:,.0f} (cost "
        f"x{base / error:.2f}); + error + measurements {both:,.0f} (x{base / both:.2f}); "
        f"+ the belief features they move {belief:,.0f} (x{base / belief:.2f})"
    )


def filter_cost(num_envs: int, steps: int) -> None:
    """ms per predict + update of the filter on the preset's world."""
    world = World(load_scenario("measured-currents"), num_envs, seed=0)
    world.reset()
    filt = CurrentErrorFilter.for_world(world)
    best = math.inf
    for _ in range(3):
        start = time.perf_counter()
        for _ in range(steps):
            filt.predict()
            filt.update(world.pos_m, world.current_measured_mps, world.t * 120.0)
        best = min(best, (time.perf_counter() - start) / steps)
    print(f"{num_envs} envs: filter predict + update {1e3 * best:.2f} ms a step")


def lead_cost(case: str, episodes: int, num_envs: int) -> None:
    """Seconds of ``optimized`` in the case's measured currents, leads run ahead or not."""
    from matsmi.cases.case_file import load_case
    from matsmi.cases.scenario import case_world
    from matsmi.evaluation.evaluate import evaluate
    from matsmi.sim import particles

    config = case_world(load_case(case), current_error=True, measure_currents=True).config
    evaluate("optimized", config, episodes=1, seed=0)  # the plan made before the clock starts
    best = {particles.LEAD_AHEAD: math.inf, 0: math.inf}
    default = particles.LEAD_AHEAD
    for _ in range(2):
        for ahead in best:
            particles.LEAD_AHEAD = ahead
            run = _timed(
                lambda: evaluate("optimized", config, episodes=episodes, seed=0, num_envs=num_envs)
            )
            best[ahead] = min(best[ahead], run)
    particles.LEAD_AHEAD = default
    print(
        f"{case}, {episodes} episodes in {num_envs} envs: leads run {default} ahead "
        f"{best[default]:.1f} s, each at its reset {best[0]:.1f} s (x{best[0] / best[default]:.2f})"
    )
    build_cost(config, num_envs)


def build_cost(config, num_envs: int) -> None:
    """Seconds to build a world of the case once its files are read (matsmi.sim.file_cache),
    against the reading every build did before: the field, its error maps, the ensemble's tracks
    and lead tracks (the readers uncached, through ``__wrapped__``); best of 3."""
    from matsmi.sim import file_cache, particles

    d, lead = config.drift, World(config, 1, seed=0).drift.lead_steps  # files read here

    def read() -> None:
        field = file_cache.read_field.__wrapped__(d.field_file(), **d.field_options())
        file_error_std_mps(d.field_file(), field)
        for steps in (0, lead):
            settings = particles.track_settings(config, steps)
            particles._world_tracks.__wrapped__(d.particles_path, **settings)

    seconds = {}
    for name, work in (("build", lambda: World(config, num_envs, seed=0)), ("read", read)):
        seconds[name] = min(_timed(work) for _ in range(3))
    print(
        f"a world of the case built in {seconds['build']:.3f} s with its files read once, "
        f"against {seconds['read']:.2f} s reading them (x{seconds['read'] / seconds['build']:.0f})"
    )


def _timed(work) -> float:
    start = time.perf_counter()
    work()
    return time.perf_counter() - start


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--episodes", type=int, default=200)
    parser.add_argument("--num-envs", type=int, nargs="+", default=[64, 1024])
    parser.add_argument("--steps", type=int, default=50)
    parser.add_argument("--case", help="time the leads in this shipped search case instead")
    parser.add_argument("--case-episodes", type=int, default=300)
    parser.add_argument("--case-envs", type=int, default=50)
    args = parser.parse_args()
    if args.case:
        lead_cost(args.case, args.case_episodes, args.case_envs)
        return
    error_against_forecast(args.episodes)
    truth_against_forecast(args.episodes)
    for num_envs in args.num_envs:
        step_cost(num_envs, args.steps)
        filter_cost(num_envs, max(1, args.steps // 5))


if __name__ == "__main__":
    main()
