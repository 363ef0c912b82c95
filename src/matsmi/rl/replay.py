"""A preallocated replay buffer filled in batches (paper §2.3: experience replay D).

One slot per transition of the whole team: observations of every agent (which include the
map features for MATSMI), their actions and rewards, the next observations and whether the
episode terminated. A time-limit truncation is stored as not terminated, so the critic keeps
bootstrapping through it (the state is not terminal; only the clock ran out).
"""

from __future__ import annotations

import torch


class ReplayBuffer:
    """Ring buffer of ``capacity`` transitions stored as torch tensors."""

    def __init__(self, capacity: int, num_agents: int, obs_dim: int) -> None:
        self.capacity = capacity
        self.obs = torch.zeros(capacity, num_agents, obs_dim)
        self.next_obs = torch.zeros(capacity, num_agents, obs_dim)
        self.actions = torch.zeros(capacity, num_agents, 2)
        self.rewards = torch.zeros(capacity, num_agents)
        self.terminated = torch.zeros(capacity)
        self.size = 0
        self.cursor = 0

    def add(self, obs, actions, rewards, next_obs, terminated) -> None:
        """Add K transitions: obs/next_obs [K, N, D], actions [K, N, 2], rewards [K, N], terminated [K]."""
        k = len(obs)
        idx = (self.cursor + torch.arange(k)) % self.capacity
        self.obs[idx] = torch.as_tensor(obs, dtype=torch.float32)
        self.next_obs[idx] = torch.as_tensor(next_obs, dtype=torch.float32)
        self.actions[idx] = torch.as_tensor(actions, dtype=torch.float32)
        self.rewards[idx] = torch.as_tensor(rewards, dtype=torch.float32)
        self.terminated[idx] = torch.as_tensor(terminated, dtype=torch.float32)
        self.cursor = int((self.cursor + k) % self.capacity)
        self.size = min(self.size + k, self.capacity)

    def sample(self, batch_size: int, generator: torch.Generator) -> dict[str, torch.Tensor]:
        """A uniform minibatch (with replacement) of ``batch_size`` transitions."""
        idx = torch.randint(0, self.size, (batch_size,), generator=generator)
        return {
            "obs": self.obs[idx],
            "actions": self.actions[idx],
            "rewards": self.rewards[idx],
            "next_obs": self.next_obs[idx],
            "terminated": self.terminated[idx],
        }

    def state_dict(self) -> dict:
        """Only the filled part is saved, so early checkpoints are small."""
        n = self.size
        return {
            "capacity": self.capacity,
            "size": n,
            "cursor": self.cursor,
            "obs": self.obs[:n].clone(),
            "next_obs": self.next_obs[:n].clone(),
            "actions": self.actions[:n].clone(),
            "rewards": self.rewards[:n].clone(),
            "terminated": self.terminated[:n].clone(),
        }

    def load_state_dict(self, state: dict) -> None:
        if state["capacity"] != self.capacity:
            raise ValueError(
                f"replay buffer capacity {state['capacity']} in the checkpoint, {self.capacity} configured"
            )
        n = state["size"]
        for name in ("obs", "next_obs", "actions", "rewards", "terminated"):
            getattr(self, name)[:n] = state[name]
        self.size, self.cursor = n, state["cursor"]
