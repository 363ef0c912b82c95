# The paper's budget (§4.2): MATSMI and MADDPG trained for 10 000 episodes at target speeds
# 1, 2 and 3 m/s with three seeds each, and every planner, all evaluated on the same 1 000
# episodes of seed 0.
name: paper
scenario: paper
algos: [matsmi, maddpg]
target_speeds: [1.0, 2.0, 3.0]
seeds: [0, 1, 2]
train_episodes: 10000
planners: [spiral, sweep, random, bayes, optimized]
eval_episodes: 1000
eval_seed: 0
