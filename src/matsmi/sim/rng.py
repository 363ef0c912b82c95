"""Counter-based random numbers: every draw is a pure function of (seed, episode, stream, step).

Why not one ``np.random.Generator`` per world: a batched world resets its environments at
different moments depending on the policy, so a shared stream would hand episode k a different
target start, drift window and noise under different policies. Paired comparisons
(the same episodes for every policy at a given seed) need each episode's randomness to depend
only on its id. Hashing the counters with SplitMix64 gives that, vectorised over environments,
and makes episode k identical whatever the batch size.
"""

from __future__ import annotations

import numpy as np

_GOLDEN = np.uint64(0x9E3779B97F4A7C15)
_MUL1 = np.uint64(0xBF58476D1CE4E5B9)
_MUL2 = np.uint64(0x94D049BB133111EB)
_TO_UNIT = 2.0**-53

# Streams: one per kind of draw, so adding draws of one kind never shifts another.
EPISODE = 1  # target start, drift window, rotation, sonar phase: drawn once at reset
NOISE = 2  # position-sensor noise, drawn every step
DRIFT = 3  # drift noise (Ornstein-Uhlenbeck, random walk), drawn every step


def _mix(x: np.ndarray) -> np.ndarray:
    """SplitMix64 finaliser on uint64 arrays (wrapping arithmetic)."""
    z = x + _GOLDEN
    z = (z ^ (z >> np.uint64(30))) * _MUL1
    z = (z ^ (z >> np.uint64(27))) * _MUL2
    return z ^ (z >> np.uint64(31))


def _keys(seed: int, episode_ids: np.ndarray, stream: int, steps: np.ndarray | int) -> np.ndarray:
    """One 64-bit key per row: the counters spread by odd multipliers, then mixed."""
    base = np.uint64(((seed * 0x2545F4914F6CDD1D) ^ (stream << 56)) & 0xFFFFFFFFFFFFFFFF)
    ep = np.asarray(episode_ids, dtype=np.uint64) * _MUL1
    st = np.asarray(steps, dtype=np.uint64) * _MUL2
    return _mix(ep ^ st ^ base)  # [K]


def uniform(
    seed: int, episode_ids: np.ndarray, stream: int, steps: np.ndarray | int, count: int
) -> np.ndarray:
    """Uniform draws in [0, 1): [K, count], row k a function of (seed, episode_ids[k], step)."""
    with np.errstate(over="ignore"):
        keys = _keys(seed, episode_ids, stream, steps)
        counters = np.arange(1, count + 1, dtype=np.uint64) * _GOLDEN
        bits = _mix(keys[:, None] + counters[None, :])
    return (bits >> np.uint64(11)).astype(np.float64) * _TO_UNIT


def normal(
    seed: int, episode_ids: np.ndarray, stream: int, steps: np.ndarray | int, count: int
) -> np.ndarray:
    """Standard normal draws [K, count] by Box-Muller from :func:`uniform`."""
    half = (count + 1) // 2
    u = uniform(seed, episode_ids, stream, steps, 2 * half)
    radius = np.sqrt(-2.0 * np.log1p(-u[:, :half]))  # 1 - u in (0, 1]: log is finite
    angle = 2.0 * np.pi * u[:, half:]
    z = np.concatenate([radius * np.cos(angle), radius * np.sin(angle)], axis=1)
    return z[:, :count]
