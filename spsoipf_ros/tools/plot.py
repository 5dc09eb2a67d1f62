"""Figures in the manner of the paper's: obstacles, the tubes swept by moving obstacles,
each planner's path, start and goal."""
import csv

import matplotlib

matplotlib.use('Agg')
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
from matplotlib.patches import Circle, Rectangle  # noqa: E402

from spsoipf_ros.core.sim.scenario import obstacle_positions  # noqa: E402


def save(fig, path, dpi=110):
    """Write ``fig`` to ``path`` laid out tight, and close it."""
    fig.tight_layout()
    fig.savefig(path, dpi=dpi)
    plt.close(fig)


def read_trajectory(path):
    """Trajectory CSV -> (T, 6) array t, x, y, yaw, v, w."""
    with open(path) as f:
        rows = [[float(r[k]) for k in ('t', 'x', 'y', 'yaw', 'v', 'w')]
                for r in csv.DictReader(f)]
    return np.array(rows).reshape(-1, 6)


def plot_runs(scenario, trajectories, path, title=None):
    """Draw ``trajectories`` ({label: (T, 6) array}) over ``scenario`` into ``path``."""
    fig, ax = plt.subplots(figsize=(7, 6))
    t_end = max([float(tr[-1, 0]) for tr in trajectories.values()] + [1.0])
    times = np.linspace(0.0, t_end, 200)
    for o in scenario.obstacles:
        if o.moving:
            track = np.array([obstacle_positions([o], t)[0] for t in times])
            for c in track[::4]:                  # the tube the disc sweeps during the run
                ax.add_patch(Circle(c, o.radius, color='tab:red', alpha=0.04, lw=0))
            ax.plot(track[:, 0], track[:, 1], color='tab:red', alpha=0.4, lw=0.8)
            ax.add_patch(Circle(track[0], o.radius, fill=False, color='tab:red', ls='--'))
        else:
            ax.add_patch(Circle(o.center, o.radius, color='0.35'))
    if scenario.map is not None:
        for x0, y0, x1, y1 in scenario.map.cell_boxes():
            ax.add_patch(Rectangle((x0, y0), x1 - x0, y1 - y0, color='0.2'))
    for label, tr in trajectories.items():
        if len(tr):
            ax.plot(tr[:, 1], tr[:, 2], label=label, linewidth=1.5)
    for i, r in enumerate(scenario.robots):
        ax.plot(*r.start[:2], 'go', label='start' if not i else None)
        ax.add_patch(Circle(r.goal, r.goal_tolerance, color='tab:green', alpha=0.3))
        ax.plot(*r.goal, 'g*', markersize=12 if len(scenario.robots) < 5 else 7,
                label='goal' if not i else None)
    ax.set_aspect('equal')
    ax.autoscale_view()
    ax.set_xlabel('x [m]')
    ax.set_ylabel('y [m]')
    ax.set_title(title or scenario.name)
    ax.legend(loc='best', fontsize=8)
    ax.grid(alpha=0.3)
    save(fig, path)
