"""The studies behind docs/results/: each module runs as ``python -m studies.NAME`` from the
repository root (studies/README.md lists them, their commands and outputs)."""
