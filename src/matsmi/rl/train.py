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
| ``checkpoint.pt`` | everything needed to continue: networks, optimisers, replay buffer, world state, RNG states, episode counter; written to a temporary file, then renamed |
| ``policy.pt`` | the actors alone, for evaluation |

Resume restores the checkpoint and cuts ``metrics.csv`` and ``evals.csv`` back to the
checkpoint's episode, so an episode finished after the checkpoint is neither lost nor counted
twice: it is run again, identically, since every random state is restored.
"""

from __future__ import annotations

import csv
import io
import pickle
import time
from collections import deque
from collections.abc import Callable
from pathlib import Path
from typing import Any

import numpy as np
import torch
import yaml

from matsmi import __version__
from matsmi.config import ScenarioConfig, TrainConfig, load_scenario, make_train_config
from matsmi.errors import ConfigError
from matsmi.evaluation.rollout import run_episodes
from matsmi.files import atomic_write_bytes
from matsmi.rl.maddpg import MADDPG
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


def _cut_csv(path: Path, episodes: int) -> None:
    """Keep the header and the rows of episodes 1..episodes."""
    if not path.exists():
        return
    rows = list(csv.reader(path.open()))
    kept = [rows[0]] + [r for r in rows[1:] if r and int(r[0]) <= episodes]
    with path.open("w", newline="") as fh:
        csv.writer(fh).writerows(kept)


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
            "world": pickle.dumps(self.world),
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
        self.world = pickle.loads(state["world"])
        self.obs = state["obs"]
        self.running_return = state["running_return"]
        self.running_terms = state["running_terms"]
        self.episode = state["episode"]
        self.env_steps = state["env_steps"]
        self.update_credit = state["update_credit"]
        self.updates = state["updates"]
        self.recent = deque(state["recent"], maxlen=100)

    def save_checkpoint(self) -> None:
        buffer = io.BytesIO()
        torch.save(self.state_dict(), buffer)
        data = buffer.getvalue()
        atomic_write_bytes(self.run_dir / CHECKPOINT, data)
        self.save_policy()

    def save_policy(self) -> None:
        buffer = io.BytesIO()
        torch.save(
            {
                "actors": self.learner.actors.state_dict(),
                "config": run_config(self.cfg, self.scenario),
                "episode": self.episode,
            },
            buffer,
        )
        atomic_write_bytes(self.run_dir / POLICY, buffer.getvalue())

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
        records = run_episodes(world, LearnerPolicy(self.learner), cfg.eval_episodes, cfg.eval_seed)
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


class LearnerPolicy:
    """The noise-free actors of a learner behind the Policy interface."""

    def __init__(self, learner: MADDPG, name: str = "learned") -> None:
        self.learner = learner
        self.name = name

    def reset(self, mask: np.ndarray) -> None:
        """Actors are memoryless: nothing to reset."""

    def act(self, observations: np.ndarray) -> np.ndarray:
        return self.learner.act(torch.as_tensor(observations)).numpy()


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
        return torch.load(path, weights_only=False)
    except Exception as exc:  # torch raises many kinds on a truncated or garbled file
        raise ResumeError(
            f"cannot resume {str(run_dir)!r}: checkpoint {CHECKPOINT} is corrupt ({type(exc).__name__}: {exc})"
        ) from exc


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
    if resume:
        if not config_path.is_file():
            raise ResumeError(
                f"cannot resume {str(run_dir)!r}: it has no config.yaml (not a matsmi run)"
            )
        saved = yaml.safe_load(config_path.read_text())
        diffs = _differences({**saved, "matsmi_version": None}, {**config, "matsmi_version": None})
        if diffs:
            raise ResumeError(
                f"cannot resume {str(run_dir)!r}: its config differs: " + "; ".join(diffs)
            )
        trainer.load_state_dict(load_checkpoint(run_dir))
        _cut_csv(run_dir / "metrics.csv", trainer.episode)
        _cut_csv(run_dir / "evals.csv", trainer.episode)
    else:
        if (run_dir / CHECKPOINT).exists() or (run_dir / "metrics.csv").exists():
            raise ConfigError(
                f"run directory {str(run_dir)!r} already holds a run: pass --resume to continue it, or choose another directory"
            )
        run_dir.mkdir(parents=True, exist_ok=True)
        config_path.write_text(yaml.safe_dump(config, sort_keys=False))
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
    saved = yaml.safe_load((Path(run_dir) / "config.yaml").read_text())
    return run_configs_from_dict(saved)


def run_configs_from_dict(saved: dict) -> tuple[TrainConfig, ScenarioConfig]:
    train_cfg = make_train_config(**saved["train"])
    scen = saved["scenario"]
    flat = {f"{s}.{k}": v for s in ("env", "drift", "map", "reward") for k, v in scen[s].items()}
    return train_cfg, load_scenario("paper", name=scen["name"], **flat)
