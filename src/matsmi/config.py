"""Configuration: frozen, validated dataclasses, YAML presets and overrides.

The dataclasses are the schema; the YAML files in ``configs/`` hold values. A scenario is a
:class:`ScenarioConfig` made of four sections (``env``, ``drift``, ``map``, ``reward``). Every field
name is unique across the sections, so an override can name a field alone
(``make_world(8, target_speed=3.0)``) or with its section (``drift.target_speed=3.0`` on the
command line). Every value is checked when the dataclass is built: a bad value raises
:class:`~matsmi.errors.ConfigError` naming the field, the value and what is allowed.

The field checks (:func:`check_positive`, :func:`check_int`, :func:`check_pair`, ...) are the
one set the scenario, training and grid configs use; booleans are never numbers, and a string
is never a sequence of numbers. Sizes past the ``MAX_*`` limits below are refused with the
memory they would need. YAML files and ``--set`` values are read by :func:`matsmi.files.parse_yaml`
(duplicate keys refused, ``1e9`` a number).

Defaults follow the paper (Sensors 2022, 22, 8562, §4.1) and docs/design.md ("The world", "Drift", "Exploration map and features").
"""

from __future__ import annotations

import dataclasses
import functools
import math
import numbers
from dataclasses import dataclass, field, fields
from datetime import UTC, datetime
from importlib import resources
from pathlib import Path
from typing import Any, get_type_hints

from matsmi.errors import ConfigError
from matsmi.files import parse_yaml, read_config_bytes

SONAR_MODELS = ("disk", "sector_scan")
DRIFT_MODELS = ("library", "field", "synthetic", "particles")
OBSERVATIONS = ("coords", "matsmi")
FEATURE_MODES = ("rays", "sectors")
REWARDS = ("paper", "belief")


# Sizes matsmi refuses before allocating anything (each message gives the size it would need).
MAX_MAP_CELLS = 2**24
"""Cells of one environment's exploration map (4096 x 4096; the paper's map has 20 x 20)."""
MAP_BYTES_PER_CELL = 9
"""Bytes the exploration map holds per cell and environment (int32 visit, int32 count, bool)."""
MAX_EPISODE_STEPS = 100_000
"""Longest ``max_steps`` and ``window_steps`` (139 days of 2-minute steps): every drift window
holds one position per step."""
MAX_EPISODES = 10_000_000
"""Most episodes of one evaluation, training run or grid setting."""
MAX_NUM_ENVS = 100_000
"""Most environments stepped together."""

# Seeds and episode ids: the range the generator (matsmi.sim.rng) tells apart.
MAX_SEED = 2**63 - 1
"""Largest seed. The generator hashes a seed modulo 2**64 (seed 2**64 would draw seed 0's
episodes); checkpoints and tensors hold it as a signed 64-bit integer, hence 2**63 - 1."""
MAX_EPISODE_ID = 2**62
"""Largest episode id a world starts. Ids are signed 64-bit integers that grow by ``num_envs``
with every episode an environment runs: this leaves room for every later episode of a world
(at most MAX_EPISODES of up to MAX_NUM_ENVS environments) without wrapping to negative."""

# Plausible ranges of the physical quantities (docs/design.md, "The world"). Each keeps every
# product the simulator forms (squared distances, move = speed x step, ping = 2 range / sound
# speed) far inside float64, and each is generous for any real search.
MIN_LENGTH_M, MAX_LENGTH_M = 1e-3, 1e7
"""Lengths (area side, sonar and modem ranges, separation, noise, spread, cell side): from a
millimetre to 10 000 km, more than any ocean basin."""
MIN_AREA_M = 1.0
"""The smallest search area side: one metre."""
MAX_SPEED_MPS = 100.0
"""Speeds (AUVs, target speed classes, wind, the slowest library window): AUVs fly 1-5 m/s and
ocean currents rarely pass 3 m/s; 100 m/s is far beyond any vehicle or current."""
MIN_STEP_S, MAX_STEP_S = 1e-3, 86_400.0
"""Time step: from a millisecond to a day (the paper's step is 2 minutes)."""
MAX_DURATION_S = 1e9
"""Time scales (window stride, Ornstein-Uhlenbeck time): up to about 31 years."""
MAX_SOUND_SPEED_MPS = 1e4
"""Speed of sound: water's is about 1 500 m/s, steel's about 6 000 m/s."""
MAX_OFFSET_M = 4.1e7
"""Offsets in a current field's frame (field_center_m): the Earth's circumference."""
MAX_DIFFUSIVITY_M2PS = 1e4
"""Horizontal diffusivity: the largest ocean eddy diffusivities are about 1e4 m^2/s."""
MAX_SPEED_FRACTION = 100.0
"""Fractions of a speed (leeway, tidal axes, noise std): at most 100 times it."""
MAX_ERROR_WAVES = 4096
"""Most wavevectors of a forecast-error field (a filter holds [2K, 2K] covariances)."""
CURRENT_NOISE_MPS = 0.01
"""Default current-measurement noise, m/s per component: a Doppler profiler's single-ping
std of several cm/s averaged over the pings of a 2-minute step, to about 1 cm/s
(docs/worlds-currents.md, "Parameters")."""
MAX_REWARD = 1e9
"""Magnitude of every reward weight, so that the sums over agents, steps and episodes stay
finite."""


def _bytes(n: float) -> str:
    """A byte count in words: ``14.4 GB``."""
    for unit, size in (("PB", 1e15), ("TB", 1e12), ("GB", 1e9), ("MB", 1e6), ("kB", 1e3)):
        if n >= size:
            return f"{n / size:.3g} {unit}"
    return f"{n:.0f} bytes"


# One set of field checks for every configuration matsmi reads (scenario, training, grid):
# each raises ConfigError "<name>=<value> is not allowed: <what is allowed>".


MAX_VALUE_TEXT = 200
"""Most characters of a refused value an error message quotes (a value may be huge)."""


def value_text(value: Any) -> str:
    """``repr(value)``, cut to MAX_VALUE_TEXT characters: a refusal stays one readable line."""
    try:
        text = repr(value)
    except (RecursionError, ValueError):  # nested too deeply, or an int too long to print
        text = f"<a {type(value).__name__}>"
    if len(text) > MAX_VALUE_TEXT:
        text = f"{text[: MAX_VALUE_TEXT - 30]}... ({len(text)} characters)"
    return text


def require(ok: bool, name: str, value: Any, allowed: str) -> None:
    if not ok:
        raise ConfigError(f"{name}={value_text(value)} is not allowed: {allowed}")


def is_number(value: Any) -> bool:
    """A finite real number; booleans are not numbers here (YAML's ``true`` is not 1)."""
    if isinstance(value, bool) or not isinstance(value, (int, float)):
        return False
    try:
        return math.isfinite(value)
    except OverflowError:  # an int too large for a float
        return False


def is_int(value: Any) -> bool:
    return isinstance(value, int) and not isinstance(value, bool)


def check_positive(name: str, value: Any) -> None:
    require(is_number(value) and value > 0, name, value, "must be a finite number > 0")


def check_non_negative(name: str, value: Any) -> None:
    require(is_number(value) and value >= 0, name, value, "must be a finite number >= 0")


def check_finite(name: str, value: Any) -> None:
    require(is_number(value), name, value, "must be a finite number")


def check_range(name: str, value: Any, least: float, most: float, why: str = "") -> None:
    """A finite number in [least, most] (one of the plausible ranges above, named in ``why``)."""
    require(
        is_number(value) and least <= value <= most,
        name,
        value,
        f"must be a number from {least:g} to {most:g}" + (f" ({why})" if why else ""),
    )


def check_magnitude(name: str, value: Any, most: float, why: str = "") -> None:
    """A finite number in [-most, most]."""
    check_range(name, value, -most, most, why)


def check_length(name: str, value: Any, least: float = MIN_LENGTH_M) -> None:
    """A length in metres in [least, MAX_LENGTH_M]."""
    check_range(name, value, least, MAX_LENGTH_M, "metres")


def check_speed(name: str, value: Any) -> None:
    """A speed in m/s in (0, MAX_SPEED_MPS]."""
    require(
        is_number(value) and 0 < value <= MAX_SPEED_MPS,
        name,
        value,
        f"must be a speed in m/s, > 0 and at most {MAX_SPEED_MPS:g}",
    )


def is_integer(value: Any) -> bool:
    """An integer of Python or numpy (never a boolean: numpy's is no ``numbers.Integral``)."""
    return isinstance(value, numbers.Integral) and not isinstance(value, bool)


def check_seed(name: str, value: Any) -> int:
    """A seed the generator tells apart from every other: an integer in [0, MAX_SEED]."""
    require(
        is_integer(value) and 0 <= value <= MAX_SEED,
        name,
        value,
        f"must be an integer from 0 to {MAX_SEED} (2**63 - 1; the generator would draw larger "
        "seeds' episodes from smaller ones)",
    )
    return int(value)


def check_int(name: str, value: Any, least: int = 1, most: int | None = None) -> None:
    """An integer in [least, most]; ``most`` is one of the size limits above."""
    if most is None:
        require(is_int(value) and value >= least, name, value, f"must be an integer >= {least}")
    else:
        require(
            is_int(value) and least <= value <= most,
            name,
            value,
            f"must be an integer from {least} to {most}",
        )


def check_choice(name: str, value: Any, choices: tuple[str, ...]) -> None:
    require(
        isinstance(value, str) and value in choices,
        name,
        value,
        f"must be one of {', '.join(choices)}",
    )


def check_bool(name: str, value: Any) -> None:
    require(isinstance(value, bool), name, value, "true/false")


def speed_text(speed_mps: float | None, choices: tuple[float, ...] | None = None) -> str:
    """How tables, file names and reports name a speed: the class ("2", "2.5"), the classes
    drawn per episode ("1/2/3", ``target_speed_choices``), or "native"."""
    if choices:
        return "/".join(f"{c:g}" for c in choices)
    return "native" if speed_mps is None else f"{speed_mps:g}"


def check_pair(name: str, value: Any) -> tuple[float, float]:
    """Two finite numbers (a list or tuple, never a string: ``'12'`` is not (1, 2))."""
    require(
        isinstance(value, (list, tuple)) and len(value) == 2 and all(map(is_number, value)),
        name,
        value,
        "must be two finite numbers, like [0.0, 0.0]",
    )
    return (float(value[0]), float(value[1]))


def utc_time(text: str) -> datetime | None:
    """``text`` as an aware UTC datetime, or None when it is not ISO 8601 with a UTC offset."""
    try:
        value = datetime.fromisoformat(text)
    except (TypeError, ValueError):
        return None
    if value.tzinfo is None or value.utcoffset() is None:
        return None
    return value.astimezone(UTC)


def check_path(name: str, value: Any) -> None:
    require(
        value is None or (isinstance(value, str) and value != ""),
        name,
        value,
        "must be a file path or null",
    )


def check_steps(name: str, value: Any) -> None:
    """A number of steps an episode or drift window may hold (see MAX_EPISODE_STEPS)."""
    check_int(name, value)
    require(
        value <= MAX_EPISODE_STEPS,
        name,
        value,
        f"at most {MAX_EPISODE_STEPS} steps: every drift window would hold {value + 1} "
        f"positions, {_bytes((value + 1) * 8.0)} per window",
    )


def check_episodes(name: str, value: Any) -> None:
    """A number of episodes (see MAX_EPISODES); each evaluated episode keeps a 34-byte record."""
    check_int(name, value)
    require(
        value <= MAX_EPISODES,
        name,
        value,
        f"at most {MAX_EPISODES} episodes (their records alone would need {_bytes(34.0 * value)})",
    )


def check_num_envs(name: str, value: Any) -> None:
    check_int(name, value, 1, MAX_NUM_ENVS)


OBSERVATION_FIELDS = (
    "observation",
    "observe_step_fraction",
    "observe_target_speed",
    "observe_start",
    "observe_belief",
    "observe_belief_sectors",
    "measure_currents",
    "pinger_range_m",
    "pinger_bearing_noise_deg",
)
"""The :class:`EnvConfig` fields that choose what the AUVs observe: a trained policy brings its
own, and an open-loop plan depends on none of them. The pinger's fields are among them: the
beacon is information only (a success still needs the sonar), so a plan flown open-loop is the
same plan with or without it."""


@dataclass(frozen=True)
class EnvConfig:
    """The world: area, AUVs, sonar, sensing and endings (paper §3.1, §4.1; docs/design.md, "The world")."""

    area_m: float = 20_000.0
    """Side of the square search area D, metres; D = [0, area_m]^2 (paper §4.1)."""
    num_agents: int = 4
    """Number of AUVs (paper §4.1: four)."""
    start_positions_m: tuple[tuple[float, float], ...] | None = None
    """AUV starts, metres; None puts them at the corners (0,0), (L,0), (0,L), (L,L) (eq. 6)."""
    step_s: float = 120.0
    """Time step, seconds; AUVs and target move once per step (paper §4.1: 2 min)."""
    max_speed_mps: float = 4.0
    """Largest commanded AUV speed over ground, m/s (paper §4.1)."""
    min_separation_m: float = 50.0
    """A move bringing two AUVs closer than this is cancelled for both (constraint b)."""
    sonar: str = "disk"
    """Detection model: ``disk`` (within range at the end of a step) or ``sector_scan``."""
    sonar_range_m: float = 1_000.0
    """Sonar detection range, metres (paper §4.1)."""
    beam_width_deg: float = 3.0
    """Horizontal beam width of the sector-scanning sonar, degrees (paper §4.1)."""
    sound_speed_mps: float = 1_500.0
    """Speed of sound, m/s; one ping per 2 * range / sound speed."""
    position_noise_m: float = 20.0
    """Std of the Gaussian noise on observed (never true) AUV coordinates, metres."""
    max_steps: int = 400
    """Time limit t_m in steps; reaching it truncates the episode (docs/design.md, "The world")."""
    observation: str = "coords"
    """What an agent observes: ``coords`` (MADDPG) or ``matsmi`` (coords + 8 map features)."""
    observe_step_fraction: bool = False
    """Append t / max_steps to every observation."""
    auv_in_current: bool = False
    """Let the current carry the AUVs too (default: AUVs are commanded over ground)."""
    start_spread_m: float = 0.0
    """Each episode moves every AUV's start by a uniform offset in [-s, s]^2 (reflected into D);
    0 starts every episode from the same positions."""
    observe_target_speed: bool = False
    """Append the episode's speed class / max_speed_mps to every observation (what a search
    planner knows of the drift; useful with ``target_speed_choices``)."""
    observe_start: bool = False
    """Append the agent's own start position of the episode (x, y / area_m): with
    ``start_spread_m`` it tells the agent how far its start moved."""
    observe_belief: bool = False
    """Append 6 features of the undetected mass of a sample of ``belief_samples`` target
    futures (its centroid's offset, alive fraction, share about to leave D, spread; ours)."""
    observe_belief_sectors: bool = False
    """With ``observe_belief``: append 16 more, where that mass lies around the agent: its
    share in each of the 8 sectors of the map features, then the same shares with each future
    discounted by its distance (:meth:`matsmi.sim.belief.BeliefMass.sectors`; ours). A
    centroid is one point; a posterior shaped by what the AUVs heard is often a ring."""
    measure_currents: bool = False
    """Every AUV measures the true current where it is, at the start and after every step (its
    Doppler profiler), and every agent observes the team's measurements (2N values, see
    :mod:`matsmi.sim.observations`); needs ``drift=field`` (docs/worlds-currents.md)."""
    current_noise_mps: float = CURRENT_NOISE_MPS
    """``measure_currents``: std of the measurement noise per component, m/s in the current
    field's own units (scaled with the field, like its error). The default is a Doppler
    profiler's figure averaged over a step (:data:`CURRENT_NOISE_MPS`)."""
    pinger_range_m: float | None = None
    """The target carries an acoustic beacon (an underwater locator beacon: 37.5 kHz, one ping a
    second) and this is its hearing range, metres: the distance at which an AUV hears it in
    half the steps, nearer more often, farther less (:mod:`matsmi.sim.pinger`). None: no
    beacon. The Dukane DK-100 manual (03-TM-0037) gives 1 800-3 600 m; the ``pinger`` preset
    sets 3 000 m. Hearing it is information only: a success still needs the sonar. Not
    required to exceed ``sonar_range_m`` (an ablation may shrink it that far)."""
    pinger_bearing_noise_deg: float | None = None
    """With a beacon: an AUV that hears it also measures the bearing to the target, with
    Gaussian noise of this std, degrees (0 = exact); None: no bearings, hearing alone."""

    def __post_init__(self) -> None:
        check_length("area_m", self.area_m, MIN_AREA_M)
        check_int("num_agents", self.num_agents)
        check_range("step_s", self.step_s, MIN_STEP_S, MAX_STEP_S, "seconds")
        check_speed("max_speed_mps", self.max_speed_mps)
        check_length("min_separation_m", self.min_separation_m, 0.0)
        check_choice("sonar", self.sonar, SONAR_MODELS)
        check_length("sonar_range_m", self.sonar_range_m)
        require(
            is_number(self.beam_width_deg) and 0 < self.beam_width_deg <= 360,
            "beam_width_deg",
            self.beam_width_deg,
            "must be in (0, 360]",
        )
        check_range("sound_speed_mps", self.sound_speed_mps, 1.0, MAX_SOUND_SPEED_MPS, "m/s")
        check_length("position_noise_m", self.position_noise_m, 0.0)
        check_steps("max_steps", self.max_steps)
        check_choice("observation", self.observation, OBSERVATIONS)
        for name in (
            "observe_step_fraction",
            "auv_in_current",
            "observe_target_speed",
            "observe_belief",
            "observe_belief_sectors",
            "observe_start",
            "measure_currents",
        ):
            check_bool(name, getattr(self, name))
        require(
            self.observe_belief or not self.observe_belief_sectors,
            "observe_belief_sectors",
            self.observe_belief_sectors,
            "the sectors are of the belief features' sample: set observe_belief=true too",
        )
        check_length("start_spread_m", self.start_spread_m, 0.0)
        check_range("current_noise_mps", self.current_noise_mps, 0.0, MAX_SPEED_MPS, "m/s")
        require(
            self.measure_currents or self.current_noise_mps == CURRENT_NOISE_MPS,
            "current_noise_mps",
            self.current_noise_mps,
            "only measure_currents=true reads it (set measure_currents=true, or leave it out)",
        )
        self._check_starts()
        self._check_spread()
        self._check_pinger()

    def _check_pinger(self) -> None:
        """A beacon's hearing range, and bearings only with a beacon (without one they would
        be ignored without a word)."""
        if self.pinger_range_m is not None:
            check_length("pinger_range_m", self.pinger_range_m)
        noise = self.pinger_bearing_noise_deg
        if noise is None:
            return
        check_range("pinger_bearing_noise_deg", noise, 0.0, 180.0, "degrees")
        require(
            self.pinger_range_m is not None,
            "pinger_bearing_noise_deg",
            noise,
            "bearings need a beacon: set pinger_range_m too (or leave pinger_bearing_noise_deg "
            "out)",
        )

    def _check_spread(self) -> None:
        """Spread starts never conflict: each moves at most sqrt(2) s (reflection into D only
        shortens a move), so every pair keeps its gap minus 2 sqrt(2) s."""
        if not self.start_spread_m:
            return
        starts = self.starts()
        gaps = [math.dist(a, b) for k, a in enumerate(starts) for b in starts[k + 1 :]]
        if not gaps:
            return
        largest = (min(gaps) - self.min_separation_m) / (2.0 * math.sqrt(2.0))
        require(
            self.start_spread_m <= largest,
            "start_spread_m",
            self.start_spread_m,
            f"at most {largest:g} m here: two starts {min(gaps):g} m apart, each moved up to "
            f"sqrt(2) * start_spread_m, must stay min_separation_m={self.min_separation_m:g} apart",
        )

    def _check_starts(self) -> None:
        if self.start_positions_m is None:
            require(
                self.num_agents <= 4,
                "num_agents",
                self.num_agents,
                "at most 4 with the default corner starts; give start_positions_m for more",
            )
            return
        require(
            isinstance(self.start_positions_m, (list, tuple)),
            "start_positions_m",
            self.start_positions_m,
            "must be a list of (x, y) positions in metres, like [[0, 0], [100, 0]]",
        )
        starts = tuple(
            check_pair(f"start_positions_m[{k}]", p) for k, p in enumerate(self.start_positions_m)
        )
        object.__setattr__(self, "start_positions_m", starts)
        require(
            len(starts) >= self.num_agents,
            "start_positions_m",
            self.start_positions_m,
            f"needs at least num_agents={self.num_agents} positions, got {len(starts)}",
        )
        for k, p in enumerate(starts[: self.num_agents]):
            require(
                all(0.0 <= c <= self.area_m for c in p),
                f"start_positions_m[{k}]",
                p,
                f"must be (x, y) inside D = [0, {self.area_m:g}]^2 metres",
            )
        for a in range(self.num_agents):
            for b in range(a + 1, self.num_agents):
                gap = math.dist(starts[a], starts[b])
                require(
                    gap >= self.min_separation_m,
                    "start_positions_m",
                    self.start_positions_m,
                    f"starts {a} and {b} are {gap:g} m apart, closer than "
                    f"min_separation_m={self.min_separation_m:g}",
                )

    def starts(self) -> tuple[tuple[float, float], ...]:
        """The AUV start positions actually used, metres (eq. 6 corners by default)."""
        if self.start_positions_m is not None:
            return self.start_positions_m[: self.num_agents]
        side = self.area_m
        corners = ((0.0, 0.0), (side, 0.0), (0.0, side), (side, side))
        return corners[: self.num_agents]


RECORDED_WHEN_SET = (
    "particles_path",
    "particles_center_lonlat",
    "particles_start_utc",
    "measure_currents",
    "current_noise_mps",
    "current_error",
    "current_error_std_mps",
    "current_error_length_m",
    "current_error_tau_s",
    "current_error_waves",
    "current_error_lead_s",
    "pinger_range_m",
    "pinger_bearing_noise_deg",
    "observe_belief_sectors",
)
"""Fields a scenario's dict holds only when they differ from their defaults (a search case's
drift ensemble, the measured-currents world, the pinger, the belief's sectors): at their
defaults they change nothing, and leaving them out keeps the records written before they
existed byte-identical."""


@dataclass(frozen=True)
class DriftConfig:
    """How the target drifts (docs/design.md, "Drift")."""

    drift: str = "library"
    """Drift model: ``library`` (real drifter windows), ``field`` (a current field), ``synthetic``,
    ``particles`` (a search case's drift ensemble: each episode's target is one particle)."""
    target_speed: float | None = 1.0
    """Speed class, m/s: mean speed the drift is scaled to (paper §4.2: 1, 2, 3); None = native."""
    target_speed_choices: tuple[float, ...] | None = None
    """Speed classes, m/s, one drawn uniformly per episode (``library`` drift); when given, it
    replaces ``target_speed``, which becomes null."""
    tracks: str | None = None
    """CSV of the user's own tracks (track_id,time_s,x_m,y_m or track_id,time_s,lon,lat)."""
    library: str | None = None
    """A track library file (``matsmi data build-library``); None = the shipped Barents library."""
    window_steps: int = 400
    """Length of every library window in steps, the span its speed is scaled over; an episode
    longer than this continues at the window's mean velocity. Independent of max_steps, so a
    different time limit leaves the tracks of an episode set unchanged."""
    window_stride_s: float = 3_600.0
    """Spacing of the start times of library windows cut from each track, seconds."""
    min_window_speed_mps: float = 0.02
    """Library windows slower than this on average are skipped (stationary, cannot be scaled)."""
    field_path: str | None = None
    """CF NetCDF current field for ``drift=field``, relative to the working folder; a path under
    ``src/matsmi/`` names a file matsmi ships, wherever it runs (:meth:`field_file`)."""
    field_u_var: str | None = None
    """Eastward (or grid-x) velocity variable, when the file lacks CF standard names."""
    field_v_var: str | None = None
    """Northward (or grid-y) velocity variable, when the file lacks CF standard names."""
    field_angle_var: str | None = None
    """Grid-angle variable (radians, xi axis to east) for grid-relative velocities (ROMS)."""
    field_center_m: tuple[float, float] = (0.0, 0.0)
    """Where the centre of D sits in the field's local frame (origin = centroid of valid data)."""
    leeway_frac: float = 0.0
    """Leeway (windage): fraction of ``wind_mps`` added to the target's drift."""
    wind_mps: tuple[float, float] = (0.0, 0.0)
    """Uniform wind (east, north), m/s, used with ``leeway_frac``."""
    diffusivity_m2ps: float = 0.0
    """Horizontal random-walk diffusivity added to the field drift, m^2/s."""
    particles_path: str | None = None
    """``drift=particles``: the drift ensemble, an OpenDrift trajectory NetCDF (``matsmi case
    drift`` writes it)."""
    particles_center_lonlat: tuple[float, float] | None = None
    """``drift=particles``: longitude and latitude of the centre of D (the case's local frame)."""
    particles_start_utc: str | None = None
    """``drift=particles``: the UTC time of step 0 (the search start), ISO 8601 with ``Z``."""
    tide_major_frac: float = 0.5
    """Synthetic drift: M2 tidal ellipse semi-major axis, as a fraction of target_speed."""
    tide_minor_frac: float = 0.2
    """Synthetic drift: M2 tidal ellipse semi-minor axis, as a fraction of target_speed."""
    ou_sigma_frac: float = 0.2
    """Synthetic drift: stationary std of the Ornstein-Uhlenbeck velocity noise / target_speed."""
    ou_tau_s: float = 3_600.0
    """Synthetic drift: correlation time of the Ornstein-Uhlenbeck noise, seconds."""
    current_error: bool = False
    """``drift=field``: the field is a forecast, not the truth; each episode's target drifts with
    the forecast plus a random, spatially correlated error field of the episode
    (:mod:`matsmi.sim.current_error`, docs/worlds-currents.md). ``drift=particles``: the case's
    currents file (``field_path``) is the forecast, and each target leaves its particle's track
    by the error (:mod:`matsmi.sim.particles`)."""
    current_error_std_mps: float | None = None
    """Std of the error per component, m/s in the field's own units; null: the field file's own
    error maps (MARACOOS ``u_err``/``v_err`` times its signal variance)."""
    current_error_length_m: float = 15_000.0
    """Correlation length of the error (Gaussian covariance), metres: the MARACOOS optimal
    interpolation's decorrelation scale (15 km east and north, stated in the file)."""
    current_error_tau_s: float = 21_600.0
    """Decorrelation time of the error (AR(1) per step), seconds: 6 h, within the hours of
    HF-radar-minus-drifter differences (Ohlmann et al. 2007; Ullman et al. 2006)."""
    current_error_waves: int = 32
    """K, random Fourier wavevectors of the error field (2K features: a cosine and a sine)."""
    current_error_lead_s: float = 0.0
    """``drift=particles``: seconds before the search start over which the error has already
    moved each target off its particle's track (a case's delay from the end of the loss window;
    `--case` sets it), so the probable area at the search start is wider than the ensemble's."""

    def field_file(self) -> Path | None:
        """The file ``field_path`` names. The shipped presets name matsmi's own current fields
        as they lie in the repository, from its root (``src/matsmi/data/NAME``); such a path
        names the installed package's copy, so a preset runs from any folder and from a wheel,
        and the path recorded with every result stays the same string everywhere. Any other
        path is the user's, relative to the working folder."""
        if self.field_path is None:
            return None
        path = Path(self.field_path)
        if not path.is_absolute() and path.parts[:2] == SHIPPED_PREFIX:
            return package_dir().joinpath(*path.parts[2:])
        return path

    def field_options(self) -> dict[str, str | None]:
        """The options :func:`matsmi.ocean.fields.read_current_field` reads ``field_path``
        with (the variable names the scenario gives)."""
        return {
            "u_var": self.field_u_var,
            "v_var": self.field_v_var,
            "angle_var": self.field_angle_var,
        }

    def __post_init__(self) -> None:
        check_choice("drift", self.drift, DRIFT_MODELS)
        self._check_current_error()
        self._check_speed_choices()
        if self.target_speed is not None:
            check_speed("target_speed", self.target_speed)
        for name in ("tracks", "library", "field_path"):
            check_path(name, getattr(self, name))
        self._check_track_sources()
        for name in ("field_u_var", "field_v_var", "field_angle_var"):
            value = getattr(self, name)
            require(
                value is None or (isinstance(value, str) and value != ""),
                name,
                value,
                "must be a variable name or null",
            )
        require(
            self.drift != "field" or self.field_path is not None,
            "field_path",
            self.field_path,
            "drift=field needs field_path (a CF NetCDF current field)",
        )
        self._check_particles()
        require(
            self.drift != "synthetic" or self.target_speed is not None,
            "target_speed",
            self.target_speed,
            "drift=synthetic needs a target_speed in m/s",
        )
        check_steps("window_steps", self.window_steps)
        check_range("window_stride_s", self.window_stride_s, MIN_STEP_S, MAX_DURATION_S, "seconds")
        check_speed("min_window_speed_mps", self.min_window_speed_mps)
        for name, most, unit in (
            ("field_center_m", MAX_OFFSET_M, "m"),
            ("wind_mps", MAX_SPEED_MPS, "m/s"),
        ):
            pair = check_pair(name, getattr(self, name))
            for k, c in enumerate(pair):
                check_magnitude(f"{name}[{k}]", c, most, unit)
            object.__setattr__(self, name, pair)
        for name in ("leeway_frac", "tide_major_frac", "tide_minor_frac", "ou_sigma_frac"):
            check_range(name, getattr(self, name), 0.0, MAX_SPEED_FRACTION, "a fraction of a speed")
        check_range("diffusivity_m2ps", self.diffusivity_m2ps, 0.0, MAX_DIFFUSIVITY_M2PS, "m^2/s")
        check_range("ou_tau_s", self.ou_tau_s, MIN_STEP_S, MAX_DURATION_S, "seconds")

    def _check_current_error(self) -> None:
        """The error model is a field drift's; its settings are read only when it is on."""
        check_bool("current_error", self.current_error)
        require(
            not self.current_error or self.drift in ("field", "particles"),
            "current_error",
            self.current_error,
            "needs drift=field or drift=particles (the error is of a forecast current field; "
            f"drift={self.drift})",
        )
        require(
            not (self.current_error and self.drift == "particles") or self.field_path is not None,
            "field_path",
            self.field_path,
            "current_error=true with drift=particles needs field_path, the case's currents file "
            "the ensemble was drifted on (`--case` sets it)",
        )
        require(
            self.current_error or self.drift != "particles" or self.field_path is None,
            "field_path",
            self.field_path,
            "drift=particles reads a currents file only with current_error=true (set "
            "current_error=true, or leave field_path out)",
        )
        if self.current_error_std_mps is not None:
            check_range("current_error_std_mps", self.current_error_std_mps, 0.0, MAX_SPEED_MPS)
        check_length("current_error_length_m", self.current_error_length_m)
        check_range(
            "current_error_tau_s", self.current_error_tau_s, MIN_STEP_S, MAX_DURATION_S, "seconds"
        )
        check_int("current_error_waves", self.current_error_waves, 1, MAX_ERROR_WAVES)
        check_range(
            "current_error_lead_s", self.current_error_lead_s, 0.0, MAX_DURATION_S, "seconds"
        )
        require(
            self.current_error_lead_s == 0.0 or self.drift == "particles",
            "current_error_lead_s",
            self.current_error_lead_s,
            "only drift=particles (a search case) has a time before the search start",
        )
        if self.current_error:
            return
        for f in fields(self):
            if f.name.startswith("current_error_"):
                require(
                    getattr(self, f.name) == f.default,
                    f.name,
                    getattr(self, f.name),
                    "only current_error=true reads it (set current_error=true, or leave it out)",
                )

    def _check_track_sources(self) -> None:
        """Tracks and a track library are read by library drift only: refuse them under any
        other drift, where they would be ignored without a word."""
        if self.drift == "library":
            return
        for name, what in (("tracks", "tracks CSV"), ("library", "track library")):
            require(
                getattr(self, name) is None,
                name,
                getattr(self, name),
                f"drift={self.drift} reads no {what}; only drift=library drifts along tracks "
                f"(set drift=library, or leave {name} out)",
            )

    def _check_particles(self) -> None:
        """A drift ensemble needs its file, its frame and its start; other drifts read none."""
        names = ("particles_path", "particles_center_lonlat", "particles_start_utc")
        if self.drift != "particles":
            for name in names:
                require(
                    getattr(self, name) is None,
                    name,
                    getattr(self, name),
                    f"only drift=particles reads {name} (drift={self.drift}; leave it out)",
                )
            return
        for name in names:
            require(
                getattr(self, name) is not None,
                name,
                None,
                "drift=particles needs particles_path, particles_center_lonlat and "
                "particles_start_utc (`matsmi evaluate --case` sets them from a case file)",
            )
        check_path("particles_path", self.particles_path)
        lon, lat = check_pair("particles_center_lonlat", self.particles_center_lonlat)
        check_range("particles_center_lonlat[0]", lon, -180.0, 180.0, "degrees east")
        check_range("particles_center_lonlat[1]", lat, -89.0, 89.0, "degrees north")
        object.__setattr__(self, "particles_center_lonlat", (lon, lat))
        require(
            isinstance(self.particles_start_utc, str) and utc_time(self.particles_start_utc),
            "particles_start_utc",
            self.particles_start_utc,
            'must be an ISO 8601 UTC time like "2022-02-21T18:00:00Z"',
        )
        require(
            self.target_speed is None,
            "target_speed",
            self.target_speed,
            "drift=particles drifts at the ensemble's own speed: set target_speed=null",
        )

    def _check_speed_choices(self) -> None:
        choices = self.target_speed_choices
        if choices is None:
            return
        require(
            isinstance(choices, (list, tuple))
            and len(choices) >= 1
            and all(is_number(c) and 0 < c <= MAX_SPEED_MPS for c in choices),
            "target_speed_choices",
            choices,
            f"must be a list of speeds in m/s, > 0 and at most {MAX_SPEED_MPS:g}, like [1, 2, 3]",
        )
        require(
            self.drift == "library",
            "target_speed_choices",
            choices,
            f"needs drift=library (drift={self.drift} has no per-episode speed class)",
        )
        object.__setattr__(self, "target_speed_choices", tuple(float(c) for c in choices))
        object.__setattr__(self, "target_speed", None)

    def speed_classes(self) -> tuple[float, ...] | None:
        """The speed classes an episode may have: the choices, or the one ``target_speed``
        (None for native speed)."""
        if self.target_speed_choices is not None:
            return self.target_speed_choices
        return None if self.target_speed is None else (self.target_speed,)


@dataclass(frozen=True)
class MapConfig:
    """The shared exploration map and its 8-direction features (paper §3.2.1; docs/design.md, "Exploration map and features")."""

    cell_m: float = 1_000.0
    """Side of a map cell, metres."""
    map_memory_steps: int = 50
    """t_m: a cell's count returns to zero this many steps after it was last explored (§4.2)."""
    visual_cells: int = 10
    """l_m: map visual distance, in cells (§4.2)."""
    features: str = "rays"
    """How the 8 directional values are gathered: ``rays`` or ``sectors``."""
    preallocate: bool = True
    """Count unexplored cells nearer another agent as explored in an agent's view (§3.2.1)."""
    comm_range_m: float | None = None
    """Acoustic-modem range: maps merge only between AUVs this close; None = always shared."""

    def __post_init__(self) -> None:
        check_length("cell_m", self.cell_m)
        check_int("map_memory_steps", self.map_memory_steps, 1, 2**31 - 1)
        check_int("visual_cells", self.visual_cells, 1, 4096)
        check_choice("features", self.features, FEATURE_MODES)
        check_bool("preallocate", self.preallocate)
        if self.comm_range_m is not None:
            check_length("comm_range_m", self.comm_range_m)


@dataclass(frozen=True)
class RewardConfig:
    """Reward weights (paper §3.3). Each term is reported separately in the step's info."""

    target_reward: float = 100.0
    """R_target paid on detection at the last step; earlier detections earn more (see below)."""
    target_early_bonus: float = 100.0
    """Extra detection reward scaled by the fraction of time left: + bonus * (1 - t / max_steps)."""
    wall_penalty: float = 1.0
    """R_punish, subtracted for every wall bump (a move clipped at the boundary of D)."""
    new_cell_reward: float = 0.1
    """Paid per cell newly explored (its count was zero) this step."""
    revisit_penalty: float = 0.02
    """Subtracted per cell explored again while it is still remembered."""
    step_penalty: float = 0.0
    """Subtracted every step, a plain time cost."""
    exit_penalty: float = 0.0
    """Subtracted from every agent when the target leaves D unfound (ours, off by default: the
    paper's reward has no such term; it tells a learner that an exit is a loss)."""
    shared_reward: bool = True
    """Pay every agent the team's total (cooperative search) instead of its own terms."""
    reward: str = "paper"
    """``paper``: the terms above; ``belief``: the detection term becomes ``target_reward`` times
    the mass of a fixed sample of target futures detected this step (ours; see
    :mod:`matsmi.sim.rewards`)."""
    belief_samples: int = 256
    """K, the target futures of the belief reward (the world keeps a [B, K] bool mask)."""

    def __post_init__(self) -> None:
        for name in (
            "target_reward",
            "target_early_bonus",
            "wall_penalty",
            "new_cell_reward",
            "revisit_penalty",
            "step_penalty",
            "exit_penalty",
        ):
            check_magnitude(name, getattr(self, name), MAX_REWARD)
        check_bool("shared_reward", self.shared_reward)
        check_choice("reward", self.reward, REWARDS)
        check_int("belief_samples", self.belief_samples, 1, 1 << 20)


SECTIONS: dict[str, type] = {
    "env": EnvConfig,
    "drift": DriftConfig,
    "map": MapConfig,
    "reward": RewardConfig,
}


@dataclass(frozen=True)
class ScenarioConfig:
    """A whole scenario: the world, the drift, the exploration map and the rewards."""

    env: EnvConfig = field(default_factory=EnvConfig)
    drift: DriftConfig = field(default_factory=DriftConfig)
    map: MapConfig = field(default_factory=MapConfig)
    reward: RewardConfig = field(default_factory=RewardConfig)
    name: str = "paper"

    def __post_init__(self) -> None:
        d = self.drift
        require(
            not self.env.measure_currents
            or d.drift == "field"
            or (d.drift == "particles" and d.current_error),
            "measure_currents",
            self.env.measure_currents,
            "needs drift=field, or drift=particles with current_error=true (the AUVs measure a "
            f"current field; drift={d.drift})",
        )
        require(
            self.map.cell_m <= self.env.area_m,
            "cell_m",
            self.map.cell_m,
            f"must not exceed area_m={self.env.area_m:g}",
        )
        side = max(1, math.ceil(self.env.area_m / self.map.cell_m - 1e-9))  # cells per side
        require(
            side * side <= MAX_MAP_CELLS,
            "cell_m",
            self.map.cell_m,
            f"gives a {side} x {side} exploration map on area_m={self.env.area_m:g}, "
            f"{_bytes(MAP_BYTES_PER_CELL * float(side) ** 2)} per environment; at most "
            f"{MAX_MAP_CELLS} cells (cell_m >= {self.env.area_m / math.isqrt(MAX_MAP_CELLS):g})",
        )

    def to_dict(self) -> dict[str, Any]:
        """Plain nested dict (YAML/JSON-ready) of every resolved value; the fields of
        :data:`RECORDED_WHEN_SET` only when they differ from their defaults, so the plan files
        and results matsmi wrote before those fields existed come out byte for byte the same."""
        out: dict[str, Any] = {"name": self.name}
        for section, cls in SECTIONS.items():
            part = getattr(self, section)
            values = _plain(dataclasses.asdict(part))
            left_out = {
                f.name
                for f in fields(cls)
                if f.name in RECORDED_WHEN_SET and getattr(part, f.name) == f.default
            }
            out[section] = {k: v for k, v in values.items() if k not in left_out}
        return out

    def replace(self, **overrides: Any) -> ScenarioConfig:
        """A copy with fields overridden by (possibly section-qualified) name."""
        return _apply(self, overrides)


def _plain(value: Any) -> Any:
    if isinstance(value, dict):
        return {k: _plain(v) for k, v in value.items()}
    if isinstance(value, (tuple, list)):
        return [_plain(v) for v in value]
    return value


def _field_index() -> dict[str, str]:
    """Field name -> section, checking that no name appears in two sections."""
    index: dict[str, str] = {}
    for section, cls in SECTIONS.items():
        for f in fields(cls):
            assert f.name not in index, f"config field {f.name} appears twice"
            index[f.name] = section
    return index


FIELD_SECTION = _field_index()


def coerce(hint: Any, value: Any) -> Any:
    """The value a field of type ``hint`` means: lists become tuples (YAML has no tuples), an
    integer becomes a float where a float is wanted and a whole float (``1e4``) an integer
    where an integer is wanted. Anything else is left for the field's check to refuse, booleans
    included: ``true`` is never a number here."""
    if isinstance(value, list):
        return tuple(tuple(v) if isinstance(v, list) else v for v in value)
    if hint in (float, float | None) and is_int(value):
        try:
            return float(value)
        except OverflowError:
            return value
    if hint in (int, int | None) and isinstance(value, float) and value.is_integer():
        return int(value) if abs(value) < 2**63 else value
    return value


@functools.cache
def field_types(cls: type) -> dict[str, Any]:
    """The type of each field of a config dataclass: ``get_type_hints`` evaluates every
    annotation's text each call (about a millisecond a class), and a scenario is resolved field
    by field, many times per command."""
    return get_type_hints(cls)


def _coerce(section: str, name: str, value: Any) -> Any:
    return coerce(field_types(SECTIONS[section])[name], value)


def _apply(base: ScenarioConfig, overrides: dict[str, Any]) -> ScenarioConfig:
    per_section: dict[str, dict[str, Any]] = {s: {} for s in SECTIONS}
    name = base.name
    for key, value in overrides.items():
        if key == "name":
            require(
                isinstance(value, (str, int, float)) and not isinstance(value, bool),
                "name",
                value,
                "must be a short text",
            )
            name = str(value)
            continue
        section, _, field_name = key.rpartition(".") if isinstance(key, str) else ("", "", key)
        if field_name not in FIELD_SECTION or (section and FIELD_SECTION[field_name] != section):
            raise ConfigError(
                f"unknown config key {value_text(key)}; known keys: {', '.join(sorted(FIELD_SECTION))}"
            )
        section = FIELD_SECTION[field_name]
        per_section[section][field_name] = _coerce(section, field_name, value)
    parts = {
        s: dataclasses.replace(getattr(base, s), **per_section[s])
        if per_section[s]
        else getattr(base, s)
        for s in SECTIONS
    }
    return ScenarioConfig(name=name, **parts)


def _flatten(doc: dict[str, Any], where: str) -> dict[str, Any]:
    """YAML document (sections of fields) -> section-qualified overrides."""
    flat: dict[str, Any] = {}
    given: dict[Any, str] = {}  # field name -> the key that set it

    def put(key: Any, field_name: Any, value: Any) -> None:
        if field_name in given:
            raise ConfigError(
                f"{where}: {value_text(field_name)} is given twice ({given[field_name]} and {key}): "
                "give each field once"
            )
        given[field_name] = str(key)
        flat[key] = value

    for key, value in doc.items():
        if key == "name":
            flat["name"] = value
        elif key in SECTIONS:
            if not isinstance(value, dict):
                raise ConfigError(f"{where}: section {key!r} must be a mapping of fields")
            for sub, subvalue in value.items():
                put(f"{key}.{sub}", sub, subvalue)
        else:
            put(key, key, value)
    return flat


SHIPPED_PREFIX = ("src", "matsmi")
"""How a config names a file matsmi ships: its path in the repository (:meth:`DriftConfig.field_file`)."""


def package_dir() -> Path:
    """The installed ``matsmi`` package's folder (``src/matsmi`` of an editable install)."""
    return Path(str(resources.files("matsmi")))


def preset_dir() -> Path:
    """The directory of the shipped YAML presets."""
    return package_dir() / "configs"


def preset_names() -> list[str]:
    return sorted(p.stem for p in preset_dir().glob("*.yaml"))


def load_scenario(scenario: str | Path = "paper", **overrides: Any) -> ScenarioConfig:
    """Resolve a scenario: a preset name or a YAML path, then keyword overrides on top.

    ``load_scenario("paper", target_speed=3.0, sonar="sector_scan")``.
    """
    path = Path(scenario)
    if path.suffix in (".yaml", ".yml"):
        if not path.is_file():
            raise ConfigError(f"scenario file {str(path)!r} does not exist")
        where = str(path)
    else:
        if str(scenario) not in preset_names():
            raise ConfigError(
                f"unknown scenario preset {str(scenario)!r}; presets: {', '.join(preset_names())}"
                " (or give a path to a .yaml file)"
            )
        path = preset_dir() / f"{scenario}.yaml"
        where = f"preset {scenario}"
    return _apply(_scenario_from_text(read_config_bytes(path, where), where, path.stem), overrides)


@functools.lru_cache(maxsize=64)
def _scenario_from_text(data: bytes, where: str, stem: str) -> ScenarioConfig:
    """The scenario a YAML text holds, kept by its bytes (a config is frozen, so one can be
    shared): a command resolves the same preset many times, and parsing YAML is the slow part
    of a resolution. Keyed by the text read each time, so an edited file is read afresh."""
    doc = parse_yaml(data, where)
    if doc is None:
        doc = {}
    if not isinstance(doc, dict):
        raise ConfigError(f"{where}: must be a mapping of sections")
    flat = _flatten(doc, where)
    flat.setdefault("name", stem)
    try:
        return _apply(ScenarioConfig(), flat)
    except ConfigError as exc:
        raise ConfigError(f"{where}: {exc}") from None


def parse_override(text: str) -> tuple[str, Any]:
    """``key=value`` from the command line; the value is read as YAML (``3``, ``null``, ``[1,2]``)."""
    key, sep, raw = text.partition("=")
    if not sep or not key.strip():
        raise ConfigError(
            f"override {value_text(text)} must look like key=value (for example sonar=disk)"
        )
    return key.strip(), parse_yaml(raw, f"override {value_text(text)}: value")


ALGOS = ("matsmi", "maddpg")
"""The paper's learners (MADDPG with and without the map features)."""
PPO_ALGOS = ("mappo", "ippo")
"""Multi-agent PPO with a centralised or independent critics."""
TRAIN_ALGOS = ALGOS + PPO_ALGOS
"""Every algorithm ``matsmi train`` takes."""
ALGO_LABELS = {"matsmi": "MATSMI", "maddpg": "MADDPG", "mappo": "MAPPO", "ippo": "IPPO"}
"""How tables and reports name each algorithm."""
WARM_STARTS = ("none", "spiral", "optimized", "replan")
"""Warm starts of the PPO actor: none, or the planner whose route is cloned first."""
DEVICES = ("cpu", "cuda")
ACTOR_OTHER_ACTIONS = ("buffer", "current")


@dataclass(frozen=True)
class RunConfig:
    """What every algorithm's run reads: its length, seed, environments, network width, reward
    scale, gradient clip, evaluation, checkpoints and device. :class:`MaddpgConfig` and
    :class:`PpoConfig` add each algorithm's own keys (paper §2.3, §3.2.2, §3.4; Lowe et al.
    2017; :mod:`matsmi.rl.ppo`).

    Each default says where it comes from: "MADDPG" = the original paper and code (Lowe et al.,
    NeurIPS 2017), "paper" = the MATSMI paper, "ours" = our tuning in this world.
    """

    algo: str = "matsmi"
    """``matsmi`` (actors and critics also see the 8 map features) or ``maddpg`` (coordinates),
    MADDPG learners; ``mappo`` / ``ippo``: PPO with a centralised / independent critics
    (:mod:`matsmi.rl.ppo`; both observe the map features)."""
    episodes: int = 10_000
    """Training episodes (paper §4.2: 10 000)."""
    seed: int = 0
    """Seeds the world's episodes, the networks, the replay sampling and the exploration noise."""
    num_envs: int = 32
    """Environments stepped together to gather experience (ours: throughput on 2 cores)."""
    hidden: int = 64
    """Units in each of the two hidden layers of actors and critics (MADDPG: 64)."""
    max_grad_norm: float = 0.5
    """Gradient-norm clip of each agent's actor and critic (MADDPG: 0.5; PPO: one global clip)."""
    reward_scale: float = 0.1
    """Rewards are multiplied by this before learning (ours: detection pays 100-200)."""
    eval_every: int = 500
    """Episodes between evaluations of the noise-free policy on a fixed episode set."""
    eval_episodes: int = 100
    """Episodes of that fixed evaluation set."""
    eval_seed: int = 1_000_003
    """Seed of the fixed evaluation set (distinct from training seeds)."""
    checkpoint_every: int = 250
    """Episodes between checkpoints (written atomically)."""
    device: str = "cpu"
    """Torch device of the PPO learner, ``cpu`` or ``cuda`` (MADDPG runs on the CPU)."""
    torch_threads: int = 1
    """CPU threads of torch in the training process (ours: 1, as ``matsmi reproduce`` runs one
    process per core; one run alone on an idle machine trains faster with one per core,
    docs/benchmarks.md). Kept with the run: torch promises identical numbers only at one count
    (1 and 2 gave identical MAPPO parameters in a measured run)."""

    FOR_ALGOS = TRAIN_ALGOS
    """The algorithms a config of this class trains (each subclass narrows it)."""

    def __post_init__(self) -> None:
        self.check()

    def check(self) -> None:
        """Refuse a bad value (ConfigError naming the key); subclasses add their own keys."""
        check_choice("algo", self.algo, self.FOR_ALGOS)
        for name in ("episodes", "eval_every", "checkpoint_every"):
            check_episodes(name, getattr(self, name))
        check_num_envs("num_envs", self.num_envs)
        check_num_envs("eval_episodes", self.eval_episodes)  # evaluated side by side
        check_int("hidden", self.hidden, 1, 4096)
        check_seed("seed", self.seed)
        check_seed("eval_seed", self.eval_seed)
        check_int("torch_threads", self.torch_threads, 1, 256)
        for name in ("reward_scale", "max_grad_norm"):
            check_positive(name, getattr(self, name))
        check_choice("device", self.device, DEVICES)
        require(
            self.device == "cpu" or self.algo in PPO_ALGOS,
            "device",
            self.device,
            f"only {' and '.join(PPO_ALGOS)} run on cuda; algo={self.algo} runs on cpu",
        )

    def warm_starts(self) -> bool:
        """Whether the actor is cloned from a planner first (:class:`WarmStartConfig`; the
        MADDPG learners start from scratch)."""
        return False

    def observation(self) -> str:
        """The world observation this algorithm needs (MAPPO / IPPO: the paper's map features)."""
        return "coords" if self.algo == "maddpg" else "matsmi"


@dataclass(frozen=True)
class MaddpgConfig(RunConfig):
    """A MADDPG / MATSMI run (:mod:`matsmi.rl.maddpg`): the shared keys, then the off-policy
    learner's: discount, learning rates, target updates, replay and exploration noise."""

    actor_lr: float = 1e-3
    """Adam learning rate of the actors (ours; MADDPG used 1e-2 on the particle tasks)."""
    critic_lr: float = 1e-3
    """Adam learning rate of the critics (ours; MADDPG used 1e-2)."""
    gamma: float = 0.95
    """Discount (MADDPG: 0.95)."""
    tau: float = 0.01
    """Soft target update rate (MADDPG: 0.01)."""
    batch_size: int = 1024
    """Minibatch of transitions per update (MADDPG: 1024)."""
    buffer_size: int = 100_000
    """Replay capacity in transitions (ours: the last 1 000-2 000 episodes here; keeps checkpoints small)."""
    learning_starts: int = 5_000
    """Transitions gathered before the first update (ours)."""
    updates_per_step: float = 0.5
    """Learner updates per world step of num_envs environments (ours)."""
    noise_start: float = 0.5
    """Std of the Gaussian exploration noise on actions at the start (ours)."""
    noise_end: float = 0.05
    """Std of the exploration noise at the end of the schedule (ours)."""
    noise_decay_episodes: int = 5_000
    """Episodes over which the noise std falls linearly from start to end (ours)."""
    actor_reg: float = 1e-3
    """Penalty on the squared actor pre-activations, keeps tanh out of saturation (MADDPG)."""
    actor_other_actions: str = "buffer"
    """Eq. 5: the other agents' actions in the actor update, from the replay ``buffer``
    (original MADDPG) or from their ``current`` policies."""

    FOR_ALGOS = ALGOS

    def check(self) -> None:
        super().check()
        check_choice("actor_other_actions", self.actor_other_actions, ACTOR_OTHER_ACTIONS)
        check_episodes("noise_decay_episodes", self.noise_decay_episodes)
        check_int("buffer_size", self.buffer_size, 1, 10**8)
        check_int("batch_size", self.batch_size, 1, self.buffer_size)
        check_int("learning_starts", self.learning_starts, 0)
        for name in ("actor_lr", "critic_lr"):
            check_positive(name, getattr(self, name))
        for name in ("updates_per_step", "noise_start", "noise_end", "actor_reg"):
            check_non_negative(name, getattr(self, name))
        require(
            is_number(self.gamma) and 0 <= self.gamma < 1, "gamma", self.gamma, "must be in [0, 1)"
        )
        require(is_number(self.tau) and 0 <= self.tau <= 1, "tau", self.tau, "must be in [0, 1]")


@dataclass(frozen=True)
class WarmStartConfig:
    """The warm start of a PPO actor (:mod:`matsmi.rl.warm_start`): behaviour cloning from a
    planner's route before the first PPO step. Part of every :class:`PpoConfig`."""

    warm_start: str = "none"
    """PPO only: behaviour-clone the actor from a planner first: a route, ``spiral`` or
    ``optimized``; the closed-loop ``replan`` (worlds with a beacon or measured currents); or
    ``none`` (ours; :mod:`matsmi.rl.warm_start`; needs observe_step_fraction, and
    observe_target_speed where the speed class varies)."""
    warm_rounds: int = 4
    """DAgger rounds of the warm start: the teacher's rollout, then the student's (ours)."""
    warm_epochs: int = 5
    """Passes over the labels gathered so far in each warm-start round (ours)."""
    warm_value_updates: int = 10
    """PPO updates after a warm start that train the critic alone, the actor held (ours)."""

    def warm_starts(self) -> bool:
        return self.warm_start != "none"

    def check_warm_start(self) -> None:
        """Refuse a bad warm-start value (ConfigError naming the key)."""
        check_choice("warm_start", self.warm_start, WARM_STARTS)
        check_int("warm_rounds", self.warm_rounds, 1, 100)
        check_int("warm_epochs", self.warm_epochs, 1, 1000)
        check_int("warm_value_updates", self.warm_value_updates, 0)


@dataclass(frozen=True)
class PpoConfig(WarmStartConfig, RunConfig):
    """A MAPPO / IPPO run (:mod:`matsmi.rl.ppo`): the shared keys, the warm start
    (:class:`WarmStartConfig`), then the on-policy learner's ``ppo_*`` keys."""

    algo: str = "mappo"
    ppo_gamma: float = 0.99
    """Discount of MAPPO / IPPO (ours: sees ~100 steps, one pass over D; ``gamma`` is MADDPG's)."""
    ppo_lr: float = 3e-4
    """Adam learning rate of the PPO actor and critic (PPO: Schulman et al. 2017, MuJoCo)."""
    rollout_steps: int = 64
    """World steps of every environment gathered before each PPO update (ours)."""
    ppo_epochs: int = 4
    """Passes over each rollout (MAPPO, Yu et al. 2022: 5-15; ours: fewer, larger rollouts)."""
    minibatches: int = 4
    """Minibatches each PPO epoch splits the rollout into (MAPPO: 1-4)."""
    clip_ratio: float = 0.2
    """PPO probability-ratio clip epsilon (PPO and MAPPO: 0.2)."""
    gae_lambda: float = 0.95
    """GAE lambda (Schulman et al. 2016; MAPPO: 0.95)."""
    entropy_coef: float = 0.0
    """Weight of the Gaussian policy's entropy bonus in the PPO loss (CleanRL continuous: 0)."""
    value_coef: float = 0.5
    """Weight of the value loss in the PPO loss (CleanRL: 0.5)."""
    init_action_std: float = 0.5
    """Initial std of the PPO Gaussian actor (a learned, state-independent log-std; ours)."""
    heading_actions: bool = False
    """The actor picks a heading and the AUV flies it at full speed: the world's action is the
    Gaussian's sample (in evaluation its mean) scaled to length 1, not clipped to [-1, 1]
    (ours: the closed-loop searchers always fly at full speed, and a clone that averages their
    headings flies slowly; docs/results/information.md)."""

    FOR_ALGOS = PPO_ALGOS

    def check(self) -> None:
        super().check()
        self.check_warm_start()
        require(
            is_number(self.ppo_gamma) and 0 <= self.ppo_gamma < 1,
            "ppo_gamma",
            self.ppo_gamma,
            "must be in [0, 1)",
        )
        require(
            is_number(self.gae_lambda) and 0 <= self.gae_lambda <= 1,
            "gae_lambda",
            self.gae_lambda,
            "must be in [0, 1]",
        )
        check_int("rollout_steps", self.rollout_steps, 1, MAX_EPISODE_STEPS)
        check_int("ppo_epochs", self.ppo_epochs, 1, 1000)
        check_int("minibatches", self.minibatches, 1, self.rollout_steps * self.num_envs)
        for name in ("ppo_lr", "clip_ratio", "init_action_std"):
            check_positive(name, getattr(self, name))
        for name in ("entropy_coef", "value_coef"):
            check_non_negative(name, getattr(self, name))
        check_bool("heading_actions", self.heading_actions)


TrainConfig = MaddpgConfig | PpoConfig
"""A training run's config: the class its ``algo`` names (:func:`train_config_class`)."""

_NOT_PPO = {
    "gamma": "PPO's discount is ppo_gamma",
    "actor_lr": "PPO's learning rate (actor and critic) is ppo_lr",
    "critic_lr": "PPO's learning rate (actor and critic) is ppo_lr",
    "tau": "PPO has no target networks",
    "batch_size": "PPO splits each rollout into minibatches",
    "buffer_size": "PPO learns from a rollout of rollout_steps steps, not a replay buffer",
    "learning_starts": "PPO updates after each rollout of rollout_steps steps",
    "updates_per_step": "PPO makes ppo_epochs passes over each rollout of rollout_steps steps",
    "noise_start": "PPO explores by its Gaussian actor, whose first std is init_action_std",
    "noise_end": "PPO explores by its Gaussian actor, whose first std is init_action_std",
    "noise_decay_episodes": "PPO explores by its Gaussian actor, whose std it learns",
    "actor_reg": "PPO's actor loss is clipped (clip_ratio) and has an entropy_coef bonus",
    "actor_other_actions": "PPO's actor update uses no other agent's actions",
}
"""For each MADDPG key, what a MAPPO / IPPO run has instead (the refusal says it)."""
_NOT_MADDPG = {
    "ppo_gamma": "MADDPG's discount is gamma",
    "ppo_lr": "MADDPG's learning rates are actor_lr and critic_lr",
    "rollout_steps": "MADDPG learns from a replay buffer (buffer_size, batch_size)",
    "ppo_epochs": "MADDPG makes updates_per_step updates per world step",
    "minibatches": "MADDPG samples batch_size transitions per update",
    "clip_ratio": "MADDPG's actor follows its critic, unclipped; its penalty is actor_reg",
    "gae_lambda": "MADDPG's critic learns one-step targets, with discount gamma",
    "entropy_coef": "MADDPG explores by noise (noise_start, noise_end)",
    "value_coef": "MADDPG's critics learn with their own rate, critic_lr",
    "init_action_std": "MADDPG explores by noise on its actions, starting at noise_start",
    "heading_actions": "MADDPG flies its actor's actions as they are, clipped to [-1, 1]",
    **{
        f.name: f"only {' and '.join(PPO_ALGOS)} warm-start; MADDPG learners start from scratch"
        for f in fields(WarmStartConfig)
    },
}
"""For each PPO key, what a MADDPG / MATSMI run has instead (the refusal says it)."""


def train_config_class(algo: Any) -> type[MaddpgConfig] | type[PpoConfig]:
    """The config class of ``algo`` (refused unless one of TRAIN_ALGOS)."""
    check_choice("algo", algo, TRAIN_ALGOS)
    return PpoConfig if algo in PPO_ALGOS else MaddpgConfig


def algo_keys(algo: Any) -> set[str]:
    """The training keys ``algo`` reads: the shared ones and its own."""
    return {f.name for f in fields(train_config_class(algo))}


def train_keys() -> set[str]:
    """Every training key of every algorithm."""
    return algo_keys(ALGOS[0]) | algo_keys(PPO_ALGOS[0])


def _refuse_unknown_keys(values: dict[str, Any]) -> None:
    known = train_keys()
    unknown = sorted(set(values) - known)
    if unknown:
        raise ConfigError(
            f"unknown training key {value_text(unknown[0])}; known keys: {', '.join(sorted(known))}"
        )


def refuse_other_algorithms_keys(algo: Any, values: dict[str, Any]) -> None:
    """A ConfigError for the first key of ``values`` that ``algo`` does not read, naming the
    key it reads instead (``gamma`` for mappo: "PPO's discount is ppo_gamma"); a key no
    algorithm has, with the list of known ones."""
    _refuse_unknown_keys(values)
    foreign = sorted(set(values) - algo_keys(algo))
    if foreign:
        key = foreign[0]
        instead = (_NOT_PPO if algo in PPO_ALGOS else _NOT_MADDPG)[key]
        raise ConfigError(
            f"training key {key}={value_text(values[key])} is not a{'n' if algo == 'ippo' else ''} "
            f"{algo} setting: {instead}"
        )


def make_train_config(**values: Any) -> TrainConfig:
    """The config of ``values["algo"]`` (default matsmi) from keyword values; a key no
    algorithm has is refused with the list of known ones, and a key of another algorithm
    (``gamma`` for mappo) with the key this one uses instead
    (:func:`refuse_other_algorithms_keys`)."""
    _refuse_unknown_keys(values)
    algo = coerce(str, values.get("algo", RunConfig.algo))
    cls = train_config_class(algo)
    refuse_other_algorithms_keys(algo, values)
    hints = field_types(cls)
    return cls(**{k: coerce(hints[k], v) for k, v in values.items()})


def own_train_values(values: dict[str, Any], algo: Any = None) -> dict[str, Any]:
    """The keys of ``values`` that ``algo`` (default: ``values["algo"]``, or matsmi) reads,
    and any key no algorithm has (for :func:`make_train_config` to refuse). A run's
    ``config.yaml`` (and the config inside its ``policy.pt``) written before the configs were
    split per algorithm holds every algorithm's keys, the other algorithm's at values it never
    read; a grid's shared ``train_set`` holds the keys of each of its algorithms."""
    algo = values.get("algo", RunConfig.algo) if algo is None else algo
    if algo not in TRAIN_ALGOS:
        return dict(values)
    own, known = algo_keys(algo), train_keys()
    return {k: v for k, v in values.items() if k in own or k not in known}
