"""Every shipped spec the symbolic backend supports: the same verdicts and ranks as explicit;
every other one is refused with a located one-line error, never solved halfway."""

from __future__ import annotations

from pathlib import Path

import pytest
from agreement import verdicts
from conftest import ROOT

from gisynth.errors import CompileError
from gisynth.spec.load import load_spec
from gisynth.symbolic.choice import unsupported
from gisynth.symbolic.game import compile_symbolic

SPECS = sorted(p for p in (ROOT / "specs").rglob("*.yaml") if "sweeps" not in p.parts)
LARGE = {"tulip_gridworld_40.yaml"}   # 3.8 M states and 951,600 starts: counts only, slow


@pytest.mark.parametrize("path", [p for p in SPECS if p.name not in LARGE], ids=lambda p: p.name)
def test_shipped_spec(path: Path) -> None:
    spec = load_spec(path)
    if unsupported(spec) is not None:
        with pytest.raises(CompileError, match=r"the symbolic backend does not"):
            compile_symbolic(spec)
        return
    explicit, symbolic = verdicts(spec)
    assert symbolic == explicit


@pytest.mark.slow
def test_large_shipped_spec_counts() -> None:
    from gisynth import pipeline
    from gisynth.symbolic.solution import solve_symbolic

    spec = load_spec(ROOT / "specs" / "gallery" / "tulip_gridworld_40.yaml")
    symbolic, explicit = solve_symbolic(spec), pipeline.solve_spec(spec)
    assert symbolic.states == explicit.game.n_states
    assert symbolic.n_winning_initial == int(explicit.initial_states.winning.sum())
    assert symbolic.max_rank == explicit.region.max_rank
