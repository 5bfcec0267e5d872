"""Benchmarks of gisynth (run from the repository root): ``python -m benchmarks.run``."""
