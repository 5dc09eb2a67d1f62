"""The paper's method: the improved potential field (potentials), the predictive influence
distance (influence), the objective as named, weighted cost terms over a batch of particles
(costs), the smoothed particle swarm (swarm), the braking check (braking) and one planning
step (planner), configured by config. Imports core.base only."""
