"""``shifted-plan``: the ``optimized`` plan moved with the drift the AUVs measure, in a search
case with measured currents (docs/worlds-currents.md, "In a search case").

In a search case the forecast's error is nearly uniform over the probable area (its correlation
length, 10-15 km, against a cloud of about 10 km), so the error moves the whole area, and moving
the plan with it is what a crew does with a datum marker buoy's drift: re-datum and shift the
pattern (IAMSAR Manual, vol. II). Each step the AUVs fly toward the plan's next positions
shifted by how far the probable area has moved from where the forecast puts it, in two parts:

- **since the search start**: the mean displacement of ``replan``'s particles
  (:class:`matsmi.policies.planners.current_replan.CurrentReplan`'s belief, moved by the
  filter's current, or by the true one for ``shifted-plan-informed``) from each particle's own
  forecast track;
- **before it** (a case's ``current_error_lead_s``, the time from the end of the loss window
  to the search start): the error's expected displacement of the area's centre,
  ``d = step_s sum_j rho^(L - j) s(x_j) phi(x_j) . E[a(0)]`` along the mean lead track x_j of
  the particles (the AR(1) run backwards: ``E[a(-i) | a(0)] = rho^i a(0)``), with the filter's
  E[a(0)] after the first step's measurements, fixed for the episode. Most of the lead's
  displacement is the error's innovations before the search start, which no measurement made
  after it can tell (the lead, 22 h in Norway's case and 18 h in New Jersey's, is three to four
  of the error's 6 h decorrelation times), so refining E[a(0)] later buys little. The
  privileged variants take the displacement the true current gave the target itself.

Only a world whose targets follow particle tracks has a forecast track to shift from (``drift:
particles``, a search case); the paper's world has the closed-loop ``replan``.
"""

from __future__ import annotations

import numpy as np

from matsmi.config import ScenarioConfig
from matsmi.errors import ConfigError
from matsmi.policies.planners.current_replan import CurrentReplan, needs_measured_currents
from matsmi.policies.planners.replan import _toward
from matsmi.sim.current_error import true_lead_displacement_m

NAME = "shifted-plan"


def check_shifted_plan(config: ScenarioConfig) -> None:
    """Refuse a scenario whose AUVs measure no current, or whose targets follow no track."""
    needs_measured_currents(config, NAME)
    if config.drift.drift != "particles":
        raise ConfigError(
            f"{NAME} shifts the plan from each particle's forecast track: it needs drift: "
            "particles (a search case, --case); in the paper's world use replan"
        )


class ShiftedPlan:
    """The ``optimized`` plan shifted by the area's estimated displacement (module docstring),
    carried by ``belief``: ``replan``'s (:func:`matsmi.policies.plans.shifted_plan_policy`
    builds it, on a scenario :func:`check_shifted_plan` passed). With ``world``, a privileged
    variant that takes its targets' true lead
    displacement: ``-informed`` with ``informed``'s belief (the true current since the start
    too), ``-true-lead`` with the filter's (what the lead alone is worth)."""

    def __init__(self, belief: CurrentReplan, world=None) -> None:
        self.belief, self.world, self.privileged = belief, world, world is not None
        self.name = NAME
        if world is not None:
            self.name += "-informed" if belief.privileged else "-true-lead"
        known = belief.currents.known
        self.tracks_m = known.forecast_tracks_m(belief.num_particles)  # [P, T + 1, 2]
        self.lead_weights = known.lead_weights(belief.num_particles)  # [M, 2] or None
        self.lead_m = np.zeros((belief.num_envs, 2))  # [B, 2] each episode's lead displacement

    def reset(self, mask: np.ndarray) -> None:
        self.belief.reset(mask)

    def act(self, observations: np.ndarray) -> np.ndarray:
        """Observations [B, N, D] -> actions [B, N, 2]."""
        b = self.belief
        k = b.steps.copy()  # [B]
        own_m = observations[..., 0:2].astype(np.float64) * b.area_m  # [B, N, 2]
        b.currents.observe(observations, own_m, k)
        b.advance(own_m, k)
        fresh = np.flatnonzero(k == 0)
        if fresh.size and self.lead_weights is not None:
            if self.world is not None:
                self.lead_m[fresh] = true_lead_displacement_m(self.world)[fresh]
            else:
                mean = b.currents.filter.mean[fresh]  # [K, M, 2] E[a(0)] after step 0's update
                self.lead_m[fresh] = np.einsum("mc,kmc->kc", self.lead_weights, mean)
        now = np.minimum(k, self.tracks_m.shape[1] - 1)
        forecast_m = np.moveaxis(self.tracks_m[:, now] - self.tracks_m[:, :1], 1, 0)  # [B, P, 2]
        since_m = (b.particle_m - b.start_m - forecast_m).mean(axis=1)  # [B, 2]
        goal_m = b.plan_m[np.minimum(k + 1, len(b.plan_m) - 1)] + (since_m + self.lead_m)[:, None]
        b.steps += 1
        return _toward(own_m, goal_m, b.move_m)
