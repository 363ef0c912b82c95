"""``matsmi reproduce``: the paper's experiments as a grid of independent trials.

:mod:`~matsmi.reproduce.grid` reads a grid (a preset or a user's YAML), :mod:`.trials` runs one
trial (config in, metrics and files out), :mod:`.runner` spreads the trials over local worker
processes or a Ray cluster and skips what is finished, :mod:`.report` turns the trials' results
into ``results.csv``, ``table1.md`` and the figures.
"""
