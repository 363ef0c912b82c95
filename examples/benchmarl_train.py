"""Train one BenchMARL experiment on matsmi and write a policy ``matsmi evaluate`` scores.

    pip install -e .[benchmarl]
    python examples/benchmarl_train.py --algorithm mappo --target-speed 1 --frames 300000 \\
        --seed 0 --out runs/benchmarl-mappo-1
    matsmi evaluate --policy runs/benchmarl-mappo-1 --target-speed 1 --episodes 1000 --seed 0

This script is the training code, as BenchMARL's and VMAS's examples are: matsmi itself only
provides the task (:mod:`matsmi.envs.benchmarl_task`, the world stepped as one batched TorchRL
env) and reads the exported actor back (:mod:`matsmi.policies.mlp`). Here: the
hyperparameters (BenchMARL's defaults, with matsmi's network width, discount and reward
scale, and matsmi's MADDPG settings for the off-policy algorithms), a MADDPG with a target
actor, the BenchMARL experiment, and the export of its deterministic actor. ``--out``
receives ``policy.pt`` (the actor as plain tensors, ``matsmi-mlp/1``) and ``benchmarl/``
(BenchMARL's own experiment folder with its CSV logs).
"""

from __future__ import annotations

import argparse
import copy
import sys
import time
from dataclasses import fields
from pathlib import Path
from typing import Any

from benchmarl.algorithms import Maddpg, MaddpgConfig
from torchrl.objectives import DDPGLoss, ValueEstimators

from matsmi.config import load_scenario, parse_override
from matsmi.envs.benchmarl_task import GROUP, matsmi_task
from matsmi.errors import ConfigError, DataError
from matsmi.policies.mlp import FORMAT

ALGORITHMS = ("mappo", "ippo", "maddpg", "masac")
ON_POLICY = ("mappo", "ippo")
HIDDEN = [64, 64]
"""Actor and critic hidden layers: the width of matsmi's own networks (docs/training.md)."""

# BenchMARL's defaults (benchmarl/conf/experiment/base_experiment.yaml) except these. Shared:
# matsmi's discount and one network per agent, as matsmi's MADDPG has. Off-policy: matsmi's
# MADDPG hyperparameters (docs/training.md): learning rate, soft update, gradient clip,
# minibatch, replay size, random start, one update per 64 frames, exploration noise 0.5 -> 0.05
# over the first half. On-policy: BenchMARL's PPO batches (6 000 frames in minibatches of 400)
# with the 10 passes and the learning rate PPO usually takes (BenchMARL's 45 passes and 5e-5
# are set for 3M frames of GPU-batched VMAS; 45 passes take 45 s a batch on 2 CPU cores).
COMMON = {"gamma": 0.95, "share_policy_params": False}
OFF_POLICY_SETTINGS = {
    "lr": 1e-3,
    "polyak_tau": 0.01,
    "clip_grad_norm": True,
    "clip_grad_val": 0.5,
    "off_policy_train_batch_size": 1024,
    "off_policy_memory_size": 100_000,
    "off_policy_init_random_frames": 5_000,
    "exploration_eps_init": 0.5,
    "exploration_eps_end": 0.05,
}
FRAMES_PER_UPDATE = 64
ON_POLICY_SETTINGS = {"lr": 3e-4, "on_policy_n_minibatch_iters": 10}
REWARD_SCALE = 0.1  # matsmi's own reward_scale


class MaddpgTargetActor(Maddpg):
    """BenchMARL's MADDPG with a target actor in its TD target, as the original MADDPG (Lowe
    et al. 2017) and matsmi's learner have. TorchRL's ``DDPGLoss`` keeps none unless
    ``delay_actor=True``, and BenchMARL does not set it; without it BenchMARL's MADDPG drives its
    actors to the bounds here (docs/results/benchmarl.md).

    ``_get_loss`` is the method BenchMARL's ``Algorithm`` declares for an algorithm to implement
    (``benchmarl/algorithms/common.py``); this is ``Maddpg._get_loss`` of BenchMARL 1.5 with
    ``delay_actor=True``, so nothing of BenchMARL is patched."""

    def _get_loss(self, group, policy_for_loss, continuous):
        if not continuous:
            raise NotImplementedError("MADDPG is not compatible with discrete actions yet")
        loss = DDPGLoss(
            actor_network=policy_for_loss,
            value_network=self.get_value_module(group),
            delay_actor=True,
            delay_value=self.delay_value,
            loss_function=self.loss_function,
        )
        loss.set_keys(
            state_action_value=(group, "state_action_value"),
            reward=(group, "reward"),
            priority=(group, "td_error"),
            done=(group, "done"),
            terminated=(group, "terminated"),
        )
        loss.make_value_estimator(ValueEstimators.TD0, gamma=self.experiment_config.gamma)
        return loss, True


class MaddpgTargetActorConfig(MaddpgConfig):
    """BenchMARL's MADDPG settings, for :class:`MaddpgTargetActor`."""

    @staticmethod
    def associated_class():
        return MaddpgTargetActor


def _algorithm_config(
    algorithm: str, overrides: dict[str, Any] | None = None, target_actor: bool = False
):
    """BenchMARL's config of ``algorithm`` (its YAML defaults), with ``overrides`` of its own
    fields (``share_param_critic=False`` for MADDPG, say); an unknown field is refused with the
    list of the algorithm's fields. ``target_actor`` (MADDPG only) adds the target actor that
    BenchMARL's MADDPG lacks."""
    from benchmarl.algorithms import IppoConfig, MaddpgConfig, MappoConfig, MasacConfig

    configs = {"mappo": MappoConfig, "ippo": IppoConfig, "maddpg": MaddpgConfig}
    configs["masac"] = MasacConfig
    config = configs[algorithm].get_from_yaml()
    known = {f.name for f in fields(config)}
    for key, value in (overrides or {}).items():
        if key not in known:
            raise ConfigError(
                f"{algorithm} has no setting {key!r}; its settings: {', '.join(sorted(known))}"
            )
        current = getattr(config, key)
        if type(value) is not type(current):
            raise ConfigError(
                f"{algorithm} setting {key}={value!r} is not allowed: must be a "
                f"{type(current).__name__} like its default {current!r}"
            )
        setattr(config, key, value)
    if target_actor:
        if algorithm != "maddpg":
            raise ConfigError(f"target_actor applies to maddpg only, not {algorithm}")
        return MaddpgTargetActorConfig(**vars(config))
    return config


def experiment_config(algorithm: str, frames: int, num_envs: int, folder: str):
    """BenchMARL's ExperimentConfig for one CPU run of ``frames`` frames (env-steps)."""
    from benchmarl.experiment import ExperimentConfig

    config = ExperimentConfig.get_from_yaml()
    settings: dict[str, Any] = {
        **COMMON,
        "sampling_device": "cpu",
        "train_device": "cpu",
        "buffer_device": "cpu",
        "max_n_frames": frames,
        "max_n_iters": None,
        "on_policy_n_envs_per_worker": num_envs,
        "off_policy_n_envs_per_worker": num_envs,
        "evaluation": False,  # matsmi evaluate scores the exported policy instead
        "render": False,
        "loggers": ["csv"],
        "create_json": False,
        "checkpoint_interval": 0,
        "checkpoint_at_end": False,
        "save_folder": folder,
    }
    steps = max(1, frames // num_envs)  # batch steps in the whole run
    if algorithm in ON_POLICY:
        per_batch = num_envs * min(config.on_policy_collected_frames_per_batch // num_envs, steps)
        settings.update(ON_POLICY_SETTINGS)
        settings.update(
            on_policy_collected_frames_per_batch=per_batch,
            on_policy_minibatch_size=min(config.on_policy_minibatch_size, per_batch),
        )
    else:
        per_batch = num_envs * min(FRAMES_PER_UPDATE, steps)
        random_frames = min(OFF_POLICY_SETTINGS["off_policy_init_random_frames"], frames // 2)
        settings.update(OFF_POLICY_SETTINGS)
        settings.update(
            off_policy_collected_frames_per_batch=per_batch,
            off_policy_n_optimizer_steps=max(1, per_batch // FRAMES_PER_UPDATE),
            # in whole collection batches, as TorchRL's collector rounds them anyway
            off_policy_init_random_frames=per_batch * -(-random_frames // per_batch),
            exploration_anneal_frames=frames // 2,
        )
    for key, value in settings.items():
        setattr(config, key, value)
    return config


def export_actor(experiment, group: str = GROUP) -> dict[str, Any]:
    """The deterministic actor of a BenchMARL experiment as a ``matsmi-mlp/1`` state
    (:mod:`matsmi.policies.mlp`): plain tensors, numbers and strings."""
    from benchmarl.models.mlp import Mlp

    actor = experiment.algorithm.get_policy_for_loss(group)
    models = [m for m in actor.modules() if isinstance(m, Mlp)]
    if len(models) != 1:
        raise ConfigError(f"the actor has {len(models)} BenchMARL MLPs, the export needs one")
    dist = next(m.distribution_class for m in actor.modules() if hasattr(m, "distribution_class"))
    return mlp_state(models[0].mlp, dist.__name__)


# TorchRL's action distributions: whether the network outputs a Gaussian's loc and scale, and
# what its deterministic action is (TanhNormal / TanhDelta on [-1, 1]: tanh of the loc).
DISTRIBUTIONS = {
    "TanhNormal": ("loc_scale", "tanh"),
    "IndependentNormal": ("loc_scale", "clamp"),
    "TanhDelta": ("action", "tanh"),
    "Delta": ("action", "clamp"),
}
_ACTIVATION_CLASSES = {"Tanh": "tanh", "ReLU": "relu", "ELU": "elu", "SiLU": "silu"}


def mlp_state(net, distribution: str) -> dict[str, Any]:
    """A ``matsmi-mlp/1`` state (without ``config``) of a TorchRL ``MultiAgentMLP`` actor
    network whose outputs feed the TorchRL distribution named ``distribution``.

    ``MultiAgentMLP`` keeps its linear layers' parameters in ``net.params``, keyed by the
    layer's index in its ``nn.Sequential`` and stacked over agents unless ``share_params``."""
    if distribution not in DISTRIBUTIONS:
        raise DataError(
            f"actor distribution {distribution!r} cannot be exported; known: {', '.join(DISTRIBUTIONS)}"
        )
    activations = {
        _ACTIVATION_CLASSES[type(m).__name__]
        for m in net.modules()
        if type(m).__name__ in _ACTIVATION_CLASSES
    }
    if len(activations) != 1:
        raise DataError(f"the actor needs one activation of {', '.join(_ACTIVATION_CLASSES)}")
    params = net.params
    layers = [
        {
            "weight": params[key, "weight"].detach().clone().contiguous(),
            "bias": params[key, "bias"].detach().clone().contiguous(),
        }
        for key in sorted(params.keys(), key=int)
    ]
    output, squash = DISTRIBUTIONS[distribution]
    return {
        "format": FORMAT,
        "layers": layers,
        "activation": activations.pop(),
        "share_params": bool(net.share_params),
        "output": output,
        "squash": squash,
    }


def train(
    algorithm: str,
    target_speed: float,
    frames: int,
    out: Path,
    seed: int = 0,
    num_envs: int = 32,
    scenario: str = "paper",
    algorithm_set: dict[str, Any] | None = None,
    target_actor: bool = False,
) -> Path:
    """Train one BenchMARL experiment on matsmi and write ``out/policy.pt`` (the exported
    deterministic actor, :mod:`matsmi.policies.mlp`); BenchMARL's own files go to
    ``out/benchmarl/``. ``algorithm_set`` overrides fields of BenchMARL's algorithm config;
    ``target_actor`` gives MADDPG a target actor (:class:`MaddpgTargetActor`).
    Returns the policy file."""
    import benchmarl
    import torch
    import torchrl
    from benchmarl.experiment import Experiment
    from benchmarl.models.mlp import MlpConfig

    from matsmi import tensorfile

    if algorithm not in ALGORITHMS:
        raise ConfigError(
            f"unknown algorithm {algorithm!r}; BenchMARL algorithms: {', '.join(ALGORITHMS)}"
        )
    for name, value in (("frames", frames), ("num_envs", num_envs)):
        if isinstance(value, bool) or not isinstance(value, int) or value < 1:
            raise ConfigError(f"{name}={value!r} is not allowed: must be an integer >= 1")
    config = load_scenario(scenario, target_speed=target_speed)
    task = matsmi_task(scenario, REWARD_SCALE, target_speed=target_speed)
    algorithm_config = _algorithm_config(algorithm, algorithm_set, target_actor)
    folder = Path(out) / "benchmarl"
    folder.mkdir(parents=True, exist_ok=True)
    exp_config = experiment_config(algorithm, frames, num_envs, str(folder))
    model = MlpConfig(num_cells=HIDDEN, layer_class=torch.nn.Linear, activation_class=torch.nn.Tanh)
    torch.set_num_threads(1)  # as matsmi's trainer: one process per core (docs/benchmarks.md)
    experiment = Experiment(
        task=task,
        algorithm_config=algorithm_config,
        model_config=model,
        critic_model_config=copy.deepcopy(model),
        seed=seed,
        config=exp_config,
    )
    experiment.run()
    state = export_actor(experiment)
    state["config"] = {
        "scenario": config.to_dict(),
        "source": {
            "library": "benchmarl",
            "benchmarl": benchmarl.__version__,
            "torchrl": torchrl.__version__,
            "algorithm": algorithm,
            "frames": int(experiment.total_frames),
            "seed": seed,
            "num_envs": num_envs,
            "algorithm_set": dict(algorithm_set or {}),
            "target_actor": target_actor,
        },
    }
    path = Path(out) / "policy.pt"
    tensorfile.save(state, path)
    return path


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--algorithm", required=True, choices=ALGORITHMS)
    parser.add_argument("--target-speed", type=float, required=True, help="m/s")
    parser.add_argument("--frames", type=int, required=True, help="env-steps to train on")
    parser.add_argument("--seed", type=int, default=0)
    parser.add_argument("--out", type=Path, default=None, help="default runs/benchmarl-ALGO-Vmps")
    parser.add_argument("--num-envs", type=int, default=32, help="environments stepped together")
    parser.add_argument("--scenario", default="paper", help="preset name or YAML file")
    parser.add_argument(
        "--algorithm-set",
        action="append",
        default=[],
        metavar="KEY=VALUE",
        help="override a field of BenchMARL's algorithm config (value read as YAML), e.g. "
        "share_param_critic=false; repeatable",
    )
    parser.add_argument(
        "--target-actor",
        action="store_true",
        help="maddpg only: a target actor in the TD target, as the original MADDPG and matsmi "
        "have (BenchMARL's loss has none by default)",
    )
    args = parser.parse_args(argv)
    out = args.out or Path(f"runs/benchmarl-{args.algorithm}-{args.target_speed:g}mps")
    started = time.perf_counter()
    try:
        overrides = dict(parse_override(text) for text in args.algorithm_set)
        path = train(
            args.algorithm,
            args.target_speed,
            args.frames,
            out,
            seed=args.seed,
            num_envs=args.num_envs,
            scenario=args.scenario,
            algorithm_set=overrides,
            target_actor=args.target_actor,
        )
    except ConfigError as exc:
        print(f"error: {exc}", file=sys.stderr)
        return 2
    print(f"wrote {path} ({time.perf_counter() - started:.0f} s)")
    return 0


if __name__ == "__main__":
    sys.exit(main())
