# The learned searcher of docs/results/mappo.md: MAPPO
# warm-started from the optimised plan, with the belief reward and the step fraction in its
# observation, at 1, 2 and 3 m/s with three seeds, against spiral and the plan itself, all on
# the same 1 000 episodes of seed 0. About 40 minutes on two cores (planning included).
name: mappo
scenario: paper
algos: [mappo]
algo_set:
  mappo:
    train_set:
      num_envs: 1024
      hidden: 128
      init_action_std: 0.2
      warm_start: optimized
      eval_every: 10000
      checkpoint_every: 2000
    scenario_set:
      reward: belief
      observe_step_fraction: true
target_speeds: [1.0, 2.0, 3.0]
seeds: [0, 1, 2]
train_episodes: 50000
planners: [spiral, optimized]
eval_episodes: 1000
eval_seed: 0
