"""matsmi as a BenchMARL task (optional extra: ``pip install -e .[benchmarl]``).

BenchMARL builds its environments from a task: a :class:`~benchmarl.environments.TaskClass`
(how to make the TorchRL env, and which of its specs are observations, state, actions) named
by a :class:`~benchmarl.environments.Task` enum, as its own VMAS and PettingZoo tasks are
(``benchmarl/environments/vmas/common.py``). Here the env is :func:`matsmi.make_torchrl_env`,
vectorised already, so BenchMARL steps ``num_envs`` searches as one batch.

| BenchMARL | matsmi |
| --- | --- |
| task | ``MatsmiTask.SEARCH``; ``matsmi_task(scenario, reward_scale, **overrides)`` makes one |
| group map | ``{"agents": ["auv_0", ..., "auv_{N-1}"]}`` |
| observation | ``("agents", "observation")`` [N, obs_dim] |
| state | ``"state"`` [N * obs_dim], so MAPPO / MADDPG / MASAC critics see every agent |
| action | ``("agents", "action")`` [N, 2] in [-1, 1], continuous only |
| max_steps | the scenario's ``max_steps`` (evaluation rollouts) |

``reward_scale`` multiplies the rewards the learner sees (a TorchRL ``RewardScaling`` on the
env), as matsmi's own trainer does with its ``reward_scale`` (docs/training.md): detection pays
100-200, which would otherwise dominate value losses. Seeds: BenchMARL passes its experiment
seed, which becomes the world's seed.
"""

from __future__ import annotations

import copy
import functools
from collections.abc import Callable
from dataclasses import asdict, dataclass, field, fields
from pathlib import Path
from typing import Any

import benchmarl.algorithms.maddpg as maddpg_module
from benchmarl.algorithms import Maddpg, MaddpgConfig
from benchmarl.environments import Task, TaskClass
from torchrl.data import Composite
from torchrl.envs import EnvBase, RewardScaling, Transform

from matsmi.config import load_scenario
from matsmi.envs.torchrl_env import GROUP
from matsmi.errors import ConfigError
from matsmi.policies.mlp import mlp_state

ENV_NAME = "matsmi"


@dataclass
class TaskConfig:
    """The task's schema (BenchMARL checks a task's config against a dataclass like this one)."""

    scenario: str = "paper"
    """Scenario preset name or YAML path."""
    reward_scale: float = 1.0
    """Factor on the rewards the learner sees."""
    overrides: dict[str, Any] = field(default_factory=dict)
    """Scenario field overrides, as ``make_world`` takes them (``target_speed=1.0``)."""


def _base(env: EnvBase) -> EnvBase:
    """The matsmi env under BenchMARL's transforms."""
    return getattr(env, "base_env", env)


class MatsmiClass(TaskClass):
    """How BenchMARL makes and reads the matsmi environment."""

    def get_env_fun(
        self, num_envs: int, continuous_actions: bool, seed: int | None, device: Any
    ) -> Callable[[], EnvBase]:
        from matsmi import make_torchrl_env

        config = copy.deepcopy(self.config)
        seed = 0 if seed is None else int(seed)
        return lambda: make_torchrl_env(
            num_envs, config["scenario"], seed, str(device), **config["overrides"]
        )

    def supports_continuous_actions(self) -> bool:
        return True

    def supports_discrete_actions(self) -> bool:
        return False

    def has_render(self, env: EnvBase) -> bool:
        return False

    def max_steps(self, env: EnvBase) -> int:
        return _base(env).max_steps

    def group_map(self, env: EnvBase) -> dict[str, list[str]]:
        return _base(env).group_map

    def observation_spec(self, env: EnvBase) -> Composite:
        spec = env.full_observation_spec_unbatched.clone()
        del spec["state"]
        return spec

    def state_spec(self, env: EnvBase) -> Composite:
        return Composite({"state": env.full_observation_spec_unbatched["state"].clone()})

    def action_spec(self, env: EnvBase) -> Composite:
        return env.full_action_spec_unbatched

    def action_mask_spec(self, env: EnvBase) -> None:
        return None

    def info_spec(self, env: EnvBase) -> None:
        return None

    def get_env_transforms(self, env: EnvBase) -> list[Transform]:
        scale = float(self.config["reward_scale"])
        if scale == 1.0:
            return []
        return [RewardScaling(loc=0.0, scale=scale, in_keys=[(GROUP, "reward")])]

    @staticmethod
    def env_name() -> str:
        return ENV_NAME


class MatsmiTask(Task):
    """matsmi's tasks: one, the search of the scenario given in the task config."""

    SEARCH = None

    @staticmethod
    def associated_class():
        return MatsmiClass


def matsmi_task(
    scenario: str = "paper", reward_scale: float = 1.0, **overrides: Any
) -> MatsmiClass:
    """The BenchMARL task for a scenario (checked now, so a bad field fails before training)."""
    if not reward_scale > 0:
        raise ConfigError(f"reward_scale={reward_scale!r} is not allowed: must be > 0")
    load_scenario(scenario, **overrides)
    config = TaskConfig(
        scenario=str(scenario), reward_scale=float(reward_scale), overrides=overrides
    )
    return MatsmiTask.SEARCH.get_task(config=asdict(config))


# --------------------------------------------------------------------------- training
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
    actors to the bounds here (docs/results.md, BenchMARL check)."""

    def _get_loss(self, group, policy_for_loss, continuous):
        plain = maddpg_module.DDPGLoss
        maddpg_module.DDPGLoss = functools.partial(plain, delay_actor=True)
        try:  # BenchMARL's own loss set-up, with the target actor on
            return super()._get_loss(group, policy_for_loss, continuous)
        finally:
            maddpg_module.DDPGLoss = plain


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
