"""Scoring policies on fixed, documented episode sets with the paper's metrics.

============== ================================================================
evaluate       ``evaluate()``: one policy on the episode set of (seed, episodes)
stats          ASSR (eq. 1) and AST (eq. 2) with bootstrap intervals, detection curves
learning       learning-curve metrics of training runs (rolling success, convergence)
paper          the paper's published numbers, shown beside ours, never computed
episode_figure one evaluated episode drawn as the paper's search-path figures
outputs        the ``matsmi evaluate --out`` folder: its writer and the readers of its
               ``episodes.csv`` and ``results.json`` (the web report and studies read them)
figures        the detection-over-time figure (``detection_curves.png``)
checks         the value checks of the JSON results files matsmi writes, for their readers
============== ================================================================

The episode loop the evaluation runs is :mod:`matsmi.policies.rollout`.
"""
