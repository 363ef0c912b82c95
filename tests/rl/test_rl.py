"""MADDPG / MATSMI learner and training runs: TD target, soft update, determinism, resume."""

from __future__ import annotations

import csv
import os
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
import torch
from cli_helpers import kill_and_resume
from train_helpers import stop_and_resume

from matsmi.config import MaddpgConfig, load_scenario, make_train_config
from matsmi.errors import ConfigError, DataError
from matsmi.rl.maddpg import MADDPG, NonFiniteLoss
from matsmi.rl.networks import Actors, soft_update
from matsmi.rl.train import ResumeError, train

TINY_TRAIN = {
    "episodes": 40,
    "num_envs": 4,
    "batch_size": 64,
    "learning_starts": 200,
    "buffer_size": 5_000,
    "eval_every": 20,
    "eval_episodes": 8,
    "checkpoint_every": 10,
    "noise_decay_episodes": 40,
    "hidden": 32,
}


def tiny_cfg(**overrides) -> MaddpgConfig:
    return make_train_config(**{**TINY_TRAIN, **overrides})


def _batch(n=2, d=5, b=6, terminated=None):
    g = torch.Generator().manual_seed(0)
    return {
        "obs": torch.rand(b, n, d, generator=g),
        "actions": torch.rand(b, n, 2, generator=g) * 2 - 1,
        "rewards": torch.arange(b * n, dtype=torch.float32).reshape(b, n),
        "next_obs": torch.rand(b, n, d, generator=g),
        "terminated": torch.zeros(b) if terminated is None else terminated,
    }


def test_td_target_respects_termination_and_ignores_truncation():
    cfg = MaddpgConfig(gamma=0.9, reward_scale=1.0, hidden=8)
    learner = MADDPG(cfg, num_agents=2, obs_dim=5)
    # truncated transitions are stored as not terminated: they bootstrap
    terminated = torch.tensor([1.0, 0.0, 1.0, 0.0, 0.0, 1.0])
    batch = _batch(terminated=terminated)
    y = learner.td_target(batch)  # [N, B]
    with torch.no_grad():
        next_a, _ = learner.target_actors(batch["next_obs"].transpose(0, 1))
        q_next = learner.target_critics(
            batch["next_obs"].reshape(6, 10), next_a.transpose(0, 1).reshape(6, 4)
        )
    r = batch["rewards"].T
    expected = r + 0.9 * (1 - terminated) * q_next
    torch.testing.assert_close(y, expected)
    torch.testing.assert_close(y[:, terminated == 1], r[:, terminated == 1])  # no bootstrap
    assert (y[:, terminated == 0] != r[:, terminated == 0]).all()


def test_truncation_is_stored_as_not_terminated(tmp_path):
    # nothing is found, nothing drifts out: every episode ends by the time limit
    scen = load_scenario("tiny", max_steps=3, sonar_range_m=1e-3, target_speed=1e-3)
    trainer = train(
        tiny_cfg(episodes=4, learning_starts=10_000), scen, tmp_path / "r", progress=False
    )
    assert trainer.buffer.size == 12
    assert trainer.buffer.terminated[:12].sum() == 0  # every episode was truncated


def test_soft_update_tau_one_copies_and_tau_zero_keeps():
    a, b = Actors(3, 4, 8), Actors(3, 4, 8)
    before = [p.clone() for p in b.parameters()]
    soft_update(b, a, 0.0)
    for p, q in zip(b.parameters(), before, strict=True):
        torch.testing.assert_close(p, q)
    soft_update(b, a, 1.0)
    for p, q in zip(b.parameters(), a.parameters(), strict=True):
        torch.testing.assert_close(p, q)


def test_one_update_moves_every_agents_actor():
    """Stacked agents are independent: agent 0's update does not depend on agent 1's nets."""
    cfg = MaddpgConfig(hidden=8, batch_size=6)
    torch.manual_seed(0)
    learner = MADDPG(cfg, 2, 5)
    w0 = learner.actors.net.weights[0].detach().clone()
    learner.update(_batch())
    changed = (learner.actors.net.weights[0] - w0).abs().sum(dim=(1, 2))
    assert (changed > 0).all()  # both agents' actors moved


def test_non_finite_loss_stops_training():
    cfg = MaddpgConfig(hidden=8)
    learner = MADDPG(cfg, 2, 5)
    batch = _batch()
    batch["rewards"][0, 0] = float("nan")
    with pytest.raises(NonFiniteLoss, match="the critic loss is nan: training stopped"):
        learner.update(batch)


def _rows(path):
    with path.open() as fh:
        return list(csv.DictReader(fh))


def test_tiny_training_writes_a_complete_run(tmp_path):
    run = tmp_path / "run"
    trainer = train(tiny_cfg(), load_scenario("tiny"), run, progress=False)
    rows = _rows(run / "metrics.csv")
    assert [int(r["episode"]) for r in rows] == list(range(1, 41))
    assert trainer.updates > 0
    for name in ("config.yaml", "checkpoint.pt", "policy.pt", "evals.csv"):
        assert (run / name).is_file()
    assert any(p.name.startswith("events.out.tfevents") for p in (run / "tb").iterdir())
    text = (run / "config.yaml").read_text()
    assert "matsmi_version" in text and "observation: matsmi" in text
    total = sum(
        float(r[f"reward_{t}"])
        for r in rows[:3]
        for t in ("target", "wall", "new_cells", "revisits", "step")
    )
    assert total == pytest.approx(sum(float(r["return"]) for r in rows[:3]), rel=1e-6)


def test_same_seed_same_metrics_twice(tmp_path):
    a = train(tiny_cfg(episodes=20), load_scenario("tiny"), tmp_path / "a", progress=False)
    b = train(tiny_cfg(episodes=20), load_scenario("tiny"), tmp_path / "b", progress=False)
    assert a.updates == b.updates > 0
    assert _rows(tmp_path / "a" / "metrics.csv") == _rows(tmp_path / "b" / "metrics.csv")
    for p, q in zip(a.learner.actors.parameters(), b.learner.actors.parameters(), strict=True):
        torch.testing.assert_close(p, q, rtol=0, atol=0)


def test_resume_after_a_stop_between_checkpoints_reproduces_the_uninterrupted_run(
    tmp_path, monkeypatch
):
    """A run stopped some episodes past a checkpoint (in this process; the real SIGKILL is the
    slow test below), resumed, gives the uninterrupted run's metrics and evaluations."""
    cfg = tiny_cfg(episodes=24, eval_every=12)
    full, stopped = tmp_path / "full", tmp_path / "stopped"
    train(cfg, load_scenario("tiny"), full, progress=False)
    written, _ = stop_and_resume(
        cfg, load_scenario("tiny"), stopped, monkeypatch, checkpoint=10, past=3
    )
    assert written == 13
    assert _rows(stopped / "metrics.csv") == _rows(full / "metrics.csv")
    assert _rows(stopped / "evals.csv") == _rows(full / "evals.csv")


@pytest.mark.slow  # two runs and a process
def test_resume_after_a_kill_reproduces_the_uninterrupted_run(tmp_path):
    """SIGKILL a training process mid-run, resume it, compare with an uninterrupted run."""
    full = tmp_path / "full"
    train(tiny_cfg(), load_scenario("tiny"), full, progress=False)
    killed = tmp_path / "killed"
    sets = [f"--train-set={k}={v}" for k, v in TINY_TRAIN.items()]
    cmd = [
        sys.executable,
        "-m",
        "matsmi",
        "train",
        "--algo",
        "matsmi",
        "--scenario",
        "tiny",
        "--run-dir",
        str(killed),
        *sets,
    ]
    kill_and_resume(cmd, killed, episodes=40, rows_before_kill=15)
    assert _rows(killed / "metrics.csv") == _rows(full / "metrics.csv")
    assert _rows(killed / "evals.csv") == _rows(full / "evals.csv")


def test_refused_resumes(tmp_path):
    scen = load_scenario("tiny")
    run = tmp_path / "run"
    train(tiny_cfg(episodes=10), scen, run, progress=False)
    with pytest.raises(ConfigError, match="already holds a run: pass --resume"):
        train(tiny_cfg(episodes=10), scen, run, progress=False)
    with pytest.raises(
        ResumeError, match=r"its config differs: train\.episodes: run has 10, now 12"
    ):
        train(tiny_cfg(episodes=12), scen, run, resume=True, progress=False)
    with pytest.raises(ResumeError, match=r"scenario\.drift\.target_speed: run has 1\.0, now 2\.0"):
        train(
            tiny_cfg(episodes=10), scen.replace(target_speed=2.0), run, resume=True, progress=False
        )
    (run / "checkpoint.pt").write_bytes(b"not a checkpoint")
    with pytest.raises(ResumeError, match=r"checkpoint '.*checkpoint\.pt' cannot be read"):
        train(tiny_cfg(episodes=10), scen, run, resume=True, progress=False)
    torch.save({"learner": {}}, run / "checkpoint.pt")
    with pytest.raises(
        ResumeError, match=r"checkpoint\.pt is not a matsmi checkpoint \(it lacks buffer"
    ):
        train(tiny_cfg(episodes=10), scen, run, resume=True, progress=False)


class _Payload:
    """Unpickling this runs code: what a crafted checkpoint or policy file would carry."""

    def __reduce__(self):

        return (os.system, ("touch " + str(self.marker),))

    def __init__(self, marker: Path) -> None:
        self.marker = marker


def test_a_crafted_pickle_in_a_checkpoint_or_policy_is_refused_and_runs_nothing(tmp_path):
    from matsmi.evaluation.evaluate import evaluate

    scen = load_scenario("tiny")
    run = tmp_path / "run"
    train(tiny_cfg(episodes=10), scen, run, progress=False)
    marker = tmp_path / "pwned"
    state = torch.load(run / "checkpoint.pt", weights_only=True)
    torch.save({**state, "world": _Payload(marker)}, run / "checkpoint.pt")
    with pytest.raises(ResumeError, match=r"is refused: it holds objects other than tensors"):
        train(tiny_cfg(episodes=10), scen, run, resume=True, progress=False)
    policy = torch.load(run / "policy.pt", weights_only=True)
    torch.save({**policy, "episode": _Payload(marker)}, run / "policy.pt")
    with pytest.raises(DataError, match=r"policy file '.*policy\.pt' is refused"):
        evaluate(str(run), scen, episodes=2, seed=0)
    assert not marker.exists()


def test_a_run_without_a_checkpoint_restarts_cleanly(tmp_path, capsys):
    """Killed before its first checkpoint: neither --resume nor a fresh start is stuck."""
    scen = load_scenario("tiny")
    run = tmp_path / "run"
    train(tiny_cfg(episodes=10), scen, run, progress=False)
    (run / "checkpoint.pt").unlink()
    (run / "policy.pt").unlink()
    for resume in (False, True):
        trainer = train(tiny_cfg(episodes=10), scen, run, resume=resume, progress=False)
        assert trainer.episode == 10
        assert "no checkpoint was saved there, so the run starts again" in capsys.readouterr().err
        rows = (run / "metrics.csv").read_text().splitlines()
        assert len(rows) == 11  # a header and episodes 1..10 once, nothing from before
        (run / "checkpoint.pt").unlink()
    fresh = tmp_path / "fresh"
    assert train(tiny_cfg(episodes=5), scen, fresh, resume=True, progress=False).episode == 5


def test_bad_training_values():
    with pytest.raises(
        ConfigError, match=r"algo='ppo' is not allowed: must be one of matsmi, maddpg"
    ):
        make_train_config(algo="ppo")
    with pytest.raises(ConfigError, match=r"tau=1\.5 is not allowed: must be in \[0, 1\]"):
        make_train_config(tau=1.5)
    with pytest.raises(ConfigError, match=r"unknown training key 'lr'"):
        make_train_config(lr=0.1)


def test_trained_policy_loads_in_a_fresh_process_and_acts_the_same(tmp_path):
    run = tmp_path / "run"
    train(tiny_cfg(episodes=20, algo="maddpg"), load_scenario("tiny"), run, progress=False)
    obs = np.random.default_rng(0).random((3, 4, 8)).astype(np.float32)
    np.save(tmp_path / "obs.npy", obs)
    code = (
        "import numpy as np, sys; from matsmi.rl.policy import load_policy;"
        "from matsmi.config import load_scenario;"
        f"p = load_policy({str(run)!r}, load_scenario('tiny'));"
        f"np.save({str(tmp_path / 'a.npy')!r}, p.act(np.load({str(tmp_path / 'obs.npy')!r})))"
    )
    subprocess.run([sys.executable, "-c", code], check=True, timeout=120)
    from matsmi.rl.policy import load_policy

    here = load_policy(str(run), load_scenario("tiny")).act(obs)
    np.testing.assert_array_equal(np.load(tmp_path / "a.npy"), here)
    assert np.abs(here).max() <= 1.0
