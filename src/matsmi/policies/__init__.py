"""Everything that acts: ``act(observations [B, N, D]) -> actions [B, N, 2]``, plus ``reset``."""
