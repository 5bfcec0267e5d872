"""Experiments at scale: ``gisynth sweep`` crosses specs and axes into learning sessions.

plan (YAML -> ``Plan``) -> cells (one session each; run as ``gisynth learn`` runs it) -> engines
(local processes or Dask) -> resume (the output folder) -> results (CSV, Parquet) and summary.
``run_sweep`` composes them.
"""

from gisynth.sweep.engines import DaskEngine, LocalEngine, SweepError
from gisynth.sweep.plan import Plan, load_plan
from gisynth.sweep.run import SweepOutcome, plan_cells, run_sweep

__all__ = ["DaskEngine", "LocalEngine", "Plan", "SweepError", "SweepOutcome", "load_plan", "plan_cells", "run_sweep"]
