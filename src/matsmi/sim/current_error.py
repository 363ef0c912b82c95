"""The measured-currents world: a forecast that is not the truth, and a filter that learns the
truth from the AUVs' current measurements (docs/worlds-currents.md).

The model. With ``current_error`` the current field of ``drift=field`` is a forecast; the
truth of an episode is, per component c (east, north),

    u_true_c(x, t) = u_forecast_c(x, t) + e_c(x, t),   e_c(x, t) = s_c(x) * phi(x) @ a_c(t)

- ``phi(x)`` [M], M = 2K: random Fourier features of a Gaussian (squared-exponential)
  covariance of correlation length L (Rahimi and Recht 2007, "Random features for large-scale
  kernel machines"): ``phi(x) = [cos(w_k . x), sin(w_k . x)]_k / sqrt(K)`` with ``w_k ~ N(0,
  I / L^2)``. The cosine-sine pair makes ``phi(x) . phi(x) = 1`` at every x, so the error's std
  at x is exactly ``s_c(x)``, and its correlation between x and x' is ``mean_k cos(w_k . (x -
  x'))``, which tends to ``exp(-|x - x'|^2 / (2 L^2))`` as K grows. The K wavevectors are one
  fixed draw (:data:`matsmi.sim.rng.WAVES`, seed 0, episode id 0), the same for every world,
  seed and episode: the error is linear in a, and the model the planners know is the world's.
- ``s_c(x)``: the std map of the error, from the field file's own error maps where it has them
  (:func:`file_error_std_mps`), else the constant ``current_error_std_mps``.
- ``a(t)`` [M, 2]: per episode, ``a(0) ~ N(0, I)``, ``a(t) = rho a(t - 1) + sqrt(1 - rho^2)
  xi(t)`` with ``rho = exp(-step_s / tau)``: N(0, I) at every step, forgetting over ``tau``.
  Draws: :data:`matsmi.sim.rng.CURRENT`, step 0 for a(0), step t for xi(t), 2M columns,
  Box-Muller in float32 (``rng.normal(..., dtype=np.float32)``: 2M draws a step are the
  measured-currents world's largest cost); the coefficients themselves are float64.

Timing: during step t (from t - 1 to t) the target drifts with ``a(t)``; the measurement taken
at the end of step t is of ``a(t)`` too, and the one at the episode's start of ``a(0)``. So a
planner's filter runs: reset, update (t = 0); then each step predict, update.

Scaling: ``drift=field`` scales the field so its mean speed is ``target_speed``
(:class:`matsmi.sim.drift.FieldDrift`, factor ``scale``); the error std and the measurement
noise are multiplied by the same factor, so the error relative to the forecast is the data's.

Everything here is batched over environments (a leading [B]); no loop runs over environments,
agents or particles.
"""

from __future__ import annotations

import math
import re
from pathlib import Path

import numpy as np

from matsmi.errors import DataError
from matsmi.sim import rng
from matsmi.sim.futures import planning_episode_ids

SIGNAL_VARIANCE = re.compile(r"signal variance", re.IGNORECASE)
"""How a HFRProgs optimal-interpolation file names the signal variance its normalised error
maps are relative to (MARACOOS: ``processing_parameters.parameter6``, 420 cm2 s-2)."""
VARIANCE_UNITS = {"cm2 s-2": 1e-4, "m2 s-2": 1.0}
"""Units of a stated signal variance, with the factor to m^2/s^2."""


def wave_vectors(num_waves: int, length_m: float) -> np.ndarray:
    """[K, 2] wavevectors, rad/m, of the error field's features: ``N(0, I / L^2)``, one fixed
    draw (stream WAVES, seed 0, episode id 0) shared by every world and episode."""
    z = rng.normal(0, np.zeros(1, dtype=np.int64), rng.WAVES, 0, 2 * num_waves)  # [1, 2K]
    return z.reshape(num_waves, 2) / length_m


def _grid_index(value: np.ndarray, axis: np.ndarray) -> np.ndarray:
    """Fractional index of ``value`` on a regular ascending axis, clamped to its ends."""
    if len(axis) == 1:
        return np.zeros_like(value)
    return np.clip((value - axis[0]) / (axis[1] - axis[0]), 0.0, len(axis) - 1.0)


def _bilinear(grid: np.ndarray, fy: np.ndarray, fx: np.ndarray) -> np.ndarray:
    """grid [C, Y, X] at fractional indices fy, fx [...] -> [..., C]."""
    y0 = np.minimum(fy.astype(np.int64), grid.shape[1] - 1)
    x0 = np.minimum(fx.astype(np.int64), grid.shape[2] - 1)
    y1 = np.minimum(y0 + 1, grid.shape[1] - 1)
    x1 = np.minimum(x0 + 1, grid.shape[2] - 1)
    wy, wx = (fy - y0)[..., None], (fx - x0)[..., None]
    cells = np.moveaxis(grid, 0, -1)  # [Y, X, C]
    low = (1 - wx) * cells[y0, x0] + wx * cells[y0, x1]
    high = (1 - wx) * cells[y1, x0] + wx * cells[y1, x1]
    return (1 - wy) * low + wy * high


class CurrentErrorModel:
    """The error field e(x; a) of one scenario (module docstring): its features, its std map
    and the per-episode AR(1) draws of its coefficients."""

    def __init__(
        self,
        *,
        std_mps: np.ndarray,
        x_m: np.ndarray,
        y_m: np.ndarray,
        offset_m: np.ndarray,
        length_m: float,
        tau_s: float,
        step_s: float,
        num_waves: int,
    ) -> None:
        """``std_mps`` [2, Y, X]: the error std per component (east, north), m/s, already
        scaled like the field, on the field's grid ``x_m`` [X], ``y_m`` [Y] (a single cell
        for a constant); ``offset_m`` [2] takes D's frame to the field's."""
        self.std_mps = np.asarray(std_mps, dtype=np.float64)  # [2, Y, X]
        self.x_m = np.asarray(x_m, dtype=np.float64)
        self.y_m = np.asarray(y_m, dtype=np.float64)
        self.offset_m = np.asarray(offset_m, dtype=np.float64)  # [2]
        self.length_m = float(length_m)
        self.tau_s = float(tau_s)
        self.rho = math.exp(-step_s / tau_s)
        self.num_waves = int(num_waves)
        self.num_features = 2 * self.num_waves
        self.waves_per_m = wave_vectors(self.num_waves, self.length_m)  # [K, 2]
        self._innovation = math.sqrt(1.0 - self.rho**2)

    def features(self, pos_m: np.ndarray) -> np.ndarray:
        """phi at positions [..., 2] (metres in D's frame) -> [..., M] float32, unit length.

        The phases are formed in float64 and their cosines and sines taken in float32: numpy's
        float64 trigonometry is about 15 times slower here (benchmarks: 4.5 against 0.3 ms
        for 1 024 environments x 4 AUVs x 32 waves), and float32's relative 1e-7 (at most
        2e-6 rad on phases of tens of radians) is far below any current an AUV measures."""
        phase = ((pos_m + self.offset_m) @ self.waves_per_m.T).astype(np.float32)  # [..., K]
        k = self.num_waves
        out = np.empty((*phase.shape[:-1], 2 * k), dtype=np.float32)
        np.cos(phase, out=out[..., :k])
        np.sin(phase, out=out[..., k:])
        out *= np.float32(1.0 / math.sqrt(k))
        return out

    def std_at(self, pos_m: np.ndarray) -> np.ndarray:
        """s(x) at positions [..., 2] in D's frame -> [..., 2] m/s (east, north)."""
        p = pos_m + self.offset_m
        return _bilinear(
            self.std_mps, _grid_index(p[..., 1], self.y_m), _grid_index(p[..., 0], self.x_m)
        )

    def error_at(self, coeffs: np.ndarray, pos_m: np.ndarray) -> np.ndarray:
        """e(x; a) [..., 2] m/s for coefficients ``coeffs`` [..., M, 2] at positions ``pos_m``
        [..., 2]; the leading axes broadcast: [B, M, 2] at [B, 2], [B, 1, M, 2] (one field per
        environment) or [B, P, M, 2] or [P, M, 2] (one per particle) at [B, P, 2]."""
        phi = self.features(pos_m)[..., None, :]  # [..., 1, M]
        return self.std_at(pos_m) * (phi @ coeffs)[..., 0, :]

    def field_error(self, coeffs: np.ndarray, pos_m: np.ndarray) -> np.ndarray:
        """e(x; a_b) [B, P, 2] m/s of each environment's one field, coefficients ``coeffs``
        [B, M, 2], at its points ``pos_m`` [B, P, 2]: :meth:`error_at` as one batched matrix
        product (the world's hot path: the AUVs' measurements)."""
        return self.std_at(pos_m) * (self.features(pos_m) @ coeffs)

    def initial(self, seed: int, episode_ids: np.ndarray) -> np.ndarray:
        """a(0) [K, M, 2] of episodes ``episode_ids`` [K]: N(0, I)."""
        z = rng.normal(seed, episode_ids, rng.CURRENT, 0, 2 * self.num_features, np.float32)
        return z.reshape(len(episode_ids), self.num_features, 2).astype(np.float64)

    def advance(
        self,
        coeffs: np.ndarray,
        seed: int,
        episode_ids: np.ndarray,
        t: np.ndarray | int,
        stream: int = rng.CURRENT,
    ) -> np.ndarray:
        """a(t) [B, M, 2] from a(t - 1) ``coeffs`` [B, M, 2] of episodes ``episode_ids`` [B]
        at steps ``t`` [B]: the AR(1) step, its innovations drawn from ``stream`` (a search
        case's steps before the search start draw theirs from ``CURRENT_LEAD``)."""
        xi = rng.normal(seed, episode_ids, stream, t, 2 * self.num_features, np.float32)
        return self.rho * coeffs + self._innovation * xi.reshape(coeffs.shape)


def _signal_variance_m2ps2(ds, path: Path) -> float:
    """The signal variance a file's normalised error maps are relative to, m^2/s^2, from the
    attribute pair ``parameterN`` / ``parameterN_description`` an HFRProgs file states it in."""
    for var in ds.variables.values():
        for key, text in var.attrs.items():
            if not (isinstance(text, str) and key.endswith("_description")):
                continue
            if not SIGNAL_VARIANCE.search(text):
                continue
            value = var.attrs.get(key[: -len("_description")])
            unit = re.search(r"\(([^)]*)\)", text)
            factor = VARIANCE_UNITS.get(unit.group(1).strip()) if unit else None
            if value is not None and factor is not None:
                return float(value) * factor
    raise DataError(
        f"{path.name}: its error maps are normalised, but it states no signal variance "
        "('Signal variance ... (cm2 s-2)'): give current_error_std_mps"
    )


def _on_field_grid(da, field, path: Path) -> np.ndarray:
    """A 2-D map of the file as the field's [Y, X] cells (ascending lat/y, lon/x), the mean over
    its other axes (time, the surface level)."""
    lon, lat = field.provenance["components"]["u"]["coordinates"]
    if lon not in da.coords or lat not in da.coords or da[lon].ndim != 1 or da[lat].ndim != 1:
        raise DataError(
            f"{path.name}: error map {da.name!r} is not on the field's regular {lon}/{lat} "
            "grid: give current_error_std_mps"
        )
    ydim, xdim = da[lat].dims[0], da[lon].dims[0]
    others = [d for d in da.dims if d not in (ydim, xdim)]
    values = da.mean(dim=others, skipna=True) if others else da
    values = values.sortby(lat).sortby(lon).transpose(ydim, xdim)
    out = np.asarray(values.values, dtype=np.float64)
    if out.shape != field.u_mps.shape[1:]:
        raise DataError(
            f"{path.name}: error map {da.name!r} has {out.shape} cells, the field "
            f"{field.u_mps.shape[1:]}: give current_error_std_mps"
        )
    return out


def file_error_std_mps(path: str | Path, field) -> np.ndarray:
    """[2, Y, X] error std (east, north), m/s, from a field file's own error maps.

    An HFRProgs optimal-interpolation file (MARACOOS; Kim et al. 2008, doi:10.1029/2007JC004244)
    carries ``u_err``/``v_err``, the normalised mapping error ``<(u_hat - u)^2> / <u^2>``
    relative to a stated signal variance (MARACOOS: 420 cm2 s-2): the std is ``sqrt(err *
    variance)``. Where the radar measured nothing the map is NaN; there the optimal
    interpolation knows nothing and its error is the whole signal variance (normalised error
    1), which is what such cells get. Only a field read on its native regular grid has cells
    to match the maps to."""
    from matsmi.ocean import cf

    path = Path(path)
    names = field.provenance["variables"]
    maps = []
    with cf.open_dataset(path) as ds:
        wanted = [f"{names[c]}_err" for c in ("u", "v")]
        missing = [name for name in wanted if name not in ds.variables]
        if missing:
            raise DataError(
                f"{path.name}: no error maps {', '.join(missing)} (the current_error std comes "
                "from the file's own u_err/v_err): give current_error_std_mps"
            )
        if not str(field.provenance["grid"]["method"]).startswith("native"):
            raise DataError(
                f"{path.name}: the field was regridded, so its error maps have no cells to "
                "match: give current_error_std_mps"
            )
        for name in wanted:
            if str(ds[name].attrs.get("units", "")) != "1":
                raise DataError(
                    f"{path.name}: error map {name!r} has units {ds[name].attrs.get('units')!r}, "
                    "not a normalised error ('1'): give current_error_std_mps"
                )
            maps.append(_on_field_grid(ds[name], field, path))
        variance = _signal_variance_m2ps2(ds, path)
    normalised = np.stack(maps)  # [2, Y, X]
    normalised = np.where(np.isfinite(normalised), np.clip(normalised, 0.0, 1.0), 1.0)
    return np.sqrt(normalised * variance)


class CurrentErrorFilter:
    """Exact Kalman filter over each environment's error coefficients a, from the AUVs'
    current measurements (what a planner may know: the forecast, the error model, the
    measurements; never the episode's a).

    The components are independent a priori and measured with independent noise, but their
    std maps differ (MARACOOS ``u_err`` != ``v_err``), so each keeps its own covariance:
    ``mean`` [B, M, 2], ``cov`` [B, 2, M, M] (component first). Measurement of component c at
    x: ``y_c = forecast_c(x) + s_c(x) phi(x) . a_c + n``, ``n ~ N(0, noise_mps^2)``.
    """

    def __init__(self, drift, num_envs: int, noise_mps: float) -> None:
        """``drift``: a :class:`matsmi.sim.drift.FieldDrift` with ``current_error`` (its
        ``error`` model and ``forecast_current``); ``noise_mps`` > 0: the measurement noise std
        in the world's (scaled) units, ``World.current_noise_mps``."""
        if drift.error is None:
            raise ValueError("the drift has no current_error model to filter")
        if not noise_mps > 0.0:
            raise ValueError(f"noise_mps={noise_mps!r}: the filter needs a noise std > 0 m/s")
        self.drift = drift
        self.model: CurrentErrorModel = drift.error
        self.noise_mps = float(noise_mps)
        m = self.model.num_features
        self.mean = np.zeros((num_envs, m, 2))  # [B, M, 2]
        self.cov = np.broadcast_to(np.eye(m), (num_envs, 2, m, m)).copy()  # [B, 2, M, M]
        self._eye = np.eye(m)

    @classmethod
    def for_world(cls, world) -> CurrentErrorFilter:
        """The filter of a world's scenario and measurement noise."""
        return cls(world.drift, world.num_envs, world.current_noise_mps)

    def reset(self, env: np.ndarray) -> None:
        """The prior N(0, I) in environments ``env`` [K] (an episode starts)."""
        self.mean[env] = 0.0
        self.cov[env] = self._eye

    def _diagonal(self) -> np.ndarray:
        """[B, 2, M] a writable view of the covariances' diagonals."""
        m = self.model.num_features
        return self.cov.reshape(*self.cov.shape[:2], m * m)[..., :: m + 1]

    def predict(self, env: np.ndarray | None = None) -> None:
        """One AR(1) step: a(t - 1) -> a(t), in place, in environments ``env`` [K] (all by
        default)."""
        rho = self.model.rho
        if env is not None:
            self.mean[env] *= rho
            self.cov[env] = rho**2 * self.cov[env] + (1.0 - rho**2) * self._eye
            return
        self.mean *= rho
        self.cov *= rho**2
        self._diagonal()[...] += 1.0 - rho**2

    def update(
        self,
        pos_m: np.ndarray,
        measured_mps: np.ndarray,
        time_s: np.ndarray,
        env: np.ndarray | None = None,
    ) -> None:
        """Condition on measurements ``measured_mps`` [B, N, 2] (east, north, m/s) taken at
        positions ``pos_m`` [B, N, 2] at times ``time_s`` [B] (the world's
        ``current_measured_mps`` at its true ``pos_m``, time ``t * step_s``); with ``env``
        [K], the measurements [K, n, 2] are of those environments only (any n >= 1: one
        measurement at a time is the same update, the noises being independent)."""
        if env is not None:
            if not len(env):
                return
            mean, cov = self.mean, self.cov
            self.mean, self.cov = mean[env], cov[env]
            try:
                self.update(pos_m, measured_mps, time_s)
                mean[env], cov[env] = self.mean, self.cov
            finally:
                self.mean, self.cov = mean, cov
            return
        time = np.broadcast_to(np.asarray(time_s, dtype=np.float64)[:, None], pos_m.shape[:2])
        innovation = measured_mps - self.drift.forecast_current(pos_m, time)  # [B, N, 2]
        phi = self.model.features(pos_m)  # [B, N, M]
        std = self.model.std_at(pos_m)  # [B, N, 2]
        h = np.moveaxis(std, -1, 1)[..., None] * phi[:, None]  # [B, 2, N, M]
        p_ht = self.cov @ np.swapaxes(h, -1, -2)  # [B, 2, M, N]
        s = h @ p_ht + self.noise_mps**2 * np.eye(h.shape[2])  # [B, 2, N, N]
        gain = np.swapaxes(np.linalg.solve(s, np.swapaxes(p_ht, -1, -2)), -1, -2)  # [B,2,M,N]
        mean = np.moveaxis(self.mean, -1, 1)  # [B, 2, M]
        residual = np.moveaxis(innovation, -1, 1) - np.einsum("bcnm,bcm->bcn", h, mean)
        mean = mean + np.einsum("bcmn,bcn->bcm", gain, residual)
        self.mean = np.moveaxis(mean, 1, -1)
        # P - K H P = P - K (P H^T)^T, in place; symmetric up to rounding (a symmetrising pass
        # costs as much again and the posterior tests hold without it)
        self.cov -= gain @ np.swapaxes(p_ht, -1, -2)

    def current_mean(
        self, pos_m: np.ndarray, time_s: np.ndarray, env: np.ndarray | slice = slice(None)
    ) -> np.ndarray:
        """The posterior mean current (forecast + the error's mean, no leeway) [K, P, 2] m/s
        at points ``pos_m`` [K, P, 2] of environments ``env`` at times ``time_s`` [K]: one
        matrix product per environment, no covariance (the world's belief moves by it,
        :mod:`matsmi.sim.current_belief`)."""
        time = np.broadcast_to(np.asarray(time_s, dtype=np.float64)[:, None], pos_m.shape[:2])
        mean = self.model.features(pos_m) @ self.mean[env].astype(np.float32)  # [K, P, 2]
        return self.drift.forecast_current(pos_m, time) + self.model.std_at(pos_m) * mean

    def error_mean_std(self, pos_m: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """The posterior error at points ``pos_m`` [B, P, 2]: mean and std, each [B, P, 2]
        m/s (per component; add :meth:`FieldDrift.forecast_current` for the current)."""
        phi = self.model.features(pos_m)  # [B, P, M]
        std = self.model.std_at(pos_m)  # [B, P, 2]
        mean = std * np.einsum("bpm,bmc->bpc", phi, self.mean)
        var = np.einsum("bpm,bcmn,bpn->bpc", phi, self.cov, phi)
        return mean, std * np.sqrt(np.maximum(var, 0.0))

    def current_mean_std(
        self, pos_m: np.ndarray, time_s: np.ndarray
    ) -> tuple[np.ndarray, np.ndarray]:
        """The posterior current at points ``pos_m`` [B, P, 2] at times ``time_s`` [B]: the
        forecast plus the error's posterior mean, and the error's std, each [B, P, 2] m/s (no
        leeway: add ``drift.carried_mps`` for the target's drift)."""
        time = np.broadcast_to(np.asarray(time_s, dtype=np.float64)[:, None], pos_m.shape[:2])
        mean, std = self.error_mean_std(pos_m)
        return self.drift.forecast_current(pos_m, time) + mean, std

    def sample_coeffs(self, normal: np.ndarray) -> np.ndarray:
        """Posterior coefficient samples [B, P, M, 2] from standard normal draws [B, P, M, 2]
        (the caller's, from its own rng stream): mean + chol(cov) z per component."""
        m = self.model.num_features
        chol = np.linalg.cholesky(self.cov + 1e-12 * np.eye(m))  # [B, 2, M, M]
        z = np.moveaxis(normal, -1, 2)  # [B, P, 2, M]
        drawn = np.einsum("bcmn,bpcn->bpcm", chol, z)  # [B, P, 2, M]
        return self.mean[:, None] + np.moveaxis(drawn, 2, -1)


def measures_currents(config) -> bool:
    """The measured-currents world: the forecast errs (``current_error``) and the AUVs measure
    the truth (``measure_currents``)."""
    return bool(config.env.measure_currents and config.drift.current_error)


class KnownCurrents:
    """What a planner may know of a measured-currents scenario, as the world scales it: the
    forecast, the error model, what carries a target besides the current (the leeway, or a
    case's particle tracks) and the measurement noise; never an episode's error
    (the planners' one door to the drift model, built from the scenario alone)."""

    def __init__(self, config, seed: int = 0) -> None:
        """``seed``: the seed whose planning particles a search case's belief follows
        (:meth:`carried_mps`); the field world's knowledge does not depend on it."""
        from matsmi.sim.drift import make_drift

        self._drift = make_drift(config, 1, seed)  # the scenario's field; no episode is drawn
        self.step_s = float(config.env.step_s)
        if self._drift.error is None:
            raise ValueError("the scenario has no current_error model: nothing to know")
        self.error: CurrentErrorModel = self._drift.error
        self.noise_mps = config.env.current_noise_mps * float(self._drift.scale)

    def forecast_current(self, pos_m: np.ndarray, time_s: np.ndarray) -> np.ndarray:
        """The forecast current (scaled, no leeway) at positions [..., 2] and times [...], m/s."""
        return self._drift.forecast_current(pos_m, time_s)

    def make_filter(self, num_envs: int) -> CurrentErrorFilter:
        """A filter over ``num_envs`` environments' error coefficients, with the world's noise."""
        return CurrentErrorFilter(self._drift, num_envs, self.noise_mps)

    def carried_mps(self, num_particles: int, time_s: np.ndarray) -> np.ndarray:
        """[K, P, 2] m/s what moves a belief's P particles besides the current at their
        positions during the steps that start at ``time_s`` [K]: the leeway (the field world),
        or in a search case each particle's track step minus the forecast at its track
        (:meth:`matsmi.sim.particles.ParticleDrift.carried_mps`). Particle p is the target of
        planning episode p of the seed, as the prior's starts are
        (:func:`matsmi.policies.planners.current_replan.prior_starts`)."""
        steps = np.rint(np.asarray(time_s) / self.step_s).astype(np.int64)
        return self._drift.carried_mps(planning_episode_ids(num_particles), steps)

    def forecast_tracks_m(self, num_particles: int) -> np.ndarray:
        """[P, T + 1, 2] a search case's belief particles' own tracks (drift: particles; the
        particles of :meth:`carried_mps`, :meth:`ParticleDrift.forecast_tracks_m`)."""
        return self._drift.forecast_tracks_m(planning_episode_ids(num_particles))

    def lead_weights(self, num_particles: int) -> np.ndarray | None:
        """[M, 2] the expected displacement of the belief particles' centre before the search
        start per unit of a(0) (None without a lead, :meth:`ParticleDrift.lead_weights`)."""
        return self._drift.lead_weights(planning_episode_ids(num_particles))


def true_lead_displacement_m(world) -> np.ndarray:
    """PRIVILEGED: [B, 2] how far the error moved each running episode's target before the
    search start (a search case with ``current_error``; zeros where its lead is 0 s)."""
    return world.drift.lead_displacement_m


def true_current_mps(world, pos_m: np.ndarray, time_s: np.ndarray, env=slice(None)) -> np.ndarray:
    """PRIVILEGED: the running episodes' true water current (forecast + error, no leeway), m/s
    [K, P, 2], at positions ``pos_m`` [K, P, 2] of environments ``env`` and times ``time_s``
    [K, P] (what ``informed`` and no honest searcher may read)."""
    return world.drift.current(pos_m, time_s, env)
