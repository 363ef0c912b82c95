"""Configuration: frozen, validated dataclasses, YAML presets and overrides.

The dataclasses are the schema; the YAML files in ``configs/`` hold values. A scenario is a
:class:`ScenarioConfig` made of four sections (``env``, ``drift``, ``map``, ``reward``). Every field
name is unique across the sections, so an override can name a field alone
(``make_world(8, target_speed=3.0)``) or with its section (``drift.target_speed=3.0`` on the
command line). Every value is checked when the dataclass is built: a bad value raises
:class:`~matsmi.errors.ConfigError` naming the field, the value and what is allowed.

Defaults follow the paper (Sensors 2022, 22, 8562, §4.1) and ``DESIGN.md`` §1-§3.
"""

from __future__ import annotations

import dataclasses
import math
from dataclasses import dataclass, field, fields
from importlib import resources
from pathlib import Path
from typing import Any, get_type_hints

import yaml

from matsmi.errors import ConfigError

SONAR_MODELS = ("disk", "sector_scan")
DRIFT_MODELS = ("library", "field", "synthetic")
OBSERVATIONS = ("coords", "matsmi")
FEATURE_MODES = ("rays", "sectors")


def _require(ok: bool, name: str, value: Any, allowed: str) -> None:
    if not ok:
        raise ConfigError(f"{name}={value!r} is not allowed: {allowed}")


def _positive(name: str, value: float) -> None:
    _require(
        isinstance(value, (int, float)) and math.isfinite(value) and value > 0,
        name,
        value,
        "must be a finite number > 0",
    )


def _non_negative(name: str, value: float) -> None:
    _require(
        isinstance(value, (int, float)) and math.isfinite(value) and value >= 0,
        name,
        value,
        "must be a finite number >= 0",
    )


def _positive_int(name: str, value: int) -> None:
    _require(
        isinstance(value, int) and not isinstance(value, bool) and value >= 1,
        name,
        value,
        "must be an integer >= 1",
    )


def _choice(name: str, value: str, choices: tuple[str, ...]) -> None:
    _require(value in choices, name, value, f"must be one of {', '.join(choices)}")


def _finite(name: str, value: float) -> None:
    _require(
        isinstance(value, (int, float)) and math.isfinite(value),
        name,
        value,
        "must be a finite number",
    )


@dataclass(frozen=True)
class EnvConfig:
    """The world: area, AUVs, sonar, sensing and endings (paper §3.1, §4.1; DESIGN §1)."""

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
    """Time limit t_m in steps; reaching it truncates the episode (DESIGN §1)."""
    observation: str = "coords"
    """What an agent observes: ``coords`` (MADDPG) or ``matsmi`` (coords + 8 map features)."""
    observe_step_fraction: bool = False
    """Append t / max_steps to every observation."""
    auv_in_current: bool = False
    """Let the current carry the AUVs too (default: AUVs are commanded over ground)."""

    def __post_init__(self) -> None:
        _positive("area_m", self.area_m)
        _positive_int("num_agents", self.num_agents)
        _positive("step_s", self.step_s)
        _positive("max_speed_mps", self.max_speed_mps)
        _non_negative("min_separation_m", self.min_separation_m)
        _choice("sonar", self.sonar, SONAR_MODELS)
        _positive("sonar_range_m", self.sonar_range_m)
        _require(
            isinstance(self.beam_width_deg, (int, float)) and 0 < self.beam_width_deg <= 360,
            "beam_width_deg",
            self.beam_width_deg,
            "must be in (0, 360]",
        )
        _positive("sound_speed_mps", self.sound_speed_mps)
        _non_negative("position_noise_m", self.position_noise_m)
        _positive_int("max_steps", self.max_steps)
        _choice("observation", self.observation, OBSERVATIONS)
        for name in ("observe_step_fraction", "auv_in_current"):
            _require(isinstance(getattr(self, name), bool), name, getattr(self, name), "true/false")
        self._check_starts()

    def _check_starts(self) -> None:
        if self.start_positions_m is None:
            _require(
                self.num_agents <= 4,
                "num_agents",
                self.num_agents,
                "at most 4 with the default corner starts; give start_positions_m for more",
            )
            return
        starts = tuple(tuple(float(c) for c in p) for p in self.start_positions_m)
        object.__setattr__(self, "start_positions_m", starts)
        _require(
            len(starts) >= self.num_agents,
            "start_positions_m",
            self.start_positions_m,
            f"needs at least num_agents={self.num_agents} positions, got {len(starts)}",
        )
        for k, p in enumerate(starts[: self.num_agents]):
            _require(
                len(p) == 2 and all(math.isfinite(c) and 0.0 <= c <= self.area_m for c in p),
                f"start_positions_m[{k}]",
                p,
                f"must be (x, y) inside D = [0, {self.area_m:g}]^2 metres",
            )
        for a in range(self.num_agents):
            for b in range(a + 1, self.num_agents):
                gap = math.dist(starts[a], starts[b])
                _require(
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


@dataclass(frozen=True)
class DriftConfig:
    """How the target drifts (DESIGN §2)."""

    drift: str = "library"
    """Drift model: ``library`` (real drifter windows), ``field`` (a current field), ``synthetic``."""
    target_speed: float | None = 1.0
    """Speed class, m/s: mean speed the drift is scaled to (paper §4.2: 1, 2, 3); None = native."""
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
    """CF NetCDF current field for ``drift=field``."""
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
    tide_major_frac: float = 0.5
    """Synthetic drift: M2 tidal ellipse semi-major axis, as a fraction of target_speed."""
    tide_minor_frac: float = 0.2
    """Synthetic drift: M2 tidal ellipse semi-minor axis, as a fraction of target_speed."""
    ou_sigma_frac: float = 0.2
    """Synthetic drift: stationary std of the Ornstein-Uhlenbeck velocity noise / target_speed."""
    ou_tau_s: float = 3_600.0
    """Synthetic drift: correlation time of the Ornstein-Uhlenbeck noise, seconds."""

    def __post_init__(self) -> None:
        _choice("drift", self.drift, DRIFT_MODELS)
        if self.target_speed is not None:
            _positive("target_speed", self.target_speed)
        for name in ("tracks", "library", "field_path"):
            value = getattr(self, name)
            _require(
                value is None or (isinstance(value, str) and value != ""),
                name,
                value,
                "must be a file path or null",
            )
        _require(
            self.drift != "field" or self.field_path is not None,
            "field_path",
            self.field_path,
            "drift=field needs field_path (a CF NetCDF current field)",
        )
        _require(
            self.drift != "synthetic" or self.target_speed is not None,
            "target_speed",
            self.target_speed,
            "drift=synthetic needs a target_speed in m/s",
        )
        _positive_int("window_steps", self.window_steps)
        _positive("window_stride_s", self.window_stride_s)
        _positive("min_window_speed_mps", self.min_window_speed_mps)
        for name in ("field_center_m", "wind_mps"):
            value = tuple(float(c) for c in getattr(self, name))
            object.__setattr__(self, name, value)
            _require(
                len(value) == 2 and all(math.isfinite(c) for c in value),
                name,
                value,
                "must be two finite numbers",
            )
        _non_negative("leeway_frac", self.leeway_frac)
        _non_negative("diffusivity_m2ps", self.diffusivity_m2ps)
        _non_negative("tide_major_frac", self.tide_major_frac)
        _non_negative("tide_minor_frac", self.tide_minor_frac)
        _non_negative("ou_sigma_frac", self.ou_sigma_frac)
        _positive("ou_tau_s", self.ou_tau_s)


@dataclass(frozen=True)
class MapConfig:
    """The shared exploration map and its 8-direction features (paper §3.2.1; DESIGN §3)."""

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
        _positive("cell_m", self.cell_m)
        _positive_int("map_memory_steps", self.map_memory_steps)
        _positive_int("visual_cells", self.visual_cells)
        _choice("features", self.features, FEATURE_MODES)
        _require(isinstance(self.preallocate, bool), "preallocate", self.preallocate, "true/false")
        if self.comm_range_m is not None:
            _positive("comm_range_m", self.comm_range_m)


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
            _finite(name, getattr(self, name))
        _require(
            isinstance(self.shared_reward, bool), "shared_reward", self.shared_reward, "true/false"
        )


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
        _require(
            self.map.cell_m <= self.env.area_m,
            "cell_m",
            self.map.cell_m,
            f"must not exceed area_m={self.env.area_m:g}",
        )

    def to_dict(self) -> dict[str, Any]:
        """Plain nested dict (YAML/JSON-ready) of every resolved value."""
        out: dict[str, Any] = {"name": self.name}
        for section in SECTIONS:
            out[section] = _plain(dataclasses.asdict(getattr(self, section)))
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


def _coerce(section: str, name: str, value: Any) -> Any:
    """Turn list values into tuples (YAML has no tuples) and check plain types."""
    hint = get_type_hints(SECTIONS[section])[name]
    if isinstance(value, list):
        value = tuple(tuple(v) if isinstance(v, list) else v for v in value)
    if hint in (float, float | None) and isinstance(value, int) and not isinstance(value, bool):
        value = float(value)
    return value


def _apply(base: ScenarioConfig, overrides: dict[str, Any]) -> ScenarioConfig:
    per_section: dict[str, dict[str, Any]] = {s: {} for s in SECTIONS}
    name = base.name
    for key, value in overrides.items():
        if key == "name":
            name = str(value)
            continue
        section, _, field_name = key.rpartition(".")
        if field_name not in FIELD_SECTION or (section and FIELD_SECTION[field_name] != section):
            raise ConfigError(
                f"unknown config key {key!r}; known keys: {', '.join(sorted(FIELD_SECTION))}"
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
    for key, value in doc.items():
        if key == "name":
            flat["name"] = value
        elif key in SECTIONS:
            if not isinstance(value, dict):
                raise ConfigError(f"{where}: section {key!r} must be a mapping of fields")
            for sub, subvalue in value.items():
                flat[f"{key}.{sub}"] = subvalue
        else:
            flat[key] = value
    return flat


def preset_dir() -> Path:
    """The directory of the shipped YAML presets."""
    return Path(str(resources.files("matsmi") / "configs"))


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
        path = preset_dir() / f"{scenario}.yaml"
        if not path.is_file():
            raise ConfigError(
                f"unknown scenario preset {str(scenario)!r}; presets: {', '.join(preset_names())}"
                " (or give a path to a .yaml file)"
            )
        where = f"preset {scenario}"
    try:
        doc = yaml.safe_load(path.read_text()) or {}
    except yaml.YAMLError as exc:
        raise ConfigError(f"{where}: not valid YAML: {exc}") from exc
    if not isinstance(doc, dict):
        raise ConfigError(f"{where}: must be a mapping of sections")
    flat = _flatten(doc, where)
    flat.setdefault("name", Path(path).stem)
    config = _apply(ScenarioConfig(), flat)
    return _apply(config, overrides)


def parse_override(text: str) -> tuple[str, Any]:
    """``key=value`` from the command line; the value is read as YAML (``3``, ``null``, ``[1,2]``)."""
    key, sep, raw = text.partition("=")
    if not sep or not key:
        raise ConfigError(f"override {text!r} must look like key=value (for example sonar=disk)")
    try:
        value = yaml.safe_load(raw)
    except yaml.YAMLError as exc:
        raise ConfigError(f"override {text!r}: value is not valid YAML: {exc}") from exc
    return key.strip(), value


ALGOS = ("matsmi", "maddpg")
ACTOR_OTHER_ACTIONS = ("buffer", "current")


@dataclass(frozen=True)
class TrainConfig:
    """MADDPG / MATSMI hyperparameters (paper §2.3, §3.2.2, §3.4; Lowe et al. 2017).

    Each default says where it comes from: "MADDPG" = the original paper and code (Lowe et al.,
    NeurIPS 2017), "paper" = the MATSMI paper, "ours" = our tuning in this world.
    """

    algo: str = "matsmi"
    """``matsmi`` (actors and critics also see the 8 map features) or ``maddpg`` (coordinates)."""
    episodes: int = 10_000
    """Training episodes (paper §4.2: 10 000)."""
    seed: int = 0
    """Seeds the world's episodes, the networks, the replay sampling and the exploration noise."""
    num_envs: int = 32
    """Environments stepped together to gather experience (ours: throughput on 2 cores)."""
    hidden: int = 64
    """Units in each of the two hidden layers of actors and critics (MADDPG: 64)."""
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
    max_grad_norm: float = 0.5
    """Gradient-norm clip of each agent's actor and critic (MADDPG: 0.5)."""
    actor_reg: float = 1e-3
    """Penalty on the squared actor pre-activations, keeps tanh out of saturation (MADDPG)."""
    reward_scale: float = 0.1
    """Rewards are multiplied by this before learning (ours: detection pays 100-200)."""
    actor_other_actions: str = "buffer"
    """Eq. 5: the other agents' actions in the actor update, from the replay ``buffer``
    (original MADDPG) or from their ``current`` policies."""
    eval_every: int = 500
    """Episodes between evaluations of the noise-free policy on a fixed episode set."""
    eval_episodes: int = 100
    """Episodes of that fixed evaluation set."""
    eval_seed: int = 1_000_003
    """Seed of the fixed evaluation set (distinct from training seeds)."""
    checkpoint_every: int = 250
    """Episodes between checkpoints (written atomically)."""

    def __post_init__(self) -> None:
        _choice("algo", self.algo, ALGOS)
        _choice("actor_other_actions", self.actor_other_actions, ACTOR_OTHER_ACTIONS)
        for name in (
            "episodes",
            "num_envs",
            "hidden",
            "batch_size",
            "buffer_size",
            "noise_decay_episodes",
            "eval_every",
            "eval_episodes",
            "checkpoint_every",
        ):
            _positive_int(name, getattr(self, name))
        _require(
            isinstance(self.seed, int) and not isinstance(self.seed, bool) and self.seed >= 0,
            "seed",
            self.seed,
            "must be an integer >= 0",
        )
        _require(
            isinstance(self.learning_starts, int) and self.learning_starts >= 0,
            "learning_starts",
            self.learning_starts,
            "must be an integer >= 0",
        )
        for name in ("actor_lr", "critic_lr", "reward_scale", "max_grad_norm"):
            _positive(name, getattr(self, name))
        _non_negative("updates_per_step", self.updates_per_step)
        _non_negative("noise_start", self.noise_start)
        _non_negative("noise_end", self.noise_end)
        _non_negative("actor_reg", self.actor_reg)
        _require(
            isinstance(self.gamma, (int, float)) and 0 <= self.gamma < 1,
            "gamma",
            self.gamma,
            "must be in [0, 1)",
        )
        _require(
            isinstance(self.tau, (int, float)) and 0 <= self.tau <= 1,
            "tau",
            self.tau,
            "must be in [0, 1]",
        )

    def observation(self) -> str:
        """The world observation this algorithm needs."""
        return "matsmi" if self.algo == "matsmi" else "coords"


def make_train_config(**values: Any) -> TrainConfig:
    """A TrainConfig from keyword values, refusing unknown keys with the list of known ones."""
    known = {f.name for f in fields(TrainConfig)}
    unknown = sorted(set(values) - known)
    if unknown:
        raise ConfigError(
            f"unknown training key {unknown[0]!r}; known keys: {', '.join(sorted(known))}"
        )
    floats = {f.name for f in fields(TrainConfig) if f.type in ("float", float)}
    coerced = {
        k: float(v) if k in floats and isinstance(v, int) and not isinstance(v, bool) else v
        for k, v in values.items()
    }
    return TrainConfig(**coerced)
