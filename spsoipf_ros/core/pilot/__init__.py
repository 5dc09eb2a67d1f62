"""The control loop across ticks: the navigator (goal, progress, recovery, guidance through
a worker process), fleet intents, and the kernels' warm-up. Imports the core packages below
it (base, method, guidance, perception)."""
