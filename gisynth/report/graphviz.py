"""SVG or PNG of DOT text through Graphviz's ``dot`` program: ``export dot --format svg|png``.

Stage: DOT text (``report.export_dot``, ``report.dot``) -> image bytes. A missing program, a
failure or a layout over ``RENDER_TIMEOUT_SECONDS`` is an ``ExportError`` with a hint.
"""

from __future__ import annotations

import shutil
import subprocess

from gisynth.report.export_dot import ExportError

RENDER_TIMEOUT_SECONDS = 120


def render(dot_text: str, output_format: str) -> bytes:
    """SVG or PNG bytes of DOT text, made by Graphviz's ``dot``.

    Raises
    ------
    ExportError
        When ``dot`` is not installed or fails.
    """
    program = shutil.which("dot")
    if program is None:
        raise ExportError(f"--format {output_format} needs Graphviz's 'dot' program, which is not installed",
                          hint="install Graphviz (e.g. apt-get install graphviz), or write --format dot")
    try:
        done = subprocess.run([program, f"-T{output_format}"], input=dot_text.encode("utf-8"), capture_output=True,
                              timeout=RENDER_TIMEOUT_SECONDS, check=False)
    except subprocess.TimeoutExpired:
        raise ExportError(f"Graphviz took more than {RENDER_TIMEOUT_SECONDS} s to lay the drawing out",
                          hint="draw less: --what strategy, or a smaller --max-states") from None
    if done.returncode != 0:
        reason = done.stderr.decode("utf-8", "replace").strip().splitlines()
        raise ExportError(f"Graphviz failed: {reason[0] if reason else f'exit code {done.returncode}'}")
    return done.stdout
