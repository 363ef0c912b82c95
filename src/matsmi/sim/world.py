"""The batched search world: ``num_envs`` independent episodes stepped as arrays (paper §3.1, §4.1).

State lives in arrays with a leading batch dimension (``[B, ...]``, B = ``num_envs``, N =
``num_agents``); ``step`` has no Python loop over environments or agents. One step, for every
environment at once:

1. the target drifts (see :mod:`matsmi.sim.drift`);
2. each AUV's commanded velocity ``action * max_speed_mps`` (an action longer than 1 is scaled
   back to length 1) moves it for ``step_s``; a move leaving D is clipped to the boundary and
   flagged as a wall bump; moves that would bring two AUVs closer than ``min_separation_m`` are
   cancelled for both (repeated until no conflict is left; positions before the step are always
   valid, so this ends within N rounds);
3. the sonar tests the true positions (see :mod:`matsmi.sim.sonar`);
4. endings: success (termination) when an AUV detects the target; failure (termination) when
   the target is outside D and was not detected; failure (truncation) at ``max_steps``. The
   search time is the detection step for a success and ``max_steps`` for every failure (DESIGN §1).

Finished episodes reset themselves inside ``step`` ("same-step autoreset"): the observation
returned for a finished environment is the first observation of its next episode, and the last
observation of the finished one is in ``info["final_obs"]`` (as are ``final_pos_m`` and
``final_target_m``). The j-th episode run by environment b has id ``first_b + j * num_envs``,
where ``first_b`` is b unless ``reset(episode_ids=...)`` chose it; every random draw of an
episode is a function of (seed, episode id) only (:mod:`matsmi.sim.rng`), so an episode can be
started directly by its id.

The public interface, which everything outside ``matsmi.sim`` uses: ``reset`` (optionally with
given episode ids), ``start_episodes`` (restart chosen environments), ``step``, ``observe``,
``state`` / ``global_state`` (the centralised critic's input), the read-only state arrays
(``pos_m``, ``target_m``, ``t``, ``episode_id``, ...), ``state_dict`` / ``load_state_dict``
(plain arrays, for checkpoints that hold no pickled objects), and
:class:`matsmi.sim.futures.FutureSampler` for the target's prior.
"""

from __future__ import annotations

from typing import Any

import numpy as np

from matsmi.config import ScenarioConfig
from matsmi.errors import DataError
from matsmi.sim import rng, sonar
from matsmi.sim.drift import make_drift
from matsmi.sim.exploration import ExplorationMap
from matsmi.sim.futures import target_starts
from matsmi.sim.observations import NUM_FEATURES, ObservationBuilder
from matsmi.sim.rewards import reward_terms
from matsmi.sim.statedict import array_like, load_arrays, save_arrays


class World:
    """``num_envs`` searches of one scenario, stepped together."""

    def __init__(self, config: ScenarioConfig, num_envs: int, seed: int = 0) -> None:
        if not isinstance(num_envs, int) or isinstance(num_envs, bool) or num_envs < 1:
            raise ValueError(f"num_envs={num_envs!r} is not allowed: must be an integer >= 1")
        self.config = config
        e = config.env
        self.num_envs = num_envs
        self.num_agents = e.num_agents
        self.area_m = e.area_m
        self.max_steps = e.max_steps
        self.seed = int(seed)
        self._max_move_m = e.max_speed_mps * e.step_s
        self._sep2 = e.min_separation_m**2
        self._range2 = e.sonar_range_m**2
        self._arc_rad = sonar.sweep_arc_rad(e)
        self._starts_m = np.asarray(e.starts(), dtype=np.float64)  # [N, 2]
        self._pairs = np.triu_indices(self.num_agents, k=1)
        self._pair_incidence = np.zeros((len(self._pairs[0]), self.num_agents))  # [P, N]
        self._pair_incidence[np.arange(len(self._pairs[0])), self._pairs[0]] = 1.0
        self._pair_incidence[np.arange(len(self._pairs[0])), self._pairs[1]] = 1.0
        self.drift = make_drift(config, num_envs, self.seed)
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
        self.t = np.zeros(b, dtype=np.int64)  # steps taken in the current episode
        self.episode_id = np.arange(b, dtype=np.int64)
        self.next_episode_id = np.arange(b, dtype=np.int64)  # id the next start in b runs
        self.beam_start_rad = np.zeros((b, n))  # sector-scan beam bearing at the step's start
        self.final_pos_m = self.pos_m.copy()
        self.final_target_m = self.target_m.copy()
        self._start_features: np.ndarray | None = None  # [N, 8], set by reset()

    # ------------------------------------------------------------------ reset
    def reset(self, seed: int | None = None, episode_ids: np.ndarray | None = None) -> np.ndarray:
        """Start episode ``episode_ids[b]`` (default b) in environment b; later episodes of b
        follow at strides of ``num_envs``. Returns observations [B, N, obs_dim]."""
        if seed is not None:
            self.seed = int(seed)
            self.drift.seed = self.seed
        if episode_ids is None:
            self.next_episode_id = np.arange(self.num_envs, dtype=np.int64)
        else:
            self.next_episode_id = self._check_ids(episode_ids, self.num_envs).copy()
        everyone = np.arange(self.num_envs)
        self._start_episodes(everyone)
        obs = self.observe()
        if self.config.env.observation == "matsmi":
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

    @staticmethod
    def _check_ids(episode_ids: np.ndarray, count: int) -> np.ndarray:
        ids = np.asarray(episode_ids)
        if ids.shape != (count,) or not np.issubdtype(ids.dtype, np.integer) or (ids < 0).any():
            raise ValueError(f"episode_ids must be {count} non-negative integers, got {ids!r}")
        return ids.astype(np.int64)

    def _start_episodes(self, env: np.ndarray) -> None:
        """Begin the next episode in environments ``env`` ([K] indices)."""
        ids = self.next_episode_id[env]
        self.next_episode_id[env] += self.num_envs
        self.episode_id[env] = ids
        start_m = target_starts(self.seed, ids, self.area_m)
        self.target_m[env] = start_m
        self.target_start_m[env] = start_m
        self.pos_m[env] = self._starts_m
        self.t[env] = 0
        self.beam_start_rad[env] = (
            2 * np.pi * rng.uniform(self.seed, ids, rng.EPISODE, 1, self.num_agents)
        )
        self.drift.reset(env, ids, start_m)
        if self.map is not None:
            mask = np.zeros(self.num_envs, dtype=bool)
            mask[env] = True
            self.map.reset(mask)
        self._sense(env)

    def _sense(self, env: np.ndarray | slice) -> None:
        """Draw this step's position-sensor noise for the given environments."""
        sigma = self.config.env.position_noise_m
        pos = self.pos_m[env]
        if sigma > 0:
            noise = rng.normal(
                self.seed, self.episode_id[env], rng.NOISE, self.t[env], 2 * self.num_agents
            )
            pos = pos + sigma * noise.reshape(pos.shape)
        self.observed_m[env] = pos

    def _observe_started(self, env: np.ndarray) -> np.ndarray:
        """Observations [K, N, obs_dim] of environments ``env`` [K] just started (t = 0)."""
        features = None
        if self.config.env.observation == "matsmi":
            if self._start_features is None:  # stepped before any reset: no shortcut known
                return self.observe()[env]
            features = np.broadcast_to(
                self._start_features, (len(env), *self._start_features.shape)
            )
        return self.observations.build(self.observed_m[env], self.t[env], features)

    def observe(self) -> np.ndarray:
        """Observations [B, N, obs_dim] of the current state (paper §3.2.1)."""
        features = None
        if self.config.env.observation == "matsmi":
            features = self.map.features(self.pos_m, self.t)
        return self.observations.build(self.observed_m, self.t, features)

    # ------------------------------------------------------------------- step
    def step(self, actions: np.ndarray):
        """Advance every environment one step.

        actions: [B, N, 2] in [-1, 1]^2 (scaled by ``max_speed_mps``).
        Returns (obs [B, N, obs_dim], rewards [B, N], terminations [B], truncations [B], info).
        """
        actions = self._check_actions(actions)
        e = self.config.env
        t_next = self.t + 1
        old_target = self.target_m
        self.target_m = self.drift.step(t_next, old_target, self.episode_id)

        norm = np.sqrt(np.einsum("bnk,bnk->bn", actions, actions))  # [B, N]
        move = actions * (self._max_move_m / np.maximum(norm, 1.0))[..., None]  # [B, N, 2]
        if e.auv_in_current:
            move = move + self._current_at_auvs(old_target, t_next) * e.step_s
        proposed = self.pos_m + move
        clipped = np.minimum(np.maximum(proposed, 0.0), self.area_m)
        wall_bump = (clipped != proposed).any(axis=2)  # [B, N]
        cancelled = self._cancel_collisions(clipped)
        self.pos_m = np.where(cancelled[..., None], self.pos_m, clipped)
        self.t = t_next

        detected_by = sonar.in_range(self.pos_m, self.target_m, e.sonar_range_m)  # [B, N]
        if e.sonar == "sector_scan":
            detected_by &= sonar.in_sweep(
                self.pos_m, self.target_m, self.beam_start_rad, self._arc_rad
            )
            self.beam_start_rad = np.mod(self.beam_start_rad + self._arc_rad, 2 * np.pi)
        found = detected_by.any(axis=1)  # [B]
        outside = ((self.target_m < 0.0) | (self.target_m > self.area_m)).any(axis=1)
        left_area = outside & ~found
        terminated = found | left_area
        truncated = (t_next >= self.max_steps) & ~terminated

        new_cells = revisits = None
        if self.map is not None:
            new_cells, revisits = self.map.update(self.pos_m, t_next)
        terms = reward_terms(
            self.config, t_next, detected_by, wall_bump, new_cells, revisits, left_area
        )  # name -> [B, N]
        rewards = np.add.reduce(list(terms.values()))

        self._sense(slice(None))
        obs = self.observe()
        done = terminated | truncated
        info: dict[str, Any] = {
            "found": found,
            "left_area": left_area,
            "detected_by": detected_by,
            "detector": np.where(found, np.argmax(detected_by, axis=1), -1),
            "detection_step": np.where(found, t_next, -1),
            "search_time": np.where(found, t_next, self.max_steps),
            "episode_id": self.episode_id.copy(),
            "target_start_m": self.target_start_m.copy(),
            "steps": t_next.copy(),
            "wall_bump": wall_bump,
            "collision": cancelled,
            "reward_terms": terms,
            "final_obs": obs,
        }
        self.final_pos_m = self.pos_m
        self.final_target_m = self.target_m
        if done.any():
            self.pos_m = self.pos_m.copy()
            self.target_m = self.target_m.copy()
            started = np.flatnonzero(done)
            self._start_episodes(started)
            obs = obs.copy()  # info["final_obs"] keeps the finished episodes' last observation
            obs[started] = self._observe_started(started)
        return obs, rewards, terminated, truncated, info

    def _check_actions(self, actions: np.ndarray) -> np.ndarray:
        actions = np.asarray(actions, dtype=np.float64)
        expected = (self.num_envs, self.num_agents, 2)
        if actions.shape != expected:
            raise ValueError(f"actions must have shape {expected}, got {actions.shape}")
        if not np.isfinite(actions).all():
            raise ValueError("actions contain NaN or infinite values")
        return actions

    def _cancel_collisions(self, proposed_m: np.ndarray) -> np.ndarray:
        """[B, N] bool: moves cancelled so that no two AUVs end closer than min_separation_m."""
        cancelled = np.zeros(proposed_m.shape[:2], dtype=bool)
        if self._sep2 == 0.0 or self.num_agents == 1:
            return cancelled
        first, second = self._pairs  # [P] agent indices of every unordered pair
        for _ in range(self.num_agents):
            cand = np.where(cancelled[..., None], self.pos_m, proposed_m)  # [B, N, 2]
            delta = cand[:, first] - cand[:, second]  # [B, P, 2]
            close = np.einsum("bpk,bpk->bp", delta, delta) < self._sep2  # [B, P]
            if not close.any():
                break
            conflict = (close.astype(np.float64) @ self._pair_incidence > 0) & ~cancelled
            if not conflict.any():
                break
            cancelled |= conflict
        return cancelled

    def _current_at_auvs(self, old_target_m: np.ndarray, t_next: np.ndarray) -> np.ndarray:
        """Current carrying the AUVs this step, [B, N, 2] m/s (DESIGN §2, ``auv_in_current``)."""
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

    def state_dict(self) -> dict[str, Any]:
        """Everything that changes while the world runs, as plain numpy arrays and numbers
        (no objects: a checkpoint of it loads with ``torch.load(weights_only=True)``). The
        configuration is not in it: load it into a world built from the same config."""
        state: dict[str, Any] = {
            "num_envs": self.num_envs,
            "num_agents": self.num_agents,
            "seed": self.seed,
            **save_arrays(self, self._STATE),
            "drift": self.drift.state_dict(),
        }
        if self._start_features is not None:
            state["start_features"] = self._start_features.copy()
        if self.map is not None:
            state["map"] = self.map.state_dict()
        return state

    def load_state_dict(self, state: dict[str, Any]) -> None:
        """Restore :meth:`state_dict`; refuses a state of another shape or layout."""
        expected = {"num_envs": self.num_envs, "num_agents": self.num_agents}
        for key, value in expected.items():
            if state.get(key) != value:
                raise DataError(f"world state has {key}={state.get(key)!r}, this world {value}")
        if ("map" in state) != (self.map is not None):
            raise DataError("world state and this world disagree on having an exploration map")
        for name in self._STATE:  # check before anything changes
            array_like(state, name, getattr(self, name))
        self.drift.load_state_dict(state.get("drift"))
        if self.map is not None:
            self.map.load_state_dict(state["map"])
        load_arrays(self, state, self._STATE)
        self.seed = int(state["seed"])
        self.drift.seed = self.seed
        features = state.get("start_features")
        self._start_features = None if features is None else np.asarray(features).copy()

    def memory_bytes(self) -> int:
        """Bytes held in this world's arrays (state, drift windows, exploration map)."""
        total = 0
        for holder in (self, self.drift, getattr(self.drift, "windows", None), self.map):
            if holder is None:
                continue
            for value in vars(holder).values():
                if isinstance(value, np.ndarray):
                    total += value.nbytes
        return total
