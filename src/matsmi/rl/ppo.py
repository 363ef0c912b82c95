"""Multi-agent PPO: MAPPO (centralised critic) and IPPO (independent critics).

On-policy, in the form of Yu et al. 2022 ("The Surprising Effectiveness of PPO in Cooperative
Multi-Agent Games") on top of PPO (Schulman et al. 2017) and GAE (Schulman et al. 2016):

- **Actor** (:class:`GaussianActor`), one network shared by the N AUVs: agent i's input is its
  observation with the one-hot of i appended, its output the mean of a diagonal Gaussian with a
  learned, state-independent log-std. The world takes actions in [-1, 1]^2; the sample is
  **clipped** to that box for the world while the update scores the unclipped sample. Clipping
  (as CleanRL and Stable-Baselines3 do for PPO) keeps the log-probability exact and the entropy
  analytic, where tanh squashing needs a log-det correction that blows up at the bounds; the
  deterministic policy used for evaluation is the clipped mean.
- **Critic**: ``mappo``: one centralised network on the global state (every agent's
  observation side by side, :meth:`matsmi.sim.world.World.state`) giving all N values at once;
  ``ippo``: one network, shared by the agents, on each agent's own observation and one-hot.
  Values are learned normalised by a running mean / std of the returns
  (:class:`RunningMeanStd`, the ValueNorm of MAPPO without PopArt's output rescaling).
- **Returns**: GAE(lambda) over rollouts of ``rollout_steps`` world steps of all ``num_envs``
  environments. The world resets a finished episode inside ``step``, so each step stores
  ``info["final_obs"]``: the value target bootstraps ``V(final_obs)`` through a time-limit
  truncation (the state is not terminal, the clock ran out) and not through a termination
  (found, or target left D); the advantage recursion stops at either end (:func:`gae`).
- **Update**: ``ppo_epochs`` passes over the rollout in ``minibatches`` random minibatches of
  team transitions (all N agents of a transition together, as the centralised critic needs);
  clipped surrogate, value MSE and entropy bonus in one loss, advantages normalised per
  minibatch, one global gradient-norm clip, Adam.

Everything runs on ``device`` (``cpu`` by default; ``cuda`` when present); the random draws
(action noise, minibatch order) come from one CPU generator, so a run and its resume draw the
same numbers. Observations cross from numpy with ``torch.from_numpy``: no loop over
environments or agents.
"""

from __future__ import annotations

import math
from typing import Any

import numpy as np
import torch
from torch import nn

from matsmi import tensorfile
from matsmi.config import PpoConfig
from matsmi.errors import ConfigError, DataError
from matsmi.rl.maddpg import NonFiniteLoss
from matsmi.rl.networks import StackedMLP

_LOG_SQRT_2PI = 0.5 * math.log(2.0 * math.pi)


def one_hot_inputs(obs: torch.Tensor) -> torch.Tensor:
    """obs [N, B, D] -> [N, B, D + N]: each agent's observation with its one-hot index."""
    n, b, _ = obs.shape
    eye = torch.eye(n, dtype=obs.dtype, device=obs.device).view(n, 1, n).expand(n, b, n)
    return torch.cat([obs, eye], dim=2)


class GaussianActor(nn.Module):
    """pi(a | o_i, i) = Normal(mu(o_i, onehot(i)), diag(std^2)), one network for all agents.

    ``forward`` is the deterministic policy in the interface of :class:`matsmi.rl.networks.
    Actors` (obs [N, B, D] -> (action in [-1, 1], mean)), so evaluation uses it unchanged.
    With ``heading`` (``heading_actions``) an action is the mean or sample scaled to length 1:
    the heading it points, at full speed.
    """

    def __init__(
        self, num_agents: int, obs_dim: int, hidden: int, init_std: float, heading: bool = False
    ) -> None:
        super().__init__()
        self.num_agents = num_agents
        self.heading = heading
        self.net = StackedMLP(1, obs_dim + num_agents, hidden, 2)
        with torch.no_grad():  # a near-zero first mean: the initial policy is the noise alone
            self.net.weights[-1].mul_(0.01)
            self.net.biases[-1].zero_()
        self.log_std = nn.Parameter(torch.full((2,), math.log(init_std)))

    def mean(self, obs: torch.Tensor) -> torch.Tensor:
        """obs [N, B, D] -> action means [N, B, 2]."""
        n, b, _ = obs.shape
        x = one_hot_inputs(obs).reshape(1, n * b, -1)
        return self.net(x).reshape(n, b, 2)

    def to_action(self, x: torch.Tensor) -> torch.Tensor:
        """The world's action [..., 2] for a mean or sample ``x`` [..., 2]: clipped to
        [-1, 1], or with ``heading`` scaled to length 1 (a zero vector stays zero)."""
        if not self.heading:
            return x.clamp(-1.0, 1.0)
        return x / x.norm(dim=-1, keepdim=True).clamp_min(1e-12)

    def forward(self, obs: torch.Tensor) -> tuple[torch.Tensor, torch.Tensor]:
        mean = self.mean(obs)
        return self.to_action(mean), mean

    def sample(self, mean: torch.Tensor, generator: torch.Generator) -> torch.Tensor:
        """A draw of Normal(mean, std) (unclipped), its noise from the CPU ``generator``."""
        noise = torch.randn(mean.shape, generator=generator).to(mean.device)
        return mean + torch.exp(self.log_std) * noise

    def log_prob(self, mean: torch.Tensor, sample: torch.Tensor) -> torch.Tensor:
        """Log-density of ``sample`` [..., 2] under Normal(mean, std), summed over the 2 axes."""
        z = (sample - mean) * torch.exp(-self.log_std)
        return (-0.5 * z * z - self.log_std - _LOG_SQRT_2PI).sum(-1)

    def entropy(self) -> torch.Tensor:
        """Entropy of one agent's action distribution (the same for every state)."""
        return (0.5 + _LOG_SQRT_2PI + self.log_std).sum()


class CentralCritic(nn.Module):
    """MAPPO: V_i(s) for every agent from the global state s = (o_1, ..., o_N)."""

    def __init__(self, num_agents: int, obs_dim: int, hidden: int) -> None:
        super().__init__()
        self.net = StackedMLP(1, num_agents * obs_dim, hidden, num_agents)

    def forward(self, obs: torch.Tensor) -> torch.Tensor:
        """obs [B, N, D] -> normalised values [B, N]."""
        b = obs.shape[0]
        return self.net(obs.reshape(1, b, -1)).squeeze(0)


class IndependentCritic(nn.Module):
    """IPPO: V(o_i, i), each agent's value from its own observation (weights shared)."""

    def __init__(self, num_agents: int, obs_dim: int, hidden: int) -> None:
        super().__init__()
        self.net = StackedMLP(1, obs_dim + num_agents, hidden, 1)

    def forward(self, obs: torch.Tensor) -> torch.Tensor:
        """obs [B, N, D] -> normalised values [B, N]."""
        b, n, _ = obs.shape
        x = one_hot_inputs(obs.transpose(0, 1)).reshape(1, n * b, -1)
        return self.net(x).reshape(n, b).T


class RunningMeanStd:
    """Running mean and variance of the value targets (parallel Welford; float64)."""

    def __init__(self, device: torch.device) -> None:
        self.mean = torch.zeros((), dtype=torch.float64, device=device)
        self.var = torch.ones((), dtype=torch.float64, device=device)
        self.count = torch.full((), 1e-4, dtype=torch.float64, device=device)

    def update(self, x: torch.Tensor) -> None:
        x = x.detach().double().flatten()
        n, mean, var = x.numel(), x.mean(), x.var(unbiased=False)
        total = self.count + n
        delta = mean - self.mean
        self.mean = self.mean + delta * n / total
        self.var = (self.var * self.count + var * n + delta**2 * self.count * n / total) / total
        self.count = total

    def std(self) -> torch.Tensor:
        return self.var.clamp(min=1e-8).sqrt()

    def normalize(self, x: torch.Tensor) -> torch.Tensor:
        return ((x - self.mean) / self.std()).to(x.dtype)

    def denormalize(self, x: torch.Tensor) -> torch.Tensor:
        return (x * self.std() + self.mean).to(x.dtype)

    def state_dict(self) -> dict:
        return {"mean": self.mean.cpu(), "var": self.var.cpu(), "count": self.count.cpu()}

    @staticmethod
    def check_state(state: dict, key: str, where: str) -> None:
        """A saved state a running variance can have: finite float64 scalars, the variance
        not negative and the count positive (it starts at 1e-4)."""
        for name, lo in (("mean", -np.inf), ("var", 0.0), ("count", 1e-4)):
            value = tensorfile.entry(state, name, where, f"{key}.")
            tensorfile.check_tensor(value, f"{key}.{name}", where, (), torch.float64)
            if not float(value) >= lo:
                raise DataError(f"{where}: {key}.{name}={float(value)} is below {lo}")

    def load_state_dict(self, state: dict) -> None:
        device = self.mean.device
        self.mean = state["mean"].to(device, torch.float64)
        self.var = state["var"].to(device, torch.float64)
        self.count = state["count"].to(device, torch.float64)


def gae(
    rewards: torch.Tensor,
    values: torch.Tensor,
    next_values: torch.Tensor,
    terminated: torch.Tensor,
    done: torch.Tensor,
    gamma: float,
    lam: float,
) -> torch.Tensor:
    """Generalised advantage estimates [T, B, N] (Schulman et al. 2016, eq. 16).

    rewards, values [T, B, N]; next_values [T, B, N] = V of the step's own next state (the
    final observation of an episode that ended there); terminated, done [T, B] (done =
    terminated or truncated). ``delta_t = r_t + gamma * (1 - terminated_t) * V(s'_t) - V(s_t)``
    bootstraps through a truncation only; ``A_t = delta_t + gamma * lam * (1 - done_t) *
    A_{t+1}`` stops at either end, since step t+1 belongs to the next episode. The last step of
    a rollout bootstraps from its own V(s'_t), so no extra value is needed.
    """
    alive = (1.0 - terminated.to(rewards.dtype)).unsqueeze(-1)  # [T, B, 1]
    carry = gamma * lam * (1.0 - done.to(rewards.dtype)).unsqueeze(-1)  # [T, B, 1]
    delta = rewards + gamma * alive * next_values - values
    adv = torch.zeros_like(rewards)
    last = torch.zeros_like(rewards[0])
    for t in range(rewards.shape[0] - 1, -1, -1):
        last = delta[t] + carry[t] * last
        adv[t] = last
    return adv


class Rollout:
    """``steps`` world steps of B environments, N agents, on ``device``."""

    FIELDS = ("obs", "final_obs", "samples", "log_probs", "values", "rewards", "terminated", "done")

    def __init__(self, steps: int, b: int, n: int, d: int, device: torch.device) -> None:
        self.steps = steps
        self.obs = torch.zeros(steps, b, n, d, device=device)
        self.final_obs = torch.zeros(steps, b, n, d, device=device)
        self.samples = torch.zeros(steps, b, n, 2, device=device)  # unclipped Gaussian draws
        self.log_probs = torch.zeros(steps, b, n, device=device)
        self.values = torch.zeros(steps, b, n, device=device)  # denormalised V(s_t)
        self.rewards = torch.zeros(steps, b, n, device=device)  # scaled by reward_scale
        self.terminated = torch.zeros(steps, b, device=device)
        self.done = torch.zeros(steps, b, device=device)
        self.t = 0  # steps filled

    def state_dict(self) -> dict:
        """The filled part (empty at a rollout boundary, where checkpoints are taken), copied:
        a saved view would write the whole preallocated storage."""
        return {
            "t": self.t,
            **{f: getattr(self, f)[: self.t].cpu().clone() for f in self.FIELDS},
        }

    def check_state(self, state: dict, key: str, where: str) -> None:
        """A saved rollout of this shape: ``t`` steps filled (fewer than a full rollout, which
        is used up at once), each field ``t`` rows of this rollout's, finite, flags 0 or 1."""
        t = tensorfile.check_int(
            tensorfile.entry(state, "t", where, f"{key}."), f"{key}.t", where, 0, self.steps - 1
        )
        for name in self.FIELDS:
            value = tensorfile.entry(state, name, where, f"{key}.")
            shape = (t, *getattr(self, name).shape[1:])
            tensorfile.check_tensor(value, f"{key}.{name}", where, shape)
            if name in ("terminated", "done") and not ((value == 0) | (value == 1)).all():
                raise DataError(f"{where}: {key}.{name} holds values other than 0 and 1")

    def load_state_dict(self, state: dict) -> None:
        self.t = int(state["t"])
        for f in self.FIELDS:
            getattr(self, f)[: self.t] = state[f].to(getattr(self, f).device)


class PPO:
    """MAPPO (``centralised=True``) or IPPO for N agents sharing one actor."""

    def __init__(self, cfg: PpoConfig, num_agents: int, obs_dim: int, num_envs: int) -> None:
        if cfg.device == "cuda" and not torch.cuda.is_available():
            raise ConfigError("device='cuda' is not available: torch sees no CUDA GPU here")
        self.cfg = cfg
        self.device = torch.device(cfg.device)
        self.num_agents, self.obs_dim = num_agents, obs_dim
        self.actor = GaussianActor(
            num_agents, obs_dim, cfg.hidden, cfg.init_action_std, cfg.heading_actions
        )
        critic = CentralCritic if cfg.algo == "mappo" else IndependentCritic
        self.critic = critic(num_agents, obs_dim, cfg.hidden)
        self.actor.to(self.device)
        self.critic.to(self.device)
        self.params = [*self.actor.parameters(), *self.critic.parameters()]
        self.opt = torch.optim.Adam(self.params, lr=cfg.ppo_lr, eps=1e-5)
        self.value_norm = RunningMeanStd(self.device)
        self.rollout = Rollout(cfg.rollout_steps, num_envs, num_agents, obs_dim, self.device)
        self.generator = torch.Generator().manual_seed(cfg.seed)

    def _values(self, obs: torch.Tensor) -> torch.Tensor:
        """Denormalised values [B, N] of observations [B, N, D]."""
        return self.value_norm.denormalize(self.critic(obs))

    @torch.no_grad()
    def act(self, obs: np.ndarray) -> np.ndarray:
        """Sample actions for observations [B, N, D] (numpy) and record them in the rollout;
        returns the actions the world takes, [B, N, 2] float64 in [-1, 1]."""
        r = self.rollout
        x = torch.from_numpy(obs).to(self.device)
        mean = self.actor.mean(x.transpose(0, 1)).transpose(0, 1)  # [B, N, 2]
        sample = self.actor.sample(mean, self.generator)
        r.obs[r.t] = x
        r.samples[r.t] = sample
        r.log_probs[r.t] = self.actor.log_prob(mean, sample)
        r.values[r.t] = self._values(x)
        return self.actor.to_action(sample).cpu().numpy().astype(np.float64)

    def observe(
        self, rewards: np.ndarray, final_obs: np.ndarray, terminated: np.ndarray, done: np.ndarray
    ) -> None:
        """The outcome of the step just acted: rewards [B, N], final observations [B, N, D],
        terminated and done (terminated or truncated) [B]."""
        r = self.rollout
        r.rewards[r.t] = torch.from_numpy(rewards * self.cfg.reward_scale).to(self.device)
        r.final_obs[r.t] = torch.from_numpy(final_obs).to(self.device)
        r.terminated[r.t] = torch.from_numpy(terminated).to(self.device)
        r.done[r.t] = torch.from_numpy(done).to(self.device)
        r.t += 1

    @property
    def rollout_full(self) -> bool:
        return self.rollout.t == self.rollout.steps

    @torch.no_grad()
    def returns(self) -> tuple[torch.Tensor, torch.Tensor]:
        """Advantages and value targets [T, B, N] of the full rollout."""
        r, cfg = self.rollout, self.cfg
        t, b, n, d = r.obs.shape
        next_values = self._values(r.final_obs.reshape(t * b, n, d)).reshape(t, b, n)
        adv = gae(
            r.rewards, r.values, next_values, r.terminated, r.done, cfg.ppo_gamma, cfg.gae_lambda
        )
        return adv, adv + r.values

    def update(self, train_actor: bool = True) -> dict[str, float]:
        """PPO epochs over the full rollout, then an empty rollout. With ``train_actor`` False
        only the critic learns (the value loss alone): a warm-started actor waits for a critic
        of its own policy (:mod:`matsmi.rl.warm_start`)."""
        cfg, r = self.cfg, self.rollout
        adv, targets = self.returns()
        self.value_norm.update(targets)
        t, b, n, d = r.obs.shape
        obs, samples = r.obs.reshape(t * b, n, d), r.samples.reshape(t * b, n, 2)
        old_logp, adv = r.log_probs.reshape(t * b, n), adv.reshape(t * b, n)
        norm_targets = self.value_norm.normalize(targets.reshape(t * b, n))
        size = -(-t * b // cfg.minibatches)
        sums = {"policy": 0.0, "value": 0.0, "approx_kl": 0.0, "clip_fraction": 0.0}
        steps = 0
        for _ in range(cfg.ppo_epochs):
            order = torch.randperm(t * b, generator=self.generator).to(self.device)
            for lo in range(0, t * b, size):
                idx = order[lo : lo + size]
                mean = self.actor.mean(obs[idx].transpose(0, 1)).transpose(0, 1)  # [M, N, 2]
                log_ratio = self.actor.log_prob(mean, samples[idx]) - old_logp[idx]
                ratio = log_ratio.exp()
                a = adv[idx]
                a = (a - a.mean()) / (a.std() + 1e-8)
                clipped = ratio.clamp(1.0 - cfg.clip_ratio, 1.0 + cfg.clip_ratio)
                policy_loss = -torch.min(ratio * a, clipped * a).mean()
                value_loss = (self.critic(obs[idx]) - norm_targets[idx]).pow(2).mean()
                entropy = self.actor.entropy()
                loss = cfg.value_coef * value_loss
                if train_actor:
                    loss = loss + policy_loss - cfg.entropy_coef * entropy
                if not torch.isfinite(loss):
                    raise NonFiniteLoss(f"the PPO loss is {float(loss.detach())}: training stopped")
                self.opt.zero_grad(set_to_none=True)
                loss.backward()
                nn.utils.clip_grad_norm_(self.params, cfg.max_grad_norm)
                self.opt.step()
                with torch.no_grad():
                    sums["policy"] += policy_loss.item()
                    sums["value"] += value_loss.item()
                    sums["approx_kl"] += ((ratio - 1) - log_ratio).mean().item()
                    sums["clip_fraction"] += (
                        ((ratio - 1).abs() > cfg.clip_ratio).float().mean().item()
                    )
                steps += 1
        r.t = 0
        out = {k: v / steps for k, v in sums.items()}
        out["entropy"] = float(self.actor.entropy().detach())
        out["action_std"] = self.action_std()
        out["value_target_mean"] = float(targets.mean())
        return out

    def action_std(self) -> float:
        """Mean std of the Gaussian actor (logged where MADDPG logs its noise std)."""
        return float(torch.exp(self.actor.log_std.detach()).mean())

    def state_dict(self) -> dict:
        return {
            "actor": {k: v.cpu() for k, v in self.actor.state_dict().items()},
            "critic": {k: v.cpu() for k, v in self.critic.state_dict().items()},
            "opt": self.opt.state_dict(),
            "value_norm": self.value_norm.state_dict(),
            "generator": self.generator.get_state(),
            "rollout": self.rollout.state_dict(),
        }

    def check_state(self, state: dict, key: str, where: str) -> None:
        """Refuse (DataError naming ``where`` and the key) a saved state that is not this
        learner's: networks of another shape or non-finite, an optimiser of other settings, a
        value normaliser, generator or rollout that could not be. Call it before
        :meth:`load_state_dict`."""

        def part(name: str) -> Any:
            return tensorfile.entry(state, name, where, f"{key}.")

        for name in ("actor", "critic"):
            tensorfile.check_module_state(part(name), getattr(self, name), f"{key}.{name}", where)
        tensorfile.check_optimizer_state(part("opt"), self.opt, f"{key}.opt", where)
        RunningMeanStd.check_state(part("value_norm"), f"{key}.value_norm", where)
        tensorfile.check_torch_generator_state(part("generator"), f"{key}.generator", where)
        self.rollout.check_state(part("rollout"), f"{key}.rollout", where)

    def load_state_dict(self, state: dict) -> None:
        self.actor.load_state_dict(state["actor"])
        self.critic.load_state_dict(state["critic"])
        self.opt.load_state_dict(state["opt"])
        self.value_norm.load_state_dict(state["value_norm"])
        self.generator.set_state(state["generator"])
        self.rollout.load_state_dict(state["rollout"])
