"""Benchmark: ``gisynth view`` on the grid family at 10^4 .. 10^6 states, against the solve.

Run: ``.venv/bin/python -m benchmarks.view [--sizes 8,15,26]`` (grid sides N; 2 N^4 states).

For each size: the solve (``solve_spec``, the baseline measured in the same run), the page's own
work beyond it (gathering the data and writing the HTML), the page's size, and, where Debian's
``chromium`` and Playwright are installed, how long the page takes to open: from the start of
the navigation until the script has drawn the plays (``#steps`` filled), median of 3. Target
(issue 24): a page for a game of 10^6 states opens in a second.
"""

from __future__ import annotations

import argparse
import shutil
import statistics
import tempfile
import time
from pathlib import Path

from gisynth.automata.model import build_model
from gisynth.families import grid_spec
from gisynth.families.text import to_yaml
from gisynth.pipeline import solve_spec
from gisynth.spec.load import loads_spec
from gisynth.view.data import page_data
from gisynth.view.html import page_html


def open_seconds(path: Path, repeat: int = 3) -> float | None:
    """Median seconds from navigation to the plays drawn, in headless Chromium (None without it)."""
    chromium = shutil.which("chromium")
    try:
        from playwright.sync_api import sync_playwright
    except ImportError:
        return None
    if chromium is None:
        return None
    times = []
    with sync_playwright() as playwright:
        browser = playwright.chromium.launch(executable_path=chromium, args=["--no-sandbox"])
        for _ in range(repeat):
            page = browser.new_page()
            start = time.perf_counter()
            page.goto(path.as_uri())
            page.wait_for_function("document.getElementById('steps').children.length > 0")
            times.append(time.perf_counter() - start)
            page.close()
        browser.close()
    return statistics.median(times)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--sizes", default="8,15,26", help="grid sides N, comma-separated")
    args = parser.parse_args()
    print(f"{'N':>3} {'states':>10} {'solve s':>8} {'page s':>8} {'page/solve':>10} {'MB':>6} {'open s':>7}")
    with tempfile.TemporaryDirectory() as folder:
        for n in (int(x) for x in args.sizes.split(",")):
            spec = loads_spec(to_yaml(grid_spec(n)), f"grid-{n}.yaml")
            model = build_model(spec)
            t0 = time.perf_counter()
            solution = solve_spec(model)
            t1 = time.perf_counter()
            text = page_html(page_data(solution, model))
            t2 = time.perf_counter()
            path = Path(folder) / f"grid-{n}.html"
            path.write_text(text, encoding="utf-8")
            opened = open_seconds(path)
            shown = "-" if opened is None else f"{opened:.2f}"
            print(f"{n:>3} {solution.game.n_states:>10,} {t1 - t0:>8.2f} {t2 - t1:>8.2f} {(t2 - t1) / (t1 - t0):>10.2f} "
                  f"{len(text.encode()) / 1e6:>6.2f} {shown:>7}", flush=True)


if __name__ == "__main__":
    main()
