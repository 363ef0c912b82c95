"""The pinger: an acoustic beacon on the target that the AUVs hear before the sonar sees it.

The beacon is an underwater locator beacon (ULB), the pinger of aircraft flight recorders: a
pulse of about 10 ms at 37.5 kHz about once a second, "detected at a range of 2000 to 4000
yards (1800 to 3600 meters)" depending on the ambient noise (Dukane DK-100 technical manual
03-TM-0037, §3.1.2-3.1.3). Its source level, 160.5 dB re 1 uPa @ 1 m (1 060 dyn/cm^2 rms
at 1 m), is the commonly quoted ULB figure (DK-100 data, SAE AS8045); we did not check it
against a copy of either, and the model does not use it (the hearing range replaces it).
It is switched on by ``pinger_range_m`` (:class:`matsmi.config.EnvConfig`).

Hearing, once per step, for every AUV (the sonar equation, passive form; Urick, *Principles of
Underwater Sound*, 3rd ed., 1983, ch. 2 and 12):

- transmission loss ``TL(r) = 20 log10(r / 1 m) + alpha r``: spherical spreading plus
  absorption at 37.5 kHz, ``alpha`` = :data:`ABSORPTION_DB_PER_KM` (10 dB/km: the Ainslie &
  McColm 1998 form of the Francois & Garrison 1982 formula gives 10.2 dB/km at 10 °C, 35 psu,
  pH 8 at the surface, 10.7 at 4 °C, 8.7 at 1 km depth; Thorp's 1967 formula 12.8 dB/km; our
  computations from the formulas as commonly stated, not checked against the papers here);
- the listening threshold is what the hearing range R = ``pinger_range_m`` stands for: the
  received level at which half the steps hear the beacon, ``SL - TL(R)`` (61.0 dB re 1 uPa for
  the source level above at R = 3 000 m), so the signal excess at range r is
  ``SE(r) = TL(R) - TL(r)`` dB and the source level itself drops out;
- the received level fluctuates from step to step (multipath fading) with a Gaussian std of
  :data:`FADING_STD_DB` = 5.6 dB, the saturated-multipath (Rayleigh) figure of Dyer (1970,
  JASA 48, 337), which is the std of 10 log10 of an exponentially distributed intensity,
  (10 / ln 10) pi / sqrt(6) = 5.57 dB (Gaussian in dB is the usual sonar-equation
  approximation of that law): the step hears the beacon with probability ``Phi(SE(r) / 5.6 dB)`` (Phi the
  standard normal distribution), which is 1/2 at R and falls smoothly around it
  (R = 3 000 m: 0.99 at 2 000 m, 0.88 at 2 500 m, 0.13 at 3 500 m, 0.013 at 4 000 m);
- below ``Phi(-3)`` (0.13 %) the probability is 0: the beacon is never heard beyond
  :func:`reach_m` (4 356 m for R = 3 000 m), so a heard ping places the target within a
  finite distance of the AUV that heard it.

"Intermittent": the beacon pings about once a second, so every 120 s step holds about 120
pings; we take a step's pings as one look (ours, assuming the fading keeps for many ping
intervals, which we did not check against a source), so they are not 120 independent chances,
and the per-step probability above is what makes hearing intermittent. The uniforms that decide whether an AUV hears, and its bearing
noise, are a function of (seed, episode, step) alone (the ``PING`` stream of
:mod:`matsmi.sim.rng`), never of the policy or of any other draw.

Bearings (``pinger_bearing_noise_deg`` set): an AUV that hears the beacon also measures the
bearing from its true position to the true target, radians counter-clockwise from +x (east),
plus Gaussian noise of that std, wrapped into [-pi, pi). Not heard, or bearings off: NaN.

The physics is written once here, for the world (:func:`draw`) and for every belief or planner
that reasons about pings (:func:`likelihood`, :func:`hear_probability`, :func:`reach_m`,
:func:`bearing_noise_rad`).
"""

from __future__ import annotations

import functools
import math

import numpy as np
from scipy.special import ndtr, ndtri

from matsmi.config import EnvConfig
from matsmi.errors import ConfigError
from matsmi.sim import rng

FREQUENCY_HZ = 37_500.0
"""The ULB's carrier, Hz (37.5 kHz; DK-100 manual §3.1.2)."""
SOURCE_LEVEL_DB = 160.5
"""The ULB's source level, dB re 1 uPa @ 1 m (1 060 dyn/cm^2 rms at 1 m, the commonly quoted
ULB figure; not checked against the DK-100 data or SAE AS8045 here). It drops out of the
hearing probability, which the hearing range sets; kept for :func:`received_level_db`."""
PING_INTERVAL_S = 1.0
"""Time between pings, seconds (about one a second; DK-100 manual §3.1.3)."""
ABSORPTION_DB_PER_KM = 10.0
"""Absorption at 37.5 kHz, dB/km (Ainslie & McColm 1998 / Francois & Garrison 1982: 10.2 at
10 °C, 35 psu, pH 8, at the surface; see the module docstring)."""
FADING_STD_DB = 5.6
"""Std of the received level from step to step, dB (saturated multipath; Dyer 1970)."""
_UNIT_FLOOR = 2.0**-54
"""The smallest uniform the bearing noise's inverse CDF reads (the generator draws 0 once in
2**53; its inverse would be -inf): noises stay within 8.3 standard deviations."""
MIN_BEARING_SIGMA_RAD = 1e-3
"""Smallest bearing noise :func:`likelihood` assumes, radians: an exact bearing (0 degrees) is
weighed as one of a milliradian, since a hypothesis exactly on it is a measure-zero event
among finitely many."""
FLOOR_SIGMAS = 3.0
"""Signal excess below ``-FLOOR_SIGMAS * FADING_STD_DB`` is never heard (probability
``Phi(-3)`` = 0.13 % and less is set to 0): the beacon has a finite reach."""


def transmission_loss_db(distance_m: np.ndarray) -> np.ndarray:
    """One-way transmission loss, dB, the shape of ``distance_m``: spherical spreading from
    1 m (closer counts as 1 m) plus :data:`ABSORPTION_DB_PER_KM`."""
    r = np.maximum(distance_m, 1.0)
    return 20.0 * np.log10(r) + ABSORPTION_DB_PER_KM * 1e-3 * r


def received_level_db(distance_m: np.ndarray) -> np.ndarray:
    """The beacon's mean received level at ``distance_m``, dB re 1 uPa (SL - TL)."""
    return SOURCE_LEVEL_DB - transmission_loss_db(distance_m)


def _range_m(env: EnvConfig) -> float:
    if env.pinger_range_m is None:
        raise ConfigError("pinger_range_m=None: this scenario has no beacon to hear")
    return env.pinger_range_m


def hear_probability(distance_m: np.ndarray, env: EnvConfig) -> np.ndarray:
    """Probability [shape of ``distance_m``] that an AUV at ``distance_m`` metres from the
    target hears the beacon in one step: ``Phi((TL(R) - TL(r)) / FADING_STD_DB)``, R =
    ``env.pinger_range_m``, and 0 where that signal excess is at or below ``-FLOOR_SIGMAS``
    standard deviations (beyond :func:`reach_m`)."""
    z = (_loss_db(_range_m(env)) - transmission_loss_db(distance_m)) / FADING_STD_DB
    return np.where(z > -FLOOR_SIGMAS, ndtr(z), 0.0)


@functools.cache
def _loss_db(range_m: float) -> float:
    """TL at the hearing range, once per range."""
    return float(transmission_loss_db(range_m))


def reach_m(env: EnvConfig) -> float:
    """The distance, metres, from which on the beacon is never heard (:func:`hear_probability`
    is 0 there and beyond; loss grows with distance). Found by bisection on TL, which grows
    at least ``ABSORPTION_DB_PER_KM`` per km past R."""
    return _reach(_range_m(env))


@functools.cache
def _reach(range_m: float) -> float:
    """:func:`reach_m` of the hearing range ``range_m``, once per range."""
    limit_db = _loss_db(range_m) + FLOOR_SIGMAS * FADING_STD_DB
    low, high = range_m, range_m + FLOOR_SIGMAS * FADING_STD_DB / (ABSORPTION_DB_PER_KM * 1e-3)
    for _ in range(200):  # float64 bisection closes in far fewer
        middle = 0.5 * (low + high)
        if middle in (low, high):
            break
        if transmission_loss_db(middle) >= limit_db:
            high = middle
        else:
            low = middle
    return float(high)


def bearing_noise_rad(env: EnvConfig) -> float | None:
    """Std of the bearing noise, radians; None when the AUVs measure no bearings."""
    noise = env.pinger_bearing_noise_deg
    return None if noise is None else math.radians(noise)


def true_bearing_rad(auv_m: np.ndarray, target_m: np.ndarray) -> np.ndarray:
    """[B, N] bearing from each AUV ``auv_m`` [B, N, 2] to its environment's target
    ``target_m`` [B, 2], radians counter-clockwise from +x (east), in [-pi, pi]."""
    return np.arctan2(target_m[:, None, 1] - auv_m[..., 1], target_m[:, None, 0] - auv_m[..., 0])


def draw(
    seed: int,
    episode_id: np.ndarray,
    t: np.ndarray,
    auv_m: np.ndarray,
    target_m: np.ndarray,
    env: EnvConfig,
) -> tuple[np.ndarray, np.ndarray]:
    """What the AUVs hear at step ``t`` [B] of episodes ``episode_id`` [B]: (heard [B, N] bool,
    bearing_rad [B, N] float64), for AUVs at ``auv_m`` [B, N, 2] and targets at ``target_m``
    [B, 2] (true positions, metres).

    AUV j hears when ``u_j < hear_probability(distance)``, u_j the j-th of the uniforms
    ``rng.uniform(seed, episode, PING, t, ...)``; with bearings, column N + j of the same
    draw gives AUV j's Gaussian noise (the inverse normal CDF of it), so hearing is the same
    with bearings on or off. ``bearing_rad`` is the noisy bearing wrapped into [-pi, pi)
    where heard, NaN elsewhere and everywhere when bearings are off.
    """
    b, n = auv_m.shape[:2]
    heard = np.zeros((b, n), dtype=bool)  # [B, N]
    bearing = np.full((b, n), np.nan)  # [B, N]
    dx = target_m[:, None, 0] - auv_m[..., 0]  # [B, N]
    dy = target_m[:, None, 1] - auv_m[..., 1]  # [B, N]
    reach = reach_m(env)
    within = dx * dx + dy * dy < reach * reach * (1.0 + 1e-9)  # [B, N], a rounding's margin
    # Only environments with an AUV within reach can hear anything: their rows alone are
    # drawn and evaluated (a row's draws depend on its own counters only: the same numbers).
    # A bool matmul is "any over the agents" (faster than .any(axis=1) on a short axis).
    rows = np.flatnonzero(within @ np.ones(n, dtype=bool))  # [K]
    if not rows.size:
        return heard, bearing
    dx, dy = dx[rows], dy[rows]  # [K, N]
    probability = hear_probability(np.hypot(dx, dy), env)  # [K, N]
    noise_rad = bearing_noise_rad(env)
    count = n if noise_rad is None else 2 * n
    u = rng.uniform(seed, episode_id[rows], rng.PING, t[rows], count)  # [K, count]
    heard_rows = u[:, :n] < probability  # [K, N]
    heard[rows] = heard_rows
    if noise_rad is None:
        return heard, bearing
    # Standard normals by the inverse CDF, the uniforms kept off 0 (whose inverse is -inf).
    noise = noise_rad * ndtri(np.maximum(u[:, n:], _UNIT_FLOOR))  # [K, N]
    wrapped = np.mod(np.arctan2(dy, dx) + noise + math.pi, 2.0 * math.pi) - math.pi
    wrapped[wrapped >= math.pi] = -math.pi  # mod can round up to its divisor
    bearing[rows] = np.where(heard_rows, wrapped, np.nan)  # [-pi, pi) where heard
    return heard, bearing


def likelihood(
    auv_m: np.ndarray,
    heard: np.ndarray,
    bearing_rad: np.ndarray,
    target_m: np.ndarray,
    env: EnvConfig,
) -> np.ndarray:
    """[K, P] the probability of what the N AUVs at ``auv_m`` [K, N, 2] heard in one step
    (``heard`` [K, N] bool, ``bearing_rad`` [K, N], NaN where none) were the target at each of
    ``target_m`` [K, P, 2]: per AUV the hearing probability where it heard and its complement
    where it did not (:func:`hear_probability`), times, with bearings, the Gaussian of the
    wrapped gap between the measured bearing and the bearing to the hypothesis (std
    :func:`bearing_noise_rad`, at least :data:`MIN_BEARING_SIGMA_RAD`); AUVs independent.

    Only hypotheses within :func:`reach_m` of an AUV are evaluated (elsewhere an AUV hears
    with probability 0: factor 0 if it heard, 1 if not), so a step far from every hypothesis
    costs one distance test. Computed in the positions' dtype: float32 positions (the belief
    sample's) give float32 factors at half the memory traffic."""
    p = target_m.shape[1]
    target_x = np.ascontiguousarray(target_m[..., 0])  # [K, P] planes: unit-stride broadcasts
    target_y = np.ascontiguousarray(target_m[..., 1])
    dx = target_x[:, None, :] - auv_m[..., 0, None]  # [K, N, P]
    dy = target_y[:, None, :] - auv_m[..., 1, None]
    distance2 = dx * dx
    distance2 += dy * dy
    reach = reach_m(env)
    near = np.flatnonzero(distance2 < reach * reach * (1.0 + 1e-9))  # flat [K, N, P], a margin
    factor = np.ones(dx.shape, dtype=dx.dtype)  # an AUV that did not hear, beyond reach: 1
    heard_k, heard_n = np.nonzero(heard)  # one that heard gives 0 beyond reach (rare rows)
    if heard_k.size:
        factor[heard_k, heard_n] = 0.0
    if near.size:
        ndx, ndy = dx.ravel()[near], dy.ravel()[near]
        p_hear = hear_probability(np.hypot(ndx, ndy), env)
        told = heard.ravel()[near // p]
        factor.ravel()[near] = np.where(told, p_hear, 1.0 - p_hear)
        sigma = bearing_noise_rad(env)
        if sigma is not None:
            measured = bearing_rad.ravel()[near // p]
            told &= np.isfinite(measured)  # a bearing was measured
            gap = np.angle(np.exp(1j * (measured[told] - np.arctan2(ndy[told], ndx[told]))))
            sigma = max(sigma, MIN_BEARING_SIGMA_RAD)
            factor.ravel()[near[told]] *= np.exp(-0.5 * (gap / sigma) ** 2)
    return factor.prod(axis=1)
