"""Guidance off the control path: the static world (discs standing, the map's cells and its
distance field), the shortest route through it and its cost-to-go, and when to replan.
Imports core.base and core.method."""
