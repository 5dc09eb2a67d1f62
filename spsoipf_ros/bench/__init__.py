"""Benchmarks: the step timer and the closed-loop suite."""
