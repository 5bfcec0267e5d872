"""Shared fixtures: paths of the shipped specs and tiny specs written like the theory."""

from __future__ import annotations

import os
from pathlib import Path

import pytest
from hypothesis import settings

# CI (CI=true) replays the same examples on every run, so a red CI is always the change's and
# never a new draw's; elsewhere each run explores new examples.
settings.register_profile("ci", derandomize=True)
if os.environ.get("CI"):
    settings.load_profile("ci")

ROOT = Path(__file__).resolve().parent.parent
DATA = Path(__file__).resolve().parent / "data"
DOOR_SPECS = ROOT / "specs" / "door_robot"


@pytest.fixture
def opposite_spec() -> Path:
    return DOOR_SPECS / "opposite.yaml"


@pytest.fixture
def two_rooms_text() -> str:
    """Agent toggles between rooms 1 and 2; the environment flips x/y; task: reach room 2."""
    return (DATA / "two_rooms.yaml").read_text()
