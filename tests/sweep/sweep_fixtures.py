"""Sweep fixtures (imported by the tests here: a conftest.py would shadow tests/conftest.py): a plan
over the door game written next to a copy of its spec."""

from __future__ import annotations

import shutil
from pathlib import Path

import pytest
import yaml

from gisynth.sweep.engines import LocalEngine
from gisynth.sweep.run import run_sweep

OPPOSITE = Path(__file__).resolve().parents[2] / "specs" / "door_robot" / "opposite.yaml"


def plan_writer(folder: Path):
    """``write(name, **axes)`` writes a plan over the door game into ``folder`` (opposite.yaml beside it)."""
    shutil.copy(OPPOSITE, folder / "opposite.yaml")

    def write(name: str = "plan.yaml", **axes) -> Path:
        path = folder / name
        path.write_text(yaml.safe_dump({"specs": "opposite.yaml", **axes}, sort_keys=False))
        return path

    return write


@pytest.fixture
def door_plan(tmp_path):
    """``door_plan(**axes)`` writes plan.yaml over the door game (opposite.yaml beside it)."""
    return plan_writer(tmp_path)


_REFERENCES: dict[str, str] = {}


def uninterrupted_csv(plan: Path, folder: Path) -> str:
    """The results.csv of an uninterrupted run in this process (run once per plan file and text)."""
    key = f"{plan}\n{plan.read_text()}"
    if key not in _REFERENCES:
        run_sweep(plan, folder, LocalEngine(1))
        _REFERENCES[key] = (folder / "results.csv").read_text()
    return _REFERENCES[key]


@pytest.fixture(scope="session")
def reference_csv():
    """``reference_csv(plan, folder)``: what an uninterrupted in-process run writes."""
    return uninterrupted_csv
