"""The MADDPG learner; MATSMI is the same learner with the map features in every observation.

Centralised critics, decentralised actors (paper §2.3, §3.2.2; Lowe et al. 2017). Per agent i:

- critic loss (eq. 3): ``(Q_i(x, m, a_1..a_N) - y)^2`` with the TD target (eq. 4)
  ``y = r_i + gamma * (1 - terminated) * Q'_i(x', m', a'_1..a'_N)``, ``a'_j = mu'_j(o'_j, m'_j)``.
  Only a termination (detection, target left D) stops the bootstrap; a time-limit truncation
  does not, because the state it cuts is not terminal (the buffer stores truncations as not
  terminated).
- actor gradient (eq. 5): ascend ``Q_i(x, m, a_1..mu_i(o_i, m_i)..a_N)``; the other agents'
  actions come from the replay buffer as in the original MADDPG (``actor_other_actions=
  "buffer"``) or from their current policies (``"current"``). A small penalty on the actor's
  pre-activations keeps tanh out of saturation (MADDPG's code).
- target networks of actors and critics follow softly with rate tau; each agent's gradients
  are clipped to ``max_grad_norm`` separately.

All N agents are updated together: their networks are stacked (:mod:`matsmi.rl.networks`) and
their losses summed, which leaves each agent's gradient its own since no parameter is shared.
"""

from __future__ import annotations

import copy

import torch

from matsmi import tensorfile
from matsmi.config import MaddpgConfig
from matsmi.rl.networks import Actors, Critics, clip_per_agent, soft_update


class NonFiniteLoss(RuntimeError):
    """A loss became NaN or infinite: the run stops before it can save a bad checkpoint."""


def _check_finite(name: str, loss: torch.Tensor) -> None:
    """Stop before a non-finite loss reaches the optimiser (and so any later checkpoint)."""
    if not torch.isfinite(loss):
        raise NonFiniteLoss(f"the {name} loss is {float(loss.detach())}: training stopped")


class MADDPG:
    """Actors, critics, their targets and optimisers for N agents."""

    def __init__(self, cfg: MaddpgConfig, num_agents: int, obs_dim: int) -> None:
        self.cfg = cfg
        self.num_agents = num_agents
        self.obs_dim = obs_dim
        state_dim = num_agents * obs_dim
        self.actors = Actors(num_agents, obs_dim, cfg.hidden)
        self.critics = Critics(num_agents, state_dim, cfg.hidden)
        self.target_actors = copy.deepcopy(self.actors).requires_grad_(False)
        self.target_critics = copy.deepcopy(self.critics).requires_grad_(False)
        self.actor_opt = torch.optim.Adam(self.actors.parameters(), lr=cfg.actor_lr)
        self.critic_opt = torch.optim.Adam(self.critics.parameters(), lr=cfg.critic_lr)
        self._eye = torch.eye(num_agents, dtype=torch.bool)

    @torch.no_grad()
    def act(self, obs: torch.Tensor) -> torch.Tensor:
        """Noise-free actions: obs [B, N, D] -> [B, N, 2] in [-1, 1]."""
        action, _ = self.actors(obs.transpose(0, 1))
        return action.transpose(0, 1)

    def _state(self, obs: torch.Tensor) -> torch.Tensor:
        """Every agent's observation side by side: [B, N, D] -> [B, N * D]."""
        return obs.reshape(obs.shape[0], self.num_agents * self.obs_dim)

    @torch.no_grad()
    def td_target(self, batch: dict[str, torch.Tensor]) -> torch.Tensor:
        """Eq. 4 for every agent, [N, B]: bootstrapped unless the episode terminated."""
        rewards = batch["rewards"].T * self.cfg.reward_scale  # [N, B]
        not_done = 1.0 - batch["terminated"]  # [B]; truncations are stored as not terminated
        next_actions, _ = self.target_actors(batch["next_obs"].transpose(0, 1))  # [N, B, 2]
        joint_next = next_actions.transpose(0, 1).reshape(-1, 2 * self.num_agents)  # [B, 2N]
        q_next = self.target_critics(self._state(batch["next_obs"]), joint_next)  # [N, B]
        return rewards + self.cfg.gamma * not_done * q_next

    def update(self, batch: dict[str, torch.Tensor]) -> dict[str, float]:
        """One gradient step of every critic, then every actor, then the soft target update."""
        cfg, n = self.cfg, self.num_agents
        obs, actions = batch["obs"], batch["actions"]  # [B, N, D], [B, N, 2]
        target = self.td_target(batch)  # [N, B]  (eq. 4)
        state = self._state(obs)  # [B, N*D]
        q = self.critics(state, actions.reshape(-1, 2 * n))  # [N, B]
        critic_loss = (q - target).pow(2).mean(dim=1).sum()  # eq. 3, summed over agents
        _check_finite("critic", critic_loss)
        self.critic_opt.zero_grad(set_to_none=True)
        critic_loss.backward()
        critic_norms = clip_per_agent(self.critics, cfg.max_grad_norm)
        self.critic_opt.step()

        own, pre = self.actors(obs.transpose(0, 1))  # [N, B, 2]
        own_slots = own.transpose(0, 1).unsqueeze(0).expand(n, -1, -1, -1)  # [N, B, N, 2]
        if cfg.actor_other_actions == "buffer":
            others = actions.unsqueeze(0).expand(n, -1, -1, -1)
        else:
            others = own_slots.detach()
        mine = self._eye.view(n, 1, n, 1)  # critic i's slot i takes mu_i's action (eq. 5)
        joint = torch.where(mine, own_slots, others)  # [N, B, N, 2]
        self.critics.requires_grad_(False)  # eq. 5 moves the actors only
        q_pi = self.critics(state, joint.reshape(n, -1, 2 * n))  # [N, B]
        self.critics.requires_grad_(True)
        actor_loss = -q_pi.mean(dim=1).sum() + cfg.actor_reg * pre.pow(2).mean(dim=(1, 2)).sum()
        _check_finite("actor", actor_loss)
        self.actor_opt.zero_grad(set_to_none=True)
        actor_loss.backward()
        actor_norms = clip_per_agent(self.actors, cfg.max_grad_norm)
        self.actor_opt.step()

        soft_update(self.target_critics, self.critics, cfg.tau)
        soft_update(self.target_actors, self.actors, cfg.tau)
        return {
            "critic": critic_loss.item(),
            "actor": actor_loss.item(),
            "q_mean": q.detach().mean().item(),
            "critic_grad_norm": float(critic_norms.mean()),
            "actor_grad_norm": float(actor_norms.mean()),
        }

    def state_dict(self) -> dict:
        return {
            "actors": self.actors.state_dict(),
            "critics": self.critics.state_dict(),
            "target_actors": self.target_actors.state_dict(),
            "target_critics": self.target_critics.state_dict(),
            "actor_opt": self.actor_opt.state_dict(),
            "critic_opt": self.critic_opt.state_dict(),
        }

    def check_state(self, state: dict, key: str, where: str) -> None:
        """Refuse (DataError naming ``where`` and the key) a saved state that is not this
        learner's: networks of another shape or with non-finite weights, optimisers of other
        settings or moments. Call it before :meth:`load_state_dict`."""
        for name in ("actors", "critics", "target_actors", "target_critics"):
            saved = tensorfile.entry(state, name, where, f"{key}.")
            tensorfile.check_module_state(saved, getattr(self, name), f"{key}.{name}", where)
        for name in ("actor_opt", "critic_opt"):
            saved = tensorfile.entry(state, name, where, f"{key}.")
            tensorfile.check_optimizer_state(saved, getattr(self, name), f"{key}.{name}", where)

    def load_state_dict(self, state: dict) -> None:
        self.actors.load_state_dict(state["actors"])
        self.critics.load_state_dict(state["critics"])
        self.target_actors.load_state_dict(state["target_actors"])
        self.target_critics.load_state_dict(state["target_critics"])
        self.actor_opt.load_state_dict(state["actor_opt"])
        self.critic_opt.load_state_dict(state["critic_opt"])
