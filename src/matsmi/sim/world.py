"""The batched search world: ``num_envs`` independent episodes stepped as arrays (paper §3.1, §4.1).

State lives in arrays with a leading batch dimension (``[B, ...]``, B = ``num_envs``, N =
``num_agents``); ``step`` has no Python loop over environments or agents. One step, for every
environment at once:

1. the target drifts (see :mod:`matsmi.sim.drift`);
2. each AUV's commanded velocity ``action * max_speed_mps`` (an action longer than 1 is scaled
   back to length 1) moves it for ``step_s``; a move leaving D is clipped to the boundary and
   flagged as a wall bump (see :mod:`matsmi.sim.kinematics`); moves that would bring two AUVs closer than ``min_separation_m`` are
   cancelled for both (repeated until no conflict is left; positions before the step are always
   valid, so this ends within N rounds);
3. the sonar tests the true positions (see :mod:`matsmi.sim.sonar`); with
   ``measure_currents`` each AUV measures the true current where it now is (a Doppler
   profiler: the truth + Gaussian noise, ``current_measured_mps``);
   with a beacon on the target (``pinger_range_m``), each AUV then hears it or not, and with
   ``pinger_bearing_noise_deg`` measures a noisy bearing to it (see :mod:`matsmi.sim.pinger`):
   information for the observation only, a success still needs the sonar;
4. endings: success (termination) when an AUV detects the target; failure (termination) when
   the target is outside D and was not detected; failure (truncation) at ``max_steps``. The
   search time is the detection step for a success and ``max_steps`` for every failure (docs/design.md, "The world").

Finished episodes reset themselves inside ``step`` ("same-step autoreset"): the observation
returned for a finished environment is the first observation of its next episode, and the last
observation of the finished one is in ``info["final_obs"]`` (as are ``final_pos_m`` and
``final_target_m``). The j-th episode run by environment b has id ``first_b + j * num_envs``,
where ``first_b`` is b unless ``reset(episode_ids=...)`` chose it; every random draw of an
episode is a function of (seed, episode id) only (:mod:`matsmi.sim.rng`), so an episode can be
started directly by its id.

The public interface, which everything outside ``matsmi.sim`` uses: the constructor (a
:class:`~matsmi.sim.drift.DriftModel` may be passed as ``drift=`` in place of the one the
config names), ``reset`` (optionally with given episode ids), ``start_episodes`` (restart
chosen environments), ``step``, ``observe``, ``state`` / ``global_state`` (the centralised
critic's input), the read-only state arrays
(``pos_m``, ``target_m``, ``t``, ``episode_id``, ``auv_start_m``, ``speed_class`` /
``target_speed_mps``, each episode's speed class, and with ``measure_currents``
``current_measured_mps`` [B, N, 2], each AUV's last current measurement, east and north, m/s
in the scaled field's units, with its noise std ``current_noise_mps``,
the pinger's ``heard`` [B, N] bool and
``ping_bearing_rad`` [B, N] float64, radians counter-clockwise from east, NaN where not heard
or without bearings: what each AUV heard this step, nothing at an episode's start and always
nothing without a beacon), ``state_dict`` / ``load_state_dict``
(plain arrays, for checkpoints that hold no pickled objects), and
:class:`matsmi.sim.futures.FutureSampler` for the target's prior.
"""

from __future__ import annotations

from typing import Any

import numpy as np

from matsmi.config import EnvConfig, ScenarioConfig
from matsmi.errors import ConfigError, DataError
from matsmi.memory import check_world_memory
from matsmi.sim import pinger, rng, sonar
from matsmi.sim.belief import BeliefMass
from matsmi.sim.current_belief import CurrentBelief
from matsmi.sim.current_error import measures_currents
from matsmi.sim.drift import DRIFT_MEMBERS, DriftModel, make_drift
from matsmi.sim.exploration import ExplorationMap
from matsmi.sim.kinematics import Separation, move
from matsmi.sim.observations import NUM_FEATURES, ObservationBuilder
from matsmi.sim.rewards import RewardTerms, reward_table
from matsmi.sim.statedict import array_like, load_arrays, save_arrays


def speed_class_scenarios(config: ScenarioConfig) -> list[ScenarioConfig]:
    """One scenario per speed class of ``config`` (each with that fixed ``target_speed``): the
    scenario itself when it has a single class. An episode of class c of ``config`` drifts as
    the same episode of the c-th of these (to the rounding of float32 drift windows)."""
    choices = config.drift.target_speed_choices
    if choices is None:
        return [config]
    return [config.replace(target_speed_choices=None, target_speed=c) for c in choices]


class World:
    """``num_envs`` searches of one scenario, stepped together."""

    def __init__(
        self,
        config: ScenarioConfig,
        num_envs: int,
        seed: int = 0,
        *,
        drift: DriftModel | None = None,
    ) -> None:
        """``drift`` (a :class:`~matsmi.sim.drift.DriftModel` built for ``num_envs``
        environments) replaces the model the config names; the world sets its seed."""
        if not isinstance(num_envs, int) or isinstance(num_envs, bool) or num_envs < 1:
            raise ValueError(f"num_envs={num_envs!r} is not allowed: must be an integer >= 1")
        check_world_memory(config, num_envs)  # before the first big array
        self.config = config
        e = config.env
        self.num_envs = num_envs
        self.num_agents = e.num_agents
        self.area_m = e.area_m
        self.max_steps = e.max_steps
        self.seed = rng.check_seed("seed", seed)
        self._max_move_m = e.max_speed_mps * e.step_s
        self._range2 = e.sonar_range_m**2
        self._arc_rad = sonar.sweep_arc_rad(e)
        self._starts_m = np.asarray(e.starts(), dtype=np.float64)  # [N, 2]
        self._spread_m = e.start_spread_m
        classes = config.drift.speed_classes()
        self._speed_classes_mps = np.asarray(classes if classes is not None else [np.nan])  # [C]
        self._one_class = np.zeros(num_envs, dtype=np.int64)  # [B] every episode's class: 0
        self._one_class.flags.writeable = False
        self._separation = Separation(self.num_agents, e.min_separation_m)
        # flags [B, N] @ this [N] = any over the agents: a bool matmul, several times faster than
        # .any(axis=1) (numpy reduces a short last axis row by row; benchmarks at 1 024 envs).
        self._any_agent = np.ones(self.num_agents, dtype=bool)
        self.drift = make_drift(config, num_envs, self.seed) if drift is None else drift
        self._check_drift()
        self.drift.seed = self.seed
        r = config.reward
        needs_map = e.observation == "matsmi" or r.new_cell_reward != 0 or r.revisit_penalty != 0
        self.map = (
            ExplorationMap(
                config.map,
                area_m=e.area_m,
                sonar_range_m=e.sonar_range_m,
                num_envs=num_envs,
                num_agents=self.num_agents,
            )
            if needs_map
            else None
        )
        self.observations = ObservationBuilder(config)
        self.obs_dim = self.observations.obs_dim
        self.state_dim = self.num_agents * self.obs_dim
        b, n = num_envs, self.num_agents
        self.pos_m = np.zeros((b, n, 2))  # true AUV positions
        self.observed_m = np.zeros((b, n, 2))  # noisy positions the AUVs know
        self.target_m = np.zeros((b, 2))  # true target position
        self.target_start_m = np.zeros((b, 2))  # where the current episode's target started
        self.auv_start_m = np.broadcast_to(self._starts_m, (b, n, 2)).copy()  # [B, N, 2]
        self.t = np.zeros(b, dtype=np.int64)  # steps taken in the current episode
        self.episode_id = np.arange(b, dtype=np.int64)
        self.next_episode_id = np.arange(b, dtype=np.int64)  # id the next start in b runs
        self.beam_start_rad = np.zeros((b, n))  # sector-scan beam bearing at the step's start
        self._pinger = e.pinger_range_m is not None
        self.heard = np.zeros((b, n), dtype=bool)  # [B, N] which AUVs heard the beacon this step
        self.ping_bearing_rad = np.full((b, n), np.nan)  # [B, N] bearing heard, NaN if none
        self.final_pos_m = self.pos_m.copy()
        self.final_target_m = self.target_m.copy()
        self._start_features: np.ndarray | None = None  # [N, 8], set by reset()
        self._envs = np.arange(b)  # [B] every environment's index
        self._unfound = np.full(b, -1)  # [B] detector and detection step when nothing is found
        self._unfound_time = np.full(b, self.max_steps)  # [B] search time if nothing is found
        self._noise = None  # position-sensor noise, drawn ahead (rng.StepNoise)
        if e.position_noise_m > 0:
            # Blocks of 64 steps for a few environments (a draw's fixed cost spread wider), 16
            # for many (fewer draws wasted on episodes that end inside a block).
            block_steps = 64 if b <= 16 else 16
            self._noise = rng.StepNoise(rng.NOISE, 2 * n, b, e.position_noise_m, block_steps)
            self._noise.refill(self.seed, self._envs, self.episode_id, self.t)
        self.current_measured_mps = None  # [B, N, 2] with measure_currents
        self.current_noise_mps = None  # the measurement noise std, scaled like the field
        self._current_noise = None  # its draws (rng.StepNoise of stream MEASURE)
        if e.measure_currents:
            self._start_measuring(e)
        self._belief_reward = r.reward == "belief"
        self.belief = self._make_belief() if self._belief_reward or e.observe_belief else None

    def _start_measuring(self, e: EnvConfig) -> None:
        """``measure_currents``: the drift must know the true current at any point, and the
        noise is scaled like the field it measures (the drift's ``scale``; 1 for a model
        without one) (docs/worlds-currents.md)."""
        if self.drift.uniform_current or not callable(getattr(self.drift, "current", None)):
            name = type(self.drift).__name__
            raise ConfigError(
                f"measure_currents=true needs a drift with a current field (drift={name} has "
                "no current(pos_m, time_s, env)): use drift=field"
            )
        b, n = self.num_envs, self.num_agents
        self.current_noise_mps = e.current_noise_mps * float(getattr(self.drift, "scale", 1.0))
        self.current_measured_mps = np.zeros((b, n, 2))
        block_steps = 64 if b <= 16 else 16
        self._current_noise = rng.StepNoise(
            rng.MEASURE, 2 * n, b, self.current_noise_mps, block_steps
        )
        self._current_noise.refill(self.seed, self._envs, self.episode_id, self.t)

    # ------------------------------------------------------------------ reset
    def reset(self, seed: int | None = None, episode_ids: np.ndarray | None = None) -> np.ndarray:
        """Start episode ``episode_ids[b]`` (default b) in environment b; later episodes of b
        follow at strides of ``num_envs``. Returns observations [B, N, obs_dim]."""
        if seed is not None:
            self.seed = rng.check_seed("seed", seed)
            self.drift.seed = self.seed
        if episode_ids is None:
            self.next_episode_id = np.arange(self.num_envs, dtype=np.int64)
        else:
            self.next_episode_id = self._check_ids(episode_ids, self.num_envs).copy()
        everyone = np.arange(self.num_envs)
        self._start_episodes(everyone)
        obs = self.observe()
        if self.config.env.observation == "matsmi" and not self._spread_m:
            # Every episode starts from the same corners on a fresh map, so its first map
            # features are one constant [N, 8]: autoreset reuses it instead of a second
            # whole-batch features call (benchmarks: about a third of the step).
            first = self.observations.coord_dim
            self._start_features = obs[0, :, first : first + NUM_FEATURES].copy()
        return obs

    def start_episodes(self, env: np.ndarray, episode_ids: np.ndarray | None = None) -> np.ndarray:
        """Abandon the current episodes of environments ``env`` [K] and start new ones: the
        environments' next ids, or ``episode_ids`` [K]. Returns their observations [K, N, obs_dim].
        """
        env = np.asarray(env, dtype=np.int64).reshape(-1)
        if env.size and (env.min() < 0 or env.max() >= self.num_envs):
            raise ValueError(f"environment indices must lie in [0, {self.num_envs})")
        if episode_ids is not None:
            self.next_episode_id[env] = self._check_ids(episode_ids, len(env))
        self._start_episodes(env)
        return self._observe_started(env)

    def _check_drift(self) -> None:
        """Refuse a drift model that lacks what this world reads of it (ConfigError)."""
        name = type(self.drift).__name__
        if not isinstance(self.drift, DriftModel):
            missing = [m for m in DRIFT_MEMBERS if not hasattr(self.drift, m)]
            raise ConfigError(
                f"drift={name} is not a DriftModel: it has no {', '.join(missing)} "
                "(subclass matsmi.sim.drift.DriftBase for the defaults)"
            )
        if self.config.drift.target_speed_choices is not None and self.drift.speed_class is None:
            raise ConfigError(
                f"drift={name} draws no speed_class, but the scenario has "
                "target_speed_choices: use a model that draws each episode's class, or leave "
                "target_speed_choices out"
            )

    @staticmethod
    def _check_ids(episode_ids: np.ndarray, count: int) -> np.ndarray:
        """Whole ids the generator tells apart (:func:`matsmi.sim.rng.check_episode_ids`)."""
        return rng.check_episode_ids(episode_ids, count)

    def _start_episodes(self, env: np.ndarray) -> None:
        """Begin the next episode in environments ``env`` ([K] indices)."""
        ids = self.next_episode_id[env]
        self.next_episode_id[env] += self.num_envs
        # A step's info holds episode_id, target_start_m and t themselves, not copies: they are
        # replaced here, never written in place.
        self.episode_id = self.episode_id.copy()
        self.episode_id[env] = ids
        start_m = self.drift.target_starts(ids, self.area_m)
        self.target_m[env] = start_m
        self.target_start_m = self.target_start_m.copy()
        self.target_start_m[env] = start_m
        if self._spread_m:
            self.pos_m[env] = self.auv_start_m[env] = self._spread_starts(ids)
        else:
            self.pos_m[env] = self._starts_m
        self.t = self.t.copy()
        self.t[env] = 0
        self.beam_start_rad[env] = sonar.beam_start_bearings(self.seed, ids, self.num_agents)
        if self._pinger:  # a started episode has heard nothing yet
            self.heard[env] = False
            self.ping_bearing_rad[env] = np.nan
        self.drift.reset(env, ids, start_m)
        if self.map is not None:
            mask = np.zeros(self.num_envs, dtype=bool)
            mask[env] = True
            self.map.reset(mask)
        if self.belief is not None:
            self.belief.reset(env, self.speed_class[env])
        self._sense(env)

    def _spread_starts(self, ids: np.ndarray) -> np.ndarray:
        """[K, N, 2] the starts moved by ``start_spread_m * (2 u - 1)`` (u uniform, EPISODE
        stream, step 2) and reflected back into D, which keeps the offsets uniform over the
        part of the square inside D."""
        u = rng.uniform(self.seed, ids, rng.EPISODE, 2, 2 * self.num_agents)  # [K, 2N]
        offset = self._spread_m * (2.0 * u - 1.0)
        moved = self._starts_m + offset.reshape(len(ids), self.num_agents, 2)
        return self.area_m - np.abs(self.area_m - np.abs(moved))

    @property
    def speed_class(self) -> np.ndarray:
        """[B] index into ``drift.speed_classes()`` of every running episode's speed class."""
        if self.config.drift.target_speed_choices is None:
            return self._one_class
        return self.drift.speed_class

    @property
    def target_speed_mps(self) -> np.ndarray:
        """[B] every running episode's speed class, m/s (NaN for native speed)."""
        return self._speed_classes_mps[self.speed_class]

    def _make_belief(self) -> BeliefMass:
        """The belief sample (reward or features): K futures of the scenario's own prior, drawn
        once from the planning range of episode ids of this world's seed (never an evaluated
        episode). With several speed classes, K futures of each class, and each episode uses
        its own class's."""
        from matsmi.sim.futures import FutureSampler

        k = self.config.reward.belief_samples
        tracks = []
        moving = measures_currents(self.config)  # the futures move by the measured current
        for config in speed_class_scenarios(self.config):
            sampler = FutureSampler(config, chunk=min(k, 4096))
            tracks.append(sampler.planning_sample(self.seed, k, 1 if moving else None).track_m)
        if moving:
            return CurrentBelief(
                np.stack(tracks)[:, :, 0],
                self.num_envs,
                self.area_m,
                self.config.env.sonar_range_m,
                self.drift,
                self.current_noise_mps,
                self.config.env.step_s,
            )
        return BeliefMass(
            np.stack(tracks), self.num_envs, self.area_m, self.config.env.sonar_range_m
        )

    def _sense(self, env: np.ndarray | slice) -> None:
        """Apply this step's position-sensor noise, ``position_noise_m * rng.normal(seed,
        episode, NOISE, t, 2 N)``, in the given environments ([K] indices or a slice)."""
        pos = self.pos_m[env]  # [K, N, 2]
        if self._noise is not None:
            noise_m = self._noise.at(self.seed, self._envs[env], self.episode_id[env], self.t[env])
            pos = pos + noise_m.reshape(pos.shape)
        self.observed_m[env] = pos
        if self._current_noise is not None:
            self._measure_currents(env)

    def _measure_currents(self, env: np.ndarray | slice) -> None:
        """Each AUV's Doppler profiler in environments ``env``: the true current at its true
        position at time ``t * step_s``, plus ``current_noise_mps * rng.normal(seed, episode,
        MEASURE, t, 2 N)``."""
        pos = self.pos_m[env]  # [K, N, 2]
        time_s = np.broadcast_to((self.t[env] * self.config.env.step_s)[:, None], pos.shape[:2])
        flow = self.drift.current(pos, time_s, env)  # [K, N, 2]
        noise = self._current_noise.at(
            self.seed, self._envs[env], self.episode_id[env], self.t[env]
        )
        self.current_measured_mps[env] = flow + noise.reshape(pos.shape)
        if isinstance(self.belief, CurrentBelief):
            self.belief.measure(env, pos, self.current_measured_mps[env], self.t[env])

    def _observe_started(self, env: np.ndarray) -> np.ndarray:
        """Observations [K, N, obs_dim] of environments ``env`` [K] just started (t = 0)."""
        features = None
        if self.config.env.observation == "matsmi":
            if self._start_features is None:  # stepped before any reset: no shortcut known
                return self.observe()[env]
            features = np.broadcast_to(
                self._start_features, (len(env), *self._start_features.shape)
            )
        speed = self.target_speed_mps[env] if self.observations.with_speed else None
        belief = self._belief_features(env)
        currents = None if self.current_measured_mps is None else self.current_measured_mps[env]
        return self.observations.build(
            self.observed_m[env],
            self.t[env],
            features,
            speed,
            belief,
            self.auv_start_m[env],
            currents,
            heard=self.heard[env],
            bearing_rad=self.ping_bearing_rad[env],
        )

    def observe(self) -> np.ndarray:
        """Observations [B, N, obs_dim] of the current state (paper §3.2.1)."""
        features = None
        if self.config.env.observation == "matsmi":
            features = self.map.features(self.pos_m, self.t)
        speed = self.target_speed_mps if self.observations.with_speed else None
        belief = self._belief_features(slice(None))
        return self.observations.build(
            self.observed_m,
            self.t,
            features,
            speed,
            belief,
            self.auv_start_m,
            self.current_measured_mps,
            heard=self.heard,
            bearing_rad=self.ping_bearing_rad,
        )

    def _belief_features(self, env: np.ndarray | slice) -> np.ndarray | None:
        """[K, N, 6] belief features of environments ``env`` (``observe_belief``), then 16 of
        its sectors (``observe_belief_sectors``: [K, N, 22]), else None. They are of the true
        AUV positions, as the mask is: the AUVs know where they searched."""
        if not self.observations.with_belief:
            return None
        args = (env, self.t[env], self.pos_m[env], self.speed_class[env])
        features = self.belief.features(*args)
        if not self.observations.with_belief_sectors:
            return features
        return np.concatenate([features, self.belief.sectors(*args)], axis=2)

    # ------------------------------------------------------------------- step
    def step(self, actions: np.ndarray):
        """Advance every environment one step.

        actions: [B, N, 2] in [-1, 1]^2 (scaled by ``max_speed_mps``).
        Returns (obs [B, N, obs_dim], rewards [B, N], terminations [B], truncations [B], info).
        """
        actions = self._check_actions(actions)  # [B, N, 2]
        e = self.config.env
        t_next = self.t + 1  # [B]
        old_target = self.target_m
        self.target_m = self.drift.step(t_next, old_target, self.episode_id)  # [B, 2]

        carried_m = None
        if e.auv_in_current:
            carried_m = self._current_at_auvs(old_target, t_next) * e.step_s  # [B, N, 2]
        clipped, wall_bump = move(self.pos_m, actions, self._max_move_m, self.area_m, carried_m)
        self.pos_m, cancelled = self._separation.cancel(self.pos_m, clipped)
        self.t = t_next

        beam = self._beam()
        detected_by = sonar.detect(
            self.pos_m, self.target_m, e.sonar_range_m, beam, self._arc_rad
        )  # [B, N]
        belief_mass = None if self.belief is None else self._belief_step(t_next)  # [B]
        if not self._belief_reward:
            belief_mass = None  # the sample is kept for the observation only
        if beam is not None:
            self.beam_start_rad = sonar.turned_beam(beam, self._arc_rad)
        if self._pinger:
            self.heard, self.ping_bearing_rad = pinger.draw(
                self.seed, self.episode_id, t_next, self.pos_m, self.target_m, e
            )  # [B, N] each
            if self.belief is not None:  # the belief sample's posterior (sim.belief)
                futures_m = self.belief.positions(t_next, self.speed_class)  # [B, K, 2] f32
                auv_m = self.pos_m.astype(np.float32)  # the sample's precision (1 mm in D)
                self.belief.weigh(
                    pinger.likelihood(auv_m, self.heard, self.ping_bearing_rad, futures_m, e)
                )
        found = detected_by @ self._any_agent  # [B]
        off = (self.target_m < 0.0) | (self.target_m > self.area_m)  # [B, 2]
        outside = off[:, 0] | off[:, 1]  # [B]
        terminated = found | outside
        # For booleans a > b is a & ~b: one operation instead of two.
        left_area = outside > found  # the target left D unfound
        truncated = (t_next >= self.max_steps) > terminated

        new_cells = revisits = None
        if self.map is not None:
            new_cells, revisits = self.map.record_step(self.pos_m, t_next)
        table = reward_table(
            self.config, t_next, detected_by, wall_bump, new_cells, revisits, left_area, belief_mass
        )  # [K, B, N], one row per term
        rewards = np.add.reduce(table, axis=0)  # [B, N]

        self._sense(slice(None))
        obs = self.observe()
        done = terminated | truncated
        if np.count_nonzero(found):
            detector = np.where(found, detected_by.argmax(axis=1), -1)
            detection_step = np.where(found, t_next, -1)
            search_time = np.where(found, t_next, self.max_steps)
        else:  # most steps: nothing found anywhere
            detector, detection_step = self._unfound.copy(), self._unfound.copy()
            search_time = self._unfound_time.copy()
        info: dict[str, Any] = {
            "found": found,
            "left_area": left_area,
            "detected_by": detected_by,
            "detector": detector,
            "detection_step": detection_step,
            "search_time": search_time,
            "episode_id": self.episode_id,
            "target_start_m": self.target_start_m,
            "steps": t_next,
            "wall_bump": wall_bump,
            "collision": cancelled,
            "reward_terms": RewardTerms(table),  # name -> [B, N]
            "final_obs": obs,
        }
        self.final_pos_m = self.pos_m
        self.final_target_m = self.target_m
        if np.count_nonzero(done):
            self.pos_m = self.pos_m.copy()
            self.target_m = self.target_m.copy()
            started = np.flatnonzero(done)
            self._start_episodes(started)
            obs = obs.copy()  # info["final_obs"] keeps the finished episodes' last observation
            obs[started] = self._observe_started(started)
        return obs, rewards, terminated, truncated, info

    def _beam(self) -> np.ndarray | None:
        """[B, N] the beams' bearings at the step's start (``sector_scan``), else None."""
        return self.beam_start_rad if self.config.env.sonar == "sector_scan" else None

    def _belief_step(self, t_next: np.ndarray) -> np.ndarray:
        """[B] fraction of the belief sample first detected this step (before the beam turns)."""
        return self.belief.step(t_next, self.pos_m, self._beam(), self._arc_rad, self.speed_class)

    def _check_actions(self, actions: np.ndarray) -> np.ndarray:
        actions = np.asarray(actions, dtype=np.float64)
        expected = (self.num_envs, self.num_agents, 2)
        if actions.shape != expected:
            raise ValueError(f"actions must have shape {expected}, got {actions.shape}")
        if np.count_nonzero(np.isfinite(actions)) != actions.size:  # cheaper than .all()
            raise ValueError("actions contain NaN or infinite values")
        return actions

    def _current_at_auvs(self, old_target_m: np.ndarray, t_next: np.ndarray) -> np.ndarray:
        """Current carrying the AUVs this step, [B, N, 2] m/s (docs/design.md, "Drift", ``auv_in_current``)."""
        if self.drift.uniform_current:
            flow = (self.target_m - old_target_m) / self.config.env.step_s  # [B, 2]
            return np.broadcast_to(flow[:, None, :], self.pos_m.shape)
        time_s = np.broadcast_to(
            ((t_next - 0.5) * self.config.env.step_s)[:, None], self.pos_m.shape[:2]
        )
        return self.drift.velocity(self.pos_m, time_s)

    # -------------------------------------------------------------- for critics
    def state(self, obs: np.ndarray) -> np.ndarray:
        """Centralised-critic state [B, N * obs_dim]: every agent's observation."""
        return obs.reshape(self.num_envs, self.state_dim)

    def global_state(self) -> np.ndarray:
        """:meth:`state` of the current observations, [B, N * obs_dim]."""
        return self.state(self.observe())

    # ------------------------------------------------------------ checkpoints
    _STATE = (
        "pos_m",
        "observed_m",
        "target_m",
        "target_start_m",
        "t",
        "episode_id",
        "next_episode_id",
        "beam_start_rad",
        "final_pos_m",
        "final_target_m",
    )

    def _state_names(self) -> tuple[str, ...]:
        """The changing arrays: the AUV starts too when they are drawn per episode, the current
        measurements when the AUVs measure, and what the AUVs heard with a beacon (the next
        observation shows it)."""
        names = (*self._STATE, "auv_start_m") if self._spread_m else self._STATE
        if self._current_noise is not None:
            names = (*names, "current_measured_mps")
        return (*names, "heard", "ping_bearing_rad") if self._pinger else names

    def state_dict(self) -> dict[str, Any]:
        """Everything that changes while the world runs, as plain numpy arrays and numbers
        (no objects: a checkpoint of it loads with ``torch.load(weights_only=True)``). The
        configuration is not in it: load it into a world built from the same config."""
        state: dict[str, Any] = {
            "num_envs": self.num_envs,
            "num_agents": self.num_agents,
            "seed": self.seed,
            **save_arrays(self, self._state_names()),
            "drift": self.drift.state_dict(),
        }
        if self._start_features is not None:
            state["start_features"] = self._start_features.copy()
        if self.map is not None:
            state["map"] = self.map.state_dict()
        if self.belief is not None:
            state["belief"] = self.belief.state_dict()
        return state

    def load_state_dict(self, state: dict[str, Any]) -> None:
        """Restore :meth:`state_dict`; refuses a state of another shape or layout."""
        expected = {"num_envs": self.num_envs, "num_agents": self.num_agents}
        for key, value in expected.items():
            if state.get(key) != value:
                raise DataError(f"world state has {key}={state.get(key)!r}, this world {value}")
        if ("map" in state) != (self.map is not None):
            raise DataError("world state and this world disagree on having an exploration map")
        if ("belief" in state) != (self.belief is not None):
            raise DataError("world state and this world disagree on having a belief sample")
        for name in self._state_names():  # check before anything changes
            array_like(state, name, getattr(self, name))
        seed = self._check_counters(state)
        self.drift.load_state_dict(state.get("drift"))
        if self.map is not None:
            self.map.load_state_dict(state["map"])
        if self.belief is not None:
            self.belief.load_state_dict(state["belief"])
        load_arrays(self, state, self._state_names())
        self.seed = seed
        self.drift.seed = self.seed
        for noise in (self._noise, self._current_noise):
            if noise is not None:
                noise.refill(self.seed, self._envs, self.episode_id, self.t)
        features = state.get("start_features")
        self._start_features = None if features is None else np.asarray(features).copy()

    def _check_counters(self, state: dict[str, Any]) -> int:
        """The state's seed, after checking it, the episode ids and the steps are counters this
        world can run on (an edited checkpoint is refused, not wrapped or cut)."""
        try:
            seed = rng.check_seed("seed", state.get("seed"))
            for name in ("episode_id", "next_episode_id"):
                rng.check_episode_ids(state[name], self.num_envs, name)
        except ConfigError as exc:
            raise DataError(f"world state is damaged: {exc}") from None
        t = np.asarray(state["t"])
        if not np.issubdtype(t.dtype, np.integer) or t.min() < 0 or t.max() > self.max_steps:
            raise DataError(
                f"world state is damaged: t must hold steps from 0 to max_steps={self.max_steps}"
            )
        return seed

    def memory_bytes(self) -> int:
        """Bytes held in this world's arrays (state, drift windows, exploration map)."""
        total = 0
        for holder in (
            self,
            self.drift,
            self.drift.windows,
            getattr(self.drift, "error", None),
            self._separation,
            self.map,
            self.belief,
            self._noise,
            self._current_noise,
        ):
            if holder is None:
                continue
            for value in vars(holder).values():
                if isinstance(value, np.ndarray):
                    total += value.nbytes
        return total
