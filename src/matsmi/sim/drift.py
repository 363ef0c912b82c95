"""Target drift models (paper §3.1, §4.1; docs/design.md, "Drift").

The paper drifts the target along historical trajectories, augmented by rotation and
translation. Three models, all batched over environments:

- ``library`` (default): windows of real drifter tracks (the shipped Barents Sea library, a
  user's library, or a user's CSV via ``tracks``). Each track is resampled to the step by linear
  interpolation and cut into windows of ``window_steps`` (400) steps starting every
  ``window_stride_s``; each window is scaled so its mean speed (path length / duration) equals
  ``target_speed`` (``None`` keeps the native speed); past its end (``max_steps`` >
  ``window_steps``) the target continues at the window's mean velocity. An episode picks a
  window uniformly, rotates it by a uniform angle and places its start at the target's start. A track shorter than one window yields one
  window that continues past the track's end at the track's mean (net) velocity. Windows
  slower than ``min_window_speed_mps`` on average are skipped (stationary stretches cannot be
  scaled to a speed class). With ``target_speed_choices`` each episode also draws its speed
  class uniformly from the choices; the windows are then scaled to 1 m/s and multiplied by it.
- ``field``: the target is advected through a CF NetCDF current field (midpoint rule), scaled so
  that the field's mean speed over its measured cells equals ``target_speed``, plus a leeway term
  ``leeway_frac * wind_mps`` and a random walk of diffusivity ``diffusivity_m2ps``. The centre of
  D sits at ``field_center_m`` in the field's local frame. Gaps in the field are filled with the
  nearest measured value when the file is read (see :mod:`matsmi.ocean.regrid`). With
  ``current_error`` the field is a forecast and each episode's truth adds a random,
  spatially correlated error field (:mod:`matsmi.sim.current_error`).
- ``synthetic``: residual drift at ``target_speed`` in a random direction + an M2 tidal ellipse
  (12.42 h, random orientation and phase) + Ornstein-Uhlenbeck velocity noise.

Every per-episode draw comes from :mod:`matsmi.sim.rng`, so an episode's drift depends only on
(seed, episode id), never on the policy that searches it.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from pathlib import Path
from typing import TYPE_CHECKING, Protocol, runtime_checkable

import numpy as np

from matsmi.config import ScenarioConfig, package_dir
from matsmi.errors import DataError
from matsmi.memory import check_fits
from matsmi.sim import rng
from matsmi.sim.file_cache import field_error_std_mps, per_file_version, read_field
from matsmi.sim.statedict import load_arrays, save_arrays

if TYPE_CHECKING:
    from matsmi.ocean.tracks import TrackSet

M2_PERIOD_S = 12.42 * 3600.0
DEFAULT_LIBRARY = "barents_drifters_2022.npz"


def uniform_starts(seed: int, episode_ids: np.ndarray, area_m: float) -> np.ndarray:
    """Target start positions [K, 2] in metres, uniform in D (paper §3.1)."""
    return rng.uniform(seed, episode_ids, rng.EPISODE, 0, 2) * area_m


def default_library_path() -> Path:
    """The shipped drifter library (built from the Barents Sea drifters, see its provenance)."""
    return package_dir() / "data" / DEFAULT_LIBRARY


@dataclass(frozen=True)
class Windows:
    """Library windows: displacement from the window's start, scaled to the speed class."""

    disp_m: np.ndarray  # [W, T+1, 2] float32, disp_m[:, 0] == 0
    track_index: np.ndarray  # [W] which track each window came from
    start_s: np.ndarray  # [W] window start time within its track, seconds
    native_speed_mps: np.ndarray  # [W] mean speed before scaling


def _resample(time_s: np.ndarray, xy_m: np.ndarray, step_s: float) -> np.ndarray:
    """Track positions every ``step_s`` from its first fix, linear in time: [S, 2]."""
    grid = np.arange(0.0, time_s[-1] - time_s[0] + 1e-9, step_s)
    t = time_s - time_s[0]
    return np.stack([np.interp(grid, t, xy_m[:, 0]), np.interp(grid, t, xy_m[:, 1])], axis=1)


def _extend(path_m: np.ndarray, length: int, velocity_m_per_step: np.ndarray) -> np.ndarray:
    """Continue a too-short path at a constant velocity up to ``length`` points."""
    missing = length - len(path_m)
    extra = path_m[-1] + velocity_m_per_step * np.arange(1, missing + 1)[:, None]
    return np.concatenate([path_m, extra], axis=0)


MAX_WINDOW_BYTES = 2**31
"""Largest set of drift windows a world builds (float64 while cut): a track spanning far more
than any drifter record would otherwise exhaust memory before the first episode."""


def _check_window_bytes(tracks: TrackSet, step_s: float, length: int, stride: int, out_len: int):
    """Refuse tracks whose windows could not fit in memory, naming the largest and its size.

    A track of span S seconds resamples to S / step_s + 1 steps and yields one window of
    ``out_len`` steps every ``stride`` steps (one, extended, when it is shorter than a window).
    """
    sizes = []
    for tid, time_s in zip(tracks.track_ids, tracks.time_s, strict=True):
        span_s = float(time_s[-1] - time_s[0])
        steps = math.floor(span_s / step_s) + 1.0
        count = 1.0 if steps < length else math.floor((steps - length) / stride) + 1.0
        sizes.append((16.0 * (steps + count * out_len), tid, span_s, steps, count))
    total = sum(size[0] for size in sizes)
    if total > MAX_WINDOW_BYTES:
        size, tid, span_s, steps, count = max(sizes)
        source = tracks.provenance.get("source", "tracks")
        raise DataError(
            f"{source}: track {tid!r} spans {span_s:.3g} s: at step_s={step_s:g} s that is "
            f"{steps:.3g} steps and {count:.3g} windows of {out_len} steps, {size:.3g} bytes of "
            f"drift windows ({total:.3g} for all tracks); a world builds at most "
            f"{MAX_WINDOW_BYTES:,}: use shorter tracks, a larger step_s or window_stride_s"
        )
    # At the peak the windows are held three times: the list cut, np.stack's float64 copy and
    # the float32 result (2.5 times the float64 total).
    setting = "window_stride_s (a larger one), step_s (a larger one) or max_steps"
    check_fits({"drift windows": (2.5 * total, setting)}, "cutting the drift windows")


def _check_float32(windows: list, owners: list, tracks: TrackSet) -> None:
    """Windows are stored as float32: refuse displacements it cannot hold (they would be inf)."""
    limit = float(np.finfo(np.float32).max)
    for window, k in zip(windows, owners, strict=True):
        size = float(np.abs(window).max())
        if size > limit:
            raise DataError(
                f"{tracks.provenance.get('source', 'tracks')}: track {tracks.track_ids[k]!r}: a "
                f"drift window reaches {size:.3g} m, beyond float32 ({limit:.3g}); positions "
                "must be metres in a local frame"
            )


def cut_windows(
    tracks: TrackSet,
    *,
    step_s: float,
    num_steps: int,
    stride_s: float,
    scaled_steps: int | None = None,
    target_speed: float | None,
    min_speed_mps: float,
) -> Windows:
    """Cut, resample and scale windows of ``num_steps`` steps from every track.

    Windows are cut ``scaled_steps`` long (default ``num_steps``) and scaled over that span;
    if ``num_steps`` is longer they continue at the window's mean (net) velocity.
    """
    scaled_steps = num_steps if scaled_steps is None else scaled_steps
    length = scaled_steps + 1
    stride = max(1, round(stride_s / step_s))
    _check_window_bytes(tracks, step_s, length, stride, max(num_steps, scaled_steps) + 1)
    windows, owners, starts, speeds = [], [], [], []
    for k, (time_s, xy_m) in enumerate(zip(tracks.time_s, tracks.xy_m, strict=True)):
        path = _resample(np.asarray(time_s, float), np.asarray(xy_m, float), step_s)
        if len(path) < 2:
            continue
        if len(path) < length:
            net = (path[-1] - path[0]) / (len(path) - 1)
            candidates = [(0, _extend(path, length, net))]
        else:
            candidates = [
                (s, path[s : s + length]) for s in range(0, len(path) - length + 1, stride)
            ]
        for start, window in candidates:
            steps = np.diff(window, axis=0)
            speed = float(np.mean(np.hypot(steps[:, 0], steps[:, 1]))) / step_s
            if speed < min_speed_mps:
                continue
            scale = 1.0 if target_speed is None else target_speed / speed
            window = (window - window[0]) * scale
            if num_steps > scaled_steps:
                window = _extend(window, num_steps + 1, window[-1] / scaled_steps)
            windows.append(window)
            owners.append(k)
            starts.append(start * step_s)
            speeds.append(speed)
    if not windows:
        raise DataError(
            f"no usable drift window in {tracks.provenance.get('source', 'the tracks')}: every "
            f"track is shorter than one step of {step_s:g} s or slower than "
            f"min_window_speed_mps={min_speed_mps:g} m/s"
        )
    _check_float32(windows, owners, tracks)
    return Windows(
        disp_m=np.stack(windows).astype(np.float32),
        track_index=np.asarray(owners),
        start_s=np.asarray(starts),
        native_speed_mps=np.asarray(speeds),
    )


@runtime_checkable
class DriftModel(Protocol):
    """What :class:`matsmi.sim.world.World` and :class:`matsmi.sim.futures.FutureSampler` read
    of a drift model: the seam a new model (a forecast beside a truth, a replayed track) plugs
    into, passed as ``World(..., drift=model)`` or built from the config by :func:`make_drift`.
    Arrays have a leading batch axis [B] of the world's ``num_envs``. :class:`DriftBase` gives
    every optional capability its "not supported" value."""

    seed: int
    """The world's seed: the model's per-episode draws are a function of (seed, episode id)."""
    uniform_current: bool
    """True: one current per environment, so the target's own displacement over a step is the
    current that carries the AUVs (``auv_in_current``); False: :meth:`velocity` gives it."""
    speed_class: np.ndarray | None
    """[B] each running episode's speed class, an index into the scenario's
    ``target_speed_choices`` (None: the model draws no speed class)."""
    windows: Windows | None
    """The drifter windows the model holds (counted by ``World.memory_bytes``), or None."""

    def target_starts(self, episode_ids: np.ndarray, area_m: float) -> np.ndarray:
        """Where the targets of episodes ``episode_ids`` [K] start, [K, 2] in D (uniform in D,
        paper §3.1, unless the model knows better: a case's particles start where the drift
        ensemble puts them at the search start)."""

    def reset(self, env: np.ndarray, episode_ids: np.ndarray, start_m: np.ndarray) -> None:
        """Draw what episodes ``episode_ids`` [K] starting in environments ``env`` [K] need; the
        targets start at ``start_m`` [K, 2]."""

    def step(self, t_next: np.ndarray, target_m: np.ndarray, episode_ids: np.ndarray) -> np.ndarray:
        """Target positions [B, 2] at steps ``t_next`` [B], from ``target_m`` [B, 2]."""

    def velocity(self, pos_m: np.ndarray, time_s: np.ndarray) -> np.ndarray:
        """Current, m/s [..., 2], at positions [..., 2] and times [...]; read only when
        ``uniform_current`` is False."""

    def state_dict(self) -> dict[str, np.ndarray]:
        """The per-episode draws as plain arrays (a checkpoint holds no objects)."""

    def load_state_dict(self, state: dict) -> None:
        """Restore :meth:`state_dict`, refusing arrays of another shape (DataError)."""


DRIFT_MEMBERS = (
    *DriftModel.__annotations__,
    *(name for name, value in vars(DriftModel).items() if callable(value) and name[0] != "_"),
)
"""The members of :class:`DriftModel` (its attributes, then its methods), named in the world's
refusal of a model lacking some."""


class DriftBase:
    """A :class:`DriftModel`'s defaults: targets starting uniformly in D, a uniform current, no
    speed class, no windows, and the arrays named in ``STATE`` saved and restored by
    ``state_dict`` / ``load_state_dict``."""

    STATE: tuple[str, ...] = ()
    seed: int = 0
    uniform_current: bool = True
    speed_class: np.ndarray | None = None
    windows: Windows | None = None

    def target_starts(self, episode_ids: np.ndarray, area_m: float) -> np.ndarray:
        return uniform_starts(self.seed, episode_ids, area_m)

    def velocity(self, pos_m: np.ndarray, time_s: np.ndarray) -> np.ndarray:
        raise NotImplementedError(
            f"{type(self).__name__} has a uniform current: the target's displacement is the "
            "current (uniform_current=True)"
        )

    def state_dict(self) -> dict[str, np.ndarray]:
        return save_arrays(self, self.STATE)

    def load_state_dict(self, state: dict) -> None:
        load_arrays(self, state, self.STATE)


def _rotate(vec_m: np.ndarray, cos: np.ndarray, sin: np.ndarray) -> np.ndarray:
    """Rotate [K, 2] vectors by per-row angles given as cos/sin [K]."""
    x, y = vec_m[:, 0], vec_m[:, 1]
    out = np.empty(vec_m.shape)  # [K, 2]; writing both columns beats np.stack (a hot line)
    np.subtract(cos * x, sin * y, out=out[:, 0])
    np.add(sin * x, cos * y, out=out[:, 1])
    return out


@per_file_version(maxsize=8)
def file_windows(path: str | Path, *, is_tracks: bool, **settings) -> Windows:
    """The windows :func:`cut_windows` cuts from a drift library (or, ``is_tracks``, a tracks
    file) with ``settings``, cut once per process and file version: every world of a run (one
    per policy evaluated, per evaluation during training, per test) shares them, read-only.
    Cutting is most of the cost of building a world (about 0.1 s of the paper world's 0.15 s)."""
    from matsmi.ocean.library import load_library
    from matsmi.ocean.tracks import read_tracks

    tracks = read_tracks(path) if is_tracks else load_library(path)
    return cut_windows(tracks, **settings)


class LibraryDrift(DriftBase):
    """Real drifter windows, rotated and translated (paper §4.1)."""

    STATE = ("window", "cos", "sin", "origin_m")

    def __init__(self, config: ScenarioConfig, num_envs: int, seed: int) -> None:
        d, e = config.drift, config.env
        self.windows = file_windows(
            d.tracks if d.tracks is not None else (d.library or default_library_path()),
            is_tracks=d.tracks is not None,
            step_s=e.step_s,
            num_steps=max(d.window_steps, e.max_steps),
            scaled_steps=d.window_steps,
            stride_s=d.window_stride_s,
            target_speed=1.0 if d.target_speed_choices else d.target_speed,
            min_speed_mps=d.min_window_speed_mps,
        )
        self.seed = seed
        self.num_steps = max(d.window_steps, e.max_steps)
        self._window_rows = self.windows.disp_m.shape[1]  # T + 1
        self._disp_rows = self.windows.disp_m.reshape(-1, 2)  # [W (T+1), 2], a view
        self.window = np.zeros(num_envs, dtype=np.int64)  # [B]
        self.cos = np.ones(num_envs)  # [B]
        self.sin = np.zeros(num_envs)  # [B]
        self.origin_m = np.zeros((num_envs, 2))  # [B, 2]
        self.choices_mps = None
        if d.target_speed_choices is not None:
            self.choices_mps = np.asarray(d.target_speed_choices)  # [C]
            self.speed_class = np.zeros(num_envs, dtype=np.int64)  # [B] index into the choices
            self.STATE = (*LibraryDrift.STATE, "speed_class")

    def reset(self, env: np.ndarray, episode_ids: np.ndarray, start_m: np.ndarray) -> None:
        """Draw a window and a rotation for the episodes starting in ``env`` ([K] indices)."""
        u = rng.uniform(self.seed, episode_ids, rng.EPISODE, 0, 8)  # [K, 8]
        n = len(self.windows.disp_m)
        self.window[env] = np.minimum((u[:, 4] * n).astype(np.int64), n - 1)
        angle = 2.0 * math.pi * u[:, 5]
        self.cos[env] = np.cos(angle)
        self.sin[env] = np.sin(angle)
        self.origin_m[env] = start_m
        if self.choices_mps is not None:
            c = len(self.choices_mps)
            self.speed_class[env] = np.minimum((u[:, 7] * c).astype(np.int64), c - 1)

    def step(self, t_next: np.ndarray, target_m: np.ndarray, episode_ids: np.ndarray) -> np.ndarray:
        """Target positions at step ``t_next`` ([B]), [B, 2]."""
        idx = np.minimum(t_next, self.num_steps)
        # One take of flat rows: several times faster than disp_m[window, idx] on small batches.
        rows = self.window * self._window_rows + idx  # [B] rows of disp_m as [W (T+1), 2]
        disp = self._disp_rows.take(rows, axis=0).astype(np.float64)  # [B, 2]
        if self.choices_mps is not None:
            disp *= self.choices_mps[self.speed_class][:, None]
        return self.origin_m + _rotate(disp, self.cos, self.sin)


class SyntheticDrift(DriftBase):
    """Residual + M2 tidal ellipse + Ornstein-Uhlenbeck noise (docs/design.md, "Drift")."""

    STATE = ("residual", "tide_cos", "tide_sin", "tide_phase", "ou_mps")

    def __init__(self, config: ScenarioConfig, num_envs: int, seed: int) -> None:
        d, e = config.drift, config.env
        assert d.target_speed is not None  # guaranteed by DriftConfig
        self.seed = seed
        self.step_s = e.step_s
        self.residual_mps = d.target_speed
        self.major_mps = d.tide_major_frac * d.target_speed
        self.minor_mps = d.tide_minor_frac * d.target_speed
        self.sigma_mps = d.ou_sigma_frac * d.target_speed
        self.decay = math.exp(-e.step_s / d.ou_tau_s)
        self.residual = np.zeros((num_envs, 2))  # [B, 2] m/s
        self.tide_cos = np.ones(num_envs)  # [B] orientation of the ellipse's major axis
        self.tide_sin = np.zeros(num_envs)
        self.tide_phase = np.zeros(num_envs)  # [B] radians
        self.ou_mps = np.zeros((num_envs, 2))  # [B, 2]

    def reset(self, env: np.ndarray, episode_ids: np.ndarray, start_m: np.ndarray) -> None:
        u = rng.uniform(self.seed, episode_ids, rng.EPISODE, 0, 8)[:, 4:7]  # [K, 3]
        heading = 2.0 * math.pi * u[:, 0]
        self.residual[env] = self.residual_mps * np.stack([np.cos(heading), np.sin(heading)], 1)
        orient = 2.0 * math.pi * u[:, 1]
        self.tide_cos[env] = np.cos(orient)
        self.tide_sin[env] = np.sin(orient)
        self.tide_phase[env] = 2.0 * math.pi * u[:, 2]
        self.ou_mps[env] = self.sigma_mps * rng.normal(self.seed, episode_ids, rng.DRIFT, 0, 2)

    def _tide_displacement(self, t0_s: np.ndarray, t1_s: np.ndarray) -> np.ndarray:
        """Exact integral of the tidal ellipse velocity over [t0, t1], [B, 2] metres."""
        omega = 2.0 * math.pi / M2_PERIOD_S
        p0, p1 = omega * t0_s + self.tide_phase, omega * t1_s + self.tide_phase
        along = self.major_mps / omega * (np.sin(p1) - np.sin(p0))
        across = -self.minor_mps / omega * (np.cos(p1) - np.cos(p0))
        return _rotate(np.stack([along, across], 1), self.tide_cos, self.tide_sin)

    def step(self, t_next: np.ndarray, target_m: np.ndarray, episode_ids: np.ndarray) -> np.ndarray:
        noise = rng.normal(self.seed, episode_ids, rng.DRIFT, t_next, 2)  # [B, 2]
        old = self.ou_mps
        self.ou_mps = old * self.decay + self.sigma_mps * math.sqrt(1 - self.decay**2) * noise
        t1 = t_next * self.step_s
        tide = self._tide_displacement(t1 - self.step_s, t1)
        return target_m + tide + (self.residual + 0.5 * (old + self.ou_mps)) * self.step_s


class FieldDrift(DriftBase):
    """Advection through a gridded current field (docs/design.md, "Drift").

    With ``current_error`` (docs/worlds-currents.md) the field is the forecast and the truth of
    an episode adds its error field ``error.error_at(coeffs)``: ``coeffs`` [B, M, 2] are the
    running episodes' coefficients a(t), drawn at reset and advanced at the start of every step
    (:class:`matsmi.sim.current_error.CurrentErrorModel`), so the whole drift of an episode is
    a function of (seed, episode id) and the futures the planners sample carry it too. The
    error std is scaled like the field (``scale``), keeping the data's relative error."""

    uniform_current = False

    def __init__(self, config: ScenarioConfig, num_envs: int, seed: int) -> None:
        d, e = config.drift, config.env
        assert d.field_path is not None  # guaranteed by DriftConfig
        self.field = read_field(d.field_file(), **d.field_options())
        f = self.field
        if d.target_speed is None:
            self.scale = 1.0
        else:
            speed = np.hypot(f.u_mps, f.v_mps)[:, f.valid]
            mean = float(speed.mean()) if speed.size else 0.0
            if mean <= 0.0:
                raise DataError(f"current field {d.field_path!r} has no non-zero measured current")
            self.scale = d.target_speed / mean
        self.offset_m = np.asarray(d.field_center_m) - e.area_m / 2.0  # D frame -> field frame
        self.leeway_mps = d.leeway_frac * np.asarray(d.wind_mps)
        self.walk_m = math.sqrt(2.0 * d.diffusivity_m2ps * e.step_s)
        self.step_s = e.step_s
        self.seed = seed
        self.error = None  # the forecast-error model (current_error), else None
        self.coeffs = None  # [B, M, 2] each running episode's a(t)
        if d.current_error:
            self.error = self._error_model(config)
            self.coeffs = np.zeros((num_envs, self.error.num_features, 2))
            self.STATE = ("coeffs",)

    def _error_model(self, config: ScenarioConfig):
        """The error model of ``current_error``, on the field's own grid and frame."""
        f = self.field
        return error_model(config, f.x_m, f.y_m, self.scale, self.offset_m)

    def reset(self, env: np.ndarray, episode_ids: np.ndarray, start_m: np.ndarray) -> None:
        """The error coefficients a(0) of the episodes starting (``current_error``); without it,
        nothing: the field is the same for every episode."""
        if self.error is not None:
            self.coeffs[env] = self.error.initial(self.seed, episode_ids)

    def forecast_current(self, pos_m: np.ndarray, time_s: np.ndarray) -> np.ndarray:
        """The field's current (scaled), no leeway, at positions [..., 2] in D's frame and
        times [...], m/s: the forecast (the truth without ``current_error``)."""
        return self.scale * forecast_at(self.field, pos_m + self.offset_m, time_s)

    def current(self, pos_m: np.ndarray, time_s: np.ndarray, env=slice(None)) -> np.ndarray:
        """The true water current (forecast + the running episodes' error), no leeway, m/s
        [B', ..., 2], at positions [B', ..., 2] of environments ``env`` (all by default)."""
        return true_current(self, pos_m, time_s, env)

    def carried_mps(self, episode_ids: np.ndarray, steps: np.ndarray) -> np.ndarray:
        """[K, P, 2] m/s what moves the targets of episodes ``episode_ids`` [P] besides the
        current at their positions during steps ``steps`` [K]: the leeway, the same for all."""
        return np.broadcast_to(self.leeway_mps, (len(steps), len(episode_ids), 2))

    def velocity(self, pos_m: np.ndarray, time_s: np.ndarray) -> np.ndarray:
        """Current (scaled, true) + leeway at positions [B, ..., 2] in D's frame and times
        [B, ...], m/s; the error, if any, is the running step's."""
        return self.current(pos_m, time_s) + self.leeway_mps

    def step(self, t_next: np.ndarray, target_m: np.ndarray, episode_ids: np.ndarray) -> np.ndarray:
        if self.error is not None:
            self.coeffs = self.error.advance(self.coeffs, self.seed, episode_ids, t_next)
        t0 = (t_next - 1) * self.step_s
        half = target_m + 0.5 * self.step_s * self.velocity(target_m, t0)
        moved = target_m + self.step_s * self.velocity(half, t0 + 0.5 * self.step_s)
        if self.walk_m > 0.0:
            moved = moved + self.walk_m * rng.normal(self.seed, episode_ids, rng.DRIFT, t_next, 2)
        return moved


def error_model(config: ScenarioConfig, x_m, y_m, scale: float, offset_m=(0.0, 0.0)):
    """The :class:`matsmi.sim.current_error.CurrentErrorModel` of ``current_error`` for the
    scenario's forecast: its file's error maps on the file's own grid (or the constant
    ``current_error_std_mps``) times ``scale``, on axes ``x_m`` [X], ``y_m`` [Y] (the file's
    cells) that ``offset_m`` [2] takes D's frame to."""
    from matsmi.sim.current_error import CurrentErrorModel

    d = config.drift
    if d.current_error_std_mps is None:
        std = field_error_std_mps(d.field_file(), **d.field_options())
    else:
        std, x_m, y_m = np.full((2, 1, 1), d.current_error_std_mps), x_m[:1], y_m[:1]
    return CurrentErrorModel(
        std_mps=scale * std,
        x_m=x_m,
        y_m=y_m,
        offset_m=np.asarray(offset_m, dtype=np.float64),
        length_m=d.current_error_length_m,
        tau_s=d.current_error_tau_s,
        step_s=config.env.step_s,
        num_waves=d.current_error_waves,
    )


def forecast_at(field, pos_m: np.ndarray, time_s: np.ndarray) -> np.ndarray:
    """A gridded field's current, m/s [..., 2], at positions [..., 2] in its own frame and
    times [...] (trilinear; clamped to its grid and its times)."""
    fx = _grid_coord(pos_m[..., 0], field.x_m)
    fy = _grid_coord(pos_m[..., 1], field.y_m)
    ft = _grid_coord(time_s, field.time_s) if len(field.time_s) > 1 else np.zeros_like(time_s)
    u = _trilinear(field.u_mps, ft, fy, fx)
    v = _trilinear(field.v_mps, ft, fy, fx)
    return np.stack([u, v], axis=-1)


def true_current(drift, pos_m: np.ndarray, time_s: np.ndarray, env=slice(None)) -> np.ndarray:
    """A forecast drift's true water current (its ``forecast_current`` + the running episodes'
    error ``error.field_error(coeffs)``; the forecast alone without an error model), no leeway,
    m/s [B', ..., 2], at positions [B', ..., 2] of environments ``env`` (all by default)."""
    flow = drift.forecast_current(pos_m, time_s)
    if drift.error is None:
        return flow
    coeffs = drift.coeffs[env]  # [B', M, 2]
    if pos_m.ndim == 2:  # [B', 2]: the targets
        return flow + drift.error.field_error(coeffs, pos_m[:, None])[:, 0]
    points = pos_m.reshape(len(coeffs), -1, 2)  # [B', P, 2]
    return flow + drift.error.field_error(coeffs, points).reshape(pos_m.shape)


def _grid_coord(value: np.ndarray, axis: np.ndarray) -> np.ndarray:
    """Fractional index of ``value`` on a regular ascending axis, clamped to its ends."""
    if len(axis) == 1:
        return np.zeros_like(value)
    return np.clip((value - axis[0]) / (axis[1] - axis[0]), 0.0, len(axis) - 1.0)


def _trilinear(grid: np.ndarray, ft: np.ndarray, fy: np.ndarray, fx: np.ndarray) -> np.ndarray:
    """Linear interpolation of grid [T, Y, X] at fractional indices (same shapes). A field of
    one time (T = 1, a snapshot) is interpolated in its one plane, half the work."""
    y0 = np.minimum(fy.astype(np.int64), grid.shape[1] - 1)
    x0 = np.minimum(fx.astype(np.int64), grid.shape[2] - 1)
    y1 = np.minimum(y0 + 1, grid.shape[1] - 1)
    x1 = np.minimum(x0 + 1, grid.shape[2] - 1)
    wy, wx = fy - y0, fx - x0

    def plane(tt):
        return (1 - wy) * ((1 - wx) * grid[tt, y0, x0] + wx * grid[tt, y0, x1]) + wy * (
            (1 - wx) * grid[tt, y1, x0] + wx * grid[tt, y1, x1]
        )

    if grid.shape[0] == 1:
        return 0.0 + plane(0)  # 0.0 + x: the same floats (and signed zeros) as two planes
    t0 = np.minimum(ft.astype(np.int64), grid.shape[0] - 1)
    t1 = np.minimum(t0 + 1, grid.shape[0] - 1)
    wt = ft - t0
    out = 0.0
    for tt, w_t in ((t0, 1 - wt), (t1, wt)):
        out = out + w_t * plane(tt)
    return out


def _particles(config: ScenarioConfig, num_envs: int, seed: int) -> DriftModel:
    from matsmi.sim.particles import ParticleDrift

    return ParticleDrift(config, num_envs, seed)


DRIFT_MODELS = {
    "library": LibraryDrift,
    "synthetic": SyntheticDrift,
    "field": FieldDrift,
    "particles": _particles,
}


def make_drift(config: ScenarioConfig, num_envs: int, seed: int) -> DriftModel:
    """The drift model the scenario names."""
    return DRIFT_MODELS[config.drift.drift](config, num_envs, seed)
