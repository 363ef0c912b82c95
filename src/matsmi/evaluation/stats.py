"""The paper's metrics with honest uncertainty (paper §3.1, eqs. 1-2; docs/design.md, "Metrics").

- ASSR (eq. 1): the fraction of episodes in which the target was detected.
- AST (eq. 2): the mean search time over all episodes, a failure counting ``max_steps`` (the
  searchers cannot know the target has gone, so a failed search costs the whole time); the mean
  over successes only is reported beside it.
- 95 % intervals are percentile bootstrap intervals over episodes (``BOOTSTRAP_RESAMPLES``
  resamples, a fixed RNG seed, so the same records give the same interval).
- Paired differences between two policies evaluated on the same episode set are bootstrapped
  over episodes with the same resampled indices for both, which is what makes the comparison
  paired.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from typing import Any

import numpy as np
from scipy.special import stdtrit  # scipy.stats' t.ppf, without its 1 s import

from matsmi.policies.rollout import EpisodeRecords

BOOTSTRAP_RESAMPLES = 2000
BOOTSTRAP_SEED = 20221116  # fixed: intervals are a function of the records only


def _resample_indices(n: int, resamples: int = BOOTSTRAP_RESAMPLES) -> np.ndarray:
    rng = np.random.default_rng(BOOTSTRAP_SEED)
    return rng.integers(0, n, size=(resamples, n))  # [R, n]


def bootstrap_ci(values: np.ndarray, level: float = 0.95) -> tuple[float, float]:
    """Percentile bootstrap interval of the mean of ``values`` [n]."""
    values = np.asarray(values, dtype=np.float64)
    if values.size == 0:
        return (math.nan, math.nan)
    means = values[_resample_indices(values.size)].mean(axis=1)  # [R]
    tail = (1.0 - level) / 2.0
    low, high = np.quantile(means, [tail, 1.0 - tail])
    return (float(low), float(high))


def paired_difference(a: np.ndarray, b: np.ndarray, level: float = 0.95) -> dict[str, Any]:
    """Mean of a - b over paired episodes with its bootstrap interval."""
    a, b = np.asarray(a, dtype=np.float64), np.asarray(b, dtype=np.float64)
    if a.shape != b.shape:
        raise ValueError(f"paired samples must have the same shape, got {a.shape} and {b.shape}")
    diff = a - b
    return {"mean": float(diff.mean()), "ci95": list(bootstrap_ci(diff, level))}


def mean_interval(
    values: Sequence[float], low: float = -math.inf, high: float = math.inf
) -> tuple[float, float, float]:
    """Mean and 95 % Student-t interval over seeds (the mean twice for one value), clipped to
    ``[low, high]``: a t-interval over few seeds can overshoot a rate's 0..1 or a time's
    0..max_steps. The seed-level interval of Table 1 and the web report."""
    x = np.asarray(values, dtype=np.float64)
    mean = float(x.mean())
    if x.size < 2:
        return mean, mean, mean
    half = float(stdtrit(x.size - 1, 0.975) * x.std(ddof=1) / np.sqrt(x.size))
    return mean, max(mean - half, low), min(mean + half, high)


def assr(records: EpisodeRecords) -> float:
    """Average search success rate (eq. 1): the fraction of episodes that found the target."""
    return float(records.found.mean())


def ast(records: EpisodeRecords) -> float:
    """Average search time (eq. 2) over all episodes, a failure counting ``max_steps``."""
    return float(records.search_time.mean())


def summarise(records: EpisodeRecords, max_steps: int) -> dict[str, Any]:
    """ASSR, AST and their spreads and intervals for one evaluation (the evaluation JSON fields of docs/design.md, "Metrics")."""
    found = records.found.astype(np.float64)
    time = records.search_time.astype(np.float64)
    success_times = time[records.found]
    n = found.size
    return {
        "episodes": int(n),
        "assr": assr(records),
        "assr_std": float(found.std(ddof=1)) if n > 1 else 0.0,
        "assr_ci95": list(bootstrap_ci(found)),
        "ast": ast(records),
        "ast_std": float(time.std(ddof=1)) if n > 1 else 0.0,
        "ast_ci95": list(bootstrap_ci(time)),
        "ast_success_only": float(success_times.mean()) if success_times.size else None,
        "ast_success_only_ci95": list(bootstrap_ci(success_times)) if success_times.size else None,
        "failures_left_area": float(records.left_area.mean()),
        "failures_time_limit": float((~records.found & ~records.left_area).mean()),
        "mean_return": float(records.episode_return.mean()),
        "max_steps": int(max_steps),
    }


def detection_curve(records: EpisodeRecords, max_steps: int) -> np.ndarray:
    """[max_steps + 1] fraction of episodes found by step n, n = 0..max_steps."""
    steps = np.arange(max_steps + 1)
    hit = np.where(records.found, records.search_time, max_steps + 1)  # [E]
    return (hit[None, :] <= steps[:, None]).mean(axis=1)


def sweep_rate_per_step(num_agents: int, range_m: float, move_m: float, area_m: float) -> float:
    """Fraction of D a team sweeps per step: N * (2 r) * (v dt) / L^2 (docs/design.md, "Metrics": 0.0096)."""
    return num_agents * 2.0 * range_m * move_m / area_m**2


def exhaustive_bound(n: np.ndarray, rate: float, initial: float) -> np.ndarray:
    """Best possible POD for a static target: min(1, rate * n + initial) (docs/design.md, "Metrics")."""
    return np.minimum(1.0, rate * np.asarray(n, dtype=np.float64) + initial)


def koopman_random_search(n: np.ndarray, rate: float) -> np.ndarray:
    """Koopman's random-search detection probability 1 - exp(-rate * n)."""
    return 1.0 - np.exp(-rate * np.asarray(n, dtype=np.float64))
