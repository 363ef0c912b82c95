"""Adapters over the batched world: the PettingZoo environment."""

from matsmi.envs.parallel import SearchParallelEnv

__all__ = ["SearchParallelEnv"]
