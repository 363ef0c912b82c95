grid:
  name: paper
  scenario: paper
  scenario_set: {}
  train_set: {}
  algos:
  - matsmi
  - maddpg
  algo_set: {}
  target_speeds:
  - 1.0
  - 2.0
  - 3.0
  seeds:
  - 0
  - 1
  - 2
  train_episodes: 10000
  planners:
  - spiral
  - sweep
  - random
  - bayes
  - optimized
  eval_episodes: 1000
  eval_seed: 0
  render_episode: 0
matsmi_version: 0.1.0
