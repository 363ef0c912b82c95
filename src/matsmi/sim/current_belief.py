"""The belief sample of the measured-currents world: the prior's target starts, carried by the
current the AUVs have measured (docs/worlds-currents.md, "The belief features learn the current").

In the other worlds the belief sample is K fixed futures of the prior
(:class:`matsmi.sim.belief.BeliefMass`): every future drifts on its own draw of the forecast's
error, and what the AUVs learn can only weigh them. Here that fails: the AUVs' measurements pin
the error down across D within a few steps (its correlation length, 15 km, is most of D's
20 km), and among 256 prior draws of a 128-coefficient field hardly any is near the truth, so
importance weights would fall on one or two futures. This belief moves its futures instead:

- **Starts**: the K target starts of the prior's planning sample (the starts the fixed belief
  and the ``optimized`` plan use), per speed class.
- **The current**: the exact Kalman filter over the error's coefficients
  (:class:`matsmi.sim.current_error.CurrentErrorFilter`), reset with the episode, then
  predicted and updated with the team's measurements every step, where the world takes them.
- **Motion**: every step each future moves by the posterior *mean* current at its position
  (forecast + mean error + leeway) times ``step_s`` (Euler; a step moves it about 100 m against
  the error's 15 km correlation length). One field, not samples of the posterior: once the
  AUVs have measured, the posterior's spread in D is a small part of the prior's, and a sample
  of fields costs a Cholesky factor of every environment's covariance every step (0.2 s at
  1 024 environments), three times the rest of this belief.
- **Negative information**: as in :class:`~matsmi.sim.belief.BeliefMass`, the world's sonar
  test takes the futures the AUVs swept out of the mask, and so does leaving D. The "about to
  leave D" feature extrapolates each future by its last step's velocity.

Everything is a function of what the AUVs know (the forecast, the error model, their
measurements); the episode's true error is never read. The features, the sectors and the belief
reward are those of :class:`~matsmi.sim.belief.BeliefMass`, of these moving futures.
"""

from __future__ import annotations

from typing import Any

import numpy as np

from matsmi.errors import DataError
from matsmi.sim.belief import LEAVE_STEPS, BeliefMass
from matsmi.sim.current_error import CurrentErrorFilter
from matsmi.sim.futures import planning_episode_ids


class CurrentBelief(BeliefMass):
    """K futures per environment started at the prior's starts and moved by the filter's
    posterior mean current (module docstring).

    ``start_m`` [C, K, 2]: the prior's target starts, one set per speed class (or [K, 2]);
    ``drift``: the world's :class:`matsmi.sim.drift.FieldDrift` with ``current_error``, of
    which only the forecast and the error model are read; ``noise_mps``: the measurement
    noise std the world applies. Positions are float32 [B, K] planes (1 mm in D), as the
    fixed sample's; the filter holds [B, M, 2] means and [B, 2, M, M] covariances.
    """

    def __init__(
        self,
        start_m: np.ndarray,
        num_envs: int,
        area_m: float,
        sonar_range_m: float,
        drift,
        noise_mps: float,
        step_s: float,
    ) -> None:
        start_m = np.asarray(start_m, dtype=np.float64)
        if start_m.ndim == 2:
            start_m = start_m[None]
        super().__init__(start_m[:, :, None, :], num_envs, area_m, sonar_range_m)
        self.filter = CurrentErrorFilter(drift, num_envs, noise_mps)
        self.drift = drift  # read for what carries the futures besides the current
        self.ids = planning_episode_ids(self.num_tracks)  # [K]
        self.step_s = float(step_s)
        shape = (num_envs, self.num_tracks)
        self.x_now = np.repeat(self.x_m[0, :1], num_envs, axis=0)  # [B, K] float32
        self.y_now = np.repeat(self.y_m[0, :1], num_envs, axis=0)
        self.vx_mps = np.zeros(shape, dtype=np.float32)  # [B, K] the last step's velocity
        self.vy_mps = np.zeros(shape, dtype=np.float32)

    def reset(self, env: np.ndarray, speed_class: np.ndarray | None = None) -> None:
        """A new episode in environments ``env`` [E] of speed classes ``speed_class`` [E]
        (default the first): the futures back at the prior's starts, at rest, and the filter
        at its prior N(0, I)."""
        super().reset(env)
        c = 0 if speed_class is None or len(self.x_m) == 1 else speed_class
        self.x_now[env] = self.x_m[c, 0]
        self.y_now[env] = self.y_m[c, 0]
        self.vx_mps[env] = 0.0
        self.vy_mps[env] = 0.0
        self.filter.reset(env)

    def measure(
        self, env: np.ndarray | slice, pos_m: np.ndarray, measured_mps: np.ndarray, t: np.ndarray
    ) -> None:
        """The team's measurements ``measured_mps`` [E, N, 2] taken at ``pos_m`` [E, N, 2] in
        environments ``env`` at their steps ``t`` [E]: an episode at step 0 (just reset) is
        updated, a running one predicted one step first."""
        index = np.arange(self.alive.shape[0])[env]  # [E]
        running = index[t > 0]
        if len(running) == len(index) and isinstance(env, slice):
            self.filter.predict()
            self.filter.update(pos_m, measured_mps, t * self.step_s)
            return
        self.filter.predict(running)
        self.filter.update(pos_m, measured_mps, t * self.step_s, index)

    def step(self, t: np.ndarray, auv_m: np.ndarray, *args, **kwargs) -> np.ndarray:
        """Move every environment's futures from step ``t - 1`` to ``t`` [B] by the posterior
        mean current of time ``(t - 1) * step_s`` plus the leeway (in a search case, what
        future k's own particle track carries it by: futures are the planning episodes 0..K-1,
        :meth:`matsmi.sim.particles.ParticleDrift.carried_mps`), then
        :meth:`BeliefMass.step`: the sonar's and D's negative information."""
        pos = np.stack([self.x_now, self.y_now], axis=2).astype(np.float64)  # [B, K, 2]
        carried = self.drift.carried_mps(self.ids, t - 1)  # [B, K, 2]
        velocity = self.filter.current_mean(pos, (t - 1) * self.step_s) + carried
        self.vx_mps[...] = velocity[..., 0]
        self.vy_mps[...] = velocity[..., 1]
        self.x_now += self.vx_mps * np.float32(self.step_s)
        self.y_now += self.vy_mps * np.float32(self.step_s)
        return super().step(t, auv_m, *args, **kwargs)

    def _at(self, env, t, speed_class) -> tuple[np.ndarray, np.ndarray]:
        """The futures' x and y [E, K] now, in environments ``env`` (``t`` is each
        environment's own step: the futures live there)."""
        return self.x_now[env], self.y_now[env]

    def _ahead(self, env, t, speed_class) -> tuple[np.ndarray, np.ndarray]:
        """[E, K] x and y :data:`LEAVE_STEPS` steps on at the last step's velocity."""
        lead_s = np.float32(LEAVE_STEPS * self.step_s)
        return (
            self.x_now[env] + lead_s * self.vx_mps[env],
            self.y_now[env] + lead_s * self.vy_mps[env],
        )

    def state_dict(self) -> dict[str, Any]:
        state = super().state_dict()
        state.update(
            x_now=self.x_now.copy(),
            y_now=self.y_now.copy(),
            vx_mps=self.vx_mps.copy(),
            vy_mps=self.vy_mps.copy(),
            filter_mean=self.filter.mean.copy(),
            filter_cov=self.filter.cov.copy(),
        )
        return state

    def load_state_dict(self, state: dict[str, Any]) -> None:
        super().load_state_dict(state)
        for name, target in (
            ("x_now", self.x_now),
            ("y_now", self.y_now),
            ("vx_mps", self.vx_mps),
            ("vy_mps", self.vy_mps),
            ("filter_mean", self.filter.mean),
            ("filter_cov", self.filter.cov),
        ):
            if name not in state:
                raise DataError(f"belief state has no {name!r} (not a measured-currents belief)")
            value = np.asarray(state[name], dtype=target.dtype)
            if value.shape != target.shape:
                raise DataError(f"belief {name} of shape {value.shape}, this world {target.shape}")
            target[...] = value
