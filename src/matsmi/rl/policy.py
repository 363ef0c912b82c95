"""Trained actors behind the Policy interface: a run directory or a shipped pretrained policy.

A run directory holds ``policy.pt`` (the actors and the run's full config). The shipped
policies live in ``matsmi/pretrained/{algo}-{speed}mps.pt`` (their names and files are
:mod:`matsmi.policies.spec`'s, which needs no torch) and are named
``matsmi-pretrained`` / ``maddpg-pretrained`` (the paper's learners) and ``mappo-pretrained``
(MAPPO warm-started from the optimised plan, docs/results.md): the file matching the
scenario's target speed is used. A MAPPO / IPPO run's ``actors`` are its shared Gaussian actor
(:class:`matsmi.rl.ppo.GaussianActor`), evaluated deterministically (the clipped mean); the
algorithm in the run's config says which network the weights fill. The evaluation world must
give the actors the observation they were trained on, so
:func:`policy_scenario` puts the run's observation and map settings into the scenario.
:class:`ActorPolicy` is the one adapter from actors to the Policy interface: training's
periodic evaluations use it too. Policy files are read with ``torch.load(weights_only=True)``
(:mod:`matsmi.tensorfile`): one that holds anything but tensors, numbers, strings and plain
containers is refused, as is one whose structure or weights are not a matsmi policy's.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
import torch

from matsmi import tensorfile
from matsmi.config import (
    OBSERVATION_FIELDS,
    PPO_ALGOS,
    EnvConfig,
    RewardConfig,
    ScenarioConfig,
)
from matsmi.errors import ConfigError, DataError
from matsmi.policies.mlp import MLPPolicy, is_mlp_state, load_mlp_policy
from matsmi.policies.spec import PRETRAINED, pretrained_path
from matsmi.rl.networks import Actors


def policy_file(spec: str, config: ScenarioConfig) -> Path:
    """``policy.pt`` of a run directory, or the pretrained file shipped for ``config``'s world
    and target speed."""
    if spec in PRETRAINED:
        return pretrained_path(spec, config)
    path = Path(spec) / "policy.pt"
    if not path.is_file():
        raise DataError(f"{spec!r} is not a trained run: it has no policy.pt")
    return path


def _load(path: Path) -> dict:
    """A policy file's contents, checked for the structure :func:`load_policy` needs."""
    state = tensorfile.load(path, "policy file")
    if is_mlp_state(state):  # exported from another library (examples/benchmarl_train.py)
        load_mlp_policy(state, str(path))  # checks its layers and weights
        return state
    ok = (
        isinstance(state, dict)
        and isinstance(state.get("actors"), dict)
        and isinstance(state.get("config"), dict)
        and isinstance(state["config"].get("scenario"), dict)
        and isinstance(state["actors"].get("net.weights.0"), torch.Tensor)
        and all(isinstance(v, torch.Tensor) for v in state["actors"].values())
    )
    if not ok:
        raise DataError(
            f"policy file {str(path)!r} is not a matsmi policy: it needs 'actors' (tensors) "
            "and 'config' (the run's scenario and training config)"
        )
    bad = [k for k, v in state["actors"].items() if not torch.isfinite(v).all()]
    if bad:
        raise DataError(f"policy file {str(path)!r} has non-finite weights in {', '.join(bad)}")
    return state


def policy_scenario(spec: str, config: ScenarioConfig) -> ScenarioConfig:
    """``config`` with the observation and map settings the trained actors expect."""
    saved = _load(policy_file(spec, config))["config"]["scenario"]
    try:
        env, cmap = saved["env"], saved["map"]
        _ = env["num_agents"], env["observation"], env["observe_step_fraction"]
    except (KeyError, TypeError) as exc:
        raise DataError(f"policy {spec!r} has no usable scenario in its config ({exc})") from None
    if env["num_agents"] != config.env.num_agents:
        raise ConfigError(
            f"policy {spec!r} was trained for num_agents={env['num_agents']}, "
            f"the scenario has {config.env.num_agents}"
        )
    # a run made before an observation field existed observed without it (the default)
    observed = {k: env.get(k, getattr(EnvConfig, k)) for k in OBSERVATION_FIELDS}
    if observed["observe_belief"]:  # the features' sample size as trained
        default = RewardConfig.belief_samples
        observed["belief_samples"] = saved.get("reward", {}).get("belief_samples", default)
    return config.replace(**observed, **{f"map.{k}": v for k, v in cmap.items()})


class ActorPolicy:
    """Noise-free trained actors: act(obs [B, N, D]) -> [B, N, 2].

    ``actors`` maps observations [N, B, D] to (actions [N, B, 2], _): the MADDPG
    :class:`~matsmi.rl.networks.Actors` or the PPO :class:`~matsmi.rl.ppo.GaussianActor`.
    """

    def __init__(self, actors: torch.nn.Module, name: str) -> None:
        self.actors = actors
        self.name = name
        self.device = next(actors.parameters()).device

    def reset(self, mask: np.ndarray) -> None:
        """Actors are memoryless: nothing to reset."""

    @torch.no_grad()
    def act(self, observations: np.ndarray) -> np.ndarray:
        obs = torch.as_tensor(observations, dtype=torch.float32).to(self.device)
        action, _ = self.actors(obs.transpose(0, 1))
        return action.transpose(0, 1).cpu().numpy()


def load_policy(spec: str, config: ScenarioConfig) -> ActorPolicy | MLPPolicy:
    """Load the actors of a run directory or a pretrained name."""
    from matsmi.rl.run_dir import run_configs_from_dict

    path = policy_file(spec, config)
    state = _load(path)
    if is_mlp_state(state):
        source = state["config"].get("source", {})
        library, algorithm = source.get("library", "mlp"), source.get("algorithm", "policy")
        return load_mlp_policy(state, f"{library} {algorithm} ({Path(spec).name})")
    train_cfg, scenario = run_configs_from_dict(state["config"], f"the config in {str(path)!r}")
    n, in_dim = scenario.env.num_agents, state["actors"]["net.weights.0"].shape[-2]
    if train_cfg.algo in PPO_ALGOS:
        from matsmi.rl.ppo import GaussianActor

        # the actor's input is the observation and the agent's one-hot
        actors = GaussianActor(
            n,
            max(in_dim - n, 1),
            train_cfg.hidden,
            train_cfg.init_action_std,
            train_cfg.heading_actions,
        )
    else:
        actors = Actors(n, in_dim, train_cfg.hidden)
    try:
        actors.load_state_dict(state["actors"])
    except RuntimeError as exc:  # missing, unexpected or mis-shaped weights
        first = str(exc).splitlines()[0]
        raise DataError(f"policy file {str(path)!r} does not fit its own config: {first}") from None
    actors.eval()
    name = spec if spec in PRETRAINED else f"{train_cfg.algo} ({Path(spec).name})"
    return ActorPolicy(actors, name)
