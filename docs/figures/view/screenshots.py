"""Remake the screenshots of docs/view.md: each shipped example's page, as Chromium shows it.

Run from the repository root: ``.venv/bin/python docs/figures/view/screenshots.py`` (needs
Playwright and Debian's ``chromium``). Each page is written by ``gisynth view``, opened headless
at 1100 x 900, stepped three moves into its play, and the top of it saved as a PNG here.
"""

from __future__ import annotations

import shutil
import subprocess
import sys
import tempfile
from pathlib import Path

from playwright.sync_api import sync_playwright

ROOT = Path(__file__).resolve().parents[3]
HERE = Path(__file__).resolve().parent
EXAMPLES = [ROOT / "specs/door_robot/opposite.yaml", *sorted((ROOT / "specs/gallery").glob("*.yaml")),
            *sorted((ROOT / "specs/objectives").glob("*.yaml"))]


def main() -> None:
    chromium = shutil.which("chromium")
    if chromium is None:
        sys.exit("no chromium: apt-get install chromium")
    with tempfile.TemporaryDirectory() as folder, sync_playwright() as playwright:
        browser = playwright.chromium.launch(executable_path=chromium, args=["--no-sandbox"])
        for spec in EXAMPLES:
            page_file = Path(folder) / f"{spec.stem}.html"
            subprocess.run([sys.executable, "-m", "gisynth", "--quiet", "view", str(spec), "-o", str(page_file)],
                           check=True)
            page = browser.new_page(viewport={"width": 1100, "height": 900})
            page.goto(page_file.as_uri())
            for _ in range(3):
                page.keyboard.press("ArrowRight")
            name = f"{spec.parent.name}-{spec.stem}.png"
            page.screenshot(path=str(HERE / name))
            page.close()
            print(name, flush=True)
        browser.close()


if __name__ == "__main__":
    main()
