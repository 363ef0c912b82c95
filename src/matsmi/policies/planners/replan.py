"""``replan``: an open-loop plan until the searchers learn something, then a particle belief and
receding-horizon replanning on it (docs/worlds.md, "Closed-loop search").

Before any evidence the AUVs' posterior over the target is exactly the prior thinned by their
own misses along the plan (docs/design.md, "Optimal search plans"), so the start is an
open-loop plan: the one made to hear the beacon (:func:`matsmi.policies.plans.listening_config`),
whose commands ``replan`` flies, so it equals that plan on every episode in which nothing is
heard.

**Belief.** On the first evidence (an AUV hears the beacon, :mod:`matsmi.sim.pinger`) each
environment seeds ``num_particles`` particles. A particle's future *shape* (its displacement
from its start, ``disp_m``) comes from the scenario's own prior, the planning sample of
:class:`matsmi.sim.futures.FutureSampler`; its *anchor* is chosen so that its position now is
drawn uniformly in a disk about the AUV that heard, weighted by the likelihood of what every AUV
heard or did not hear (and of the bearings). Re-anchoring is exact for drift that does not depend
on where the target is (the drifter windows, the synthetic drift): a particle is a whole future,
known for every step ahead. Every later step multiplies each particle's weight by the
probability that the sonar missed it at the AUVs' observed positions (the soft edge of the
position noise, :func:`matsmi.sim.sonar.miss_probability`) and by the likelihood of the step's
hearing (Stone 1975, *Theory of Optimal Search*, §2.2: negative and positive information alike).

**Planning** (receding horizon, every ``replan_steps`` steps): each AUV picks, among
``headings`` full-speed straight tracks of ``horizon_steps`` steps and its plan's next steps,
the track that sweeps the most posterior mass (a systematic resample of ``plan_particles``
particles), the AUVs in turn, each claiming the mass its track sweeps (Stone's greedy allocation,
as SAROPS plans legs). The joint choice replaces the plan only when it sweeps at least as much
mass over the horizon as the plan's own next steps on the same sample, so ``replan`` never does
worse than its open-loop start on its own sample. A belief explained away (every particle
missed) returns the AUVs to the plan's route until the next evidence.
"""

from __future__ import annotations

import numpy as np

from matsmi.config import ScenarioConfig, check_int
from matsmi.errors import ConfigError
from matsmi.sim import pinger, sonar
from matsmi.sim.observations import ObservationBuilder

DEAD_WEIGHT = 1e-12
"""Total weight below which a belief counts as explained away (relative to its seeding)."""
HEADINGS = 12
"""Candidate headings the receding horizon chooses among (every 30 degrees)."""


class PingEvidence:
    """The likelihood of a step's hearing: which AUVs heard the beacon and at what bearing."""

    def __init__(self, config: ScenarioConfig) -> None:
        e = config.env
        if e.pinger_range_m is None:
            raise ConfigError(
                "replan needs information before detection: set pinger_range_m (--scenario "
                "pinger) so the AUVs can hear the target"
            )
        self.env = e
        names = ObservationBuilder(config).names()
        self.heard_col = names.index("ping_heard_self")
        self.sin_col = names.index("ping_sin_self")
        self.cos_col = names.index("ping_cos_self")
        self.bearings = pinger.bearing_noise_rad(e) is not None
        self.reach_m = pinger.reach_m(e)

    def read(self, observations: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """Observations [B, N, D] -> (heard [B, N] bool, bearing [B, N] radians, NaN where none)."""
        heard = observations[..., self.heard_col] > 0.5
        bearing = np.arctan2(observations[..., self.sin_col], observations[..., self.cos_col])
        return heard, np.where(heard & self.bearings, bearing, np.nan)

    def likelihood(
        self, auv_m: np.ndarray, heard: np.ndarray, bearing: np.ndarray, particle_m: np.ndarray
    ) -> np.ndarray:
        """[K, P]: the probability of what each of the N AUVs at ``auv_m`` [K, N, 2] heard
        (``heard`` [K, N], ``bearing`` [K, N]) were the target at ``particle_m`` [K, P, 2]
        (:func:`matsmi.sim.pinger.likelihood`)."""
        return pinger.likelihood(auv_m, heard, bearing, particle_m, self.env)


class RecedingHorizon:
    """The receding-horizon step the closed-loop searchers share (this module's :class:`Replan`
    and :class:`matsmi.policies.planners.current_replan.CurrentReplan`): the candidate tracks
    and the choice among them on the searcher's own ``sample(env)`` [K, Q, h, 2]. The searcher
    sets up what they share with :meth:`_set_up` (the figures, the plan, the headings, the
    per-environment ``heading``, ``follow_plan``, ``deviated``, ``until_replan`` and
    ``steps``)."""

    def _set_up(
        self,
        config: ScenarioConfig,
        actions: np.ndarray,
        plan_m: np.ndarray,
        num_envs: int,
        *,
        plan_particles: int,
        horizon_steps: int,
        headings: int,
        replan_steps: int,
    ) -> None:
        """What every closed-loop searcher holds: the scenario's figures, the open-loop start
        (its commands ``actions`` [T + 1, N, 2] and positions ``plan_m`` [S + 1, N, 2], S >= T +
        ``horizon_steps`` + 1), the ``headings`` unit headings, and the plan-following state of
        ``num_envs`` environments, every one on its plan."""
        for name, value in (
            ("plan_particles", plan_particles),
            ("horizon_steps", horizon_steps),
            ("headings", headings),
            ("replan_steps", replan_steps),
        ):
            check_int(name, value, 1)
        e = config.env
        self.num_envs, self.num_agents = num_envs, e.num_agents
        self.area_m = e.area_m
        self.move_m = e.max_speed_mps * e.step_s
        self.range_m = e.sonar_range_m
        self.noise_m = e.position_noise_m
        self.horizon = horizon_steps
        self.replan_steps = replan_steps
        self.plan_particles = plan_particles
        self.actions = np.asarray(actions, dtype=np.float64)  # [T + 1, N, 2]
        self.plan_m = np.asarray(plan_m, dtype=np.float64)  # [S + 1, N, 2]
        needed = e.max_steps + horizon_steps + 2
        if len(self.plan_m) < needed:
            raise ValueError(f"plan_m holds {len(self.plan_m)} steps; replan needs {needed}")
        angle = 2 * np.pi * np.arange(headings) / headings
        self.unit = np.stack([np.cos(angle), np.sin(angle)], axis=1)  # [H, 2]
        b = num_envs
        self.deviated = np.zeros(b, dtype=bool)  # [B] left the plan's commands this episode
        self.follow_plan = np.ones(b, dtype=bool)  # [B] the last choice kept the plan
        self.heading = np.zeros((b, e.num_agents, 2))  # [B, N, 2] chosen unit headings
        self.until_replan = np.zeros(b, dtype=np.int64)  # [B]
        self.steps = np.zeros(b, dtype=np.int64)  # [B] steps taken this episode

    def _restart_following(self, mask: np.ndarray) -> None:
        """Environments ``mask`` [B] begin an episode: back on the plan's first step."""
        self.steps[mask] = 0
        self.deviated[mask] = False
        self.follow_plan[mask] = True
        self.until_replan[mask] = 0

    def _plan(self, env: np.ndarray, own_m: np.ndarray) -> None:
        """Receding-horizon choice for ``env`` [K]: a heading per AUV, or the plan."""
        future = self.sample(env)  # [K, Q, h, 2]
        tracks = self.candidates(env, own_m)  # [K, N, C, h, 2]
        choice, _, _ = choose(tracks, future, self.range_m)  # [K, N]
        last = tracks.shape[2] - 1
        on_plan = choice == last
        keep = on_plan.all(axis=1)
        self.follow_plan[env] = keep
        self.deviated[env[~keep]] = True
        heading = self.unit[np.minimum(choice, len(self.unit) - 1)]  # [K, N, 2]
        first = (tracks[:, :, last, 0] - own_m) / self.move_m  # [K, N, 2] the plan's next move
        heading[on_plan] = first[on_plan]
        self.heading[env] = heading
        self.until_replan[env] = self.replan_steps

    def candidates(self, env: np.ndarray, own_m: np.ndarray) -> np.ndarray:
        """[K, N, C, h, 2] each AUV's candidate tracks from ``own_m`` [K, N, 2]: the
        ``headings`` straight full-speed tracks (kept inside D), then, last, its way back along
        the plan."""
        h = self.horizon
        reach_m = np.arange(1, h + 1)[:, None] * self.move_m  # [h, 1]
        straight = own_m[:, :, None, None] + self.unit[:, None] * reach_m  # [K, N, C-1, h, 2]
        straight = np.clip(straight, 0.0, self.area_m)
        planned = _steer_along(own_m, self.plan_m, self.steps[env], h, self.move_m)
        return np.concatenate([straight, planned[:, :, None]], axis=2)


class Replan(RecedingHorizon):
    """The open-loop plan, then a particle belief replanned on, for ``num_envs`` environments."""

    name = "replan"
    privileged = False
    PARTICLES = 1000
    """Particles per belief (and futures of the planning sample whose shapes they take)."""
    HORIZON_STEPS = 10
    """Steps the receding-horizon choice looks ahead."""
    JITTER_M = 500.0
    """Radius of the resample-move pattern. Chosen on seeds 0-2 (1 000 episodes each, the study's
    seed 7 held out): at 3 m/s the mean ASSR over the three seeds is 57.6 % with 200 m, 59.0,
    58.8 and 59.1 % with 400, 500 and 600 m (a plateau); at 1 and 2 m/s (seed 0) 500 m gives
    +0.1 and +0.3 points. A survivor's copies must cover where a fast target can have gone: a
    3 m/s target moves 360 m a step."""

    def __init__(
        self,
        config: ScenarioConfig,
        actions: np.ndarray,
        plan_m: np.ndarray,
        track_m: np.ndarray,
        num_envs: int,
        *,
        num_particles: int = PARTICLES,
        plan_particles: int = 128,
        horizon_steps: int = HORIZON_STEPS,
        headings: int = HEADINGS,
        replan_steps: int = 1,
        rejuvenate_below: float = 0.1,
        jitter_m: float = JITTER_M,
    ) -> None:
        """The open-loop start: its commands ``actions`` [T + 1, N, 2] (the last row zeros, held
        past the plan's end) and the positions they fly the AUVs to, ``plan_m`` [S + 1, N, 2] (S
        >= T + ``horizon_steps``), both of the scenario's ``optimized`` plan
        (:func:`matsmi.policies.plans.replan_policy`); ``track_m`` [K, T+1, 2]: futures of the
        scenario's prior (the planning sample), whose shapes the particles take."""
        check_int("num_particles", num_particles, 1)
        self.evidence = PingEvidence(config)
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
        self.rejuvenate_below = float(rejuvenate_below)
        self.jitter_m = float(jitter_m)
        steps = config.env.max_steps + horizon_steps + 1
        track_m = np.asarray(track_m, dtype=np.float64)
        pick = np.arange(min(num_particles, len(track_m)))
        shape = track_m[pick] - track_m[pick, :1]  # [P, T+1, 2] displacement from the start
        pad = np.repeat(shape[:, -1:], max(0, steps + 1 - shape.shape[1]), axis=1)
        self.disp_m = np.concatenate([shape, pad], axis=1).astype(np.float32)  # [P, S+1, 2]
        self.num_particles = len(pick)
        # Seeds on the unit disk, evenly spread (Vogel's sunflower: radius sqrt((j + 1/2) / P),
        # golden-angle turns): no random draw, so an episode's belief never depends on the batch.
        j = np.arange(self.num_particles) + 0.5
        turn = np.pi * (3.0 - np.sqrt(5.0)) * j
        self.disk = np.sqrt(j / self.num_particles)[:, None] * np.stack(
            [np.cos(turn), np.sin(turn)], axis=1
        )  # [P, 2]
        b, p = num_envs, self.num_particles
        self.anchor_m = np.zeros((b, p, 2), dtype=np.float32)  # [B, P, 2] particle starts
        self.shape = np.broadcast_to(np.arange(p), (b, p)).copy()  # [B, P] rows of disp_m
        self.weight = np.zeros((b, p))  # [B, P]
        self.seeded_weight = np.ones(b)  # [B] total weight at seeding
        self.closed = np.zeros(b, dtype=bool)  # [B] a belief is held

    def reset(self, mask: np.ndarray) -> None:
        mask = np.asarray(mask, dtype=bool)
        self._restart_following(mask)
        self.closed[mask] = False

    def particles_m(self, env: np.ndarray, steps: np.ndarray) -> np.ndarray:
        """[K, P, 2] the particles of environments ``env`` [K] at steps ``steps`` [K]."""
        return self.disp_m[self.shape[env], steps[:, None]] + self.anchor_m[env]

    def act(self, observations: np.ndarray) -> np.ndarray:
        """Observations [B, N, D] -> actions [B, N, 2]."""
        k = self.steps
        own_m = observations[..., 0:2].astype(np.float64) * self.area_m  # [B, N, 2]
        heard, bearing = self.evidence.read(observations)
        held = np.flatnonzero(self.closed)
        if held.size:
            self._update(held, own_m[held], heard[held], bearing[held])
        fresh = np.flatnonzero(~self.closed & heard.any(axis=1))
        if fresh.size:
            self._seed(fresh, own_m[fresh], heard[fresh], bearing[fresh])
        due = np.flatnonzero(self.closed & (self.until_replan <= 0))
        if due.size:
            self._plan(due, own_m[due])
        actions = self.actions[np.minimum(k, len(self.actions) - 1)].copy()  # [B, N, 2]
        steer = self.deviated & (~self.closed | self.follow_plan)
        if steer.any():
            goal = self.plan_m[np.minimum(k[steer] + 1, len(self.plan_m) - 1)]  # [K, N, 2]
            actions[steer] = _toward(own_m[steer], goal, self.move_m)
        chase = self.closed & ~self.follow_plan
        actions[chase] = self.heading[chase]
        self.until_replan -= self.closed
        self.steps += 1
        return actions

    def _update(self, env, own_m, heard, bearing) -> None:
        """Bayes' rule on the held beliefs of ``env`` [K]: sonar misses and the step's hearing."""
        part = self.particles_m(env, self.steps[env])  # [K, P, 2]
        gap = part[:, None] - own_m[:, :, None].astype(np.float32)  # [K, N, P, 2]
        miss = sonar.miss_probability(
            np.hypot(gap[..., 0], gap[..., 1]), self.range_m, self.noise_m
        )
        inside = ((part >= 0) & (part <= self.area_m)).all(axis=2)  # [K, P]
        w = self.weight[env] * miss.prod(axis=1) * inside
        w *= self.evidence.likelihood(own_m, heard, bearing, part)
        self.weight[env] = w
        total = w.sum(axis=1)  # [K]
        dead = total < DEAD_WEIGHT * self.seeded_weight[env]
        self.closed[env[dead]] = False
        self.follow_plan[env[dead]] = True
        ess = total**2 / np.maximum((w * w).sum(axis=1), 1e-300)  # [K] effective sample size
        thin = ~dead & (ess < self.rejuvenate_below * self.num_particles)
        if thin.any():
            self._rejuvenate(env[thin], total[thin])

    def _rejuvenate(self, env: np.ndarray, total: np.ndarray) -> None:
        """Resample-move (Gilks and Berzuini 2001) in ``env`` [K] whose beliefs have thinned to
        a few particles: resample by weight, keep each copy's future shape and move its position
        now by an even pattern of radius ``jitter_m``, so copies of one survivor spread over
        the ground it may be in instead of stacking on it."""
        p = self.num_particles
        pick = systematic(self.weight[env], p)  # [K, P]
        rows = env[:, None]
        self.shape[env] = self.shape[rows, pick]
        self.anchor_m[env] = self.anchor_m[rows, pick] + self.jitter_m * self.disk
        self.weight[env] = (total / p)[:, None]

    def _seed(self, env, own_m, heard, bearing) -> None:
        """New beliefs in ``env`` [K]: particles now uniform in a disk about the first AUV that
        heard (an even sunflower pattern, no random draw), weighted by the likelihood of the step's
        hearing and sonar misses."""
        k, p = len(env), self.num_particles
        hearer = own_m[np.arange(k), heard.argmax(axis=1)]  # [K, 2]
        now_m = hearer[:, None] + self.evidence.reach_m * self.disk  # [K, P, 2]
        self.shape[env] = np.arange(p)
        self.anchor_m[env] = now_m - self.disp_m[self.shape[env], self.steps[env, None]]
        self.weight[env] = 1.0
        self.seeded_weight[env] = p
        self.closed[env] = True
        self.deviated[env] = True
        self.until_replan[env] = 0
        self._update(env, own_m, heard, bearing)

    def sample(self, env: np.ndarray) -> np.ndarray:
        """[K, Q, h, 2] the next ``horizon_steps`` positions of ``plan_particles`` particles
        resampled from the beliefs of ``env`` [K] (systematic resampling, Kitagawa 1996, offset
        one half: an episode's choice never depends on the batch)."""
        pick = systematic(self.weight[env], self.plan_particles)  # [K, Q]
        ahead = self.steps[env, None] + np.arange(1, self.horizon + 1)  # [K, h]
        shape = self.shape[env[:, None], pick]  # [K, Q]
        return (
            self.disp_m[shape[:, :, None], ahead[:, None, :]]
            + self.anchor_m[env[:, None], pick][:, :, None]
        )


def systematic(weight: np.ndarray, count: int) -> np.ndarray:
    """[K, count] indices into the columns of ``weight`` [K, P] (non-negative rows with positive
    sums): systematic resampling (Kitagawa 1996) with the offset one half, no random draw, so a
    row's picks never depend on the batch it is in. One search over the rows laid end to end."""
    k, p = weight.shape
    cum = np.cumsum(weight, axis=1) / weight.sum(axis=1, keepdims=True)  # [K, P], rows end at 1
    rows = np.arange(k)[:, None]
    grid = (0.5 + np.arange(count)) / count  # [count]
    pick = np.searchsorted((cum + rows).ravel(), (grid + rows).ravel(), side="right")
    return np.minimum(pick.reshape(k, count) - rows * p, p - 1)


def swept(tracks: np.ndarray, future: np.ndarray, range_m: float) -> np.ndarray:
    """[K] how many of the particles ``future`` [K, Q, h, 2] come within ``range_m`` of any AUV
    flying ``tracks`` [K, N, h, 2] at some step of the horizon."""
    gap = tracks[:, :, None] - future[:, None]  # [K, N, Q, h, 2]
    seen = sonar.offsets_in_range(gap[..., 0], gap[..., 1], range_m)  # [K, N, Q, h]
    return seen.any(axis=(1, 3)).sum(axis=1)


CHOOSE_BLOCK_ENVS = 16
"""Environments per block of :func:`_seen_over_horizon`: a block's [k, N, C, Q] scratch planes
(800 kB each at N = 4, C = 13, Q = 128) stay in cache across the horizon's steps."""


def _seen_over_horizon(tracks: np.ndarray, future: np.ndarray, range_m: float) -> np.ndarray:
    """[K, N, C, Q] whether each candidate track [K, N, C, h, 2] comes within ``range_m`` of
    each particle ``future`` [K, Q, h, 2] at some step of the horizon: the same float64 test as
    :func:`matsmi.sim.sonar.offsets_in_range`, in blocks of :data:`CHOOSE_BLOCK_ENVS`
    environments on reused coordinate planes (no [K, N, C, Q, 2] temporaries: 3x faster)."""
    k, n, c, h, _ = tracks.shape
    q = future.shape[1]
    seen = np.zeros((k, n, c, q), dtype=bool)
    track_x = np.ascontiguousarray(np.moveaxis(tracks[..., 0], 3, 0))  # [h, K, N, C]
    track_y = np.ascontiguousarray(np.moveaxis(tracks[..., 1], 3, 0))
    future_x = np.ascontiguousarray(np.moveaxis(future[..., 0], 2, 0))  # [h, K, Q]
    future_y = np.ascontiguousarray(np.moveaxis(future[..., 1], 2, 0))
    size = min(k, CHOOSE_BLOCK_ENVS)
    dx, dy = np.empty((size, n, c, q)), np.empty((size, n, c, q))
    near = np.empty((size, n, c, q), dtype=bool)
    for lo in range(0, k, size):  # blocks of environments, each kept in cache
        hi = min(lo + size, k)
        m = hi - lo
        bx, by, hit, block = dx[:m], dy[:m], near[:m], seen[lo:hi]
        for step in range(h):  # the horizon's steps, each a [k, N, C, Q] test
            np.subtract(track_x[step, lo:hi, :, :, None], future_x[step, lo:hi, None, None], out=bx)
            np.subtract(track_y[step, lo:hi, :, :, None], future_y[step, lo:hi, None, None], out=by)
            sonar.offsets_in_range(bx, by, range_m, out=hit, overwrite=True)
            block |= hit
    return seen


def choose(
    tracks: np.ndarray, future: np.ndarray, range_m: float
) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """The receding-horizon choice among candidate tracks [K, N, C, h, 2] (the last of each
    AUV's C its plan) on particles ``future`` [K, Q, h, 2]: (choice [K, N] candidate indices,
    particles the choice sweeps [K], particles the plan sweeps [K]).

    The AUVs pick in turn the track sweeping the most particles not yet claimed, and claim
    them (Stone 1975, greedy allocation); where the joint greedy choice sweeps fewer particles
    than every AUV's plan together, the plan is chosen: never fewer than the plan."""
    k, n, c = tracks.shape[:3]
    seen = _seen_over_horizon(tracks, future, range_m)  # [K, N, C, Q]
    alive = np.ones((k, future.shape[1]), dtype=bool)
    choice = np.empty((k, n), dtype=np.int64)
    for i in range(n):  # the AUVs claim in turn (the greedy allocation is sequential)
        gain = (seen[:, i] & alive[:, None]).sum(axis=2)  # [K, C]
        choice[:, i] = gain.argmax(axis=1)
        alive &= ~seen[np.arange(k), i, choice[:, i]]
    greedy = future.shape[1] - alive.sum(axis=1)  # [K]
    plan = seen[:, :, -1].any(axis=1).sum(axis=1)  # [K]
    keep = plan >= greedy
    choice[keep] = c - 1
    return choice, np.maximum(greedy, plan), plan


def _toward(own_m: np.ndarray, goal_m: np.ndarray, move_m: float) -> np.ndarray:
    """[K, N, 2] actions flying from ``own_m`` toward ``goal_m`` (both [K, N, 2]) at up to full speed."""
    delta = goal_m - own_m
    dist = np.hypot(delta[..., 0], delta[..., 1])[..., None]
    return delta / np.maximum(dist, move_m)


def _steer_along(
    own_m: np.ndarray, plan_m: np.ndarray, steps: np.ndarray, horizon: int, move_m: float
) -> np.ndarray:
    """[K, N, h, 2] positions of AUVs at ``own_m`` [K, N, 2] steering back onto the plan's
    positions ``plan_m`` [S + 1, N, 2] over the next ``horizon`` steps from ``steps`` [K]."""
    out = np.empty((*own_m.shape[:2], horizon, 2))
    pos = own_m
    last = len(plan_m) - 1
    for h in range(horizon):  # the horizon's steps
        goal = plan_m[np.minimum(steps + h + 1, last)]  # [K, N, 2]
        pos = pos + _toward(pos, goal, move_m) * move_m
        out[:, :, h] = pos
    return out
