"""Figures as files: the format the file name asks for, drawn the same way every time.

Stage: a matplotlib ``Figure`` -> bytes. matplotlib writes PNG, SVG and PDF; any other extension
is refused before anything is drawn (``plot_format``), so ``--plot x.svg`` is an SVG file and
``--plot x.jpg`` an error, never PNG bytes under another name. Dates and random ids are left out
of the files, so the same input gives the same bytes.
"""

from __future__ import annotations

import importlib.util
import io
from pathlib import Path
from typing import Any

from gisynth.errors import GisynthError, Location, install_hint

PLOT_FORMATS = ("png", "svg", "pdf")
_METADATA: dict[str, dict[str, Any]] = {"png": {"Software": None}, "svg": {"Date": None},
                                        "pdf": {"CreationDate": None, "Producer": None}}


def require(module: str, option: str) -> None:
    """Refuse ``option`` up front, naming the extra to install, when ``module`` is missing (the
    core install, e.g. the pre-commit hook's, has no matplotlib or pillow)."""
    if importlib.util.find_spec(module) is None:
        raise GisynthError(f"{option} needs {module}", hint=install_hint("plot"))


def plot_format(path: Path | str, option: str = "--plot") -> str:
    """The format a plot file's extension names; a ``GisynthError`` for any other, or without
    matplotlib.

    >>> plot_format("curve.SVG")
    'svg'
    """
    require("matplotlib", option)
    suffix = Path(path).suffix.lower().lstrip(".")
    if suffix not in PLOT_FORMATS:
        shown = f"'.{suffix}'" if suffix else "no extension"
        raise GisynthError(f"cannot draw a plot with {shown} (name it .png, .svg or .pdf)", Location(Path(path)))
    return suffix


def figure_bytes(figure: Any, fmt: str) -> bytes:
    """``figure`` saved as ``fmt`` (one of ``PLOT_FORMATS``), without dates or random ids."""
    import matplotlib

    buffer = io.BytesIO()
    with matplotlib.rc_context({"svg.hashsalt": "gisynth"}):
        figure.savefig(buffer, format=fmt, metadata=_METADATA[fmt])
    return buffer.getvalue()
