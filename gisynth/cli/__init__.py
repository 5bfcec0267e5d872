"""Command-line interface: ``gisynth COMMAND``; each command is a thin layer over ``gisynth.pipeline``."""

from gisynth.cli import check as _check  # noqa: F401  (each import registers its command)
from gisynth.cli import control as _control  # noqa: F401
from gisynth.cli import export as _export  # noqa: F401
from gisynth.cli import infer as _infer  # noqa: F401
from gisynth.cli import learn as _learn  # noqa: F401
from gisynth.cli import schema as _schema  # noqa: F401
from gisynth.cli import simulate as _simulate  # noqa: F401
from gisynth.cli import solve as _solve  # noqa: F401
from gisynth.cli import sweep as _sweep  # noqa: F401
from gisynth.cli import view as _view  # noqa: F401
from gisynth.cli.app import app


def main() -> None:
    """Entry point of the ``gisynth`` console script."""
    app()
