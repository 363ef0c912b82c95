"""Thin adapters over the batched world: the PettingZoo ``ParallelEnv`` (``parallel``, whose
docstring is the env card), the TorchRL ``EnvBase`` (``torchrl_env``, extra ``torchrl``) and
the BenchMARL task (``benchmarl_task``, extra ``benchmarl``). Training lives with the learners
(:mod:`matsmi.rl`) or, for BenchMARL, in ``examples/benchmarl_train.py``."""

from matsmi.envs.parallel import SearchParallelEnv

__all__ = ["SearchParallelEnv"]
