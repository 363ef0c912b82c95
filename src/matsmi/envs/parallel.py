"""PettingZoo ``ParallelEnv`` over one search world (paper §3.1, §4.1).

The env card below is matsmi's one description of the environment (the defaults are the
``paper`` scenario's); the TorchRL and BenchMARL adapters describe only their own layout of it,
and ``tests/project/test_docs_code.py`` checks this card, those layouts and docs/design.md
against the code.

| | |
| --- | --- |
| agents | ``auv_0`` .. ``auv_{N-1}`` (default 4), starting at (0,0), (L,0), (0,L), (L,L) (eq. 6) |
| action | ``Box(-1, 1, (2,), float32)``: commanded velocity / ``max_speed_mps`` (4 m/s); a vector longer than 1 is scaled back to length 1; one step lasts ``step_s`` (120 s) |
| observation | ``Box(low, high, (obs_dim,), float32)``, in [0, 1] by default: [0:2] own noisy x, y / L; [2:2N] the other agents' noisy x, y / L in agent order; with ``observation="matsmi"`` 8 map features in [0, 1] at 0°, 45°, ..., 315°; with ``observe_step_fraction`` t / max_steps; the optional entries of :mod:`matsmi.sim.observations` (belief features and their sectors, start, measured currents with ``measure_currents``, the pinger's heard flags and bearing sin / cos with ``pinger_range_m``, speed class) with their own bounds (``ObservationBuilder.bounds``) |
| state | ``Box`` of ``(N * obs_dim,)``, the observation's bounds per agent: every agent's observation, agent order (centralised critic) |
| rewards | ``target`` (detection, larger when earlier), ``wall`` (-R_punish per wall bump), ``new_cells`` and ``revisits`` (exploration map), ``step`` (``step_penalty`` per step, 0 by default), ``exit`` (``exit_penalty`` when the target leaves D unfound, 0 by default); shared by the team by default; each term in ``infos[agent]["reward_<term>"]`` |
| endings | termination on detection (``found``) or when the target leaves D (``left_area``); truncation at ``max_steps`` (400) |
| info | the same flat keys with numeric values at ``reset()`` and at every ``step()``: ``found``, ``left_area``, ``wall_bump``, ``collision`` (bool), ``detection_step`` (-1 until found), ``search_time`` (0 at reset), ``episode_id``, ``steps`` (int), ``reward_<term>`` (float, 0 at reset) for every reward term. Wrappers that build their specs from the first infos (TorchRL's ``PettingZooWrapper``) see every key from the start |

Seeding: ``reset(seed=s)`` starts episode 0 of seed ``s``; later ``reset()`` calls run episodes
1, 2, ... of the same seed, exactly as a batched :class:`~matsmi.sim.world.World` with one
environment does (episode k of seed s is the same in every world, see :mod:`matsmi.sim.rng`).
"""

from __future__ import annotations

from typing import Any, ClassVar

import numpy as np
from gymnasium import spaces
from pettingzoo import ParallelEnv

from matsmi.config import ScenarioConfig
from matsmi.extras import requires
from matsmi.sim.rewards import TERMS
from matsmi.sim.world import World


class SearchParallelEnv(ParallelEnv):
    """Multi-AUV search for a drifting, invisible target, one episode at a time."""

    metadata: ClassVar[dict[str, Any]] = {
        "name": "matsmi_search_v0",
        "render_modes": ["rgb_array"],
        "render_fps": 10,
        "is_parallelizable": True,
    }

    def __init__(self, config: ScenarioConfig, render_mode: str | None = None) -> None:
        if render_mode not in (None, *self.metadata["render_modes"]):
            raise ValueError(f"render_mode={render_mode!r} is not allowed: use None or 'rgb_array'")
        self.config = config
        self.render_mode = render_mode
        self.world = World(config, num_envs=1, seed=0)
        self.possible_agents = [f"auv_{i}" for i in range(self.world.num_agents)]
        self.agents: list[str] = []
        low, high = self.world.observations.bounds()
        obs_box = spaces.Box(low, high, dtype=np.float32)
        act_box = spaces.Box(-1.0, 1.0, (2,), np.float32)
        self._obs_spaces = {a: obs_box for a in self.possible_agents}
        self._act_spaces = {a: act_box for a in self.possible_agents}
        n = self.world.num_agents
        self.state_space = spaces.Box(np.tile(low, n), np.tile(high, n), dtype=np.float32)
        self._obs = np.zeros((1, self.world.num_agents, self.world.obs_dim), np.float32)
        self._next_obs: np.ndarray | None = None  # first obs of the episode the world autoreset
        self._seeded = False
        self._history: list[tuple[np.ndarray, np.ndarray]] = []
        self._found_at: np.ndarray | None = None
        self._term_keys = tuple(f"reward_{t}" for t in TERMS)  # info keys of the reward terms

    def observation_space(self, agent: str) -> spaces.Box:
        return self._obs_spaces[agent]

    def action_space(self, agent: str) -> spaces.Box:
        return self._act_spaces[agent]

    def reset(self, seed: int | None = None, options: dict | None = None):
        if seed is not None:
            self._obs = self.world.reset(seed)
            self._seeded = True
        elif not self._seeded:
            self._obs = self.world.reset(int(np.random.SeedSequence().entropy % 2**31))
            self._seeded = True
        elif self._next_obs is not None:  # the world already started the next episode
            self._obs = self._next_obs
        else:  # reset in mid-episode: abandon it for the next one
            self._obs = self.world.start_episodes(np.array([0]))
        self._next_obs = None
        self.agents = list(self.possible_agents)
        self._history = [(self.world.pos_m[0].copy(), self.world.target_m[0].copy())]
        self._found_at = None
        observations = {a: self._obs[0, i] for i, a in enumerate(self.agents)}
        shared = {
            "found": False,
            "left_area": False,
            "detection_step": -1,
            "search_time": 0,
            "episode_id": int(self.world.episode_id[0]),
            "steps": 0,
        }
        infos = {
            a: {
                **shared,
                "wall_bump": False,
                "collision": False,
                **{f"reward_{t}": 0.0 for t in TERMS},
            }
            for a in self.agents
        }
        return observations, infos

    def step(self, actions: dict[str, Any]):
        if not self.agents:
            raise RuntimeError("step() called on a finished episode: call reset() first")
        agents = self.agents
        try:
            batch = np.array([actions[a] for a in agents], dtype=np.float64)[None]  # [1, N, 2]
        except KeyError:
            missing = [a for a in agents if a not in actions]
            raise ValueError(f"actions missing for agents {missing}") from None
        obs, rewards, terminated, truncated, info = self.world.step(batch)
        ended, cut = bool(terminated[0]), bool(truncated[0])
        done = ended or cut
        found = bool(info["found"][0])
        if self.render_mode is not None:  # the path so far, for render()
            self._history.append(
                (self.world.final_pos_m[0].copy(), self.world.final_target_m[0].copy())
            )
            if found:
                self._found_at = self.world.final_target_m[0].copy()
        self._obs = info["final_obs"] if done else obs
        self._next_obs = obs if done else None
        # Python values from whole rows (.tolist()), not element by element: the dicts are most
        # of this adapter's cost per step.
        observations = dict(zip(agents, self._obs[0], strict=True))
        reward = dict(zip(agents, rewards[0].tolist(), strict=True))
        shared = {
            "found": found,
            "left_area": bool(info["left_area"][0]),
            "detection_step": int(info["detection_step"][0]),
            "search_time": int(info["search_time"][0]),
            "episode_id": int(info["episode_id"][0]),
            "steps": int(info["steps"][0]),
        }
        terms = info["reward_terms"].table[:, 0].T.tolist()  # N lists of K terms
        bumps, hits = info["wall_bump"][0].tolist(), info["collision"][0].tolist()
        infos = {}
        for a, bump, hit, paid in zip(agents, bumps, hits, terms, strict=True):
            infos[a] = agent_info = shared.copy()
            agent_info["wall_bump"] = bump
            agent_info["collision"] = hit
            agent_info.update(zip(self._term_keys, paid, strict=True))
        terminations = dict.fromkeys(agents, ended)
        truncations = dict.fromkeys(agents, cut)
        if done:
            self.agents = []
        return observations, reward, terminations, truncations, infos

    def state(self) -> np.ndarray:
        return self.world.state(self._obs)[0]

    def render(self) -> np.ndarray | None:
        if self.render_mode is None:
            return None
        with requires("report", "render_mode='rgb_array'"):  # matplotlib, not in the core
            from matsmi.render import draw_episode
        auv = np.stack([h[0] for h in self._history])  # [T, N, 2]
        target = np.stack([h[1] for h in self._history])  # [T, 2]
        recency = None
        if self.world.map is not None:
            t = np.array([len(self._history) - 1])
            recency = self.world.map.recency(t)[0] if self._next_obs is None else None
        e = self.config.env
        return draw_episode(
            e.area_m,
            auv,
            target,
            e.sonar_range_m,
            found_at_m=self._found_at,
            map_recency=recency,
            title=f"{self.config.name}: step {len(self._history) - 1}",
        )

    def close(self) -> None:
        self._history = []
