"""Per-agent networks stacked along a leading agent dimension (paper §3.2.2, Figs. 1-2).

Each of the N agents has its own actor and its own critic (no parameter sharing, as in
MADDPG). Instead of N separate modules called in a Python loop, the N networks' weights are
stacked ``[N, in, out]`` and evaluated with one batched matrix product per layer, so a learner
update costs a handful of kernels whatever N is (measured in ``benchmarks/bench_learner.py``).
"""

from __future__ import annotations

import itertools
import math

import torch
from torch import nn


class StackedMLP(nn.Module):
    """N independent MLPs with ReLU hidden layers (two by default): x [N, B, in] -> [N, B, out]."""

    def __init__(
        self, num_nets: int, in_dim: int, hidden: int, out_dim: int, hidden_layers: int = 2
    ) -> None:
        super().__init__()
        dims = [in_dim] + [hidden] * hidden_layers + [out_dim]
        self.weights = nn.ParameterList()
        self.biases = nn.ParameterList()
        for fan_in, fan_out in itertools.pairwise(dims):
            bound = 1.0 / math.sqrt(fan_in)  # torch.nn.Linear's default initialisation
            self.weights.append(
                nn.Parameter(torch.empty(num_nets, fan_in, fan_out).uniform_(-bound, bound))
            )
            self.biases.append(
                nn.Parameter(torch.empty(num_nets, 1, fan_out).uniform_(-bound, bound))
            )

    def forward(self, x: torch.Tensor) -> torch.Tensor:
        last = len(self.weights) - 1
        for k, (w, b) in enumerate(zip(self.weights, self.biases, strict=True)):
            x = torch.baddbmm(b, x, w)
            if k < last:
                x = torch.relu(x)
        return x


class Actors(nn.Module):
    """mu_i(o_i[, m_i]) for every agent: observations [N, B, D] -> pre-activations [N, B, 2].

    The bounded action is ``tanh`` of the pre-activation; the pre-activation is returned too
    so the MADDPG regulariser can penalise it.
    """

    def __init__(self, num_agents: int, obs_dim: int, hidden: int) -> None:
        super().__init__()
        self.net = StackedMLP(num_agents, obs_dim, hidden, 2)

    def forward(self, obs: torch.Tensor) -> tuple[torch.Tensor, torch.Tensor]:
        pre = self.net(obs)
        return torch.tanh(pre), pre


class Critics(nn.Module):
    """Q_i(o_1..o_N[, m_1..m_N], a_1..a_N) for every agent -> [N, B].

    Every critic sees the same state [B, S]; the joint action is either shared [B, 2N] (the
    critic and TD-target passes) or one per critic [N, B, 2N] (the actor pass of eq. 5, where
    critic i sees mu_i's action in slot i). The first layer is split into a state part and an
    action part so the shared state is multiplied once by all N critics' weights together
    (one GEMM) instead of being copied N times.
    """

    def __init__(self, num_agents: int, state_dim: int, hidden: int) -> None:
        super().__init__()
        n, a = num_agents, 2 * num_agents
        bound = 1.0 / math.sqrt(state_dim + a)  # torch.nn.Linear's default for the whole layer
        self.w_state = nn.Parameter(torch.empty(n, state_dim, hidden).uniform_(-bound, bound))
        self.w_action = nn.Parameter(torch.empty(n, a, hidden).uniform_(-bound, bound))
        self.b_first = nn.Parameter(torch.empty(n, 1, hidden).uniform_(-bound, bound))
        self.rest = StackedMLP(n, hidden, hidden, 1, hidden_layers=1)

    def forward(self, state: torch.Tensor, joint_action: torch.Tensor) -> torch.Tensor:
        h = torch.einsum("bs,nsh->nbh", state, self.w_state) + self.b_first  # [N, B, H]
        if joint_action.dim() == 2:  # shared by every critic: [B, 2N]
            h = h + torch.einsum("ba,nah->nbh", joint_action, self.w_action)
        else:  # one per critic: [N, B, 2N]
            h = h + torch.bmm(joint_action, self.w_action)
        return self.rest(torch.relu(h)).squeeze(-1)


def soft_update(target: nn.Module, source: nn.Module, tau: float) -> None:
    """Polyak averaging target <- (1 - tau) target + tau source (MADDPG; tau=1 copies)."""
    with torch.no_grad():
        for t, s in zip(target.parameters(), source.parameters(), strict=True):
            t.lerp_(s, tau)


def clip_per_agent(module: nn.Module, max_norm: float) -> torch.Tensor:
    """Clip each agent's gradient norm separately (as N separate clip_grad_norm_ calls would).

    Parameters are stacked [N, ...]; returns the [N] norms before clipping.
    """
    grads = [p.grad for p in module.parameters() if p.grad is not None]
    sq = torch.stack([g.pow(2).flatten(1).sum(1) for g in grads]).sum(0)  # [N]
    norms = sq.sqrt()
    scale = (max_norm / (norms + 1e-6)).clamp(max=1.0)  # [N]
    for g in grads:
        g.mul_(scale.view(-1, *([1] * (g.dim() - 1))))
    return norms
