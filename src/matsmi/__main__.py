"""``python -m matsmi`` is the ``matsmi`` command."""

from matsmi.cli import main

main()
