"""The benchmark on top of everything: planners (parameter files of the one node) x
scenarios x seeds, its report and figures, the scenario families, and the timing benches.
Imports core, ros and tools."""
