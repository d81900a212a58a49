"""Benchmarks of the stages (mapper, planner, robot actions) that `tools/bench.py` runs.

They live here, above the stages they time, so that `mapping`, `planning` and `robot` import
nothing from later stages: no stage imports this package.
"""
