"""Why a student cannot copy ``replan`` by regression in a world (docs/results/information.md,
"A learned searcher in the measured-currents world").

    python -m studies.clone_diagnostic [--scenario measured-currents] [--target-speed 2]
        [--set KEY=VALUE]... [--envs 256] [--steps 120] [--epochs 20]

``replan`` flies ``--envs`` environments of episodes from the warm start's range (seed 0; never
an evaluation episode) for ``--steps`` steps, as DAgger's first round does, in the world with
the belief features and their sectors. It prints how ``replan`` acts (the share of running
episode-steps it spends off the plan, and of agent-steps whose heading turns by more than 60°
from the step before), then fits the actor's network shape (two tanh layers of 128, the agent's
one-hot appended) by the warm start's mean squared error to its actions on 80 % of the
agent-steps, twice: on the observation alone, and with 8 more inputs per agent, the share of
the belief's mass that a straight full-speed track in each of 8 headings would sweep within
20 steps (each future extrapolated by its last step's velocity; what ``replan`` weighs its
candidates by, without its urgency term). For each fit: the error on the other 20 %, and the
mean length of the fitted actions against that of ``replan``'s (1 at full speed). Last, a
categorical student on the observation: the same network with one output per heading of
``replan``'s 12 candidates (every 30 degrees), fitted by cross entropy to the candidate nearest
each action, which picks a heading instead of averaging two; printed: how often it picks the
teacher's heading on the held-out 20 %, how sure it is, and the error of the picked heading.
"""

from __future__ import annotations

import argparse

import numpy as np
import torch
import yaml

from matsmi.config import load_scenario
from matsmi.policies.planners.replan import HEADINGS as CANDIDATES
from matsmi.policies.registry import make_policy
from matsmi.rl.warm_start import WARM_EPISODE_OFFSET
from matsmi.sim.belief import LEAVE_STEPS
from matsmi.sim.world import World

HEADINGS = 8
LEAD_STEPS = (5, 10, 15, 20)
"""The track's points where the sweep is tested (steps ahead, up to the belief's look-ahead)."""


def heading_values(world: World) -> np.ndarray:
    """[B, N, 8] for each agent and heading, the share of the belief's alive weight within sonar
    range of the agent's straight full-speed track at any of :data:`LEAD_STEPS`, the futures
    moved linearly to where the belief puts them :data:`LEAVE_STEPS` steps on."""
    e, belief = world.config.env, world.belief
    step_m = e.max_speed_mps * e.step_s
    angle = np.arange(HEADINGS) * (2 * np.pi / HEADINGS)
    unit = np.stack([np.cos(angle), np.sin(angle)], axis=1)  # [8, 2]
    now = belief.positions(world.t, world.speed_class)  # [B, K, 2]
    ahead = belief.positions_ahead(world.t, world.speed_class)  # [B, K, 2], 20 steps on
    weight = (belief.alive * belief.weight).astype(np.float32)  # [B, K]
    total = np.maximum(weight.sum(axis=1), 1e-12)
    out = np.zeros((*world.pos_m.shape[:2], HEADINGS), dtype=np.float32)
    for i in range(world.pos_m.shape[1]):
        for h in range(HEADINGS):
            hit = np.zeros(weight.shape, dtype=bool)
            for j in LEAD_STEPS:
                q = np.clip(world.pos_m[:, i] + unit[h] * step_m * j, 0.0, e.area_m)  # [B, 2]
                future = now + (ahead - now) * (j / LEAVE_STEPS)  # [B, K, 2] j steps on
                gap = future - q[:, None, :]
                hit |= (gap**2).sum(axis=-1) <= e.sonar_range_m**2
            out[:, i, h] = (weight * hit).sum(axis=1) / total
    return out


def collect(scenario: str, overrides: dict, envs: int, steps: int):
    """``replan``'s rollout: observations [T, B, N, D], heading values [T, B, N, 8], its
    actions [T, B, N, 2], and the two shares of how it acts."""
    config = load_scenario(scenario, **overrides, observe_belief=True, observe_belief_sectors=True)
    world = World(config, envs, seed=0)
    teacher = make_policy("replan", config, envs, 0)
    obs = world.reset(0, episode_ids=WARM_EPISODE_OFFSET + np.arange(envs))
    teacher.reset(np.ones(envs, dtype=bool))
    running = np.ones(envs, dtype=bool)
    off_plan = turns = agent_steps = env_steps = 0
    observations, values, labels, previous = [], [], [], None
    for _ in range(steps):
        action = teacher.act(obs)
        off_plan += int((~teacher.follow_plan & running).sum())
        env_steps += int(running.sum())
        if previous is not None:
            cos = (action * previous).sum(-1) / (
                np.linalg.norm(action, axis=-1) * np.linalg.norm(previous, axis=-1) + 1e-12
            )
            turns += int(((cos < 0.5) & running[:, None]).sum())
            agent_steps += int(running.sum()) * action.shape[1]
        observations.append(obs)
        values.append(heading_values(world))
        labels.append(action)
        previous = action
        obs, _, terminated, truncated, _ = world.step(action)
        done = terminated | truncated
        running &= ~done
        teacher.reset(done)
    shares = (off_plan / max(env_steps, 1), turns / max(agent_steps, 1))
    return np.stack(observations), np.stack(values), np.stack(labels), shares


def _agent_steps(inputs: np.ndarray, generator: torch.Generator):
    """(x [M N, D + N] with the agent's one-hot appended, the 80 % trained on, the 20 % held
    out) of ``inputs`` [M, N, D]."""
    n = inputs.shape[1]
    x = torch.tensor(inputs.reshape(-1, inputs.shape[-1]), dtype=torch.float32)
    x = torch.cat([x, torch.eye(n).repeat(len(x) // n, 1)], dim=1)
    order = torch.randperm(len(x), generator=generator)
    return x, order[: int(0.8 * len(x))], order[int(0.8 * len(x)) :]


def _trained(x, target, train, outputs: int, loss, epochs: int, generator) -> torch.nn.Module:
    """The actor-shaped network (two tanh layers of 128) with ``outputs`` outputs, fitted by
    ``loss(net(x), target)`` on the rows ``train`` in minibatches of 512."""
    torch.manual_seed(0)
    net = torch.nn.Sequential(
        torch.nn.Linear(x.shape[1], 128),
        torch.nn.Tanh(),
        torch.nn.Linear(128, 128),
        torch.nn.Tanh(),
        torch.nn.Linear(128, outputs),
    )
    optimizer = torch.optim.Adam(net.parameters(), lr=1e-3)
    for _ in range(epochs):
        shuffled = train[torch.randperm(len(train), generator=generator)]
        for lo in range(0, len(shuffled), 512):
            batch = shuffled[lo : lo + 512]
            value = loss(net(x[batch]), target[batch])
            optimizer.zero_grad()
            value.backward()
            optimizer.step()
    return net


def fit(inputs: np.ndarray, labels: np.ndarray, epochs: int) -> tuple[float, float, float]:
    """(held-out MSE, mean |fitted action|, mean |label|) of the actor-shaped network fitted to
    ``labels`` [M, N, 2] from ``inputs`` [M, N, D] on 80 % of the agent-steps."""
    generator = torch.Generator().manual_seed(0)
    x, train, held = _agent_steps(inputs, generator)
    y = torch.tensor(labels.reshape(-1, 2), dtype=torch.float32)

    def squared_error(out, target):
        return (out - target).pow(2).sum(-1).mean()

    net = _trained(x, y, train, 2, squared_error, epochs, generator)
    with torch.no_grad():
        fitted = net(x[held])
        mse = float((fitted - y[held]).pow(2).sum(-1).mean())
        return mse, float(fitted.norm(dim=-1).mean()), float(y[held].norm(dim=-1).mean())


def fit_headings(inputs: np.ndarray, labels: np.ndarray, epochs: int) -> tuple[float, float, float]:
    """A categorical student: the same network with :data:`CANDIDATES` outputs, fitted by cross
    entropy to the candidate heading nearest each of ``replan``'s actions, so that it picks one
    heading instead of averaging them. (held-out share of the teacher's heading picked, MSE of
    the picked heading's unit vector against the action, mean probability of the pick)."""
    generator = torch.Generator().manual_seed(0)
    x, train, held = _agent_steps(inputs, generator)
    step = 2 * np.pi / CANDIDATES
    angle = np.arctan2(labels[..., 1], labels[..., 0]).reshape(-1) % (2 * np.pi)
    heading = torch.tensor(np.round(angle / step).astype(np.int64) % CANDIDATES)
    net = _trained(
        x, heading, train, CANDIDATES, torch.nn.functional.cross_entropy, epochs, generator
    )
    with torch.no_grad():
        probability = net(x[held]).softmax(-1)
        picked = probability.argmax(-1)
        unit = torch.stack([torch.cos(picked * step), torch.sin(picked * step)], -1)
        y = torch.tensor(labels.reshape(-1, 2)[held.numpy()], dtype=torch.float32)
        mse = float((unit - y).pow(2).sum(-1).mean())
        hits = float((picked == heading[held]).float().mean())
        return hits, mse, float(probability.max(-1).values.mean())


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--scenario", default="measured-currents")
    parser.add_argument("--target-speed", type=float, default=2.0)
    parser.add_argument("--set", action="append", default=[], metavar="KEY=VALUE")
    parser.add_argument("--envs", type=int, default=256)
    parser.add_argument("--steps", type=int, default=120)
    parser.add_argument("--epochs", type=int, default=20)
    args = parser.parse_args()
    torch.set_num_threads(1)
    overrides = {"target_speed": args.target_speed}
    for item in args.set:
        key, _, value = item.partition("=")
        overrides[key] = yaml.safe_load(value)
    obs, values, labels, (off_plan, turns) = collect(
        args.scenario, overrides, args.envs, args.steps
    )
    print(
        f"{args.scenario} at {args.target_speed:g} m/s, {args.envs} episodes x {args.steps} "
        f"steps: replan off the plan on {100 * off_plan:.1f} % of running episode-steps; "
        f"headings turning by more than 60 deg on {100 * turns:.1f} % of agent-steps"
    )
    with_values = np.concatenate([obs, values], axis=-1)
    for name, inputs in (("observation", obs), ("observation + heading values", with_values)):
        mse, fitted, label = fit(inputs, labels, args.epochs)
        print(
            f"{name}: held-out MSE {mse:.3f}; mean |action| fitted {fitted:.2f}, "
            f"replan's {label:.2f}"
        )
    hits, mse, probability = fit_headings(obs, labels, args.epochs)
    print(
        f"observation, one of {CANDIDATES} headings (cross entropy): the teacher's heading "
        f"picked on {100 * hits:.1f} % of held-out agent-steps (mean probability of the pick "
        f"{probability:.2f}); held-out MSE of the picked heading {mse:.3f}"
    )


if __name__ == "__main__":
    main()
