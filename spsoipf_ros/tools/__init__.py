"""Harnesses on top of the nodes: one closed-loop run and a fleet's, ``spsoipf-run``, bags
and their replay, run metrics and pictures, the parameter reference. Imports core, ros."""
