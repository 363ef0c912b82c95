"""Training loop (paper Algorithm 1), batched over environments, resumable from any kill.

Experience comes from ``num_envs`` worlds stepped together. The loop, the run directory and
resume are shared by every algorithm; the algorithm is a pluggable part (:class:`Algorithm`):
it chooses the actions, sees each step's outcome and updates itself when it wants to.
MADDPG / MATSMI (:class:`MADDPGAlgorithm`): every world step adds ``num_envs`` team
transitions to the replay buffer and earns ``updates_per_step`` learner updates. MAPPO / IPPO
(:class:`PPOAlgorithm`): every ``rollout_steps`` world steps make one PPO update. Episodes are
numbered 1..N in the order they finish (environments in index order within a step);
``metrics.csv`` gets exactly one row per finished episode up to N.

Run directory:

| file | content |
| --- | --- |
| ``config.yaml`` | resolved scenario and training config, matsmi version |
| ``metrics.csv`` | one row per episode: success, search time, return, reward terms, noise |
| ``evals.csv`` | periodic evaluations of the noise-free policy on a fixed episode set (with a warm start, a first row at episode 0: the cloned actor) |
| ``warm_start.csv`` | with ``warm_start``: one row per behaviour-cloning round (:mod:`matsmi.rl.warm_start`) |
| ``tb/`` | TensorBoard events (``charts/``, ``losses/``, ``eval/``) |
| ``checkpoint.pt`` | everything needed to continue: networks, optimisers, replay buffer or rollout, world state (plain arrays, ``World.state_dict``), RNG states, episode counter; written to a temporary file, then renamed |
| ``policy.pt`` | the actors alone, for evaluation |
| ``matsmi-output.json`` | the marker that makes the folder a matsmi training run's (:class:`matsmi.files.OutputDir`) |

matsmi trains only into a folder that is new, empty or a run's (marked, or an unmarked run of
an earlier matsmi: a ``config.yaml`` its reader accepts); a folder of the user's is refused
before any work and nothing in it changes, and so is a run folder where a file above would be a
directory (or ``tb`` a file). A run's folder without a checkpoint (killed before its first one)
starts again from episode 0, and only the files of the table, TensorBoard's event files and the
temporaries of the run's own writes are removed: anything else the user put there stays.

A checkpoint is due every ``checkpoint_every`` episodes and is taken at the algorithm's next
clean point (:meth:`Algorithm.at_boundary`: any step for MADDPG, right after an update for
PPO, so a PPO checkpoint holds no half-filled rollout), and always at the end.

Both files hold tensors, numbers, strings and plain containers only and are read with
``torch.load(weights_only=True)`` (:mod:`matsmi.tensorfile`): a file holding anything else is
refused, never executed.

Resume restores the checkpoint and cuts ``metrics.csv`` and ``evals.csv`` back to the
checkpoint's episode, so an episode finished after the checkpoint is neither lost nor counted
twice: it is run again, identically, since every random state is restored. Before anything is
restored or cut, every number read back is checked (:meth:`Trainer.check_state`): the episode
within the configured episodes, the step and update counters consistent with it, networks and
optimiser moments of the config's shapes and finite, RNG states their generators take, the
world's part by the world itself; and the rows kept of the CSVs must be whole (metrics.csv:
episodes 1..episode, once each). An edited or damaged file is one :class:`ResumeError` naming
the file and the key, and the run directory is left as it was.
"""

from __future__ import annotations

import contextlib
import csv
import dataclasses
import io
import itertools
import sys
import time
from collections import deque
from collections.abc import Callable
from pathlib import Path
from typing import Any, Protocol

import numpy as np
import torch
import yaml

from matsmi import __version__, tensorfile
from matsmi.config import (
    PPO_ALGOS,
    RUN_CONFIG,
    ScenarioConfig,
    TrainConfig,
    check_run_config,
    load_scenario,
    make_train_config,
    read_run_config,
)
from matsmi.errors import ConfigError, DataError
from matsmi.files import OutputDir, atomic_write_bytes, atomic_write_text
from matsmi.memory import check_training_memory
from matsmi.policies.rollout import run_episodes
from matsmi.rl.maddpg import MADDPG
from matsmi.rl.policy import ActorPolicy
from matsmi.rl.ppo import PPO
from matsmi.rl.replay import ReplayBuffer
from matsmi.rl.warm_start import check_warm_start
from matsmi.sim.rewards import TERMS
from matsmi.sim.world import World

CHECKPOINT = "checkpoint.pt"
POLICY = "policy.pt"
METRICS_COLUMNS = (
    "episode",
    "success",
    "left_area",
    "search_time",
    "return",
    *(f"reward_{t}" for t in TERMS),
    "noise_std",
    "env_steps",
)
EVAL_COLUMNS = ("episode", "assr", "ast", "ast_success_only", "left_area")
WARM_COLUMNS = ("round", "agent_steps", "mse", "off_route_m")
RUN_CSVS = ("metrics.csv", "evals.csv", "warm_start.csv")
TB = "tb"
TB_EVENTS = "events.out.tfevents."
"""How the names of TensorBoard's event files begin (the only files a run writes in ``tb/``)."""
RUN_FILES = (RUN_CONFIG, *RUN_CSVS, CHECKPOINT, POLICY, f"{TB}/{TB_EVENTS}")
"""What a run writes in its directory, checked before any work (``tb/`` must be a folder)."""
CHECKPOINT_KEYS = frozenset(
    {"world", "obs", "running_return", "running_terms", "recent", "torch_rng"}
    | {"episode", "env_steps"}  # the counters, checked before anything is cut
)
"""Keys of every checkpoint; each algorithm adds its own (:attr:`Algorithm.STATE_KEYS`)."""


class ResumeError(ConfigError):
    """A run directory that cannot be resumed (missing, corrupt, or a different config)."""


def run_config(train: TrainConfig, scenario: ScenarioConfig) -> dict[str, Any]:
    """The full resolved config written to (and checked against) ``config.yaml``."""
    return {
        "matsmi_version": __version__,
        "train": dataclasses.asdict(train),
        "scenario": scenario.to_dict(),
    }


def training_scenario(train: TrainConfig, scenario: ScenarioConfig) -> ScenarioConfig:
    """The scenario with the observation the algorithm needs (MATSMI: coords + map features)."""
    return scenario.replace(observation=train.observation())


def noise_std(cfg: TrainConfig, episode: int) -> float:
    """Linear schedule from noise_start to noise_end over noise_decay_episodes."""
    frac = min(1.0, episode / cfg.noise_decay_episodes)
    return cfg.noise_start + frac * (cfg.noise_end - cfg.noise_start)


def _differences(saved: dict, current: dict, prefix: str = "") -> list[str]:
    out = []
    for key in sorted(set(saved) | set(current)):
        a, b = saved.get(key), current.get(key)
        if isinstance(a, dict) and isinstance(b, dict):
            out += _differences(a, b, f"{prefix}{key}.")
        elif a != b:
            out.append(f"{prefix}{key}: run has {a!r}, now {b!r}")
    return out


def _row_problem(row: list[str], columns: tuple[str, ...], finite: bool) -> str | None:
    """Why a CSV row is not a whole row of ``columns`` numbers with a whole episode (round)
    number first (``finite``: no NaN or infinity either), or None for a whole one."""
    if len(row) != len(columns):
        return f"{len(row)} cells, a row has {len(columns)}"
    for column, cell in zip(columns, row, strict=True):
        try:
            value = float(cell)
        except ValueError:
            return f"{column} is {tensorfile.shown(cell)}, not a number"
        if finite and not np.isfinite(value):
            return f"{column} is {tensorfile.shown(cell)}, not a finite number"
    if not float(row[0]).is_integer():
        return f"{columns[0]} is {tensorfile.shown(row[0])}, not a whole number"
    return None


def _rows_up_to(path: Path, episode: int, columns: tuple[str, ...], every: bool) -> list[list[str]]:
    """The rows of a run's CSV up to the checkpoint's ``episode``, each checked, in order; with
    ``every`` (metrics.csv) they must be episodes 1..episode, one each, and finite. The lines
    after the last of them were written after the checkpoint (the last one maybe torn or
    garbled by a kill), so they are left out and the resumed run writes them again; a line
    that is not a whole row before it is a DataError naming the file, the line and the cell."""
    where = f"{path.name} {str(path)!r}"
    if not path.exists():
        if every and episode > 0:
            raise DataError(f"{where} is missing: the checkpoint is at episode {episode}")
        return []
    text = path.read_bytes().decode("utf-8", errors="replace")
    lines = text.splitlines()
    if lines and not text.endswith("\n"):
        lines.pop()  # written up to the kill: its last number may be cut short
    try:
        header, *rows = list(csv.reader(lines)) or [list(columns)]
    except csv.Error as exc:
        raise DataError(f"{where} is not a CSV file ({exc})") from None
    if tuple(header) != columns:
        raise DataError(
            f"{where}: its columns are {tensorfile.shown(header, 60)}, a run's are {list(columns)}"
        )
    problems = [_row_problem(row, columns, finite=every) for row in rows]
    kept = [i for i, bad in enumerate(problems) if bad is None and float(rows[i][0]) <= episode]
    last = max(kept, default=-1)
    for i in range(last):
        if problems[i] is not None:
            raise DataError(f"{where} line {i + 2}: {problems[i]}")
    numbers = [int(float(row[0])) for row in rows[: last + 1]]
    if every and numbers != list(range(1, episode + 1)):
        raise DataError(
            f"{where} does not hold episodes 1..{episode} once each, in order, as the "
            f"checkpoint's episode={episode} needs (it holds {len(numbers)} rows up to it)"
        )
    if any(b <= a for a, b in itertools.pairwise(numbers)) or (numbers and numbers[0] < 0):
        raise DataError(f"{where}: its episodes are not in increasing order")
    return rows[: last + 1]


def _write_rows(path: Path, columns: tuple[str, ...], rows: list[list[str]]) -> None:
    """Rewrite ``path`` (atomically) as the header and ``rows``: the file cut back to the
    checkpoint."""
    if not path.exists():
        return
    out = io.StringIO()
    csv.writer(out).writerows([list(columns), *rows])  # the \r\n rows that _append_row writes
    atomic_write_bytes(path, out.getvalue().encode())


def _is_run_folder(path: Path) -> bool:
    """A run folder an earlier matsmi wrote before folders were marked: its ``config.yaml`` is
    one matsmi's own reader accepts."""
    try:
        read_run_config(path)
    except ConfigError:
        return False
    return True


def run_output(run_dir: Path) -> OutputDir:
    """The run directory as an output folder of its own kind (:class:`matsmi.files.OutputDir`):
    matsmi trains only into a new or empty folder, or one that is a run's already."""
    return OutputDir(Path(run_dir), "train", "--run-dir", legacy=_is_run_folder)


class Algorithm(Protocol):
    """What the training loop needs of a learning algorithm.

    Per world step the loop calls :meth:`act` on the observations, steps the world, then
    :meth:`observe_step` with the outcome, then :meth:`update`. Its ``state_dict`` keys join the
    checkpoint's top level (so they must not clash with the loop's own keys).
    """

    STATE_KEYS: frozenset[str]
    learner: Any
    updates: int

    def act(self, obs: np.ndarray, episode: int) -> np.ndarray:
        """Actions [B, N, 2] float64 in [-1, 1] for observations [B, N, D]."""

    def exploration(self) -> float:
        """The exploration level of the last :meth:`act` (metrics.csv's ``noise_std``)."""

    def observe_step(
        self,
        obs: np.ndarray,
        actions: np.ndarray,
        rewards: np.ndarray,
        final_obs: np.ndarray,
        terminated: np.ndarray,
        truncated: np.ndarray,
    ) -> None:
        """The outcome of the step: rewards [B, N], the step's own next observations
        (``info["final_obs"]``) [B, N, D], terminated and truncated [B]."""

    def update(self) -> dict[str, float] | None:
        """Learn if it is time to: the losses of the last update made, or None."""

    def at_boundary(self) -> bool:
        """Whether a checkpoint now is small and clean (no partial rollout)."""

    def state_dict(self) -> dict: ...

    def check_state(self, state: dict, env_steps: int, where: str) -> None:
        """Refuse (DataError naming ``where`` and the key) a checkpoint whose algorithm part
        this algorithm could not be at after ``env_steps`` (already checked) environment
        steps: networks of another shape, counters out of reach, RNG states that are not."""

    def load_state_dict(self, state: dict) -> None: ...

    def policy_module(self) -> torch.nn.Module:
        """The actors' module, ``forward(obs [N, B, D]) -> (action [N, B, 2], _)``."""


class MADDPGAlgorithm:
    """MADDPG / MATSMI (:mod:`matsmi.rl.maddpg`): replay buffer, decaying Gaussian noise."""

    STATE_KEYS = frozenset({"learner", "buffer"})

    def __init__(self, cfg: TrainConfig, num_agents: int, obs_dim: int) -> None:
        self.cfg = cfg
        self.learner = MADDPG(cfg, num_agents, obs_dim)
        self.buffer = ReplayBuffer(cfg.buffer_size, num_agents, obs_dim)
        self.sample_gen = torch.Generator().manual_seed(cfg.seed)
        self.noise_rng = np.random.default_rng([cfg.seed, 7])
        self.update_credit = 0.0
        self.updates = 0
        self.sigma = 0.0

    def act(self, obs: np.ndarray, episode: int) -> np.ndarray:
        self.sigma = noise_std(self.cfg, episode)
        action = self.learner.act(torch.as_tensor(obs)).numpy().astype(np.float64)
        if self.sigma > 0:
            action = action + self.sigma * self.noise_rng.standard_normal(action.shape)
        return np.clip(action, -1.0, 1.0)

    def exploration(self) -> float:
        return self.sigma

    def observe_step(self, obs, actions, rewards, final_obs, terminated, truncated) -> None:
        # a truncation is stored as not terminated: the critic bootstraps through it
        self.buffer.add(obs, actions, rewards, final_obs, terminated)

    def update(self) -> dict[str, float] | None:
        cfg, losses = self.cfg, None
        if self.buffer.size >= max(cfg.learning_starts, cfg.batch_size):
            self.update_credit += cfg.updates_per_step
            while self.update_credit >= 1.0:
                losses = self.learner.update(self.buffer.sample(cfg.batch_size, self.sample_gen))
                self.update_credit -= 1.0
                self.updates += 1
        return losses

    def at_boundary(self) -> bool:
        return True

    def state_dict(self) -> dict:
        return {
            "learner": self.learner.state_dict(),
            "buffer": self.buffer.state_dict(),
            "sample_gen": self.sample_gen.get_state(),
            "noise_rng": self.noise_rng.bit_generator.state,
            "update_credit": self.update_credit,
            "updates": self.updates,
        }

    def check_state(self, state: dict, env_steps: int, where: str) -> None:
        self.learner.check_state(state["learner"], "learner", where)
        _check_buffer_state(state["buffer"], self.buffer, env_steps, where)
        tensorfile.check_torch_generator_state(
            tensorfile.entry(state, "sample_gen", where), "sample_gen", where
        )
        tensorfile.check_numpy_generator_state(
            tensorfile.entry(state, "noise_rng", where),
            "noise_rng",
            where,
            self.noise_rng.bit_generator.state,
        )
        credit = tensorfile.entry(state, "update_credit", where)
        tensorfile.check_real(credit, "update_credit", where, 0.0, 1.0)
        most = int(env_steps // self.cfg.num_envs * self.cfg.updates_per_step) + 1
        tensorfile.check_int(tensorfile.entry(state, "updates", where), "updates", where, 0, most)

    def load_state_dict(self, state: dict) -> None:
        self.learner.load_state_dict(state["learner"])
        self.buffer.load_state_dict(state["buffer"])
        self.sample_gen.set_state(state["sample_gen"])
        self.noise_rng.bit_generator.state = state["noise_rng"]
        self.update_credit = state["update_credit"]
        self.updates = state["updates"]

    def policy_module(self) -> torch.nn.Module:
        return self.learner.actors


class PPOAlgorithm:
    """MAPPO / IPPO (:mod:`matsmi.rl.ppo`): one update per full rollout."""

    STATE_KEYS = frozenset({"learner"})

    def __init__(self, cfg: TrainConfig, num_agents: int, obs_dim: int) -> None:
        self.learner = PPO(cfg, num_agents, obs_dim, cfg.num_envs)
        self.updates = 0
        # after a warm start, the first updates fit the critic to the cloned actor alone
        self.value_only_updates = cfg.warm_value_updates if cfg.warm_start != "none" else 0

    def act(self, obs: np.ndarray, episode: int) -> np.ndarray:
        return self.learner.act(obs)

    def exploration(self) -> float:
        return self.learner.action_std()

    def observe_step(self, obs, actions, rewards, final_obs, terminated, truncated) -> None:
        self.learner.observe(rewards, final_obs, terminated, terminated | truncated)

    def update(self) -> dict[str, float] | None:
        if not self.learner.rollout_full:
            return None
        self.updates += 1
        return self.learner.update(train_actor=self.updates > self.value_only_updates)

    def at_boundary(self) -> bool:
        return self.learner.rollout.t == 0

    def state_dict(self) -> dict:
        return {"learner": self.learner.state_dict(), "updates": self.updates}

    def check_state(self, state: dict, env_steps: int, where: str) -> None:
        self.learner.check_state(state["learner"], "learner", where)
        # every world step fills one rollout slot, every full rollout makes one update
        steps = self.learner.rollout.steps
        filled = env_steps // self.learner.rollout.obs.shape[1] - state["learner"]["rollout"]["t"]
        updates = tensorfile.entry(state, "updates", where)
        if filled < 0 or filled % steps or type(updates) is not int or updates != filled // steps:
            raise DataError(
                f"{where}: updates={tensorfile.shown(updates)} does not match env_steps={env_steps} and "
                f"learner.rollout.t (one update per {steps} world steps of every environment)"
            )

    def load_state_dict(self, state: dict) -> None:
        self.learner.load_state_dict(state["learner"])
        self.updates = state["updates"]

    def policy_module(self) -> torch.nn.Module:
        return self.learner.actor


def _check_buffer_state(state: Any, buffer: ReplayBuffer, env_steps: int, where: str) -> None:
    """A saved replay buffer that this run's buffer is after ``env_steps`` environment steps
    (one transition each): the configured capacity, ``min(env_steps, capacity)`` transitions
    of this run's shapes, finite, and the cursor where they end."""

    def part(name: str) -> Any:
        return tensorfile.entry(state, name, where, "buffer.")

    expected = {
        "capacity": buffer.capacity,
        "size": min(env_steps, buffer.capacity),
        "cursor": env_steps % buffer.capacity,
    }
    for name, value in expected.items():
        saved = part(name)
        if isinstance(saved, bool) or not isinstance(saved, int) or saved != value:
            raise DataError(
                f"{where}: buffer.{name} is {tensorfile.shown(saved)}, where this run (buffer_size="
                f"{buffer.capacity}, env_steps={env_steps}) has {value}"
            )
    for name in ("obs", "next_obs", "actions", "rewards", "terminated"):
        shape = (expected["size"], *getattr(buffer, name).shape[1:])
        tensorfile.check_tensor(part(name), f"buffer.{name}", where, shape)
    flags = part("terminated")
    if not ((flags == 0) | (flags == 1)).all():
        raise DataError(f"{where}: buffer.terminated holds values other than 0 and 1")


def make_algorithm(cfg: TrainConfig, num_agents: int, obs_dim: int) -> Algorithm:
    """The algorithm ``cfg.algo`` names."""
    kind = PPOAlgorithm if cfg.algo in PPO_ALGOS else MADDPGAlgorithm
    return kind(cfg, num_agents, obs_dim)


class Trainer:
    """Owns one run: its world, algorithm, RNGs and files."""

    def __init__(self, train: TrainConfig, scenario: ScenarioConfig, run_dir: Path) -> None:
        check_training_memory(train, scenario)  # before the first array is built
        self.cfg = train
        self.scenario = training_scenario(train, scenario)
        check_warm_start(train, self.scenario)
        self.run_dir = Path(run_dir)
        torch.manual_seed(train.seed)
        self.world = World(self.scenario, num_envs=train.num_envs, seed=train.seed)
        self.algo = make_algorithm(train, self.world.num_agents, self.world.obs_dim)
        self.learner = self.algo.learner
        self.obs = self.world.reset(train.seed)
        b = train.num_envs
        self.running_return = np.zeros(b)
        self.running_terms = np.zeros((b, len(TERMS)))
        self.episode = 0
        self.env_steps = 0
        self.saved_episode = 0  # the episode count at the last checkpoint
        self.recent = deque(maxlen=100)  # (success, search_time) of the last 100 episodes
        self.last_losses: dict[str, float] = {}

    @property
    def updates(self) -> int:
        return self.algo.updates

    @property
    def buffer(self) -> ReplayBuffer:
        """The replay buffer (MADDPG / MATSMI runs)."""
        return self.algo.buffer

    # ---------------------------------------------------------------- state
    def state_dict(self) -> dict:
        return {
            **self.algo.state_dict(),
            "torch_rng": torch.get_rng_state(),
            "world": self.world.state_dict(),
            "obs": self.obs,
            "running_return": self.running_return,
            "running_terms": self.running_terms,
            "episode": self.episode,
            "env_steps": self.env_steps,
            "recent": list(self.recent),
        }

    def check_state(self, state: dict, where: str) -> None:
        """Refuse (DataError naming ``where`` and the key) a checkpoint this run could not have
        written: every counter in the range the config allows and consistent with the others,
        every array of this run's shape and finite, every RNG state one its generator takes.
        Nothing changes; the world's part is checked by :meth:`World.load_state_dict`, which
        also refuses before it changes anything."""
        cfg, world = self.cfg, self.world
        b, n, d = cfg.num_envs, world.num_agents, world.obs_dim
        episode = tensorfile.check_int(state["episode"], "episode", where, 0, cfg.episodes)
        # each episode takes at least one step and at most max_steps
        most = world.max_steps * (episode + b)
        env_steps = tensorfile.check_int(state["env_steps"], "env_steps", where, episode, most)
        if env_steps % b:
            raise DataError(f"{where}: env_steps={env_steps} is not a multiple of num_envs={b}")
        tensorfile.check_tensor(state["obs"], "obs", where, (b, n, d))
        tensorfile.check_tensor(
            state["running_return"], "running_return", where, (b,), torch.float64
        )
        terms = (b, len(TERMS))
        tensorfile.check_tensor(
            state["running_terms"], "running_terms", where, terms, torch.float64
        )
        _check_recent(state["recent"], world.max_steps, where)
        _check_world_plain(state["world"], world.state_dict(), "world", where)
        tensorfile.check_torch_generator_state(state["torch_rng"], "torch_rng", where)
        self.algo.check_state(state, env_steps, where)

    def load_state_dict(self, state: dict) -> None:
        self.algo.load_state_dict(state)
        torch.set_rng_state(state["torch_rng"])
        self.world.load_state_dict(state["world"])
        self.obs = np.asarray(state["obs"], dtype=np.float32)
        self.running_return = np.asarray(state["running_return"], dtype=np.float64)
        self.running_terms = np.asarray(state["running_terms"], dtype=np.float64)
        self.episode = state["episode"]
        self.saved_episode = self.episode
        self.env_steps = state["env_steps"]
        self.recent = deque(state["recent"], maxlen=100)

    def save_checkpoint(self) -> None:
        tensorfile.save(self.state_dict(), self.run_dir / CHECKPOINT)
        self.save_policy()
        self.saved_episode = self.episode

    def save_policy(self) -> None:
        actors = self.algo.policy_module().state_dict()
        tensorfile.save(
            {
                "actors": {k: v.detach().cpu() for k, v in actors.items()},
                "config": run_config(self.cfg, self.scenario),
                "episode": self.episode,
            },
            self.run_dir / POLICY,
        )

    # ----------------------------------------------------------------- loop
    def step(self, on_episode: Callable[[dict], None]) -> None:
        """One world step of every environment, its transitions, and the learner updates."""
        cfg = self.cfg
        actions = self.algo.act(self.obs, self.episode)
        sigma = self.algo.exploration()
        next_obs, rewards, terminated, truncated, info = self.world.step(actions)
        self.algo.observe_step(self.obs, actions, rewards, info["final_obs"], terminated, truncated)
        self.env_steps += cfg.num_envs
        self.running_return += rewards.mean(axis=1)
        self.running_terms += info["reward_terms"].table.mean(axis=2).T  # [B, K]
        done = terminated | truncated
        for b in np.flatnonzero(done):
            if self.episode >= cfg.episodes:
                break
            self.episode += 1
            success = bool(info["found"][b])
            self.recent.append((success, int(info["search_time"][b])))
            on_episode(
                {
                    "episode": self.episode,
                    "success": int(success),
                    "left_area": int(info["left_area"][b]),
                    "search_time": int(info["search_time"][b]),
                    "return": float(self.running_return[b]),
                    **{
                        f"reward_{t}": float(v)
                        for t, v in zip(TERMS, self.running_terms[b], strict=True)
                    },
                    "noise_std": sigma,
                    "env_steps": self.env_steps,
                }
            )
        self.running_return[done] = 0.0
        self.running_terms[done] = 0.0
        self.obs = next_obs
        losses = self.algo.update()
        if losses is not None:
            self.last_losses = losses

    def evaluate(self) -> dict[str, float]:
        """The noise-free policy on the fixed evaluation set (eval_seed, eval_episodes)."""
        cfg = self.cfg
        world = World(self.scenario, num_envs=cfg.eval_episodes, seed=cfg.eval_seed)
        policy = ActorPolicy(self.algo.policy_module(), name=cfg.algo)
        records = run_episodes(world, policy, cfg.eval_episodes, cfg.eval_seed)
        success = records.search_time[records.found]
        return {
            "episode": self.episode,
            "assr": records.assr,
            "ast": records.ast,
            "ast_success_only": float(success.mean()) if success.size else float("nan"),
            "left_area": float(records.left_area.mean()),
        }

    def warm_start(self) -> list[dict[str, float]]:
        """Behaviour-clone the PPO actor from the configured planner's route, before the first
        step (:mod:`matsmi.rl.warm_start`); returns its per-round statistics."""
        from matsmi.rl.warm_start import behaviour_clone, teacher_route

        route_m = teacher_route(self.cfg.warm_start, self.scenario, self.cfg.seed)
        return behaviour_clone(self.learner, self.cfg, self.scenario, route_m)

    def rolling(self) -> tuple[float, float]:
        if not self.recent:
            return (float("nan"), float("nan"))
        arr = np.asarray(self.recent, dtype=np.float64)
        return float(arr[:, 0].mean()), float(arr[:, 1].mean())


def _finite(tensor: torch.Tensor) -> bool:
    return not tensor.is_floating_point() or bool(torch.isfinite(tensor).all())


def _check_world_plain(state: Any, like: dict, key: str, where: str) -> None:
    """The world's part holds what this run's :meth:`World.state_dict` (``like``) holds, kind
    for kind (mappings, arrays, integer counters), every number finite (positions, headings,
    drift and features: no NaN in a running world); shapes and the counters' ranges are the
    world's own to check (:meth:`World.load_state_dict`)."""
    if not isinstance(state, dict):
        raise DataError(f"{where}: {key} is not a mapping")
    for name, value in state.items():
        here, mine = f"{key}.{name}", like.get(name)
        if isinstance(mine, dict):
            _check_world_plain(value, mine, here, where)
        elif isinstance(mine, np.ndarray):
            if not isinstance(value, torch.Tensor):
                raise DataError(f"{where}: {here} is {tensorfile.shown(value)}, not an array")
            if not _finite(value):
                raise DataError(f"{where}: {here} holds non-finite values (NaN or infinity)")
        elif isinstance(mine, int) and (isinstance(value, bool) or not isinstance(value, int)):
            raise DataError(f"{where}: {here} is {tensorfile.shown(value)}, not an integer")


def _check_recent(recent: Any, max_steps: int, where: str) -> None:
    """The last (up to) 100 episodes' (success, search time) pairs."""
    if not isinstance(recent, list | tuple) or len(recent) > 100:
        raise DataError(f"{where}: recent is not a list of at most 100 episodes")
    for i, pair in enumerate(recent):
        ok = isinstance(pair, list | tuple) and len(pair) == 2 and isinstance(pair[0], bool)
        if not ok:
            raise DataError(
                f"{where}: recent.{i} is {tensorfile.shown(pair)}, not (success, search_time)"
            )
        tensorfile.check_int(pair[1], f"recent.{i}.search_time", where, 0, max_steps)


def _append_row(path: Path, columns: tuple[str, ...], row: dict) -> None:
    new = not path.exists()
    with path.open("a", newline="") as fh:
        writer = csv.DictWriter(fh, fieldnames=columns)
        if new:
            writer.writeheader()
        writer.writerow(row)


def load_checkpoint(run_dir: Path, keys: frozenset[str] = frozenset()) -> dict:
    """The checkpoint of ``run_dir``, which must hold the loop's keys and ``keys``."""
    path = run_dir / CHECKPOINT
    if not path.is_file():
        raise ResumeError(f"cannot resume {str(run_dir)!r}: no checkpoint ({CHECKPOINT}) in it")
    try:
        state = tensorfile.load(path, "checkpoint")
    except DataError as exc:
        raise ResumeError(f"cannot resume {str(run_dir)!r}: {exc}") from None
    needed = CHECKPOINT_KEYS | keys
    have = set(state) if isinstance(state, dict) else set()
    if not have >= needed:
        raise ResumeError(
            f"cannot resume {str(run_dir)!r}: {CHECKPOINT} is not a matsmi checkpoint "
            f"(it lacks {', '.join(sorted(needed - have))})"
        )
    return state


def has_checkpoint(run_dir: Path) -> bool:
    """Whether a run directory holds a checkpoint to resume from."""
    return (Path(run_dir) / CHECKPOINT).is_file()


def _unsaved_files(run_dir: Path) -> list[Path]:
    """What a run killed (or stopped) before its first checkpoint left behind, and nothing
    else: its files, TensorBoard's event files in ``tb/``, and the temporary files of its
    atomic writes (:func:`matsmi.files.atomic_write_bytes` names them ``.<name>.*.matsmi-tmp``)."""
    names = (RUN_CONFIG, *RUN_CSVS, POLICY, CHECKPOINT)
    found = [run_dir / name for name in names if (run_dir / name).is_file()]
    for name in names:
        found += [p for p in run_dir.glob(f".{name}.*.matsmi-tmp") if p.is_file()]
    if (run_dir / TB).is_dir():
        found += [p for p in (run_dir / TB).glob(f"{TB_EVENTS}*") if p.is_file()]
    return found


def _clear_unsaved_run(run_dir: Path, files: list[Path]) -> None:
    """Remove ``files`` (:func:`_unsaved_files`) so the run starts again from episode 0; a
    ``tb/`` left empty goes too, one that holds anything else stays."""
    for path in files:
        path.unlink(missing_ok=True)
    with contextlib.suppress(OSError):
        (run_dir / TB).rmdir()


def _check_same_config(run_dir: Path, config: dict) -> None:
    """The run's ``config.yaml`` must be the one this resume would write."""
    if not (run_dir / RUN_CONFIG).is_file():
        raise ResumeError(
            f"cannot resume {str(run_dir)!r}: it has no config.yaml (not a matsmi run)"
        )
    try:
        saved = read_run_config(run_dir)
    except ConfigError as exc:
        raise ResumeError(f"cannot resume {str(run_dir)!r}: {exc}") from None
    # a run made before a training key existed ran with that key's default
    saved_train = {**dataclasses.asdict(TrainConfig()), **saved["train"]}
    diffs = _differences(
        {**saved, "train": saved_train, "matsmi_version": None},
        {**config, "matsmi_version": None},
    )
    if diffs:
        raise ResumeError(
            f"cannot resume {str(run_dir)!r}: its config differs: " + "; ".join(diffs)
        )


def _resume(trainer: Trainer, output: OutputDir, config: dict) -> None:
    """Restore the run's checkpoint into ``trainer`` and cut its CSVs back to it. Everything
    read (the config, every number of the checkpoint, every row kept) is checked first: a
    damaged or edited file is one ResumeError naming it and its key, and then nothing in the
    run directory has changed."""
    run_dir = Path(output.path)
    _check_same_config(run_dir, config)
    state = load_checkpoint(run_dir, trainer.algo.STATE_KEYS)
    where = f"checkpoint {str(run_dir / CHECKPOINT)!r}"
    try:
        trainer.check_state(state, where)
        episode = state["episode"]
        metrics = _rows_up_to(run_dir / "metrics.csv", episode, METRICS_COLUMNS, every=True)
        evals = _rows_up_to(run_dir / "evals.csv", episode, EVAL_COLUMNS, every=False)
        try:
            trainer.load_state_dict(state)  # the world checks its own part before it changes
        except DataError as exc:
            raise DataError(f"{where}: {exc}") from None
    except DataError as exc:
        raise ResumeError(
            f"cannot resume {str(run_dir)!r}: {exc}; it is damaged or not this run's: "
            "train into a new --run-dir"
        ) from None
    output.claim()
    _write_rows(run_dir / "metrics.csv", METRICS_COLUMNS, metrics)
    _write_rows(run_dir / "evals.csv", EVAL_COLUMNS, evals)


def _start(trainer: Trainer, output: OutputDir, config: dict) -> None:
    """Begin the run from episode 0: in a new or empty folder, or in a run's folder that
    holds no checkpoint (killed before its first one), whose run files alone are removed."""
    run_dir = Path(output.path)
    if has_checkpoint(run_dir):
        raise ConfigError(
            f"run directory {str(run_dir)!r} already holds a run: pass --resume to continue "
            "it, or choose another directory"
        )
    unsaved = _unsaved_files(run_dir)
    output.claim()
    if unsaved:
        _clear_unsaved_run(run_dir, unsaved)
        from tqdm import tqdm

        tqdm.write(
            f"{run_dir}: no checkpoint was saved there, so the run starts again from episode 0",
            file=sys.stderr,
        )
    atomic_write_text(run_dir / RUN_CONFIG, yaml.safe_dump(config, sort_keys=False))
    if trainer.cfg.warm_start != "none":
        for row in trainer.warm_start():
            _append_row(run_dir / "warm_start.csv", WARM_COLUMNS, row)
        _append_row(run_dir / "evals.csv", EVAL_COLUMNS, trainer.evaluate())


def train(
    train_cfg: TrainConfig,
    scenario: ScenarioConfig,
    run_dir: Path,
    *,
    resume: bool = False,
    progress: bool = True,
) -> Trainer:
    """Train (or resume) a run to ``train_cfg.episodes`` finished episodes.

    Before any work, ``run_dir`` must be a folder matsmi may train into (:func:`run_output`:
    new, empty, or a run's) where every file the run writes can be written (a directory named
    ``policy.pt`` or a file named ``tb`` is refused); with ``resume`` and a checkpoint, that
    checkpoint is checked whole (:func:`_resume`). Each refusal is a ConfigError and leaves the
    folder as it was."""
    from torch.utils.tensorboard import SummaryWriter
    from tqdm import tqdm

    run_dir = Path(run_dir)
    output = run_output(run_dir).check(RUN_FILES)
    # One thread per training process by default: `matsmi reproduce` runs one process per core,
    # and a second thread each would oversubscribe them (docs/benchmarks.md, learner sections).
    torch.set_num_threads(train_cfg.torch_threads)
    trainer = Trainer(train_cfg, scenario, run_dir)
    config = run_config(train_cfg, trainer.scenario)
    if resume and has_checkpoint(run_dir):
        _resume(trainer, output, config)
    else:
        _start(trainer, output, config)
    writer = SummaryWriter(
        log_dir=str(run_dir / "tb"), purge_step=trainer.episode if resume else None
    )
    cfg = train_cfg
    started, steps_at_start = time.perf_counter(), trainer.env_steps

    def on_episode(row: dict) -> None:
        _append_row(run_dir / "metrics.csv", METRICS_COLUMNS, row)
        k = row["episode"]
        writer.add_scalar("charts/episode_return", row["return"], k)
        writer.add_scalar("charts/search_time", row["search_time"], k)
        assr, ast = trainer.rolling()
        writer.add_scalar("charts/rolling_assr", assr, k)
        writer.add_scalar("charts/rolling_ast", ast, k)
        bar.update(1)

    with tqdm(
        total=cfg.episodes,
        initial=trainer.episode,
        desc=f"train {cfg.algo}",
        unit="ep",
        disable=not progress,
    ) as bar:
        while trainer.episode < cfg.episodes:
            before = trainer.episode
            trainer.step(on_episode)
            after = trainer.episode
            if after != before:
                sps = (trainer.env_steps - steps_at_start) / max(
                    time.perf_counter() - started, 1e-9
                )
                assr, ast = trainer.rolling()
                bar.set_postfix(
                    assr=f"{assr:.2f}", ast=f"{ast:.0f}", sps=f"{sps:,.0f}", refresh=False
                )
                if trainer.last_losses:
                    for key, value in trainer.last_losses.items():
                        writer.add_scalar(f"losses/{key}", value, after)
                writer.add_scalar("charts/env_steps_per_s", sps, after)
                if after // cfg.eval_every > before // cfg.eval_every or after == cfg.episodes:
                    result = trainer.evaluate()
                    _append_row(run_dir / "evals.csv", EVAL_COLUMNS, result)
                    for key in ("assr", "ast", "ast_success_only", "left_area"):
                        writer.add_scalar(f"eval/{key}", result[key], after)
            due = after // cfg.checkpoint_every > trainer.saved_episode // cfg.checkpoint_every
            if (due and trainer.algo.at_boundary()) or (after != before and after == cfg.episodes):
                writer.flush()
                trainer.save_checkpoint()
    writer.close()
    return trainer


def load_run_config(run_dir: Path) -> tuple[TrainConfig, ScenarioConfig]:
    """The training and scenario config a run was made with."""
    path = Path(run_dir) / RUN_CONFIG
    return run_configs_from_dict(read_run_config(run_dir), str(path))


def run_configs_from_dict(
    saved: Any, where: str = "the run's config"
) -> tuple[TrainConfig, ScenarioConfig]:
    """The configs of a run's saved dict (``config.yaml``, or the one inside ``policy.pt``);
    a dict that is not one, or holds a refused value, is a ConfigError naming ``where``."""
    check_run_config(saved, where)
    scen = saved["scenario"]
    try:
        train_cfg = make_train_config(**{str(k): v for k, v in saved["train"].items()})
        flat = {
            f"{s}.{k}": v for s in ("env", "drift", "map", "reward") for k, v in scen[s].items()
        }
        return train_cfg, load_scenario("paper", name=scen.get("name", "run"), **flat)
    except ConfigError as exc:
        raise ConfigError(f"{where}: {exc}") from None
