"""Particle drift: a search case's targets are particles of its drift ensemble (docs/cases.md).

A case's ensemble (OpenDrift Leeway from the datum, :mod:`matsmi.cases.leeway`) is many equally
likely futures of the lost object. Each episode's target is one particle: it starts where the
ensemble puts that particle at the search start and follows its track
(:func:`matsmi.ocean.ensemble.world_tracks`), so an evaluation's ASSR is the plan's probability
of success against the ensemble.

Planning and evaluation never share a particle, as planning and evaluation episodes never share
an id in the other worlds (:data:`matsmi.sim.futures.PLANNING_EPISODE_OFFSET`): the ensemble is
split at random into an *evaluation pool* and a *planning pool* of about half each (a draw per
particle index, ``EPISODE`` stream, step :data:`POOL_STEP`, with the fixed key 0: the same split
for every seed). The split cannot follow the file's order: OpenDrift's Leeway gives elements
alternating jibing orientations (left and right of downwind), so the even and the odd
particles are the two crosswind lobes of the cloud, a few kilometres apart. Episode id i of seed
s takes the particle at ``i mod P`` of its pool in an order that depends on s alone
(``EPISODE`` stream, step :data:`ORDER_STEP`), so the episodes 0..P-1 of a seed are P distinct
particles and every policy meets the same ones.

With ``current_error`` (the measured-currents world in a case, docs/worlds-currents.md) the
case's currents file is the *forecast* the ensemble was drifted on, and each episode's truth
adds the error field of :mod:`matsmi.sim.current_error` to it. The target then leaves its
particle's track: during step t (from t - 1 to t) its displacement from the track grows by

    step_s * (forecast(x, t0) - forecast(x_track, t0) + e(x, t0; a(t)))

with ``x`` the target's position and ``x_track`` the particle's at step t - 1, ``t0`` the step's
start: the track's own step carries OpenDrift's leeway (the wind, the object's jibing,
OpenDrift's integration) and the forecast at the track, so the truth is the same object moved
by the true current at its true position. The error is evaluated at the step's start (Euler:
a step moves a target a few hundred metres, against an error correlation length of 10-15 km).
The forecast is the file read by :func:`matsmi.ocean.fields.read_current_field` and put in D's
frame exactly (:func:`case_forecast`); the case's wind is not perturbed.
"""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np

from matsmi.config import ScenarioConfig, utc_time
from matsmi.errors import ConfigError, DataError
from matsmi.sim import rng
from matsmi.sim.drift import DriftBase, error_model, forecast_at, true_current
from matsmi.sim.file_cache import per_file_version, read_field
from matsmi.sim.futures import PLANNING_EPISODE_OFFSET

ORDER_STEP = 3
"""``EPISODE`` stream step of the draws that order each pool (one column per particle)."""
POOL_STEP = 4
"""``EPISODE`` stream step of the draw that splits the ensemble into its two pools."""


def particle_tracks(config: ScenarioConfig, lead_steps: int = 0) -> np.ndarray:
    """[K, max_steps + 1, 2] float32 tracks of every particle of the scenario's ensemble from
    the search start; with ``lead_steps`` > 0, [K, lead_steps + 1, 2] those of the steps before
    it instead (the last is the search start). Read-only: computed once per process and file
    version for every world of the case."""
    path = config.drift.particles_path
    assert path is not None
    return _world_tracks(path, **track_settings(config, lead_steps))


def track_settings(config: ScenarioConfig, lead_steps: int = 0) -> dict:
    """The settings of :func:`matsmi.ocean.ensemble.world_tracks` that put the ensemble on the
    world's steps (:func:`particle_tracks`)."""
    from datetime import timedelta

    d, e = config.drift, config.env
    assert d.particles_center_lonlat is not None
    start = utc_time(d.particles_start_utc or "")
    assert start is not None  # guaranteed by DriftConfig
    return {
        "center_lonlat": tuple(d.particles_center_lonlat),
        "area_m": e.area_m,
        "start": start - timedelta(seconds=lead_steps * e.step_s),
        "step_s": e.step_s,
        "num_steps": lead_steps if lead_steps else e.max_steps,
    }


@per_file_version(maxsize=8)
def _world_tracks(path: str | Path, **settings) -> np.ndarray:
    """The ensemble itself (tens of MB) is not kept: only its tracks on the world's steps."""
    from matsmi.ocean.ensemble import read_ensemble, world_tracks

    return world_tracks(read_ensemble(path), **settings)


def split_pools(count: int) -> tuple[np.ndarray, np.ndarray]:
    """(evaluation, planning) particle indices of an ensemble of ``count`` (module docstring)."""
    u = rng.uniform(0, np.array([0]), rng.EPISODE, POOL_STEP, count)[0]  # [count]
    index = np.arange(count)
    return index[u < 0.5], index[u >= 0.5]


def planning_pool_size(config: ScenarioConfig) -> int:
    """How many particles the planning pool of the scenario's ensemble holds."""
    from matsmi.ocean import cf

    assert config.drift.particles_path is not None
    with cf.open_dataset(Path(config.drift.particles_path)) as ds:
        return len(split_pools(int(ds.sizes.get("trajectory", 0)))[1])


def case_forecast(config: ScenarioConfig):
    """A case's currents file in D's frame (a :class:`matsmi.ocean.fields.CurrentField`): the
    forecast of ``current_error``.

    Both frames are equirectangular tangent planes (:mod:`matsmi.ocean.projection`): D's about
    ``particles_center_lonlat`` (shifted by half a side), the field's about its own reference
    point. So east in one is ``cos(lat_field) / cos(lat_D)`` times east in the other plus a
    constant, north is north plus a constant, and the field's regular axes map to regular axes
    of D's frame: the forecast is interpolated in D's frame with no approximation beyond the
    planes'. Velocities are m/s east and north in both. Times: the field's seconds since its
    first frame, shifted to the search start (step 0); times outside the file hold its first or
    last frame (a single map is persistence, as the drift ensemble used it). The axes keep the
    file's cells, which its error maps are on (:func:`matsmi.sim.drift.error_model`)."""
    from matsmi.ocean.fields import CurrentField
    from matsmi.ocean.projection import lonlat_to_local_m

    d, e = config.drift, config.env
    assert d.field_path is not None and d.particles_center_lonlat is not None
    field = read_field(d.field_file(), **d.field_options())
    ref = field.provenance.get("reference_lonlat_deg")
    if ref is None:
        raise DataError(
            f"{d.field_path}: the currents file has projected x/y coordinates, not "
            "longitude and latitude, so it cannot be placed in the case's frame"
        )
    lon_c, lat_c = d.particles_center_lonlat
    center_m = lonlat_to_local_m(lon_c, lat_c, ref[0], ref[1])  # D's centre, field frame
    east_scale = math.cos(math.radians(ref[1])) / math.cos(math.radians(lat_c))
    half = e.area_m / 2.0
    x_m = (field.x_m - center_m[0]) / east_scale + half  # [X] in D's frame
    y_m = field.y_m - center_m[1] + half  # [Y]
    start = utc_time(d.particles_start_utc or "")
    first = utc_time(field.provenance["time_start_utc"])
    assert start is not None and first is not None
    time_s = field.time_s - (start - first).total_seconds()  # [T] from the search start
    return CurrentField(x_m, y_m, time_s, field.u_mps, field.v_mps, field.valid, {})


LEAD_AHEAD = 64
"""Episodes past the highest one asked for whose leads :meth:`ParticleDrift._lead_of` runs in
the same batch (the next episodes to start, in an evaluation)."""
LEAD_KEPT = 8192
"""Leads kept at most before the store starts afresh (about 1 kB each)."""


class ParticleDrift(DriftBase):
    """Each episode's target follows one particle of the case's ensemble (with
    ``current_error``: displaced from it by the episode's error field, module docstring)."""

    uniform_current = False
    STATE = ("particle",)
    scale = 1.0  # the ensemble drifts at its own speed: currents in the file's m/s

    def __init__(
        self, config: ScenarioConfig, num_envs: int, seed: int, tracks: np.ndarray | None = None
    ) -> None:
        if config.env.auv_in_current:
            raise ConfigError(
                "auv_in_current=true is not allowed with drift=particles: a particle track "
                "gives the target's path, not the current at the AUVs; leave it false"
            )
        self.tracks_m = particle_tracks(config) if tracks is None else tracks  # [K, T+1, 2]
        k = len(self.tracks_m)
        self.pools = split_pools(k)  # evaluation, planning
        if min(len(pool) for pool in self.pools) == 0:
            raise ConfigError(
                f"the drift ensemble holds {k} particle(s), too few to split into an evaluation "
                "and a planning pool: drift more particles"
            )
        self.seed = seed
        self._orders: dict[int, tuple[np.ndarray, np.ndarray]] = {}
        self._last = self.tracks_m.shape[1] - 1
        self.particle = np.zeros(num_envs, dtype=np.int64)  # [B] the running episodes' particles
        self.step_s = config.env.step_s
        self.forecast_field = None  # the case's currents in D's frame (current_error)
        self.error = None
        self.coeffs = None  # [B, M, 2] each running episode's a(t)
        self.displacement_m = None  # [B, 2] each target's displacement from its particle's track
        self.lead_displacement_m = None  # [B, 2] the part of it from before the search start
        self.lead_steps = 0
        self._leads: dict[tuple[int, int], tuple[np.ndarray, np.ndarray]] = {}
        # (seed, episode id) -> (its lead's displacement [2], its a(0) [M, 2])
        if config.drift.current_error:
            self.forecast_field = case_forecast(config)
            f = self.forecast_field
            self.error = error_model(config, f.x_m, f.y_m, 1.0)
            self.coeffs = np.zeros((num_envs, self.error.num_features, 2))
            self.displacement_m = np.zeros((num_envs, 2))
            self.lead_displacement_m = np.zeros((num_envs, 2))
            self.STATE = ("particle", "coeffs", "displacement_m", "lead_displacement_m")
            self.lead_steps = round(config.drift.current_error_lead_s / self.step_s)
            if self.lead_steps:
                self.lead_tracks_m = particle_tracks(config, self.lead_steps)  # [K, L + 1, 2]

    def _order(self) -> tuple[np.ndarray, np.ndarray]:
        """Both pools in the seed's order (computed once per seed)."""
        if self.seed not in self._orders:
            draws = rng.uniform(
                self.seed, np.array([0]), rng.EPISODE, ORDER_STEP, len(self.tracks_m)
            )
            self._orders[self.seed] = tuple(pool[np.argsort(draws[0, pool])] for pool in self.pools)
        return self._orders[self.seed]

    def particles_of(self, episode_ids: np.ndarray) -> np.ndarray:
        """[K] the particle index each episode's target follows."""
        ids = np.asarray(episode_ids, dtype=np.int64)
        evaluation, planning = self._order()
        plan = ids >= PLANNING_EPISODE_OFFSET
        out = evaluation[ids % len(evaluation)]
        out[plan] = planning[(ids[plan] - PLANNING_EPISODE_OFFSET) % len(planning)]
        return out

    def target_starts(self, episode_ids: np.ndarray, area_m: float) -> np.ndarray:
        start = self.tracks_m[self.particles_of(episode_ids), 0].astype(np.float64)
        if self.lead_steps:
            start = start + self._lead_of(episode_ids)[1]
        return start

    def _lead_of(self, episode_ids: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """(ids, displacement [K, 2], a(0) [K, M, 2]) of episodes ``episode_ids`` [K]: the
        error's work over the ``lead_steps`` steps before the search start, kept for the
        episodes :meth:`target_starts` and :meth:`reset` are called with in turn.

        The AR(1) runs forward from ``a(-L)`` (``error.initial``: N(0, I)) with innovations of
        stream :data:`matsmi.sim.rng.CURRENT_LEAD`, step j for step -L + j, and its end is the
        episode's a(0), N(0, I) like every a(t): the filter's prior at the search start is
        unchanged, and the lead's displacement is a function of (seed, episode id). Each lead
        step moves the target as the steps after the start do (module docstring), along the
        particle's track from the end of the loss window.

        Episodes start a few at a time as others end, and a lead's hundreds of steps cost about
        as much for one episode as for many, so the leads of the :data:`LEAD_AHEAD` episodes
        after the highest one asked for are run in the same batch and kept (every row of the
        batch is computed on its own: an episode's lead does not depend on its batch)."""
        ids = np.asarray(episode_ids, dtype=np.int64)
        missing = np.array(
            [i for i in ids.tolist() if (self.seed, i) not in self._leads], dtype=np.int64
        )
        if missing.size:
            if len(self._leads) > LEAD_KEPT:
                self._leads.clear()
            ahead = np.arange(missing.max() + 1, missing.max() + 1 + LEAD_AHEAD)
            ahead = ahead[[(self.seed, i) not in self._leads for i in ahead.tolist()]]
            batch = np.unique(np.concatenate([missing, ahead]))
            moved, coeffs = self._run_leads(batch)
            for i, m, c in zip(batch.tolist(), moved, coeffs, strict=True):
                self._leads[(self.seed, i)] = (m, c)
        kept = [self._leads[(self.seed, i)] for i in ids.tolist()]
        moved = np.array([m for m, _ in kept]).reshape(len(ids), 2)
        coeffs = np.array([c for _, c in kept]).reshape(len(ids), self.error.num_features, 2)
        return ids, moved, coeffs

    def _run_leads(self, ids: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """(displacement [K, 2], a(0) [K, M, 2]) of the leads of episodes ``ids`` [K]."""
        member = self.particles_of(ids)
        coeffs = self.error.initial(self.seed, ids)  # a(-L)
        moved = np.zeros((len(ids), 2))
        for j in range(1, self.lead_steps + 1):  # the step from -L + j - 1 to -L + j
            coeffs = self.error.advance(coeffs, self.seed, ids, j, rng.CURRENT_LEAD)
            t0 = np.full(len(ids), (j - 1 - self.lead_steps) * self.step_s)
            moved = self._displaced(self.lead_tracks_m[member, j - 1], moved, coeffs, t0)
        return moved, coeffs

    def reset(self, env: np.ndarray, episode_ids: np.ndarray, start_m: np.ndarray) -> None:
        self.particle[env] = self.particles_of(episode_ids)
        if self.error is None:
            return
        if self.lead_steps:
            _, moved, coeffs = self._lead_of(episode_ids)
            self.coeffs[env] = coeffs
            self.displacement_m[env] = moved
            self.lead_displacement_m[env] = moved
            return
        self.coeffs[env] = self.error.initial(self.seed, episode_ids)
        self.displacement_m[env] = 0.0

    def _displaced(
        self, track_m: np.ndarray, moved_m: np.ndarray, coeffs: np.ndarray, t0_s: np.ndarray
    ) -> np.ndarray:
        """[K, 2] the displacements ``moved_m`` [K, 2] from the tracks, whose positions at a
        step's start are ``track_m`` [K, 2], after that step (starting at ``t0_s`` [K], the
        error ``coeffs`` [K, M, 2] its a(t)): the forecast's shear between the target and its
        track plus the error at the target, times ``step_s`` (module docstring)."""
        before = track_m.astype(np.float64)
        pos = before + moved_m  # [K, 2] the targets at the step's start
        shear = self.forecast_current(pos, t0_s) - self.forecast_current(before, t0_s)
        error = self.error.field_error(coeffs, pos[:, None])[:, 0]  # [K, 2]
        return moved_m + self.step_s * (shear + error)

    def forecast_current(self, pos_m: np.ndarray, time_s: np.ndarray) -> np.ndarray:
        """``current_error``: the case's forecast current, m/s [..., 2], at positions [..., 2]
        and times [...] (seconds from the search start)."""
        return forecast_at(self.forecast_field, pos_m, time_s)

    def current(self, pos_m: np.ndarray, time_s: np.ndarray, env=slice(None)) -> np.ndarray:
        """``current_error``: the true water current (forecast + the running episodes' error),
        m/s [B', ..., 2], at positions [B', ..., 2] of environments ``env`` (all by default)."""
        return true_current(self, pos_m, time_s, env)

    def carried_mps(self, episode_ids: np.ndarray, steps: np.ndarray) -> np.ndarray:
        """[K, P, 2] m/s what moves the targets of episodes ``episode_ids`` [P] during steps
        ``steps`` [K] (from step k to k + 1) besides the current at their own positions: each
        particle's track step minus the forecast at the track (the object's leeway, module
        docstring). A target at x then moves by ``forecast(x) + error(x) + carried`` times
        ``step_s``."""
        members = self.particles_of(episode_ids)  # [P]
        k0 = np.clip(steps, 0, self._last - 1)[:, None]  # [K, 1]
        here = self.tracks_m[members[None, :], k0].astype(np.float64)  # [K, P, 2]
        ahead = self.tracks_m[members[None, :], k0 + 1].astype(np.float64)
        time_s = np.broadcast_to((k0 * self.step_s).astype(np.float64), here.shape[:2])
        return (ahead - here) / self.step_s - self.forecast_current(here, time_s)

    def forecast_tracks_m(self, episode_ids: np.ndarray) -> np.ndarray:
        """[K, T + 1, 2] the tracks of episodes ``episode_ids`` [K]' particles: where the
        forecast and the leeway carry each target, step by step from the search start."""
        return self.tracks_m[self.particles_of(episode_ids)].astype(np.float64)

    def lead_weights(self, episode_ids: np.ndarray) -> np.ndarray | None:
        """[M, 2] the lead's expected displacement of the centre of episodes ``episode_ids``
        [K]' targets per unit of a(0), component by component (None without a lead):
        ``d_c = step_s sum_j rho^(L - j) s_c(x_j) phi(x_j) . a_c(0)`` along the mean lead track
        x_j of their particles (the AR(1) run backwards, ``E[a(-i) | a(0)] = rho^i a(0)``; the
        forecast's shear between a target and its track left out)."""
        if not self.lead_steps:
            return None
        lead, model = self.lead_steps, self.error
        members = self.particles_of(episode_ids)
        centre = self.lead_tracks_m[members, :-1].astype(np.float64).mean(axis=0)  # [L, 2]
        decay = model.rho ** (lead - 1 - np.arange(lead))  # [L]: rho^(L - j), j = 1..L
        phi = model.features(centre).astype(np.float64)  # [L, M]
        return self.step_s * np.einsum("l,lm,lc->mc", decay, phi, model.std_at(centre))

    def step(self, t_next: np.ndarray, target_m: np.ndarray, episode_ids: np.ndarray) -> np.ndarray:
        step = np.minimum(t_next, self._last)
        track = self.tracks_m[self.particle, step].astype(np.float64)  # [B, 2]
        if self.error is None:
            return track
        self.coeffs = self.error.advance(self.coeffs, self.seed, episode_ids, t_next)
        before = self.tracks_m[self.particle, np.minimum(t_next - 1, self._last)]
        t0 = (t_next - 1) * self.step_s
        self.displacement_m = self._displaced(before, self.displacement_m, self.coeffs, t0)
        return track + self.displacement_m
