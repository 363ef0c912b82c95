"""The memory a run will need, estimated from its settings and refused before anything is allocated.

Settings that each pass their own limit can still multiply into more memory than the machine
has (a fine map times many environments, a long episode times a large sample), and numpy then
fails after minutes of work, or the system swaps. Every command that builds big arrays asks this
module first: it adds up the largest arrays of the run from the configuration alone (the world's
state and observations, the exploration map and its sonar stencil, the belief sample, the
position noise blocks, evaluation records and curves, the replay buffer, the PPO rollout, a
planning sample) and refuses with a :class:`~matsmi.errors.ConfigError` that names the size, the
part that needs it and the setting to change, when the total exceeds :func:`available_bytes`.

The estimates count the arrays a run holds at its peak, temporaries of one step included; they
are meant to be within a factor of about 2 of the truth for the big arrays
(tests/config/test_memory.py compares them with tracemalloc's peak), not exact. Drift windows
are checked where the tracks are cut (the drift model checks them against the same bound), and
current fields where a NetCDF file declares its sizes (:mod:`matsmi.ocean`). Plain Python, below
the simulator (no numpy, no torch).
"""

from __future__ import annotations

import math
from pathlib import Path
from typing import Any

from matsmi.errors import ConfigError

MAX_RUN_BYTES = 64 * 2**30
"""Most memory one matsmi run may plan to use (64 GiB), whatever the machine has: the paper's
runs need well under 1 GiB, and a larger plan is a mistyped setting far more often than a wish."""

MEMINFO = Path("/proc/meminfo")

_OBS_COPIES = 4  # observations [B, N, D]: returned, final_obs, a copy on autoreset, the policy's


def _bytes(n: float) -> str:
    """A byte count in words: ``7.5 GiB``."""
    for unit, size in (("TiB", 2**40), ("GiB", 2**30), ("MiB", 2**20), ("kiB", 2**10)):
        if n >= size:
            return f"{n / size:.3g} {unit}"
    return f"{n:.0f} bytes"


def available_bytes() -> tuple[float, str]:
    """(bytes a run may use, where that bound comes from): the smaller of the memory the kernel
    reports available now (``MemAvailable`` of /proc/meminfo) and :data:`MAX_RUN_BYTES`."""
    try:
        for line in MEMINFO.read_text().splitlines():
            if line.startswith("MemAvailable:"):
                free = float(line.split()[1]) * 1024.0
                if free < MAX_RUN_BYTES:
                    return free, "available on this machine (MemAvailable)"
                break
    except (OSError, ValueError, IndexError):
        pass
    return float(MAX_RUN_BYTES), "matsmi's cap on one run (matsmi.memory.MAX_RUN_BYTES)"


def check_fits(parts: dict[str, tuple[float, str]], what: str) -> float:
    """Refuse ``what`` when its parts (name -> (bytes, the setting that sizes it)) add up to more
    than :func:`available_bytes`; the message names the total and the largest part."""
    total = float(sum(size for size, _ in parts.values()))
    limit, source = available_bytes()
    if total > limit:
        name, (size, setting) = max(parts.items(), key=lambda item: item[1][0])
        raise ConfigError(
            f"{what} would need about {_bytes(total)} of memory, more than the "
            f"{_bytes(limit)} {source}: its {name} alone needs {_bytes(size)}; lower {setting}"
        )
    return total


# ------------------------------------------------------------------------------ parts


def obs_dim(config: Any) -> int:
    """Values of one agent's observation (matsmi.sim.observations.ObservationBuilder: its own
    and the others' coordinates, then 8 map features, 6 belief features and 16 of their
    sectors, its start, the 2N measured currents, the 3N pinger values, the step fraction and
    the speed class, each when observed). Written out here, as this module sits below the simulator;
    tests/config/test_memory.py checks it against the builder."""
    e = config.env
    return (
        2 * e.num_agents
        + 8 * (e.observation == "matsmi")
        + 6 * e.observe_belief
        + 16 * e.observe_belief_sectors
        + 2 * e.observe_start
        + 2 * e.num_agents * e.measure_currents
        + 3 * e.num_agents * (e.pinger_range_m is not None)
        + e.observe_step_fraction
        + e.observe_target_speed
    )


def grid_cells(area_m: float, cell_m: float) -> int:
    """Map cells per side (matsmi.sim.exploration.grid_cells)."""
    return max(1, math.ceil(area_m / cell_m - 1e-9))


def sonar_reach(sonar_range_m: float, cell_m: float) -> int:
    """Cells from an AUV's cell to the farthest its sonar explores (matsmi.sim.exploration)."""
    return math.floor(sonar_range_m / cell_m + 0.5 + 1e-9)


def _needs_map(config: Any) -> bool:
    r = config.reward
    return config.env.observation == "matsmi" or r.new_cell_reward != 0 or r.revisit_penalty != 0


def map_parts(config: Any, num_envs: int) -> dict[str, tuple[float, str]]:
    """The exploration map (matsmi.sim.exploration): per cell and environment two int32 records,
    an intp explorer count and a bool view (one per agent with ``comm_range_m``, which adds each
    agent's int64 map too); per step the sonar's (2h + 1)^2 candidate cells of every AUV, h the
    sonar range in cells, as int64 indices, a table of them and a hit mask."""
    if not _needs_map(config):
        return {}
    e, m = config.env, config.map
    b, n = float(num_envs), float(e.num_agents)
    side = float(grid_cells(e.area_m, m.cell_m))
    cells = side * side
    per_agent = m.comm_range_m is not None
    planes = b * n if per_agent else b
    pad = 0.0 if m.features == "rays" else 2.0 * m.visual_cells
    view = planes * (side + pad) ** 2
    grid = b * cells * (4 + 4 + 8) + view + (b * n * cells * 8 if per_agent else 0.0)
    reach = float(sonar_reach(e.sonar_range_m, m.cell_m))
    stencil = (2 * reach + 1) ** 2 * b * (n * (8 + 8 + 8 + 1 + 1) + 8)
    return {
        "exploration map": (grid, "num_envs, or the map's size (a larger cell_m)"),
        "sonar stencil": (stencil, "num_envs, or the sonar range in cells (a larger cell_m)"),
    }


def belief_parts(config: Any, num_envs: int) -> dict[str, tuple[float, str]]:
    """The belief sample (matsmi.sim.belief.BeliefMass): ``belief_samples`` futures of
    ``max_steps + 1`` positions per speed class, drawn as float64 [K, T+1, 2], stacked, then
    kept as float32 planes; per environment a [K] mask and a [N, B, K] distance scratch. In the
    measured-currents world (matsmi.sim.current_belief) the futures are starts moved per
    environment: float32 positions and velocities, the float64 [B, K, 2] arrays of a step's
    move, and the filter's [B, M, 2] means and [B, 2, M, M] covariances with the update's
    copy of them."""
    if not (config.reward.reward == "belief" or config.env.observe_belief):
        return {}
    k = float(config.reward.belief_samples)
    classes = float(len(config.drift.speed_classes() or (None,)))
    steps = float(config.env.max_steps + 1)
    b, n = float(num_envs), float(config.env.num_agents)
    mask = b * k * (1 + 9 * n)
    if config.env.measure_currents and config.drift.current_error:
        m = 2.0 * config.drift.current_error_waves
        moving = b * k * (4 * 4 + 6 * 2 * 8) + 2 * b * (m * 2 + 2 * m * m) * 8
        return {"belief sample": (mask + moving, "belief_samples or num_envs")}
    sample = classes * k * steps * (16 + 16 + 8) + mask
    return {"belief sample": (sample, "belief_samples, max_steps or num_envs")}


def world_parts(config: Any, num_envs: int) -> dict[str, tuple[float, str]]:
    """Every big array of a World of ``num_envs`` environments of ``config``."""
    e = config.env
    b, n = float(num_envs), float(e.num_agents)
    state = b * n * (2 * 8 * 12) + _OBS_COPIES * b * n * obs_dim(config) * 8
    if e.position_noise_m > 0:
        state += b * (64 if num_envs <= 16 else 16) * 2 * n * 8
    return {
        "world state": (state, "num_envs"),
        **map_parts(config, num_envs),
        **belief_parts(config, num_envs),
    }


def sample_parts(count: int, steps: int, itemsize: int = 8) -> dict[str, tuple[float, str]]:
    """A sample of ``count`` target futures of ``steps + 1`` positions (x, y)."""
    size = float(count) * (float(steps) + 1.0) * 2.0 * itemsize
    return {"sample of target futures": (size, "the sample size (plan --samples) or max_steps")}


def check_sample_bytes(count: int, steps: int, itemsize: int = 8) -> float:
    """Refuse a sample of target futures that cannot fit (matsmi.sim.futures, planning)."""
    return check_fits(sample_parts(count, steps, itemsize), f"a sample of {count} target futures")


def check_world_memory(config: Any, num_envs: int, what: str | None = None) -> float:
    """Refuse a World of ``num_envs`` environments that cannot fit."""
    return check_fits(world_parts(config, num_envs), what or f"a world of {num_envs} environments")


def check_evaluation_memory(config: Any, num_envs: int, episodes: int) -> float:
    """Refuse an evaluation that cannot fit: its world, a 34-byte record per episode, and a
    curve of ``max_steps + 1`` float64 per policy and result."""
    parts = world_parts(config, num_envs)
    parts["episode records"] = (34.0 * episodes, "the number of episodes")
    parts["detection curves"] = (8.0 * 4 * (config.env.max_steps + 1), "max_steps")
    return check_fits(parts, f"evaluating {episodes} episodes in {num_envs} environments")


def training_parts(train: Any, config: Any) -> dict[str, tuple[float, str]]:
    """The learner's buffers: MADDPG's replay (float32 obs and next obs [C, N, D], actions,
    rewards, flags) or the PPO rollout (float32 [T, B, N, D] obs and final obs, samples,
    log-probs, values, rewards, flags; the update's flattened copies, advantages and returns
    about double it)."""
    from matsmi.config import PPO_ALGOS

    scenario = config.replace(observation=train.observation())
    d, n = float(obs_dim(scenario)), float(config.env.num_agents)
    if train.algo in PPO_ALGOS:
        rows = float(train.rollout_steps) * float(train.num_envs)
        size = 2.0 * rows * (n * (2 * d + 2 + 3) + 2) * 4
        return {"PPO rollout": (size, "rollout_steps or num_envs")}
    size = float(train.buffer_size) * (n * (2 * d + 2 + 1) + 1) * 4
    return {"replay buffer": (size, "buffer_size")}


def check_training_memory(train: Any, config: Any) -> float:
    """Refuse a training run that cannot fit: its world of ``num_envs`` environments, the
    evaluation world of ``eval_episodes``, and the learner's buffers (:func:`training_parts`).
    Call it before the first array is built (matsmi.rl.train)."""
    scenario = config.replace(observation=train.observation())
    parts = world_parts(scenario, train.num_envs)
    for name, (size, setting) in world_parts(scenario, train.eval_episodes).items():
        parts[f"evaluation {name}"] = (size, f"eval_episodes ({setting})")
    parts.update(training_parts(train, config))
    return check_fits(parts, f"training {train.algo} with num_envs={train.num_envs}")


def array_bytes(shape: tuple[int, ...], itemsize: int) -> float:
    """Bytes of an array of ``shape`` (a float: declared sizes may be absurd)."""
    return float(math.prod(float(s) for s in shape)) * itemsize
