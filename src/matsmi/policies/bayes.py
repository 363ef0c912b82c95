"""Bayesian search planner: a particle belief over the target, updated by negative information.

The idea is the classical one of search theory and of operational search-and-rescue planning
(SAROPS: Kratzke, Stone & Frost 2010): keep a probability distribution over where the object
is, lower it wherever the sensors looked and found nothing, and send the searchers where the
most probability is left.

- **Belief.** ``num_particles`` particles per environment, drawn from the prior the world draws
  its targets from: a uniform start in D and, for ``library`` drift, a uniform window of the
  same drifter library and a uniform rotation. A particle carries its whole future with it:
  its position at any step ``t`` is ``origin + e^{i angle} disp[window, t]`` (positions are
  complex numbers ``x + iy``), so predicting it ``k`` steps ahead is one table look-up.
- **Negative information** (Koopman 1946, *Search and Screening*, ch. 2-3; Stone 1975, *Theory
  of Optimal Search*, §2.2): every step the episode is still running, nothing was detected, so
  Bayes' rule multiplies each particle's weight by the probability that the sonar missed it at
  the AUVs' *observed* positions. A running episode also means the target is still inside D,
  so particles outside D get weight 0.
- **Planning** (Stone 1975, ch. 2, greedy incremental allocation of effort, as SAROPS plans
  search legs): each AUV picks, among ``headings`` full-speed straight tracks of
  ``horizon_steps`` steps, the one that sweeps the most predicted belief mass. The AUVs choose
  in turn; the mass an AUV's chosen track would detect is claimed (removed) before the next
  one chooses, so two AUVs do not chase the same mass.

Detection (miss-probability) model
----------------------------------
The planner knows where its AUVs are only through the position sensor (Gaussian, sigma 20 m
per axis), so the true distance to a particle at observed distance ``d`` is about
``d + N(0, sigma^2)`` and the disk sonar detects it with probability ``Phi((range - d) /
sigma)``. A hard disk at the observed position would wrongly zero particles just beyond the
true range; the planner uses this soft edge, linearised (``0.5 + 0.4 (range - d) / sigma``,
clipped to [0, 1], the tangent of Phi at 0, so the edge is 2.5 sigma wide). ``sector_scan``
detects a target in range only when the beam sweeps its bearing; the beam phase is not
observed, so its marginal detection probability in range is ``arc / 360°`` (0.75 with the
defaults), taken as independent from step to step (the real phase carries over). Only the
nearest AUV is scored (overlapping sonar disks are rare: the planner spreads its AUVs).

Zero belief, resampling, rejuvenation
-------------------------------------
The total weight is checked *before* normalising (DESIGN §6): when it is zero (every particle
explained away or gone out of D) the environment's belief is re-drawn uniformly over the cells
of D not searched in the last ``map_memory_steps`` steps (all of D when every cell was), with
fresh drift windows and rotations. Systematic resampling (Kitagawa 1996) runs when the effective
sample size ``1 / sum(w^2)`` drops below half the particle count. A copy keeps its parent's
drift window; copies of one parent would then move as one clump for the rest of the episode,
so each copy is jittered (regularised particle filter, Musso, Oudjane & Le Gland 2001): its
position by ``jitter_m`` and its rotation by ``rotation_jitter_deg`` about its current
position, so the copies fan out along slightly different futures.

Urgency: a target that is about to leave D
------------------------------------------
Most failures in this world are targets drifting out of D unfound (DESIGN §1). A particle's
path is known, so is the step it would leave D (its deadline, on a coarse grid of
``exit_stride_steps`` steps). Searching a particle now is worth more the sooner it leaves: if
left alone it would still be found later with probability about ``1 - exp(-rate (deadline -
t))`` (Koopman's random-search law at the team's sweep rate, ``rate = swept area per step /
area of D``), so the planner scores a particle's mass times ``exp(-urgency * rate (deadline -
t))`` (``urgency = 0`` scores plain mass). This is the marginal value of detection for a moving
target with a deadline, a one-step form of Stone's optimal search for a target that can be
lost.

Fast planning with polar kernels
--------------------------------
Scoring every heading against every particle at every horizon step would cost B x P x H x
horizon distance tests per AUV. Instead the planner takes ``plan_particles`` particles (a fixed,
evenly spread subset), cuts the horizon into segments of ``segment_steps`` steps and places the
particles at the first step of each segment. Around an AUV, space is cut into polar bins:
``bin_m`` rings out to the horizon's reach (coarser rings beyond) times ``bearing_bins``
bearings. Once, at construction, each bin is sub-sampled on a 4 x 4 grid of points and the
fraction of it that heading 0's swath covers *first* in each segment (within sonar range of that
segment's track but of no earlier one) is stored; heading ``h`` is heading 0 turned by ``h``
bearing shifts, so one table serves all headings. At run time a particle's (segment, ring,
bearing) bin picks a row of the table, and one matrix product gives every heading's score:
the sum of the particles' urgency-weighted mass times the fraction of their bin the swath
covers. The AUVs choose in turn; after each choice, each particle's mass is multiplied by the
probability that the chosen swath misses it (the ``claim``), so later AUVs score what is left.
Particles predicted to have left D drop out. A weak terminal term (``terminal_weight``) adds the
predicted mass around the track's end point, weighted by ``exp(-distance / horizon length)``,
so an AUV whose horizon holds no mass still heads for the nearest mass. The previous heading's
score is raised by the factor ``1 + persistence`` (straight tracks sweep more new water than
zig-zags; 0.3 was chosen on 200-400 episodes at 1-2 m/s, seeds 0 and 7, a gain within the
noise). Headings whose first step would take the observed position closer than
``wall_margin_m`` to the edge are not allowed and the move is shortened at the walls, so
position noise does not cause wall bumps.

``synthetic`` and ``field`` drift
---------------------------------
The planner builds its own drift model with :func:`~matsmi.sim.drift.make_drift` (episode ids
far above any a world uses, so it never replays a real episode) and records ``bank_paths``
sample paths of it as a private window library. ``synthetic`` drift is translation invariant and
isotropic, so these windows are used like drifter windows (relocated and rotated). ``field``
drift depends on position: each sample path starts at a uniform point of D, a prior particle
takes a path with its start and no rotation (an exact prior sample); only jitter and re-drawn
beliefs translate a path, an approximation.
"""

from __future__ import annotations

import math

import numpy as np

from matsmi.config import ScenarioConfig
from matsmi.sim.drift import FieldDrift, LibraryDrift, make_drift
from matsmi.sim.sonar import sweep_arc_rad

PLANNER_EPISODE_BASE = 1 << 40
"""Episode ids of the planner's private drift samples: far above any id a world reaches."""


class Bayes:
    """Batched particle-belief search planner for ``num_envs`` environments of ``config``."""

    name = "bayes"

    def __init__(
        self,
        config: ScenarioConfig,
        num_envs: int,
        seed: int = 0,
        *,
        num_particles: int = 2000,
        horizon_steps: int = 10,
        headings: int = 16,
        plan_particles: int = 512,
        segment_steps: int = 2,
        bin_m: float = 250.0,
        bearing_bins: int = 64,
        urgency: float = 1.0,
        exit_stride_steps: int = 4,
        fresh_fraction: float = 0.25,
        history_steps: int = 60,
        jitter_m: float = 100.0,
        rotation_jitter_deg: float = 5.0,
        terminal_weight: float = 0.02,
        persistence: float = 0.3,
        wall_margin_m: float = 80.0,
        bank_paths: int = 1024,
    ) -> None:
        for name, value in (
            ("num_particles", num_particles),
            ("horizon_steps", horizon_steps),
            ("headings", headings),
            ("plan_particles", plan_particles),
            ("segment_steps", segment_steps),
            ("exit_stride_steps", exit_stride_steps),
        ):
            if not isinstance(value, int) or value < 1:
                raise ValueError(f"{name}={value!r} is not allowed: must be an integer >= 1")
        e = config.env
        self.num_envs = num_envs
        self.num_agents = e.num_agents
        self.num_particles = num_particles
        self.area_m = e.area_m
        self.max_steps = e.max_steps
        self.range_m = e.sonar_range_m
        self.noise_m = e.position_noise_m
        self.move_m = e.max_speed_mps * e.step_s
        self.memory_steps = config.map.map_memory_steps
        self.segment_steps = segment_steps
        self.exit_stride = exit_stride_steps
        self.jitter_m = jitter_m
        self.fresh_fraction = fresh_fraction
        self.history_steps = history_steps
        self.rotation_jitter_rad = math.radians(rotation_jitter_deg)
        self.terminal_weight = terminal_weight
        self.persistence = persistence
        self.wall_margin_m = wall_margin_m
        self.p_sweep = sweep_arc_rad(e) / (2 * math.pi) if e.sonar == "sector_scan" else 1.0
        sweep_m2 = self.num_agents * 2 * self.range_m * self.move_m  # swept per step
        self.urgency_per_step = urgency * sweep_m2 / self.area_m**2
        self.rng = np.random.default_rng(seed)
        self._build_bank(config, seed, bank_paths)
        self._build_kernels(horizon_steps, segment_steps, headings, bin_m, bearing_bins)
        self.plan_index = np.linspace(
            0, num_particles - 1, min(plan_particles, num_particles)
        ).astype(np.int64)
        self.cell_m = config.map.cell_m
        self.grid_cells = math.ceil(self.area_m / self.cell_m)
        reach = math.ceil(self.range_m / self.cell_m + 0.5)
        dy, dx = np.meshgrid(
            np.arange(-reach, reach + 1), np.arange(-reach, reach + 1), indexing="ij"
        )
        self.disk_dx, self.disk_dy = dx.ravel(), dy.ravel()  # [K] cells around an AUV's cell

        b, p = num_envs, num_particles
        self.origin_m = np.zeros((b, p), dtype=np.complex64)  # [B, P] x + iy at step 0
        self.rot = np.ones((b, p), dtype=np.complex64)  # [B, P] e^{i angle}
        self.window = np.zeros((b, p), dtype=np.int64)  # [B, P] index into the bank
        self.exit_step = np.zeros((b, p), dtype=np.int64)  # [B, P] first step outside D
        self.weight = np.full((b, p), 1.0 / p)  # [B, P], sums to one per env
        self.t = np.zeros(b, dtype=np.int64)  # [B] steps into the episode
        self.heading = np.zeros((b, self.num_agents), dtype=np.int64)  # [B, N] last choice
        self.searched_step = np.zeros((b, self.grid_cells**2), dtype=np.int64)  # [B, G*G]
        self.redraws = np.zeros(b, dtype=np.int64)  # [B] zero-belief re-draws (diagnostic)
        self.history_m = np.zeros((b, self.max_steps + 1, self.num_agents), dtype=np.complex64)
        # [B, T+1, N] observed AUV positions of the episode so far
        self.reset(np.ones(b, dtype=bool))

    # ------------------------------------------------------------------ set-up
    def _build_bank(self, config: ScenarioConfig, seed: int, bank_paths: int) -> None:
        """The drift windows particles draw from, flat complex ``bank_m`` [W * (T+1)]."""
        steps = self.max_steps
        self.bank_start_m = None  # [W] complex, field drift only: where each path starts
        if config.drift.drift == "library":
            library = make_drift(config, 1, seed)
            assert isinstance(library, LibraryDrift)
            disp = library.windows.disp_m.astype(np.float64)  # [W, T+1, 2]
        else:
            model = make_drift(config, bank_paths, seed)
            ids = PLANNER_EPISODE_BASE + np.arange(bank_paths)
            env = np.arange(bank_paths)
            field = isinstance(model, FieldDrift)
            start = (
                self.rng.uniform(0.0, self.area_m, (bank_paths, 2))
                if field
                else np.zeros((bank_paths, 2))
            )
            model.reset(env, ids, start)
            path = np.empty((bank_paths, steps + 1, 2))  # [W, T+1, 2]
            path[:, 0] = start
            for k in range(1, steps + 1):
                path[:, k] = model.step(np.full(bank_paths, k), path[:, k - 1], ids)
            disp = path - start[:, None, :]
            if field:
                self.bank_start_m = (start[:, 0] + 1j * start[:, 1]).astype(np.complex64)
        self.rotate = self.bank_start_m is None
        self.bank_size, self.bank_len = disp.shape[0], disp.shape[1]
        self.bank_m = (disp[..., 0] + 1j * disp[..., 1]).astype(np.complex64).ravel()

    def _build_kernels(
        self, horizon: int, seg: int, headings: int, bin_m: float, bearing_bins: int
    ) -> None:
        """Polar scoring kernels: how much of each (distance, bearing) bin around an AUV each
        candidate heading's swath covers, per horizon segment."""
        if bearing_bins % headings:
            raise ValueError(f"bearing_bins={bearing_bins} must be a multiple of headings")
        # Segment k holds the detection points of steps first[k]..last[k] after now; its
        # particles are placed at step first[k].
        first = np.arange(1, horizon + 1, seg)
        last = np.minimum(first + seg - 1, horizon)
        self.seg_first = first  # [S]
        s = self.num_seg = len(first)
        self.horizon_m = horizon * self.move_m
        reach_m = self.horizon_m + self.range_m
        fine = math.ceil(reach_m / bin_m)
        coarse_m = 4 * bin_m
        coarse = math.ceil((math.sqrt(2) * self.area_m - fine * bin_m) / coarse_m) + 1
        self.bin_m = bin_m
        self.fine_edge_m = fine * bin_m
        nr = self.radial_bins = fine + max(coarse, 1)
        nb = self.bearing_bins = bearing_bins
        self.bearing_shift = bearing_bins // headings
        angle = 2 * np.pi * np.arange(headings) / headings  # [H]
        unit = np.stack([np.cos(angle), np.sin(angle)], -1)  # [H, 2]
        unit[np.abs(unit) < 1e-12] = 0.0
        self.unit = unit
        # Sub-sample every bin on a 4 x 4 grid of points, in the frame of heading 0 (+x).
        sub = (np.arange(4) + 0.5) / 4
        lo_r = np.concatenate(
            [np.arange(fine) * bin_m, self.fine_edge_m + np.arange(nr - fine) * coarse_m]
        )
        width_r = np.where(np.arange(nr) < fine, bin_m, coarse_m)
        r = lo_r[:, None] + width_r[:, None] * sub  # [R, 4]
        phi = (np.arange(nb)[:, None] + sub) * (2 * np.pi / nb)  # [Phi, 4]
        x = r[:, None, :, None] * np.cos(phi)[None, :, None, :]  # [R, Phi, 4, 4]
        y = r[:, None, :, None] * np.sin(phi)[None, :, None, :]
        points = np.stack([x.ravel(), y.ravel()], -1)
        inside = []
        for k in range(s):
            a, b = np.array([first[k] * self.move_m, 0.0]), np.array([last[k] * self.move_m, 0.0])
            inside.append(_segment_distance(points, a, b) <= self.range_m)
        inside = np.array(inside).reshape(s, nr, nb, 16)  # [S, R, Phi, 16]
        earlier = np.logical_or.accumulate(inside, axis=0)
        earlier = np.concatenate([np.zeros_like(inside[:1]), earlier[:-1]], axis=0)
        fresh = (inside & ~earlier).mean(axis=3)  # [S, R, Phi] first covered by segment k
        end_gap = np.hypot(x - self.horizon_m, y).mean(axis=(2, 3))  # [R, Phi]
        terminal = np.zeros_like(fresh)
        terminal[-1] = self.terminal_weight * np.exp(-end_gap / self.horizon_m)
        # Heading h sees a particle in bearing bin j in its own bin j - h * shift.
        j = np.arange(nb)
        shifted = [(j - h * self.bearing_shift) % nb for h in range(headings)]
        score = (fresh + terminal).reshape(s * nr, nb)  # heading 0
        cover = inside.mean(axis=3).reshape(s * nr, nb)
        self.score_kernel = np.stack([score[:, c].ravel() for c in shifted], 1).astype(np.float32)
        self.cover_kernel = np.stack([cover[:, c].ravel() for c in shifted], 1).astype(np.float32)
        # [S * R * Phi, H] each; a distance -> ring look-up table at bin_m resolution.
        dist = (np.arange(math.ceil(math.sqrt(2) * self.area_m / bin_m) + 2) + 0.5) * bin_m
        ring = np.where(
            dist < self.fine_edge_m, dist // bin_m, fine + (dist - self.fine_edge_m) // coarse_m
        )
        self.ring_of = np.minimum(ring, nr - 1).astype(np.int32)

    # -------------------------------------------------------------- the belief
    def reset(self, mask: np.ndarray) -> None:
        """Re-draw the belief of environments ``mask`` [B] from the prior (a new episode)."""
        env = np.flatnonzero(mask)
        k, p = len(env), self.num_particles
        if k == 0:
            return
        window = self.rng.integers(0, self.bank_size, (k, p))
        self.window[env] = window
        if self.rotate:
            xy = self.rng.uniform(0.0, self.area_m, (k, p, 2))
            self.origin_m[env] = xy[..., 0] + 1j * xy[..., 1]
            self.rot[env] = np.exp(1j * self.rng.uniform(0.0, 2 * np.pi, (k, p)))
        else:
            self.origin_m[env] = self.bank_start_m[window]
            self.rot[env] = 1.0
        self.weight[env] = 1.0 / p
        self.t[env] = 0
        self.heading[env] = 0
        self.searched_step[env] = -(10**9)
        self._find_exits(env)

    def positions(self, steps: np.ndarray, env: np.ndarray | slice = slice(None)) -> np.ndarray:
        """Particle positions (complex, metres) at steps ``steps`` ([K] or [K, S]) of envs ``env``.

        Returns [K, P] or [K, P, S] complex64.
        """
        return self._path(self.origin_m[env], self.rot[env], self.window[env], steps)

    def _path(
        self, origin_m: np.ndarray, rot: np.ndarray, window: np.ndarray, steps: np.ndarray
    ) -> np.ndarray:
        """Positions of particles (origin, rotation, window [K, M]) at steps [K] or [K, S]."""
        steps = np.minimum(np.asarray(steps), self.bank_len - 1)
        start = window * self.bank_len  # [K, M]
        if steps.ndim == 1:
            return origin_m + rot * np.take(self.bank_m, start + steps[:, None])  # [K, M]
        disp = np.take(self.bank_m, start[:, :, None] + steps[:, None, :])  # [K, M, S]
        return origin_m[..., None] + rot[..., None] * disp

    def _inside(self, z: np.ndarray) -> np.ndarray:
        return (z.real >= 0) & (z.real <= self.area_m) & (z.imag >= 0) & (z.imag <= self.area_m)

    def _find_exits(self, env: np.ndarray) -> None:
        """Deadline of every particle of envs ``env`` [K]: the first step (on a grid of
        ``exit_stride_steps``) at which its path is outside D; ``max_steps + 1`` if never."""
        if len(env) == 0:
            return
        exit_step = np.full((len(env), self.num_particles), self.max_steps + 1)  # [K, P]
        t0 = int(self.t[env].min())
        for step in range(self.max_steps, t0 - 1, -self.exit_stride):  # latest first
            steps = np.maximum(np.full(len(env), step), self.t[env])
            out = ~self._inside(self.positions(steps, env))  # [K, P]
            exit_step = np.where(out, steps[:, None], exit_step)
        self.exit_step[env] = exit_step

    def miss_probability(self, particle_m: np.ndarray, auv_m: np.ndarray) -> np.ndarray:
        """[B, P] probability that the sonar missed each particle (complex [B, P]) when the AUVs
        were observed at ``auv_m`` (complex [B, N]); nearest AUV only (see module notes)."""
        dist2 = np.full(particle_m.shape, np.inf, dtype=np.float32)  # [B, P]
        for i in range(auv_m.shape[1]):
            delta = particle_m - auv_m[:, i, None]
            np.minimum(dist2, delta.real**2 + delta.imag**2, out=dist2)
        dist_m = np.sqrt(dist2)
        if self.noise_m > 0:
            p_range = np.clip(0.5 + 0.4 * (self.range_m - dist_m) / self.noise_m, 0.0, 1.0)
        else:
            p_range = (dist_m <= self.range_m).astype(np.float32)
        return 1.0 - self.p_sweep * p_range

    def update(self, auv_m: np.ndarray, active: np.ndarray) -> None:
        """Negative information of the step just taken, for environments ``active`` [B].

        ``auv_m`` (complex [B, N]) are the AUVs' observed positions at step ``self.t``.
        """
        here = self.positions(self.t)  # [B, P]
        factor = self.miss_probability(here, auv_m) * self._inside(here)  # [B, P]
        self.weight = np.where(active[:, None], self.weight * factor, self.weight)
        self.history_m[active, np.minimum(self.t[active], self.max_steps)] = auv_m[active]
        self._mark_searched(auv_m, active)
        total = self.weight.sum(axis=1)  # [B], checked before any division
        empty = ~(total > 0.0)
        if empty.any():
            self._redraw(empty)
            total = self.weight.sum(axis=1)
        self.weight /= total[:, None]
        ess = 1.0 / np.einsum("bp,bp->b", self.weight, self.weight)  # [B]
        low = ess < 0.5 * self.num_particles
        if low.any():
            self._resample(low)

    def _mark_searched(self, auv_m: np.ndarray, active: np.ndarray) -> None:
        """Record, per ``cell_m`` cell of the map config, the last step an AUV's sonar disk
        touched it (its centre within range + half a cell of the observed position)."""
        g, c = self.grid_cells, self.cell_m
        cx = np.clip((auv_m.real // c).astype(np.int64), 0, g - 1)[..., None] + self.disk_dx
        cy = np.clip((auv_m.imag // c).astype(np.int64), 0, g - 1)[..., None] + self.disk_dy
        gap = (cx + 0.5) * c - auv_m.real[..., None] + 1j * ((cy + 0.5) * c - auv_m.imag[..., None])
        ok = (cx >= 0) & (cx < g) & (cy >= 0) & (cy < g) & active[:, None, None]  # [B, N, K]
        ok &= np.abs(gap) <= self.range_m + 0.5 * c
        env = np.broadcast_to(np.arange(self.num_envs)[:, None, None], cx.shape)
        stamp = np.broadcast_to(self.t[:, None, None], cx.shape)
        self.searched_step[env[ok], cy[ok] * g + cx[ok]] = stamp[ok]

    def _redraw(self, mask: np.ndarray) -> None:
        """Fresh belief for the zero-belief environments ``mask`` [B]: uniform over the cells not
        searched in the last ``map_memory_steps`` steps (all of D when every cell was)."""
        env = np.flatnonzero(mask)
        k, p, g = len(env), self.num_particles, self.grid_cells
        self.redraws[env] += 1
        fresh = self.t[env, None] - self.searched_step[env] >= self.memory_steps  # [K, G*G]
        fresh[~fresh.any(axis=1)] = True
        cum = np.cumsum(fresh, axis=1) / fresh.sum(axis=1, keepdims=True)
        cell = _batched_search(cum, self.rng.random((k, p)))  # [K, P]
        xy = np.stack([cell % g, cell // g], -1) * self.cell_m
        xy = np.minimum(xy + self.rng.uniform(0.0, self.cell_m, (k, p, 2)), self.area_m)
        self.window[env] = self.rng.integers(0, self.bank_size, (k, p))
        if self.rotate:
            self.rot[env] = np.exp(1j * self.rng.uniform(0.0, 2 * np.pi, (k, p)))
        self.origin_m[env] = 0.0
        drift_m = self.positions(self.t[env], env)  # [K, P]: drift so far from a zero origin
        self.origin_m[env] = xy[..., 0] + 1j * xy[..., 1] - drift_m
        self.weight[env] = 1.0 / p
        self._find_exits(env)

    def _resample(self, mask: np.ndarray) -> None:
        """Systematic resampling of environments ``mask`` [B], jitter, and fresh particles."""
        env = np.flatnonzero(mask)
        k, p = len(env), self.num_particles
        n_fresh = min(p - 1, round(self.fresh_fraction * p))
        n_copy = p - n_fresh
        idx = _systematic(self.weight[env], self.rng.random((k, 1)), n_copy)  # [K, C]
        rows = env[:, None]
        now = self.positions(self.t[env], env)[np.arange(k)[:, None], idx]  # [K, C]
        window = self.window[rows, idx]
        rot = self.rot[rows, idx]
        if self.rotate and self.rotation_jitter_rad > 0:
            rot = rot * np.exp(1j * self.rng.normal(0.0, self.rotation_jitter_rad, (k, n_copy)))
        jitter = self.rng.normal(0.0, self.jitter_m, (k, n_copy, 2))
        now = now + (jitter[..., 0] + 1j * jitter[..., 1])
        # Keep the copy's (jittered) position now: origin = now - rotated drift so far.
        drift = self._path(np.zeros_like(rot), rot, window, self.t[env])  # [K, C]
        origin = now - drift
        if n_fresh:
            f_origin, f_rot, f_window = self._fresh(env, n_fresh)
            origin = np.concatenate([origin, f_origin], axis=1)
            rot = np.concatenate([rot, f_rot], axis=1)
            window = np.concatenate([window, f_window], axis=1)
        self.origin_m[env] = origin
        self.rot[env] = rot
        self.window[env] = window
        self.weight[env] = 1.0 / p
        self._find_exits(env)

    def _fresh(self, env: np.ndarray, count: int) -> tuple[np.ndarray, ...]:
        """``count`` new particles per env of ``env`` [K] drawn from the posterior by importance
        sampling: proposals uniform in D now with prior drift, weighted by the prior's own
        condition (inside D at every past step, checked every ``exit_stride_steps``) and the miss
        likelihood of the last ``history_steps`` steps of the AUVs' observed positions.

        This is the prior-injection remedy for sample impoverishment (Thrun, Burgard & Fox,
        *Probabilistic Robotics*, 2005, §4.3.4 and §8.3.5): resampled copies of survivors cover
        an ever smaller part of the posterior, while these samples cover all of it.
        """
        k, m = len(env), 2 * count
        t = self.t[env]
        xy = self.rng.uniform(0.0, self.area_m, (k, m, 2))
        window = self.rng.integers(0, self.bank_size, (k, m))
        if self.rotate:
            rot = np.exp(1j * self.rng.uniform(0.0, 2 * np.pi, (k, m))).astype(np.complex64)
        else:
            rot = np.ones((k, m), dtype=np.complex64)
        origin = (xy[..., 0] + 1j * xy[..., 1]) - self._path(np.zeros_like(rot), rot, window, t)
        weight = np.ones((k, m))  # [K, M]
        for back in range(0, int(t.max()) + 1, self.exit_stride):
            step = np.maximum(t - back, 0)
            weight *= self._inside(self._path(origin, rot, window, step))
        weight *= self._inside(origin)
        for back in range(min(self.history_steps, int(t.max()))):
            step = t - back  # [K]
            used = step >= 1
            if not used.any():
                break
            seen = self.history_m[env, np.maximum(step, 0)]  # [K, N]
            miss = self.miss_probability(self._path(origin, rot, window, step), seen)
            weight *= np.where(used[:, None], miss, 1.0)
        total = weight.sum(axis=1, keepdims=True)  # [K, 1], checked before dividing
        weight = np.where(total > 0.0, weight, 1.0)
        pick = _systematic(
            weight / weight.sum(axis=1, keepdims=True), self.rng.random((k, 1)), count
        )
        rows = np.arange(k)[:, None]
        return origin[rows, pick].astype(np.complex64), rot[rows, pick], window[rows, pick]

    # ------------------------------------------------------------------ acting
    def act(self, observations: np.ndarray) -> np.ndarray:
        """Update the belief with this step's negative information, then steer: [B, N, 2]."""
        xy = observations[..., 0:2].astype(np.float64) * self.area_m  # [B, N, 2]
        auv_m = (xy[..., 0] + 1j * xy[..., 1]).astype(np.complex64)  # [B, N]
        self.update(auv_m, self.t > 0)
        actions = self.plan(xy)
        self.t += 1
        return actions

    def plan(self, auv_xy_m: np.ndarray) -> np.ndarray:
        """Greedy sequential heading choice, agent by agent: [B, N, 2] actions.

        ``auv_xy_m`` [B, N, 2] are the observed positions.
        """
        b, s = self.num_envs, self.num_seg
        nr, nb = self.radial_bins, self.bearing_bins
        sub = self.plan_index  # [Q] a fixed, evenly spread subset of the particles
        weight = self.weight[:, sub]  # [B, Q]
        steps = np.minimum(self.t[:, None] + self.seg_first, self.bank_len - 1)  # [B, S]
        start = self.window[:, sub] * self.bank_len  # [B, Q]
        disp = np.take(self.bank_m, start[:, :, None] + steps[:, None, :])  # [B, Q, S]
        future = self.origin_m[:, sub, None] + self.rot[:, sub, None] * disp  # [B, Q, S]
        deadline = self.exit_step[:, sub]  # [B, Q]
        alive = steps[:, None, :] < deadline[..., None]  # [B, Q, S]
        value = weight * np.exp(-self.urgency_per_step * (deadline - self.t[:, None]))
        mass = (value / np.maximum(value.sum(axis=1, keepdims=True), 1e-300))[..., None] * alive
        mass = mass.astype(np.float32)  # [B, Q, S]
        auv_m = (auv_xy_m[..., 0] + 1j * auv_xy_m[..., 1]).astype(np.complex64)  # [B, N]
        seg_row = (np.arange(s, dtype=np.int32) * nr)[None, None, :]  # [1, 1, S]

        first_m = auv_xy_m[:, :, None, :] + self.unit * self.move_m  # [B, N, H, 2]
        lo, hi = self.wall_margin_m, self.area_m - self.wall_margin_m
        allowed = ((first_m >= lo) & (first_m <= hi)).all(axis=3)  # [B, N, H]
        allowed |= ~allowed.any(axis=2, keepdims=True)  # never leave an AUV without a choice
        keep = np.arange(len(self.unit)) == self.heading[..., None]  # [B, N, H]
        p_seg = 1.0 - (1.0 - self.p_sweep) ** self.segment_steps  # detection in a segment
        claim = np.ones(mass.shape[:2], dtype=np.float32)  # [B, Q] earlier AUVs miss it
        choice = np.zeros((b, self.num_agents), dtype=np.int64)
        to_bin = np.float32(nb / (2 * np.pi))
        last_bin = len(self.ring_of) - 1
        for i in range(self.num_agents):
            rel = future - auv_m[:, i, None, None]  # [B, Q, S]
            dist_bins = np.sqrt(rel.real**2 + rel.imag**2) * np.float32(1.0 / self.bin_m)
            ring = self.ring_of[np.minimum(dist_bins.astype(np.int32), last_bin)]  # [B, Q, S]
            sector = (np.arctan2(rel.imag, rel.real) * to_bin + nb).astype(np.int32)
            sector -= nb * (sector >= nb)  # [B, Q, S] in [0, Phi)
            local = (seg_row + ring) * nb + sector  # [B, Q, S] row of the kernels
            rows = np.take(self.score_kernel, local.reshape(b, -1), axis=0)  # [B, Q * S, H]
            weighted = (mass * claim[..., None]).reshape(b, 1, -1)  # [B, 1, Q * S]
            score = np.matmul(weighted, rows)[:, 0]  # [B, H]
            score = score * (1.0 + self.persistence * keep[:, i])
            h = np.argmax(np.where(allowed[:, i], score, -1.0), axis=1)  # [B]
            choice[:, i] = h
            if i + 1 < self.num_agents:
                covered = self.cover_kernel[local, h[:, None, None]]  # [B, Q, S]
                claim = claim * np.prod(1.0 - p_seg * covered, axis=2)
        self.heading = choice
        return self._keep_inside(auv_xy_m, self.unit[choice])

    def _keep_inside(self, auv_xy_m: np.ndarray, direction: np.ndarray) -> np.ndarray:
        """Shorten each move so that the observed position stays ``wall_margin_m`` inside D."""
        lo, hi = self.wall_margin_m, self.area_m - self.wall_margin_m
        room_down = np.maximum(auv_xy_m - lo, 0.0)  # [B, N, 2]
        room_up = np.maximum(hi - auv_xy_m, 0.0)
        move = np.clip(direction * self.move_m, -room_down, room_up)
        return np.clip(move / self.move_m, -1.0, 1.0)


def _segment_distance(point_m: np.ndarray, a_m: np.ndarray, b_m: np.ndarray) -> np.ndarray:
    """Distance from points [C, 2] to the segment a-b, metres."""
    ab = b_m - a_m
    length2 = float(ab @ ab)
    u = np.zeros(len(point_m)) if length2 == 0 else np.clip((point_m - a_m) @ ab / length2, 0, 1)
    return np.hypot(*(point_m - (a_m + u[:, None] * ab)).T)


def _batched_search(cum: np.ndarray, u: np.ndarray) -> np.ndarray:
    """Row-wise ``searchsorted(cum[k], u[k], side="right")`` for [K, C] and [K, M], no loop.

    Rows of ``cum`` end at 1; adding the row number makes all rows one sorted array.
    """
    k, c = cum.shape
    row = np.arange(k)[:, None]
    flat = np.searchsorted((cum + row).ravel(), (u + row).ravel(), side="right")
    return np.clip(flat.reshape(u.shape) - row * c, 0, c - 1)


def _systematic(weight: np.ndarray, u0: np.ndarray, count: int) -> np.ndarray:
    """Systematic resampling (Kitagawa 1996): [K, count] indices into the rows of ``weight``
    [K, P] (rows sum to one), one uniform offset ``u0`` [K, 1] per row."""
    cum = np.cumsum(weight, axis=1)
    cum /= cum[:, -1:]
    return _batched_search(cum, (u0 + np.arange(count)) / count)
