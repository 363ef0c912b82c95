"""Counter-based random numbers: every draw is a pure function of (seed, episode, stream, step).

Why not one ``np.random.Generator`` per world: a batched world resets its environments at
different moments depending on the policy, so a shared stream would hand episode k a different
target start, drift window and noise under different policies. Paired comparisons
(the same episodes for every policy at a given seed) need each episode's randomness to depend
only on its id. Hashing the counters with SplitMix64 gives that, vectorised over environments,
and makes episode k identical whatever the batch size.

Because a draw depends only on its counters, draws can be made before they are needed: the
per-step position noise is drawn a block of steps ahead (:class:`StepNoise`), the same numbers
with a fraction of the calls.

Where every draw lives (stream, step, columns), so a new draw takes a free slot and shifts none:

============  ============  =======  =================================================
stream        step          columns  draw (owner)
============  ============  =======  =================================================
``EPISODE``   0             0-1      target start in D (``drift.uniform_starts``)
``EPISODE``   0             4, 5, 7  library drift: window, rotation, speed class
                                     (``drift.LibraryDrift.reset``; 6 unused there)
``EPISODE``   0             4-6      synthetic drift: residual heading, tide orientation
                                     and phase (``drift.SyntheticDrift.reset``)
``EPISODE``   1             0..N-1   sonar beam start bearings (``sonar.beam_start_bearings``)
``EPISODE``   2             0..2N-1  AUV start spread (``world.World._spread_starts``)
``EPISODE``   3             0..K-1   particle drift: each pool's order, per seed
                                     (``particles.ParticleDrift``; episode id 0)
``EPISODE``   4             0..K-1   particle drift: the evaluation / planning split
                                     (``particles.split_pools``; seed 0, episode id 0)
``NOISE``     t = 0..T      0..2N-1  position-sensor noise at step t (``StepNoise``)
``DRIFT``     0             0-1      synthetic drift: initial Ornstein-Uhlenbeck velocity
``DRIFT``     t = 1..T      0-1      synthetic OU noise, or field drift random walk
``CURRENT``   0             0..2M-1  forecast-error coefficients a(0), M features x 2
                                     components (``current_error.CurrentErrorModel``)
``CURRENT``   t = 1..T      0..2M-1  their AR(1) innovations at step t (same owner)
``MEASURE``   t = 0..T      0..2N-1  current-measurement noise at step t
                                     (``world.World``, ``measure_currents``)
``WAVES``     0             0..2K-1  the error field's K wavevectors: seed 0, episode
                                     id 0 for every world (``current_error.wave_vectors``)
``PING``      t = 1..T      0..N-1   pinger: whether each AUV hears the beacon at step t
                                     (``pinger.draw``)
``PING``      t = 1..T      N..2N-1  pinger: each AUV's bearing noise at step t, by the
                                     inverse normal CDF (``pinger.draw``; drawn only with
                                     ``pinger_bearing_noise_deg``)
============  ============  =======  =================================================

Columns 2-3 of ``EPISODE`` step 0 and steps 5 and up are free. Episode ids partition the
uses of one seed: evaluation and training episodes count up from 0 (``evaluate --episodes``,
a trainer's environments; a training run's evaluation set draws them from its own
``eval_seed``), planning samples start at ``futures.PLANNING_EPISODE_OFFSET`` (2**40)
and warm-start rollouts at ``rl.warm_start.WARM_EPISODE_OFFSET`` (2**41), all below
``MAX_EPISODE_ID`` (2**62).
"""

from __future__ import annotations

import functools

import numpy as np

from matsmi.config import MAX_EPISODE_ID, MAX_SEED, check_seed
from matsmi.errors import ConfigError

__all__ = ["MAX_EPISODE_ID", "MAX_SEED", "check_episode_ids", "check_seed", "normal", "uniform"]

_GOLDEN = np.uint64(0x9E3779B97F4A7C15)
_MUL1 = np.uint64(0xBF58476D1CE4E5B9)
_MUL2 = np.uint64(0x94D049BB133111EB)
_SHIFTS = (np.uint64(30), np.uint64(27), np.uint64(31))
_TO_UNIT = 2.0**-53
_BITS_53 = np.uint64(11)

# Streams: one per kind of draw, so adding draws of one kind never shifts another.
EPISODE = 1  # target start, drift window, rotation, sonar phase: drawn once at reset
NOISE = 2  # position-sensor noise, drawn every step
DRIFT = 3  # drift noise (Ornstein-Uhlenbeck, random walk), drawn every step
CURRENT = 4  # forecast-error coefficients of the measured-currents world: at reset, every step
MEASURE = 5  # current-measurement noise of the AUVs' Doppler profilers, drawn every step
WAVES = 6  # the forecast-error field's wavevectors: one fixed draw shared by every episode
PING = 7  # pinger: whether each AUV hears the beacon, and its bearing noise, drawn every step
FIELDS = 8  # the measured-currents replan's posterior-field draws: one fixed draw, every episode
CURRENT_LEAD = 9  # forecast-error innovations before step 0 (a search case's delay), at reset


def check_episode_ids(
    episode_ids, count: int | None = None, name: str = "episode_ids"
) -> np.ndarray:
    """``episode_ids`` as int64 [K] (``count`` of them when given), or a ConfigError.

    An id is hashed as a uint64 and held as an int64 that grows by ``num_envs`` with every later
    episode: ids must be whole and in [0, MAX_EPISODE_ID], never a float that would be cut
    (1.9 is no id) or an integer that would wrap to negative (2**63).
    """
    try:
        ids = np.asarray(episode_ids)
    except (OverflowError, ValueError):
        ids = np.asarray(episode_ids, dtype=object)
    shape_ok = ids.ndim == 1 and (count is None or len(ids) == count)
    whole = np.issubdtype(ids.dtype, np.integer)  # object arrays (huge ints) are not
    if not (shape_ok and whole) or (ids.size and (ids.min() < 0 or ids.max() > MAX_EPISODE_ID)):
        many = "" if count is None else f"{count} "
        shown = np.array2string(ids, threshold=6) if ids.size else "[]"
        raise ConfigError(
            f"{name} must be {many}non-negative integers of at most {MAX_EPISODE_ID} (2**62), "
            f"got {shown[:200]}"
        )
    return ids.astype(np.int64)


def _mix(x: np.ndarray) -> np.ndarray:
    """SplitMix64 finaliser on uint64 arrays (wrapping arithmetic), in place on one copy."""
    z = x + _GOLDEN
    z ^= z >> _SHIFTS[0]
    z *= _MUL1
    z ^= z >> _SHIFTS[1]
    z *= _MUL2
    z ^= z >> _SHIFTS[2]
    return z


def _keys(seed: int, episode_ids: np.ndarray, stream: int, steps: np.ndarray | int) -> np.ndarray:
    """One 64-bit key per row: the counters spread by odd multipliers, then mixed.

    ``episode_ids`` and ``steps`` broadcast together: [K] and [K] (or a scalar step) give [K]
    keys, [K, 1] and [K, W] give [K, W].
    """
    base = np.uint64(((seed * 0x2545F4914F6CDD1D) ^ (stream << 56)) & 0xFFFFFFFFFFFFFFFF)
    ep = np.asarray(episode_ids, dtype=np.uint64) * _MUL1
    st = np.asarray(steps, dtype=np.uint64) * _MUL2
    return _mix(ep ^ st ^ base)  # [K] or [K, W]


@functools.cache
def _counters(count: int) -> np.ndarray:
    """[count] the per-draw counters 1..count spread by the golden ratio (read-only)."""
    counters = np.arange(1, count + 1, dtype=np.uint64) * _GOLDEN
    counters.flags.writeable = False
    return counters


def uniform(
    seed: int, episode_ids: np.ndarray, stream: int, steps: np.ndarray | int, count: int
) -> np.ndarray:
    """Uniform draws in [0, 1): [K, count], row k a function of (seed, episode_ids[k], step).

    With ``episode_ids`` [K, 1] and ``steps`` [K, W], draws [K, W, count] (row (k, w) the one
    of episode k at step steps[k, w]).
    """
    with np.errstate(over="ignore"):
        keys = _keys(seed, episode_ids, stream, steps)
        bits = _mix(keys[..., None] + _counters(count))  # [..., count]
    return np.multiply(bits >> _BITS_53, _TO_UNIT)  # 53 bits, exactly representable


def normal(
    seed: int,
    episode_ids: np.ndarray,
    stream: int,
    steps: np.ndarray | int,
    count: int,
    dtype: type = np.float64,
) -> np.ndarray:
    """Standard normal draws [K, count] (or [K, W, count], see :func:`uniform`) by Box-Muller.

    ``dtype=np.float32`` takes the cosines and sines in float32 and returns float32: about
    2.5 times faster for wide draws (numpy's float64 trigonometry is most of the cost: 4.7
    against 1.9 ms for 1 024 x 128 draws, benchmarks), for draws where 7 digits are plenty
    (the forecast error's 2M coefficients a step, :mod:`matsmi.sim.current_error`). The
    default float64 draws are unchanged."""
    half = (count + 1) // 2
    u = uniform(seed, episode_ids, stream, steps, 2 * half)
    radius = np.sqrt(-2.0 * np.log1p(-u[..., :half]))  # 1 - u in (0, 1]: log is finite
    angle = 2.0 * np.pi * u[..., half:]
    if dtype is np.float32:
        radius, angle = radius.astype(np.float32), angle.astype(np.float32)
    z = np.empty(u.shape, dtype)
    np.multiply(radius, np.cos(angle), out=z[..., :half])
    np.multiply(radius, np.sin(angle), out=z[..., half:])
    return z[..., :count]


class StepNoise:
    """Normal draws of one stream for every environment and step, made ``block_steps`` ahead.

    Environment b's draws at step t are ``scale * normal(seed, episode_id[b], stream, t,
    count)``, bit for bit: only the moment they are made changes. One call of :func:`normal`
    per environment and block replaces one per step; for few environments the ~40 small array
    operations of a call, not its arithmetic, are what it costs. A block holds the steps
    ``[t - t % block_steps, t - t % block_steps + block_steps)``; :meth:`at` draws the block a
    step enters, so resets (t = 0) need nothing else. The blocks are derived state: after the
    seed, episode ids or steps are set from outside (a loaded checkpoint), call :meth:`refill`.
    """

    def __init__(
        self, stream: int, count: int, num_envs: int, scale: float = 1.0, block_steps: int = 16
    ) -> None:
        self.stream = stream
        self.count = count
        self.scale = scale
        self.block_steps = block_steps
        self.draws = np.zeros((num_envs, block_steps, count))  # [B, W, count]
        self._offsets = np.arange(block_steps)  # [W]

    def refill(self, seed: int, env: np.ndarray, episode_ids: np.ndarray, t: np.ndarray) -> None:
        """Draw the blocks holding steps ``t`` [K] of episodes ``episode_ids`` [K] for
        environments ``env`` [K]."""
        first = t - t % self.block_steps  # [K]
        steps = first[:, None] + self._offsets  # [K, W]
        draws = normal(seed, episode_ids[:, None], self.stream, steps, self.count)
        self.draws[env] = self.scale * draws

    def at(self, seed: int, env: np.ndarray, episode_ids: np.ndarray, t: np.ndarray) -> np.ndarray:
        """Scaled draws [K, count] of environments ``env`` [K] (episodes ``episode_ids``) at
        steps ``t`` [K]; draws the blocks the steps enter."""
        phase = t % self.block_steps  # [K]
        if np.count_nonzero(phase) < len(phase):  # some step enters a new block
            entering = (phase == 0).nonzero()[0]
            self.refill(seed, env[entering], episode_ids[entering], t[entering])
        rows = self.draws.reshape(-1, self.count)  # [B W, count], a view
        return rows.take(env * self.block_steps + phase, axis=0)
