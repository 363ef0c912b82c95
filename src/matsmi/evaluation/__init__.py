"""Scoring policies on fixed, documented episode sets with the paper's metrics.

============== ================================================================
evaluate       ``evaluate()``: one policy on the episode set of (seed, episodes)
stats          ASSR (eq. 1) and AST (eq. 2) with bootstrap intervals, detection curves
learning       learning-curve metrics of training runs (rolling success, convergence)
paper          the paper's published numbers, shown beside ours, never computed
episode_figure one evaluated episode drawn as the paper's search-path figures
============== ================================================================

The episode loop the evaluation runs is :mod:`matsmi.policies.rollout`.
"""
