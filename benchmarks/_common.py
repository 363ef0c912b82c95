"""Helpers the benchmark scripts share and matsmi itself does not need (not shipped in the wheel).

The scripts run as ``python benchmarks/NAME.py``, so this directory is on ``sys.path`` and
``from _common import ...`` finds this module. What ``matsmi bench`` needs as well (``machine``,
the section writer ``write_markdown_section``) stays in :mod:`matsmi.bench`.
"""

from __future__ import annotations

import numpy as np


class Counted:
    """A policy that counts the batch steps it acts in (the planner benchmarks' denominator)."""

    def __init__(self, policy) -> None:
        self.policy, self.calls = policy, 0

    def reset(self, mask: np.ndarray) -> None:
        self.policy.reset(mask)

    def act(self, observations: np.ndarray) -> np.ndarray:
        self.calls += 1
        return self.policy.act(observations)
