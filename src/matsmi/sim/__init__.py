"""The batched search world: numpy only, no torch, no gym."""
