"""Command-line interface: ``gisynth COMMAND``; each command is a thin layer over ``gisynth.pipeline``.

A command's module (``gisynth.cli.solve`` ...) is imported when the command is looked up
(``gisynth.cli.app.COMMANDS``), not here: ``gisynth solve`` does not pay for ``learn``'s options.
"""

from gisynth.cli.app import app


def main() -> None:
    """Entry point of the ``gisynth`` console script."""
    app()
