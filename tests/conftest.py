"""Shared fixtures: paths of the shipped specs and tiny specs written like the theory."""

from __future__ import annotations

import os
from pathlib import Path

import pytest
from hypothesis import HealthCheck, settings

# No property test is failed for being slow on a busy machine (issue 26): no deadline per example
# and no health check on the speed of the draws, in every profile. CI (CI=true) also replays the
# same examples on every run, so a red CI is always the change's and never a new draw's; elsewhere
# each run explores new examples.
settings.register_profile("load-proof", deadline=None, suppress_health_check=[HealthCheck.too_slow])
settings.register_profile("ci", parent=settings.get_profile("load-proof"), derandomize=True)
settings.load_profile("ci" if os.environ.get("CI") else "load-proof")

# The limit of a wait on a subprocess or a socket: a guard against a hang, never a speed check (a
# command that takes 2 s on a quiet machine takes 20 times that with both cores busy).
HANG_SECONDS = 900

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
