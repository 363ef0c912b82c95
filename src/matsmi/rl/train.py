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

A checkpoint is due every ``checkpoint_every`` episodes and is taken at the algorithm's next
clean point (:meth:`Algorithm.at_boundary`: any step for MADDPG, right after an update for
PPO, so a PPO checkpoint holds no half-filled rollout), and always at the end.

Both files hold tensors, numbers, strings and plain containers only and are read with
``torch.load(weights_only=True)`` (:mod:`matsmi.tensorfile`): a file holding anything else is
refused, never executed.

Resume restores the checkpoint and cuts ``metrics.csv`` and ``evals.csv`` back to the
checkpoint's episode, so an episode finished after the checkpoint is neither lost nor counted
twice: it is run again, identically, since every random state is restored.
"""

from __future__ import annotations

import csv
import dataclasses
import io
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
from matsmi.files import atomic_write_bytes, atomic_write_text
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
CHECKPOINT_KEYS = frozenset({"world", "obs", "episode", "env_steps"})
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


def _whole_row(line: str, width: int, episodes: int) -> list[str] | None:
    """A metrics row of ``width`` numbers for an episode in 1..episodes, else None."""
    try:
        (row,) = csv.reader([line])
        values = [float(v) for v in row]
    except (csv.Error, ValueError):
        return None
    if len(values) != width or not values[0].is_integer() or not 1 <= values[0] <= episodes:
        return None
    return row


def _cut_csv(path: Path, episodes: int, columns: tuple[str, ...]) -> None:
    """Rewrite ``path`` (atomically) as the header and the whole rows of episodes
    1..episodes: later rows, and a torn or garbled one (a kill mid-write, a damaged file), are
    cut, not kept."""
    if not path.exists():
        return
    text = path.read_bytes().decode("utf-8", errors="replace")
    lines = text.splitlines()
    if lines and not text.endswith("\n"):
        lines.pop()  # written up to the kill: its last number may be cut short
    kept = [row for line in lines if (row := _whole_row(line, len(columns), episodes))]
    out = io.StringIO()
    csv.writer(out).writerows([list(columns), *kept])  # the \r\n rows that _append_row writes
    atomic_write_bytes(path, out.getvalue().encode())


def _check_run_dir(run_dir: Path) -> None:
    """Refuse a directory that holds a ``config.yaml`` or ``metrics.csv`` of something other
    than a matsmi run: matsmi replaces only files it wrote."""
    if not (run_dir / RUN_CONFIG).exists() and not (run_dir / "metrics.csv").exists():
        return
    try:
        read_run_config(run_dir)
    except ConfigError as exc:
        raise ConfigError(
            f"run directory {str(run_dir)!r} holds files that are not a matsmi run's ({exc}); "
            "matsmi does not overwrite them: choose another --run-dir"
        ) from None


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

    def load_state_dict(self, state: dict) -> None:
        self.learner.load_state_dict(state["learner"])
        self.updates = state["updates"]

    def policy_module(self) -> torch.nn.Module:
        return self.learner.actor


def make_algorithm(cfg: TrainConfig, num_agents: int, obs_dim: int) -> Algorithm:
    """The algorithm ``cfg.algo`` names."""
    kind = PPOAlgorithm if cfg.algo in PPO_ALGOS else MADDPGAlgorithm
    return kind(cfg, num_agents, obs_dim)


class Trainer:
    """Owns one run: its world, algorithm, RNGs and files."""

    def __init__(self, train: TrainConfig, scenario: ScenarioConfig, run_dir: Path) -> None:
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
    if not isinstance(state, dict) or not set(state) >= needed:
        raise ResumeError(
            f"cannot resume {str(run_dir)!r}: {CHECKPOINT} is not a matsmi checkpoint "
            f"(it lacks {', '.join(sorted(needed - set(state or {})))})"
        )
    return state


def has_checkpoint(run_dir: Path) -> bool:
    """Whether a run directory holds a checkpoint to resume from."""
    return (Path(run_dir) / CHECKPOINT).is_file()


def _clear_unsaved_run(run_dir: Path) -> None:
    """Remove what a run killed (or stopped) before its first checkpoint left behind: the
    files of that run alone, so it can start again from episode 0."""
    import shutil

    for name in (*RUN_CSVS, POLICY, CHECKPOINT + ".tmp", POLICY + ".tmp"):
        (run_dir / name).unlink(missing_ok=True)
    shutil.rmtree(run_dir / "tb", ignore_errors=True)


def train(
    train_cfg: TrainConfig,
    scenario: ScenarioConfig,
    run_dir: Path,
    *,
    resume: bool = False,
    progress: bool = True,
) -> Trainer:
    """Train (or resume) a run to ``train_cfg.episodes`` finished episodes."""
    from torch.utils.tensorboard import SummaryWriter
    from tqdm import tqdm

    run_dir = Path(run_dir)
    # One thread per training process by default: `matsmi reproduce` runs one process per core,
    # and a second thread each would oversubscribe them (docs/benchmarks.md, learner sections).
    torch.set_num_threads(train_cfg.torch_threads)
    trainer = Trainer(train_cfg, scenario, run_dir)
    config = run_config(train_cfg, trainer.scenario)
    config_path = run_dir / "config.yaml"
    if resume and has_checkpoint(run_dir):
        if not config_path.is_file():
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
        trainer.load_state_dict(load_checkpoint(run_dir, trainer.algo.STATE_KEYS))
        _cut_csv(run_dir / "metrics.csv", trainer.episode, METRICS_COLUMNS)
        _cut_csv(run_dir / "evals.csv", trainer.episode, EVAL_COLUMNS)
    else:
        _check_run_dir(run_dir)
        if has_checkpoint(run_dir):
            raise ConfigError(
                f"run directory {str(run_dir)!r} already holds a run: pass --resume to continue it, or choose another directory"
            )
        if any((run_dir / name).exists() for name in RUN_CSVS) or (resume and config_path.exists()):
            # Killed (or stopped) before its first checkpoint: nothing of it can be resumed.
            _clear_unsaved_run(run_dir)
            tqdm.write(
                f"{run_dir}: no checkpoint was saved there, so the run starts again from episode 0",
                file=sys.stderr,
            )
        run_dir.mkdir(parents=True, exist_ok=True)
        atomic_write_text(config_path, yaml.safe_dump(config, sort_keys=False))
        if train_cfg.warm_start != "none":
            for row in trainer.warm_start():
                _append_row(run_dir / "warm_start.csv", WARM_COLUMNS, row)
            _append_row(run_dir / "evals.csv", EVAL_COLUMNS, trainer.evaluate())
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
