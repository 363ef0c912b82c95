"""Training loop (paper Algorithm 1), batched over environments, resumable from any kill.

Experience comes from ``num_envs`` worlds stepped together; every world step adds
``num_envs`` team transitions to the replay buffer and earns ``updates_per_step`` learner
updates. Episodes are numbered 1..N in the order they finish (environments in index order
within a step); ``metrics.csv`` gets exactly one row per finished episode up to N.

Run directory:

| file | content |
| --- | --- |
| ``config.yaml`` | resolved scenario and training config, matsmi version |
| ``metrics.csv`` | one row per episode: success, search time, return, reward terms, noise |
| ``evals.csv`` | periodic evaluations of the noise-free policy on a fixed episode set |
| ``tb/`` | TensorBoard events (``charts/``, ``losses/``, ``eval/``) |
| ``checkpoint.pt`` | everything needed to continue: networks, optimisers, replay buffer, world state (plain arrays, ``World.state_dict``), RNG states, episode counter; written to a temporary file, then renamed |
| ``policy.pt`` | the actors alone, for evaluation |

Both files hold tensors, numbers, strings and plain containers only and are read with
``torch.load(weights_only=True)`` (:mod:`matsmi.tensorfile`): a file holding anything else is
refused, never executed.

Resume restores the checkpoint and cuts ``metrics.csv`` and ``evals.csv`` back to the
checkpoint's episode, so an episode finished after the checkpoint is neither lost nor counted
twice: it is run again, identically, since every random state is restored.
"""

from __future__ import annotations

import csv
import io
import sys
import time
from collections import deque
from collections.abc import Callable
from pathlib import Path
from typing import Any

import numpy as np
import torch
import yaml

from matsmi import __version__, tensorfile
from matsmi.config import (
    RUN_CONFIG,
    ScenarioConfig,
    TrainConfig,
    check_run_config,
    load_scenario,
    make_train_config,
    read_run_config,
)
from matsmi.errors import ConfigError, DataError
from matsmi.evaluation.rollout import run_episodes
from matsmi.files import atomic_write_bytes, atomic_write_text
from matsmi.rl.maddpg import MADDPG
from matsmi.rl.policy import ActorPolicy
from matsmi.rl.replay import ReplayBuffer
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
CHECKPOINT_KEYS = frozenset({"learner", "buffer", "world", "obs", "episode", "env_steps"})


class ResumeError(ConfigError):
    """A run directory that cannot be resumed (missing, corrupt, or a different config)."""


def run_config(train: TrainConfig, scenario: ScenarioConfig) -> dict[str, Any]:
    """The full resolved config written to (and checked against) ``config.yaml``."""
    import dataclasses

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


class Trainer:
    """Owns one run: its world, learner, buffer, RNGs and files."""

    def __init__(self, train: TrainConfig, scenario: ScenarioConfig, run_dir: Path) -> None:
        self.cfg = train
        self.scenario = training_scenario(train, scenario)
        self.run_dir = Path(run_dir)
        torch.manual_seed(train.seed)
        self.world = World(self.scenario, num_envs=train.num_envs, seed=train.seed)
        n, d = self.world.num_agents, self.world.obs_dim
        self.learner = MADDPG(train, n, d)
        self.buffer = ReplayBuffer(train.buffer_size, n, d)
        self.sample_gen = torch.Generator().manual_seed(train.seed)
        self.noise_rng = np.random.default_rng([train.seed, 7])
        self.obs = self.world.reset(train.seed)
        b = train.num_envs
        self.running_return = np.zeros(b)
        self.running_terms = np.zeros((b, len(TERMS)))
        self.episode = 0
        self.env_steps = 0
        self.update_credit = 0.0
        self.updates = 0
        self.recent = deque(maxlen=100)  # (success, search_time) of the last 100 episodes
        self.last_losses: dict[str, float] = {}

    # ---------------------------------------------------------------- state
    def state_dict(self) -> dict:
        return {
            "learner": self.learner.state_dict(),
            "buffer": self.buffer.state_dict(),
            "sample_gen": self.sample_gen.get_state(),
            "torch_rng": torch.get_rng_state(),
            "noise_rng": self.noise_rng.bit_generator.state,
            "world": self.world.state_dict(),
            "obs": self.obs,
            "running_return": self.running_return,
            "running_terms": self.running_terms,
            "episode": self.episode,
            "env_steps": self.env_steps,
            "update_credit": self.update_credit,
            "updates": self.updates,
            "recent": list(self.recent),
        }

    def load_state_dict(self, state: dict) -> None:
        self.learner.load_state_dict(state["learner"])
        self.buffer.load_state_dict(state["buffer"])
        self.sample_gen.set_state(state["sample_gen"])
        torch.set_rng_state(state["torch_rng"])
        self.noise_rng.bit_generator.state = state["noise_rng"]
        self.world.load_state_dict(state["world"])
        self.obs = np.asarray(state["obs"], dtype=np.float32)
        self.running_return = np.asarray(state["running_return"], dtype=np.float64)
        self.running_terms = np.asarray(state["running_terms"], dtype=np.float64)
        self.episode = state["episode"]
        self.env_steps = state["env_steps"]
        self.update_credit = state["update_credit"]
        self.updates = state["updates"]
        self.recent = deque(state["recent"], maxlen=100)

    def save_checkpoint(self) -> None:
        tensorfile.save(self.state_dict(), self.run_dir / CHECKPOINT)
        self.save_policy()

    def save_policy(self) -> None:
        tensorfile.save(
            {
                "actors": self.learner.actors.state_dict(),
                "config": run_config(self.cfg, self.scenario),
                "episode": self.episode,
            },
            self.run_dir / POLICY,
        )

    # ----------------------------------------------------------------- loop
    def _act(self, sigma: float) -> np.ndarray:
        action = self.learner.act(torch.as_tensor(self.obs)).numpy().astype(np.float64)
        if sigma > 0:
            action = action + sigma * self.noise_rng.standard_normal(action.shape)
        return np.clip(action, -1.0, 1.0)

    def step(self, on_episode: Callable[[dict], None]) -> None:
        """One world step of every environment, its transitions, and the learner updates."""
        cfg = self.cfg
        sigma = noise_std(cfg, self.episode)
        actions = self._act(sigma)
        next_obs, rewards, terminated, truncated, info = self.world.step(actions)
        self.buffer.add(self.obs, actions, rewards, info["final_obs"], terminated)
        self.env_steps += cfg.num_envs
        self.running_return += rewards.mean(axis=1)
        self.running_terms += np.stack([info["reward_terms"][t].mean(axis=1) for t in TERMS], 1)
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
        if self.buffer.size >= max(cfg.learning_starts, cfg.batch_size):
            self.update_credit += cfg.updates_per_step
            while self.update_credit >= 1.0:
                self.last_losses = self.learner.update(
                    self.buffer.sample(cfg.batch_size, self.sample_gen)
                )
                self.update_credit -= 1.0
                self.updates += 1

    def evaluate(self) -> dict[str, float]:
        """The noise-free policy on the fixed evaluation set (eval_seed, eval_episodes)."""
        cfg = self.cfg
        world = World(self.scenario, num_envs=cfg.eval_episodes, seed=cfg.eval_seed)
        policy = ActorPolicy(self.learner.actors, name=cfg.algo)
        records = run_episodes(world, policy, cfg.eval_episodes, cfg.eval_seed)
        success = records.search_time[records.found]
        return {
            "episode": self.episode,
            "assr": records.assr,
            "ast": records.ast,
            "ast_success_only": float(success.mean()) if success.size else float("nan"),
            "left_area": float(records.left_area.mean()),
        }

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


def load_checkpoint(run_dir: Path) -> dict:
    path = run_dir / CHECKPOINT
    if not path.is_file():
        raise ResumeError(f"cannot resume {str(run_dir)!r}: no checkpoint ({CHECKPOINT}) in it")
    try:
        state = tensorfile.load(path, "checkpoint")
    except DataError as exc:
        raise ResumeError(f"cannot resume {str(run_dir)!r}: {exc}") from None
    if not isinstance(state, dict) or not set(state) >= CHECKPOINT_KEYS:
        raise ResumeError(
            f"cannot resume {str(run_dir)!r}: {CHECKPOINT} is not a matsmi checkpoint "
            f"(it lacks {', '.join(sorted(CHECKPOINT_KEYS - set(state or {})))})"
        )
    return state


def has_checkpoint(run_dir: Path) -> bool:
    """Whether a run directory holds a checkpoint to resume from."""
    return (Path(run_dir) / CHECKPOINT).is_file()


def _clear_unsaved_run(run_dir: Path) -> None:
    """Remove what a run killed (or stopped) before its first checkpoint left behind: the
    files of that run alone, so it can start again from episode 0."""
    import shutil

    for name in ("metrics.csv", "evals.csv", POLICY, CHECKPOINT + ".tmp", POLICY + ".tmp"):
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
    # One thread per training process: `matsmi reproduce` runs one process per core, and a
    # second thread each would oversubscribe them (docs/benchmarks.md, learner sections).
    torch.set_num_threads(1)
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
        diffs = _differences({**saved, "matsmi_version": None}, {**config, "matsmi_version": None})
        if diffs:
            raise ResumeError(
                f"cannot resume {str(run_dir)!r}: its config differs: " + "; ".join(diffs)
            )
        trainer.load_state_dict(load_checkpoint(run_dir))
        _cut_csv(run_dir / "metrics.csv", trainer.episode, METRICS_COLUMNS)
        _cut_csv(run_dir / "evals.csv", trainer.episode, EVAL_COLUMNS)
    else:
        _check_run_dir(run_dir)
        if has_checkpoint(run_dir):
            raise ConfigError(
                f"run directory {str(run_dir)!r} already holds a run: pass --resume to continue it, or choose another directory"
            )
        if (run_dir / "metrics.csv").exists() or (resume and config_path.exists()):
            # Killed (or stopped) before its first checkpoint: nothing of it can be resumed.
            _clear_unsaved_run(run_dir)
            tqdm.write(
                f"{run_dir}: no checkpoint was saved there, so the run starts again from episode 0",
                file=sys.stderr,
            )
        run_dir.mkdir(parents=True, exist_ok=True)
        atomic_write_text(config_path, yaml.safe_dump(config, sort_keys=False))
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
            if after == before:
                continue
            sps = (trainer.env_steps - steps_at_start) / max(time.perf_counter() - started, 1e-9)
            assr, ast = trainer.rolling()
            bar.set_postfix(assr=f"{assr:.2f}", ast=f"{ast:.0f}", sps=f"{sps:,.0f}", refresh=False)
            if trainer.last_losses:
                for key, value in trainer.last_losses.items():
                    writer.add_scalar(f"losses/{key}", value, after)
            writer.add_scalar("charts/env_steps_per_s", sps, after)
            if after // cfg.eval_every > before // cfg.eval_every or after == cfg.episodes:
                result = trainer.evaluate()
                _append_row(run_dir / "evals.csv", EVAL_COLUMNS, result)
                for key in ("assr", "ast", "ast_success_only", "left_area"):
                    writer.add_scalar(f"eval/{key}", result[key], after)
            if (
                after // cfg.checkpoint_every > before // cfg.checkpoint_every
                or after == cfg.episodes
            ):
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
