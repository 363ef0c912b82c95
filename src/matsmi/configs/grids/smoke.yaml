# A tiny grid for tests and a first look: the 6 km world, both algorithms, two speeds, two
# seeds, three planners. Finishes in about a minute on two cores.
name: smoke
scenario: tiny
algos: [matsmi, maddpg]
target_speeds: [1.0, 2.0]
seeds: [0, 1]
train_episodes: 60
train_set:
  num_envs: 8
  learning_starts: 200
  batch_size: 64
  buffer_size: 5000
  noise_decay_episodes: 40
  eval_every: 30
  eval_episodes: 8
  checkpoint_every: 20
planners: [spiral, bayes, optimized]
eval_episodes: 50
eval_seed: 0
