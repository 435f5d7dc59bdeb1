"""Benchmark commands (``armplan bench ...``): each prints a table and can write JSON."""

from .fk import FKBenchConfig, run_fk_benchmark
from .ik import IKBenchConfig, run_ik_benchmark

__all__ = ["FKBenchConfig", "IKBenchConfig", "run_fk_benchmark", "run_ik_benchmark"]
