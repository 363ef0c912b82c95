"""The learners (PyTorch) and the resumable run-directory loop they share.

============ ====================================================================
maddpg       MADDPG, and MATSMI (the same learner with the map features observed)
ppo          multi-agent PPO: MAPPO (centralised critic) and IPPO (independent critics)
networks     per-agent actors and critics stacked along an agent dimension
replay       the preallocated replay buffer (MADDPG)
warm_start   the PPO actor's warm start: behaviour cloning of a planner's route
train        the training loop (paper Algorithm 1), batched, resumable from any kill
run_dir      a run directory's files: names, CSV columns, ``config.yaml``, the checkpoint
policy       trained actors behind the Policy interface (run directories, shipped files)
============ ====================================================================
"""
