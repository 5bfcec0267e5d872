"""``python -m gisynth`` runs the command-line interface."""

from gisynth.cli import main

main()
