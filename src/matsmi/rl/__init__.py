"""MADDPG and MATSMI learners (PyTorch): networks, replay, the update, and training."""
