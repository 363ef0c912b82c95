"""Warm start of the PPO actor: behaviour cloning of a search route, by DAgger.

A planner's route (the paper's spiral, or the optimised plan of :mod:`matsmi.planning`) is a
fixed position per AUV per step, ``route_m`` [T + 1, N, 2]. The teacher that labels a state is
the route's *tracking* controller: from the AUV's true position at step t, head for the route's
position at step t + 1, at most full speed (:func:`tracking_actions`). On the route itself this
is exactly the plan's commanded action, so a student that imitates it perfectly flies the plan;
off the route it steers back, which is what a student needs to learn after its own mistakes.

Plain behaviour cloning fits the teacher on the teacher's own states only, and a student's
small errors carry it into states it never saw (Ross, Gordon & Bagnell 2011). DAgger fixes
that: round 0 rolls the teacher, every later round rolls the student (its Gaussian policy, the
exploration PPO will start from) with the teacher labelling the states the student reaches,
and each round fits the actor's mean to all the labels gathered so far (mean squared error).
The critic is then fitted by PPO's own value loss while the actor is held for
``warm_value_updates`` updates (:meth:`matsmi.rl.ppo.PPO.update`), so the first policy
gradients use a critic of this policy rather than a random one.

The actor observes its own noisy position and, with ``observe_step_fraction``, the step: a
route is a function of time, so warm starts require that observation. In a scenario whose speed
class varies per episode (``target_speed_choices``) the teacher flies the route of the
episode's class (``optimized``: the plan made for that class), and the student must observe the
class (``observe_target_speed``); with ``start_spread_m`` the teacher's route is shifted by the
episode's start offset (clipped into D), as the plan's own commands would shift it. Rollouts
run in their own world on episode ids no training or evaluation episode uses
(:data:`WARM_EPISODE_OFFSET`).

``replan`` is a closed-loop teacher (:class:`PolicyTeacher`): in a world with information
before detection (a beacon) its action depends on what the AUVs heard, not on the step alone.
It runs beside the student, observing every step of the states the student reaches and
keeping its own belief along them, and labels each state with the action it would take there
(DAgger with a stateful expert). The student observes one step, not the history, so what it
can copy is what the observation holds of the teacher's belief: the ping columns and, with
``observe_belief``, the belief features weighed by the pings (:mod:`matsmi.sim.belief`).
"""

from __future__ import annotations

import numpy as np
import torch

from matsmi.config import PpoConfig, ScenarioConfig, TrainConfig
from matsmi.errors import ConfigError
from matsmi.rl.ppo import PPO, one_hot_inputs
from matsmi.sim.world import World

WARM_EPISODE_OFFSET = 1 << 41
"""First episode id of the warm-start rollouts: above training's ids and below none that an
evaluation set or the planning sample (from 2**40 + its size, far below this) uses."""
_MINIBATCH = 4096  # agent-steps per behaviour-cloning gradient step
_BC_LR = 1e-3


class RouteTeacher:
    """The tracking controller of a planner's route (``spiral``, ``optimized``): labels a state
    by :func:`tracking_actions` toward the episode's route (:func:`episode_routes`)."""

    def __init__(self, route_m: np.ndarray, scenario: ScenarioConfig, num_envs: int) -> None:
        e = scenario.env
        self.route_m = route_m  # [C, T + 1, N, 2]
        self.routes = np.empty((num_envs, *route_m.shape[1:]))  # [B, T + 1, N, 2], set at t = 0
        self.nominal_m = np.asarray(e.starts(), dtype=np.float64)  # [N, 2]
        self.max_move_m = e.max_speed_mps * e.step_s
        self.area_m = e.area_m

    def label(self, world: World, obs: np.ndarray) -> tuple[np.ndarray, float]:
        """(the teacher's actions [B, N, 2], the AUVs' mean distance from the route, m)."""
        started = np.flatnonzero(world.t == 0)
        if started.size:  # new episodes (and autoresets): their class and start offset
            self.routes[started] = episode_routes(
                self.route_m,
                world.speed_class[started],
                world.pos_m[started] - self.nominal_m,
                self.area_m,
            )
        routes = self.routes
        label = tracking_actions(routes, world.pos_m, world.t, self.max_move_m)
        now = routes[np.arange(len(routes)), np.minimum(world.t, routes.shape[1] - 1)]
        gap = world.pos_m - now
        return label, float(np.sqrt((gap * gap).sum(-1)).mean())


class PolicyTeacher:
    """A closed-loop planner (``replan``) labelling the states the student reaches (module
    docstring): reset with every episode that starts, then asked every step."""

    def __init__(self, policy) -> None:
        self.policy = policy

    def label(self, world: World, obs: np.ndarray) -> tuple[np.ndarray, float]:
        """(the teacher's actions [B, N, 2], NaN: a closed-loop teacher has no route)."""
        self.policy.reset(world.t == 0)
        return np.asarray(self.policy.act(obs), dtype=np.float64), float("nan")


def make_teacher(teacher: str, scenario: ScenarioConfig, seed: int, num_envs: int):
    """The warm start's teacher for ``num_envs`` rollout environments: a route's tracking
    controller (``spiral``, ``optimized``) or the closed-loop ``replan``."""
    if teacher == "replan":
        from matsmi.policies.registry import make_policy

        return PolicyTeacher(make_policy("replan", scenario, num_envs, seed))
    return RouteTeacher(teacher_route(teacher, scenario, seed), scenario, num_envs)


def rollout_envs(train: PpoConfig) -> int:
    """Environments of the warm start's rollouts."""
    return min(train.num_envs, 256)


def teacher_route(teacher: str, scenario: ScenarioConfig, seed: int) -> np.ndarray:
    """[C, max_steps + 1, N, 2] the positions the teacher's route visits at every step, one
    route per speed class of the scenario (C = 1 unless ``target_speed_choices``).

    ``optimized`` is the cached plan of each class (planned now if absent, which takes about a
    minute, :func:`matsmi.planning.cache.cached_plan`)."""
    from matsmi.sim.world import speed_class_scenarios

    steps = scenario.env.max_steps
    routes = []
    for config in speed_class_scenarios(scenario):
        if teacher == "spiral":
            from matsmi.planning.optimize import spiral_positions

            routes.append(spiral_positions(config))
        elif teacher == "optimized":
            from matsmi.planning.cache import cached_plan

            plan_file, _, _ = cached_plan(config, seed=seed)
            routes.append(plan_file.plan.positions_m(steps))
        else:
            raise ConfigError(
                f"warm_start={teacher!r} names no teacher: use spiral, optimized or replan"
            )
    return np.stack(routes)


def episode_routes(
    route_m: np.ndarray, speed_class: np.ndarray, offset_m: np.ndarray, area_m: float
) -> np.ndarray:
    """[B, T + 1, N, 2] each environment's teacher route: ``route_m[speed_class[b]]`` ([C, T+1,
    N, 2]) shifted by its episode's start offset ``offset_m`` [B, N, 2] and clipped into D."""
    shifted = route_m[speed_class] + offset_m[:, None]
    return np.clip(shifted, 0.0, area_m)


def tracking_actions(
    route_m: np.ndarray, pos_m: np.ndarray, t: np.ndarray, max_move_m: float
) -> np.ndarray:
    """The teacher's actions [B, N, 2] in [-1, 1]^2 (length at most 1).

    route_m [T + 1, N, 2], or [B, T + 1, N, 2] one per environment; pos_m [B, N, 2] true
    positions at step t [B] (before the move of step t + 1). The action flies toward
    ``route_m[t + 1]`` (the last row past the route's end), scaled back to full speed when it
    is farther than one step.
    """
    if route_m.ndim == 4:
        target = route_m[np.arange(len(t)), np.minimum(t + 1, route_m.shape[1] - 1)]
    else:
        target = route_m[np.minimum(t + 1, len(route_m) - 1)]  # [B, N, 2]
    action = (target - pos_m) / max_move_m
    length = np.sqrt((action * action).sum(-1, keepdims=True))
    return action / np.maximum(length, 1.0)


def check_warm_start(train: TrainConfig, scenario: ScenarioConfig) -> None:
    """Refuse a warm start the run cannot use, before anything is trained or planned."""
    if not train.warm_starts():
        return
    if not scenario.env.observe_step_fraction:
        raise ConfigError(
            f"warm_start={train.warm_start} needs --set observe_step_fraction=true: a route is a "
            "function of time, and the actor must see the step to follow it"
        )
    from matsmi.policies.registry import planner_names

    if train.warm_start == "replan" and "replan" not in planner_names(scenario):
        raise ConfigError(
            "warm_start=replan needs information before detection to replan on: a beacon "
            "(--scenario pinger) or measured currents (--scenario measured-currents)"
        )
    if scenario.drift.target_speed_choices is not None and not scenario.env.observe_target_speed:
        raise ConfigError(
            f"warm_start={train.warm_start} with target_speed_choices needs --set "
            "observe_target_speed=true: each speed class has its own route, and the actor must "
            "see the class to follow it"
        )


def behaviour_clone(
    learner: PPO, train: PpoConfig, scenario: ScenarioConfig, teacher
) -> list[dict[str, float]]:
    """Fit ``learner.actor``'s mean to ``teacher`` by DAgger (module docstring): a
    :func:`make_teacher` for :func:`rollout_envs` environments.

    Returns one row per round: the round, the agent-steps gathered so far, the fit's mean
    squared error, and the distance of the driven AUVs from the route (metres, mean over the
    round's steps; NaN for a closed-loop teacher), which falls as the student learns to fly
    the route.
    """
    e = scenario.env
    num_envs = rollout_envs(train)
    # the rollouts need states, not rewards: the paper's reward spares a belief sample
    world = World(scenario.replace(reward="paper"), num_envs=num_envs, seed=train.seed)
    ids = WARM_EPISODE_OFFSET + np.arange(num_envs, dtype=np.int64)
    generator = torch.Generator().manual_seed(train.seed + 1)
    actor = learner.actor
    device = learner.device
    optimizer = torch.optim.Adam(actor.net.parameters(), lr=_BC_LR)
    inputs: list[torch.Tensor] = []  # per round [T B N, D] observations
    labels: list[torch.Tensor] = []  # per round [T B N, 2] teacher actions
    rows = []
    for round_ in range(train.warm_rounds):
        obs = world.reset(train.seed, episode_ids=ids + round_ * num_envs)
        round_obs, round_labels, off_route_m = [], [], 0.0
        for _ in range(e.max_steps):
            label, off_m = teacher.label(world, obs)  # [B, N, 2], metres
            off_route_m += off_m
            round_obs.append(obs)
            round_labels.append(label)
            if round_ == 0:
                action = label
            else:
                with torch.no_grad():
                    x = torch.from_numpy(obs).to(device).transpose(0, 1)
                    sample = actor.sample(actor.mean(x).transpose(0, 1), generator)
                action = actor.to_action(sample).cpu().numpy().astype(np.float64)
            obs = world.step(action)[0]
        d = obs.shape[-1]
        inputs.append(torch.from_numpy(np.stack(round_obs)).to(device).reshape(-1, d))
        labels.append(torch.from_numpy(np.stack(round_labels)).float().to(device).reshape(-1, 2))
        loss = _fit(actor, optimizer, torch.cat(inputs), torch.cat(labels), train, generator)
        rows.append(
            {
                "round": round_,
                "agent_steps": sum(len(x) for x in inputs),
                "mse": loss,
                "off_route_m": off_route_m / e.max_steps,
            }
        )
    return rows


def _fit(
    actor,
    optimizer: torch.optim.Optimizer,
    obs: torch.Tensor,
    labels: torch.Tensor,
    train: PpoConfig,
    generator: torch.Generator,
) -> float:
    """``warm_epochs`` passes of MSE on (obs [M, D], labels [M, 2]); returns the last pass's
    mean loss. Rows are agent-steps in (t, env, agent) order; each is fed to the network as
    GaussianActor.mean feeds it, with its agent's one-hot."""
    n, d = actor.num_agents, obs.shape[1]
    team = obs.reshape(-1, n, d).transpose(0, 1)  # [N, T B, D]
    x = one_hot_inputs(team).transpose(0, 1).reshape(len(obs), d + n)  # back to row order
    for _ in range(train.warm_epochs):
        order = torch.randperm(len(x), generator=generator).to(obs.device)
        total, batches = 0.0, 0
        for lo in range(0, len(x), _MINIBATCH):
            idx = order[lo : lo + _MINIBATCH]
            mean = actor.net(x[idx].unsqueeze(0)).squeeze(0)
            if actor.heading:  # fit the heading the world will fly, not the raw mean
                mean = actor.to_action(mean)
            loss = (mean - labels[idx]).pow(2).sum(-1).mean()
            optimizer.zero_grad(set_to_none=True)
            loss.backward()
            optimizer.step()
            total += loss.item()
            batches += 1
    return total / batches
