"""The one interface every policy (classical plan or learned) implements."""

from __future__ import annotations

from typing import Protocol

import numpy as np


class Policy(Protocol):
    """Acts for a batch of environments at once.

    ``reset(mask)`` forgets the state of the environments where ``mask`` [B] is True (a new
    episode began there); ``act`` maps observations [B, N, obs_dim] to actions [B, N, 2] in
    [-1, 1]^2. A policy sees only what the AUVs know, never the true target.
    """

    name: str

    def reset(self, mask: np.ndarray) -> None: ...

    def act(self, observations: np.ndarray) -> np.ndarray: ...
