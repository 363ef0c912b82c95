"""Training loop (paper Algorithm 1), batched over environments, resumable from any kill.

Experience comes from ``num_envs`` worlds stepped together. The loop, the run directory and
resume are shared by every algorithm; the algorithm is a pluggable part (:class:`Algorithm`):
it chooses the actions, sees each step's outcome and updates itself when it wants to.
MADDPG / MATSMI (:class:`MADDPGAlgorithm`): every world step adds ``num_envs`` team
transitions to the replay buffer and earns ``updates_per_step`` learner updates. MAPPO / IPPO
(:class:`PPOAlgorithm`): every ``rollout_steps`` world steps make one PPO update. Episodes are
numbered 1..N in the order they finish (environments in index order within a step);
``metrics.csv`` gets exactly one row per finished episode up to N.

The run directory (its files, ``config.yaml``, the CSVs and how a resume cuts them) is
:mod:`matsmi.rl.run_dir`'s.

matsmi trains only into a folder that is new, empty or a run's (marked, or an unmarked run of
an earlier matsmi: a ``config.yaml`` its reader accepts); a folder of the user's is refused
before any work and nothing in it changes, and so is a run folder where a file above would be a
directory (or ``tb`` a file). A run's folder without a checkpoint (killed before its first one)
starts again from episode 0, and only the run's own files
(:data:`~matsmi.rl.run_dir.RUN_FILES`), TensorBoard's event files and the temporaries of the
run's own writes are removed: anything else the user put there stays.

A checkpoint is due every ``checkpoint_every`` episodes and is taken at the algorithm's next
clean point (:meth:`Algorithm.at_boundary`: any step for MADDPG, right after an update for
PPO, so a PPO checkpoint holds no half-filled rollout), and always at the end.

``checkpoint.pt`` and ``policy.pt`` hold tensors, numbers, strings and plain containers only
and are read with ``torch.load(weights_only=True)`` (:mod:`matsmi.tensorfile`): a file holding
anything else is refused, never executed.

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

import sys
import time
from collections import deque
from collections.abc import Callable
from functools import partial
from pathlib import Path
from typing import Any, Protocol

import numpy as np
import torch

from matsmi import tensorfile
from matsmi.config import PPO_ALGOS, MaddpgConfig, PpoConfig, ScenarioConfig, TrainConfig
from matsmi.errors import ConfigError, DataError
from matsmi.files import OutputDir
from matsmi.memory import check_training_memory
from matsmi.policies.rollout import run_episodes
from matsmi.rl.maddpg import MADDPG
from matsmi.rl.policy import ActorPolicy
from matsmi.rl.ppo import PPO
from matsmi.rl.replay import ReplayBuffer
from matsmi.rl.run_dir import (
    CHECKPOINT,
    EVAL_COLUMNS,
    EVALS_CSV,
    METRICS_COLUMNS,
    METRICS_CSV,
    POLICY,
    RUN_FILES,
    TB,
    WARM_COLUMNS,
    WARM_CSV,
    ResumeError,
    append_row,
    check_same_config,
    clear_unsaved_run,
    has_checkpoint,
    load_checkpoint,
    load_run_config,
    rows_up_to,
    run_config,
    run_configs_from_dict,
    run_output,
    unsaved_files,
    write_rows,
    write_run_config,
)
from matsmi.rl.warm_start import check_warm_start
from matsmi.sim.futures import training_episode_ids
from matsmi.sim.rewards import TERMS
from matsmi.sim.world import World

__all__ = [  # the run-directory names importers of this module had before run_dir.py
    "CHECKPOINT",
    "POLICY",
    "ResumeError",
    "Trainer",
    "has_checkpoint",
    "load_run_config",
    "run_configs_from_dict",
    "run_output",
    "train",
    "training_scenario",
]


def training_scenario(train: TrainConfig, scenario: ScenarioConfig) -> ScenarioConfig:
    """The scenario with the observation the algorithm needs (MATSMI: coords + map features)."""
    return scenario.replace(observation=train.observation())


def noise_std(cfg: MaddpgConfig, episode: int) -> float:
    """Linear schedule from noise_start to noise_end over noise_decay_episodes."""
    frac = min(1.0, episode / cfg.noise_decay_episodes)
    return cfg.noise_start + frac * (cfg.noise_end - cfg.noise_start)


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

    def __init__(self, cfg: MaddpgConfig, num_agents: int, obs_dim: int) -> None:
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

    def __init__(self, cfg: PpoConfig, num_agents: int, obs_dim: int) -> None:
        self.learner = PPO(cfg, num_agents, obs_dim, cfg.num_envs)
        self.updates = 0
        # after a warm start, the first updates fit the critic to the cloned actor alone
        self.value_only_updates = cfg.warm_value_updates if cfg.warm_starts() else 0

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
        self.obs = self.world.reset(
            train.seed, episode_ids=training_episode_ids(self.scenario, train.num_envs)
        )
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
        """Behaviour-clone the PPO actor from the configured planner (its route, or the
        closed-loop ``replan``), before the first step (:mod:`matsmi.rl.warm_start`); returns
        its per-round statistics."""
        from matsmi.rl.warm_start import behaviour_clone, make_teacher, rollout_envs

        teacher = make_teacher(
            self.cfg.warm_start, self.scenario, self.cfg.seed, rollout_envs(self.cfg)
        )
        return behaviour_clone(self.learner, self.cfg, self.scenario, teacher)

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


def _resume(trainer: Trainer, output: OutputDir, config: dict) -> None:
    """Restore the run's checkpoint into ``trainer`` and cut its CSVs back to it. Everything
    read (the config, every number of the checkpoint, every row kept) is checked first: a
    damaged or edited file is one ResumeError naming it and its key, and then nothing in the
    run directory has changed."""
    run_dir = Path(output.path)
    check_same_config(run_dir, config)
    state = load_checkpoint(run_dir, trainer.algo.STATE_KEYS)
    where = f"checkpoint {str(run_dir / CHECKPOINT)!r}"
    try:
        trainer.check_state(state, where)
        episode = state["episode"]
        metrics = rows_up_to(run_dir / METRICS_CSV, episode, METRICS_COLUMNS, every=True)
        evals = rows_up_to(run_dir / EVALS_CSV, episode, EVAL_COLUMNS, every=False)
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
    write_rows(run_dir / METRICS_CSV, METRICS_COLUMNS, metrics)
    write_rows(run_dir / EVALS_CSV, EVAL_COLUMNS, evals)


def _start(trainer: Trainer, output: OutputDir, config: dict) -> None:
    """Begin the run from episode 0: in a new or empty folder, or in a run's folder that
    holds no checkpoint (killed before its first one), whose run files alone are removed."""
    run_dir = Path(output.path)
    if has_checkpoint(run_dir):
        raise ConfigError(
            f"run directory {str(run_dir)!r} already holds a run: pass --resume to continue "
            "it, or choose another directory"
        )
    unsaved = unsaved_files(run_dir)
    output.claim()
    if unsaved:
        clear_unsaved_run(run_dir, unsaved)
        from tqdm import tqdm

        tqdm.write(
            f"{run_dir}: no checkpoint was saved there, so the run starts again from episode 0",
            file=sys.stderr,
        )
    write_run_config(run_dir, config)
    if trainer.cfg.warm_starts():
        _warm_start(trainer)


def _warm_start(trainer: Trainer) -> None:
    """Clone the actor from the planner (``warm_start.csv``), then evaluate the clone: the
    first row of ``evals.csv``, at episode 0."""
    for row in trainer.warm_start():
        append_row(trainer.run_dir / WARM_CSV, WARM_COLUMNS, row)
    append_row(trainer.run_dir / EVALS_CSV, EVAL_COLUMNS, trainer.evaluate())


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
    _loop(trainer, purge_step=trainer.episode if resume else None, progress=progress)
    return trainer


def _loop(trainer: Trainer, purge_step: int | None, progress: bool) -> None:
    """Step the run to its last episode: each finished episode a metrics.csv row, the
    evaluations and checkpoints when due, TensorBoard scalars and the progress bar along.
    ``purge_step``: TensorBoard drops its events from there (those after the checkpoint)."""
    from torch.utils.tensorboard import SummaryWriter
    from tqdm import tqdm

    cfg = trainer.cfg
    writer = SummaryWriter(log_dir=str(trainer.run_dir / TB), purge_step=purge_step)
    started, steps_at_start = time.perf_counter(), trainer.env_steps
    with tqdm(
        total=cfg.episodes,
        initial=trainer.episode,
        desc=f"train {cfg.algo}",
        unit="ep",
        disable=not progress,
    ) as bar:
        on_episode = partial(_log_episode, trainer, writer, bar)
        while trainer.episode < cfg.episodes:
            before = trainer.episode
            trainer.step(on_episode)
            after = trainer.episode
            if after != before:
                sps = (trainer.env_steps - steps_at_start) / max(
                    time.perf_counter() - started, 1e-9
                )
                _log_step(trainer, writer, bar, sps)
                if after // cfg.eval_every > before // cfg.eval_every or after == cfg.episodes:
                    _evaluate(trainer, writer)
            due = after // cfg.checkpoint_every > trainer.saved_episode // cfg.checkpoint_every
            if (due and trainer.algo.at_boundary()) or (after != before and after == cfg.episodes):
                writer.flush()
                trainer.save_checkpoint()
    writer.close()


def _log_episode(trainer: Trainer, writer: Any, bar: Any, row: dict) -> None:
    """A finished episode: its metrics.csv row, its scalars, one tick of the bar."""
    append_row(trainer.run_dir / METRICS_CSV, METRICS_COLUMNS, row)
    k = row["episode"]
    writer.add_scalar("charts/episode_return", row["return"], k)
    writer.add_scalar("charts/search_time", row["search_time"], k)
    assr, ast = trainer.rolling()
    writer.add_scalar("charts/rolling_assr", assr, k)
    writer.add_scalar("charts/rolling_ast", ast, k)
    bar.update(1)


def _log_step(trainer: Trainer, writer: Any, bar: Any, sps: float) -> None:
    """After a step that finished episodes: the rolling ASSR / AST and the speed on the bar,
    the last losses and the speed in TensorBoard."""
    assr, ast = trainer.rolling()
    bar.set_postfix(assr=f"{assr:.2f}", ast=f"{ast:.0f}", sps=f"{sps:,.0f}", refresh=False)
    for key, value in trainer.last_losses.items():
        writer.add_scalar(f"losses/{key}", value, trainer.episode)
    writer.add_scalar("charts/env_steps_per_s", sps, trainer.episode)


def _evaluate(trainer: Trainer, writer: Any) -> None:
    """Evaluate the noise-free policy now: an evals.csv row and its scalars."""
    result = trainer.evaluate()
    append_row(trainer.run_dir / EVALS_CSV, EVAL_COLUMNS, result)
    for key in ("assr", "ast", "ast_success_only", "left_area"):
        writer.add_scalar(f"eval/{key}", result[key], trainer.episode)
