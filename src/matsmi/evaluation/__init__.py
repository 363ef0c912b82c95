"""Rollouts on fixed episode sets and the paper's metrics (ASSR eq. 1, AST eq. 2)."""
