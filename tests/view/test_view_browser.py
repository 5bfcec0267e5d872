"""The page as a person sees it, in headless Chromium (Debian's ``chromium`` driven by Playwright):
the map, stepping through the door game's play, the heat map's count, keyboard-only use, no
console errors, nothing fetched from a network; and the HTML checked by the Nu validator.

Skipped with a reason where Playwright, Chromium, Java or the validator's jar is missing.
"""

import json
import os
import shutil
import subprocess
from pathlib import Path

import pytest
from conftest import ROOT
from typer.testing import CliRunner

from gisynth.cli import app

sync_api = pytest.importorskip("playwright.sync_api", reason="Playwright is not installed (pip install playwright)")
CHROMIUM = os.environ.get("GISYNTH_CHROMIUM") or shutil.which("chromium") or shutil.which("chromium-browser")
pytestmark = pytest.mark.skipif(CHROMIUM is None, reason="no Chromium (apt-get install chromium)")
runner = CliRunner()
GRID_MAP = """##########
#S...#...#
#.##.#.#.#
#....#.#G#
#.##...#.#
#........#
##########"""  # specs/gallery/robot_and_obstacle.yaml


def vnu_jar() -> Path | None:
    """The Nu Html Checker: $VNU_JAR, or the npm package ``vnu-jar`` under .ci/tools or /opt/vnu."""
    candidates = [os.environ.get("VNU_JAR")] + [str(base / "node_modules/vnu-jar/build/dist/vnu.jar")
                                               for base in (ROOT / ".ci" / "tools", Path("/opt/vnu"))]
    return next((Path(c) for c in candidates if c and Path(c).is_file()), None)


@pytest.fixture(scope="module")
def pages(tmp_path_factory):
    folder = tmp_path_factory.mktemp("pages")
    graph = folder / "toggle.yaml"  # states no world holds: the page draws the game graph
    graph.write_text("agent:\n  states: [p, q]\n  transitions: [[p, go, q], [q, back, p]]\n"
                     "environment:\n  states: [x, y]\n  transitions: [[x, flip, y], [y, flip, x]]\n"
                     "task:\n  reach: [q]\n")
    made = {}
    for name, args in {"door": [], "grid": [str(ROOT / "specs/gallery/robot_and_obstacle.yaml")],
                       "graph": [str(graph)],
                       "learning": ["--learn", "15", "--seed", "1"]}.items():
        made[name] = folder / f"{name}.html"
        result = runner.invoke(app, ["view", *args, "-o", str(made[name])])
        assert result.exit_code == 0, result.output
    return made


@pytest.fixture(scope="module")
def browser():
    with sync_api.sync_playwright() as playwright:
        chromium = playwright.chromium.launch(executable_path=CHROMIUM, args=["--no-sandbox"])
        yield chromium
        chromium.close()


@pytest.fixture
def open_page(browser):
    opened = []

    def open_(path: Path):
        page = browser.new_page()
        page.problems = []
        page.requests = []
        page.on("console", lambda m: page.problems.append(m.text) if m.type in ("error", "warning") else None)
        page.on("pageerror", lambda e: page.problems.append(str(e)))
        page.on("request", lambda r: page.requests.append(r.url))
        page.goto(path.as_uri())
        opened.append(page)
        return page

    yield open_
    for page in opened:
        assert page.problems == [], "the page logged errors"
        assert all(url.startswith("file:") or url.startswith("data:") for url in page.requests), page.requests
        page.close()


def test_stepping_through_the_door_game(pages, open_page):
    page = open_page(pages["door"])
    assert page.locator("#world-svg polygon.room").count() == 4
    assert page.locator("#world-svg line.door").count() == 6
    steps = page.locator("#steps li")
    assert steps.count() == 8  # the start and 7 moves
    expected = ["(4, ad, 0, 14)", "(4, ae, 1, 14)", "(2, ae, 0, 124)", "(2, ce, 1, 124)", "(1, ce, 0, 124)"]
    for i, state in enumerate(expected, start=1):
        page.click("#next")
        assert page.locator("#steps li.current").inner_text().split("→")[1].strip().startswith(state)
        assert page.locator("#step-count").inner_text() == f"move {i} of 7"
    # the closed doors drawn are those of the environment state reached: (1, ce) closes c and e
    closed = page.eval_on_selector_all("#world-svg line.door.closed", "els => els.length")
    assert closed == 2
    page.click("#prev")
    assert page.locator("#step-count").inner_text() == "move 4 of 7"
    assert "The task is done." in page.locator("#play-end").inner_text()
    lost = page.locator("#play-select option", has_text="(lost)").first.get_attribute("value")
    page.select_option("#play-select", lost)
    assert page.locator("#play-end").inner_text().startswith("Lost: the environment's spoiling play")
    assert "Why: " in page.locator("#play-end").inner_text()


def test_keyboard_only(pages, open_page):
    page = open_page(pages["door"])
    page.focus("#play-select")
    page.keyboard.press("Tab")  # past the previous button, disabled at the start
    assert page.evaluate("document.activeElement.id") == "next"
    page.keyboard.press("Enter")
    page.keyboard.press("Enter")
    assert page.locator("#step-count").inner_text() == "move 2 of 7"
    page.evaluate("document.activeElement.blur()")
    page.keyboard.press("ArrowRight")
    assert page.locator("#step-count").inner_text() == "move 3 of 7"
    page.keyboard.press("ArrowLeft")
    assert page.locator("#step-count").inner_text() == "move 2 of 7"
    unlabelled = page.evaluate("""[...document.querySelectorAll('select, input, button')]
        .filter(c => !(c.labels && c.labels.length) && !c.textContent.trim()).map(c => c.id)""")
    assert unlabelled == []


def test_heat_map_count_equals_solve(pages, open_page):
    from gisynth import solve_spec

    page = open_page(pages["door"])
    won = sum(r.winning for r in solve_spec(None or ROOT / "specs/door_robot/opposite.yaml").initial_states)
    assert page.locator("#region-count").inner_text() == f"{won} of 24 initial states winning"
    total = 0
    for name in ["ad", "ae", "af", "bf", "ce", "ef"]:
        page.select_option("#env-select", name)
        text = page.locator("#region-count").inner_text()
        total += int(text.split(" of ")[0])
        assert page.locator("#region-table tbody tr").count() == 4
    assert total == won


def test_grid_map_has_every_cell(pages, open_page):
    page = open_page(pages["grid"])
    assert page.locator("#world-svg rect.cell").count() == 7 * 10
    free = sum(line.count(".") + sum(c.isalnum() for c in line) for line in GRID_MAP.splitlines())
    assert page.locator("#world-svg rect.cell.free").count() == free == 30
    assert page.locator("#world-svg .goal").count() == 1
    page.select_option("#env-select", "r1c6")
    assert "reachable agent positions win" in page.locator("#position-count").inner_text()
    page.fill("#strategy-filter", "r5c8")
    shown = page.locator("#strategy-table tbody tr")
    assert shown.count() > 0
    assert all("r5c8" in row for row in shown.all_inner_texts())


def test_graph_world_and_learning_chart(pages, open_page):
    page = open_page(pages["graph"])
    assert page.locator("#world-svg .node").count() > 0
    page = open_page(pages["learning"])
    assert page.locator("#learning").is_visible()
    assert page.locator("#wins-svg polyline.curve").count() == 3
    assert page.locator("#factors-table tbody tr").count() > 0


@pytest.mark.slow  # a Java start and a validation of 8 pages: a minute on 2 cores
@pytest.mark.skipif(shutil.which("java") is None or vnu_jar() is None,
                    reason="no Java or no Nu Html Checker (npm install vnu-jar; or set VNU_JAR)")
def test_pages_pass_the_nu_html_checker(pages, browser, tmp_path):
    """The page as written, and as the script leaves it drawn (its DOM serialized), are valid."""
    files = [str(p) for p in pages.values()]
    for name, path in pages.items():
        page = browser.new_page()
        page.goto(path.as_uri())
        drawn = tmp_path / f"{name}-drawn.html"
        drawn.write_text(page.content())
        files.append(str(drawn))
        page.close()
    result = subprocess.run(["java", "-jar", str(vnu_jar()), "--format", "json", "--also-check-svg", *files],
                            capture_output=True, text=True, timeout=1200)
    messages = json.loads(result.stderr or '{"messages": []}')["messages"]
    assert [(m["url"].rsplit("/", 1)[-1], m.get("lastLine"), m["message"]) for m in messages if m.get("type") == "error"] == []
