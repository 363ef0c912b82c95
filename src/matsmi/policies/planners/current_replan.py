"""``replan`` in the measured-currents world (docs/worlds-currents.md): a particle belief over
the target carried by the current the AUVs measure, and receding-horizon replanning on it.

Before a detection the AUVs learn nothing about the target itself, but every step they measure
the true current where they are, and the target drifts in that current. The searcher keeps:

- **The current**, :class:`FilterCurrents`: the exact Kalman filter over the error field's
  coefficients (:class:`matsmi.sim.current_error.CurrentErrorFilter`), reset at an episode's
  first step and then predicted and updated with the team's measurements every step (read from
  the observation's ``current_*`` columns). The posterior is carried by ``num_fields``
  coefficient samples ``mean + chol(cov) z_s`` with fixed standard normal draws ``z_s`` (one
  draw shared by every episode, stream :data:`matsmi.sim.rng.FIELDS`): where the AUVs have
  measured, the samples agree; where they have not, they spread as the prior does, so the
  belief keeps the uncertainty the ``optimized`` plan was made against.
- **The target**, a particle belief per environment: ``P`` particles started at the prior's
  target starts (the planning sample of :class:`matsmi.sim.futures.FutureSampler`, the starts
  the ``optimized`` plan was scored on), weights 1; particle p lives in field ``p // (P / S)``.
  Every step each particle moves by its field's current (forecast + error sample + leeway) at
  its position times ``step_s`` (Euler: a step moves a target about 100 m, against the error
  field's 15 km correlation length), and its weight is multiplied by the probability that the
  sonar missed it at the AUVs' observed positions (:func:`matsmi.sim.sonar.miss_probability`,
  the soft edge of the position noise) and zeroed outside D (the episode goes on, so the target
  is inside; Stone 1975, *Theory of Optimal Search*, §2.2, negative information).
- **The choice**, every ``replan_steps`` steps: :func:`matsmi.policies.planners.replan.choose`
  on ``plan_particles`` particles resampled (systematic, offset one half: an episode's choice
  never depends on the batch) and extrapolated over ``horizon_steps`` by the velocity of their
  last step; the candidates are ``headings`` straight full-speed tracks and the plan's own next
  steps, so the choice never sweeps fewer particles than the plan on the same sample. A belief
  explained away (every particle missed or outside D) returns the AUVs to the plan.
- **Urgency**: the resampling weight is the belief's times ``1 + exit_weight exp(-tau / h)``,
  tau the steps until the particle leaves D at its velocity, h the horizon. A target that
  leaves D is lost for good (the spiral's episodes at seed 0 end so 36.7 % of the time,
  docs/worlds-currents.md), so sweeping it now is worth more than sweeping one that stays,
  which a horizon of h steps does not see. Measured on seed 0, 300 episodes, 1 m/s, paired against ``optimized`` (95 %
  intervals about +-6 points, so only the large steps are told apart): the informed searcher
  without urgency, horizon 10, -1.7 points; horizon 20 and ``exit_weight`` 3, 10, 30: +4.3,
  +10.0, +10.3; ``replan`` (the filter) at 3 and 10: +5.0 and +8.7. The defaults (horizon 20,
  replanning every 4 steps, ``exit_weight`` 10) are those; seed 7 was never tuned on.

The open-loop start is the scenario's ``optimized`` plan. :func:`matsmi.policies.plans.informed_policy` is the same
searcher with the episode's true current (:class:`TrueCurrents`): privileged, the value-of-
information bound of this searcher.
"""

from __future__ import annotations

import numpy as np

from matsmi.config import ScenarioConfig, check_int
from matsmi.errors import ConfigError
from matsmi.policies.planners.replan import HEADINGS, RecedingHorizon, _toward
from matsmi.sim import rng, sonar
from matsmi.sim.current_error import measures_currents
from matsmi.sim.observations import ObservationBuilder

DEAD_WEIGHT = 1e-12
"""Total weight below which a belief counts as explained away (relative to its start)."""


def needs_measured_currents(config: ScenarioConfig, name: str) -> None:
    """Refuse a scenario whose AUVs measure no current, or whose forecast is the truth."""
    if not measures_currents(config):
        raise ConfigError(
            f"{name} in the measured-currents world needs measure_currents=true and "
            "current_error=true (--scenario measured-currents)"
        )


class FilterCurrents:
    """What the AUVs know of the current: the filter's posterior, as ``num_fields`` samples."""

    def __init__(
        self, config: ScenarioConfig, num_envs: int, num_fields: int = 16, seed: int = 0
    ) -> None:
        """``seed``: the seed whose planning particles the belief's particles are (a search
        case's particles each follow their own track, :meth:`KnownCurrents.carried_mps`)."""
        from matsmi.sim.current_error import KnownCurrents

        check_int("num_fields", num_fields, 1)
        needs_measured_currents(config, "replan")
        e = config.env
        self.known = KnownCurrents(config, seed)  # the forecast, the error model, no episode
        self.filter = self.known.make_filter(num_envs)
        m = self.known.error.num_features
        self.num_fields = num_fields
        z = rng.normal(0, np.zeros(1, dtype=np.int64), rng.FIELDS, 0, num_fields * m * 2)
        self.normal = z.reshape(num_fields, m, 2)  # [S, M, 2] fixed draws, every episode
        self.coeffs = np.zeros((num_envs, num_fields, m, 2), dtype=np.float32)  # [B, S, M, 2]
        self.step_s = e.step_s
        names = ObservationBuilder(config).names()
        self.columns = [names.index(f"current_{c}_self") for c in ("east", "north")]
        self.max_speed_mps = e.max_speed_mps

    def observe(self, observations: np.ndarray, own_m: np.ndarray, steps: np.ndarray) -> None:
        """The team's measurements in observations [B, N, D] (each AUV's own columns), taken at
        ``own_m`` [B, N, 2] at steps ``steps`` [B]: reset at step 0, else predict; update."""
        unit = observations[..., self.columns].astype(np.float64)  # [B, N, 2] in [-1, 1]
        measured_mps = unit * self.max_speed_mps
        f = self.filter
        f.predict()
        f.reset(np.flatnonzero(steps == 0))
        time_s = steps * self.step_s  # [B]
        # The observation clips a current as fast as the AUV to +-1: such a measurement says
        # only "at least that fast", so it is left out, AUV by AUV, in the environments it
        # happened in (one measurement at a time is the same update: the noises are independent).
        usable = (np.abs(unit) < 1.0).all(axis=2)  # [B, N]
        whole = usable.all(axis=1)  # [B]
        if whole.all():
            f.update(own_m, measured_mps, time_s)  # [B, N, 2] each
        else:
            env = np.flatnonzero(whole)
            f.update(own_m[env], measured_mps[env], time_s[env], env)
            for i in range(usable.shape[1]):  # the AUVs in turn, where some measurement clipped
                env = np.flatnonzero(~whole & usable[:, i])
                pick = (env, slice(i, i + 1))
                f.update(own_m[pick], measured_mps[pick], time_s[env], env)
        normal = np.broadcast_to(self.normal, (len(steps), *self.normal.shape))
        self.coeffs = f.sample_coeffs(normal).astype(np.float32)  # [B, S, M, 2]

    def velocity(self, pos_m: np.ndarray, time_s: np.ndarray, env=slice(None)) -> np.ndarray:
        """[K, P, 2] m/s the drift of particles ``pos_m`` [K, P, 2] of environments ``env``
        (all by default; P a multiple of S, particle p in field p // (P / S)) at times
        ``time_s`` [K]: forecast + the posterior error sample + the leeway (in a search case,
        what the particle's own track carries it by, :meth:`KnownCurrents.carried_mps`)."""
        b, p, _ = pos_m.shape
        s = self.num_fields
        model = self.known.error
        time = np.broadcast_to(time_s[:, None], (b, p))
        phi = model.features(pos_m).reshape(b, s, p // s, -1)  # [K, S, R, M]
        error = (phi @ self.coeffs[env]).reshape(b, p, 2) * model.std_at(pos_m)  # [K, P, 2]
        carried = self.known.carried_mps(p, time_s)
        return self.known.forecast_current(pos_m, time) + error + carried


class TrueCurrents:
    """The running episodes' true current (PRIVILEGED: read from the world's drift)."""

    num_fields = 1

    def __init__(self, world, seed: int = 0) -> None:
        """``seed``: as :class:`FilterCurrents`'s."""
        from matsmi.sim.current_error import KnownCurrents

        needs_measured_currents(world.config, "informed")
        self.world = world
        self.known = KnownCurrents(world.config, seed)  # the leeway or the particles' tracks

    def observe(self, observations: np.ndarray, own_m: np.ndarray, steps: np.ndarray) -> None:
        """Nothing to learn: the truth is known."""

    def velocity(self, pos_m: np.ndarray, time_s: np.ndarray, env=slice(None)) -> np.ndarray:
        """[K, P, 2] m/s the true drift (current + leeway) at ``pos_m`` [K, P, 2] of
        environments ``env`` (all by default), times ``time_s`` [K], with the running step's
        error coefficients (PRIVILEGED: the world's drift), plus what the particles' tracks
        carry them by as :class:`FilterCurrents` has it."""
        from matsmi.sim.current_error import true_current_mps

        time = np.broadcast_to(time_s[:, None], pos_m.shape[:2])
        true_current = true_current_mps(self.world, pos_m, time, env)
        return true_current + self.known.carried_mps(pos_m.shape[1], time_s)


class CurrentReplan(RecedingHorizon):
    """The particle belief of the measured-currents world, replanned on, for ``num_envs``
    environments (module docstring)."""

    name = "replan"
    HORIZON_STEPS = 20
    """Steps the receding-horizon choice looks ahead."""
    privileged = False

    def __init__(
        self,
        config: ScenarioConfig,
        actions: np.ndarray,
        plan_m: np.ndarray,
        start_m: np.ndarray,
        currents: FilterCurrents | TrueCurrents,
        num_envs: int,
        *,
        plan_particles: int = 128,
        horizon_steps: int = HORIZON_STEPS,
        headings: int = HEADINGS,
        replan_steps: int = 4,
        exit_weight: float = 10.0,
    ) -> None:
        """The open-loop start: its commands ``actions`` [T + 1, N, 2] and the positions they
        fly the AUVs to, ``plan_m`` [S + 1, N, 2] (S >= T + ``horizon_steps``), of the
        scenario's ``optimized`` plan (:func:`matsmi.policies.plans.current_replan_policy`);
        ``start_m`` [P, 2]: the particles' starts, samples of
        the prior's target starts (P a multiple of ``currents.num_fields``); ``currents``:
        what moves the particles."""
        start_m = np.asarray(start_m, dtype=np.float64)
        if len(start_m) % currents.num_fields:
            raise ConfigError(
                f"num_particles={len(start_m)} must be a multiple of num_fields="
                f"{currents.num_fields}"
            )
        self._set_up(
            config,
            actions,
            plan_m,
            num_envs,
            plan_particles=plan_particles,
            horizon_steps=horizon_steps,
            headings=headings,
            replan_steps=replan_steps,
        )
        self.currents = currents
        self.step_s = config.env.step_s
        self.exit_weight = float(exit_weight)
        self.start_m = start_m  # [P, 2]
        self.num_particles = p = len(start_m)
        b = num_envs
        self.particle_m = np.zeros((b, p, 2))  # [B, P, 2] particle positions now
        self.velocity_mps = np.zeros((b, p, 2))  # [B, P, 2] their velocity over the last step
        self.weight = np.zeros((b, p))  # [B, P]

    def reset(self, mask: np.ndarray) -> None:
        """Environments ``mask`` [B] begin an episode: their belief restarts at the next act."""
        self._restart_following(np.asarray(mask, dtype=bool))

    def act(self, observations: np.ndarray) -> np.ndarray:
        """Observations [B, N, D] -> actions [B, N, 2]."""
        if len(observations) != self.num_envs:
            raise ValueError(
                f"replan was built for {self.num_envs} environments, got observations of "
                f"{len(observations)}"
            )
        k = self.steps
        own_m = observations[..., 0:2].astype(np.float64) * self.area_m  # [B, N, 2]
        self.currents.observe(observations, own_m, k)
        self.advance(own_m, k)
        alive = self.weight.sum(axis=1) >= DEAD_WEIGHT * self.num_particles  # [B]
        self.follow_plan[~alive] = True
        due = np.flatnonzero(alive & (self.until_replan <= 0))
        if due.size:
            self._plan(due, own_m[due])
        actions = self.actions[np.minimum(k, len(self.actions) - 1)].copy()  # [B, N, 2]
        steer = self.deviated & self.follow_plan
        if steer.any():
            goal = self.plan_m[np.minimum(k[steer] + 1, len(self.plan_m) - 1)]  # [K, N, 2]
            actions[steer] = _toward(own_m[steer], goal, self.move_m)
        chase = ~self.follow_plan
        actions[chase] = self.heading[chase]
        self.until_replan -= 1
        self.steps += 1
        return actions

    def advance(self, own_m: np.ndarray, steps: np.ndarray) -> None:
        """The belief from step ``steps - 1`` to ``steps`` [B] (a fresh one at step 0): move
        every particle by its current, then weigh it by the sonar's miss at the AUVs' observed
        positions ``own_m`` [B, N, 2] and by being inside D."""
        time_s = (steps - 1) * self.step_s  # [B] the step's start
        self.velocity_mps = self.currents.velocity(self.particle_m, time_s)  # [B, P, 2]
        self.particle_m = self.particle_m + self.velocity_mps * self.step_s
        fresh = np.flatnonzero(steps == 0)
        if fresh.size:  # a new belief: the prior's starts, their drift at the episode's start
            start_m = np.broadcast_to(self.start_m, (fresh.size, *self.start_m.shape))
            self.particle_m[fresh] = start_m
            self.velocity_mps[fresh] = self.currents.velocity(start_m, np.zeros(fresh.size), fresh)
            self.weight[fresh] = 1.0
        part = self.particle_m
        gap = part[:, None] - own_m[:, :, None]  # [B, N, P, 2]
        miss = sonar.miss_probability(
            np.hypot(gap[..., 0], gap[..., 1]), self.range_m, self.noise_m
        ).prod(axis=1)  # [B, P]
        miss[fresh] = 1.0  # no sonar look before the first move
        inside = ((part >= 0) & (part <= self.area_m)).all(axis=2)  # [B, P]
        self.weight *= miss * inside

    def sample(self, env: np.ndarray) -> np.ndarray:
        """[K, Q, h, 2] the next ``horizon_steps`` positions of ``plan_particles`` particles
        resampled from the beliefs of ``env`` [K] (systematic resampling, Kitagawa 1996, offset
        one half), each extrapolated by its last step's velocity."""
        k, q = len(env), self.plan_particles
        w = self.weight[env]  # [K, P]
        if self.exit_weight:
            w = w * (1.0 + self.exit_weight * np.exp(-self.steps_to_exit(env) / self.horizon))
        cum = np.cumsum(w, axis=1) / w.sum(axis=1, keepdims=True)  # [K, P], rows end at 1
        rows = np.arange(k)[:, None]
        grid = (0.5 + np.arange(q)) / q  # [Q]
        pick = np.searchsorted((cum + rows).ravel(), (grid + rows).ravel(), side="right")
        pick = np.minimum(pick.reshape(k, q) - rows * cum.shape[1], cum.shape[1] - 1)  # [K, Q]
        now = self.particle_m[env[:, None], pick]  # [K, Q, 2]
        step_m = self.velocity_mps[env[:, None], pick] * self.step_s  # [K, Q, 2]
        ahead = np.arange(1, self.horizon + 1)[:, None]  # [h, 1]
        return now[:, :, None] + step_m[:, :, None] * ahead  # [K, Q, h, 2]

    def steps_to_exit(self, env: np.ndarray) -> np.ndarray:
        """[K, P] steps until each particle of ``env`` [K] leaves D at its last step's velocity
        (inf for one at rest)."""
        pos, vel = self.particle_m[env], self.velocity_mps[env] * self.step_s  # [K, P, 2]
        with np.errstate(divide="ignore", invalid="ignore"):
            room = np.where(vel > 0, self.area_m - pos, np.where(vel < 0, pos, np.inf))
            ahead = np.where(vel != 0, room / np.abs(vel), np.inf)  # [K, P, 2]
        outside = ((pos < 0) | (pos > self.area_m)).any(axis=2)  # [K, P] already left
        return np.where(outside, 0.0, ahead.min(axis=2))


def prior_starts(config: ScenarioConfig, seed: int, num_particles: int) -> np.ndarray:
    """[P, 2] the particles' starts: the planning sample's target starts (the prior the
    ``optimized`` plan was scored on)."""
    from matsmi.sim.futures import FutureSampler

    return FutureSampler(config).planning_sample(seed, num_particles, 1).track_m[:, 0]


class Informed(CurrentReplan):
    """PRIVILEGED, not a baseline to beat: :class:`CurrentReplan` whose particles move with
    the running episodes' TRUE current (:class:`TrueCurrents`, read from the world's drift). It
    knows the current, not the target: it is the measured-currents world's value-of-information
    bound *for this searcher* (what perfect current measurements everywhere could give it),
    where the ``oracle`` bounds every search."""

    name = "informed"
    privileged = True
