"""Detection models (paper §4.1: 700 kHz sector-scanning sonar, 3° beam, 1 000 m range).

Both models test the true positions at the end of a step (the paper's AUVs are stationary between
moves), never the noisy ones the AUVs observe.

- ``disk``: detected when the target is within ``sonar_range_m`` (inclusive) of an AUV.
- ``sector_scan``: the beam turns continuously at one beam width per ping, one ping per
  ``2 * range / sound speed`` (1.33 s at 1 000 m). Over a step it covers an arc of
  ``step_s / ping_s * beam_width`` (270° with the defaults: a full turn takes 160 s, longer than
  the 120 s step), starting where it stopped the step before. The target is detected when it is
  within range and its bearing lies inside the arc swept this step. Each AUV's beam starts at a
  random bearing.
"""

from __future__ import annotations

import math

import numpy as np

from matsmi.config import EnvConfig

TWO_PI = 2.0 * math.pi


def sweep_arc_rad(cfg: EnvConfig) -> float:
    """Bearing arc the sector-scanning beam covers in one step, radians (at most a full turn)."""
    ping_s = 2.0 * cfg.sonar_range_m / cfg.sound_speed_mps
    arc = cfg.step_s / ping_s * math.radians(cfg.beam_width_deg)
    return min(arc, TWO_PI)


def in_range(auv_m: np.ndarray, target_m: np.ndarray, range_m: float) -> np.ndarray:
    """[B, N] bool: target within range of each AUV. auv_m [B, N, 2], target_m [B, 2]."""
    delta = target_m[:, None, :] - auv_m  # [B, N, 2]
    square = delta * delta
    return square[..., 0] + square[..., 1] <= range_m * range_m


def in_sweep(
    auv_m: np.ndarray, target_m: np.ndarray, beam_start_rad: np.ndarray, arc_rad: float
) -> np.ndarray:
    """[B, N] bool: target bearing inside the arc [start, start + arc) each beam swept."""
    if arc_rad >= TWO_PI:
        return np.ones(beam_start_rad.shape, dtype=bool)
    delta = target_m[:, None, :] - auv_m  # [B, N, 2]
    bearing = np.arctan2(delta[..., 1], delta[..., 0])  # [B, N]
    return np.mod(bearing - beam_start_rad, TWO_PI) < arc_rad
