"""A run as a GIF: the robot and its heading, the obstacles and the tubes they sweep, the
scan's returns and the laser tracks where there are, the swarm's rollout ends, the
predicted path, the guidance path and the goal.

:class:`Views` keeps what the planner published during a run (subscribed on the run's
harness node); :func:`animate` draws it over the world's true trajectory, with matplotlib
and pillow.
"""
import bisect

import matplotlib

matplotlib.use('Agg')
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
from matplotlib.animation import FuncAnimation, PillowWriter  # noqa: E402
from matplotlib.patches import Circle, Rectangle  # noqa: E402
from nav_msgs.msg import Path  # noqa: E402
from sensor_msgs.msg import LaserScan  # noqa: E402
from visualization_msgs.msg import MarkerArray  # noqa: E402

from spsoipf_ros.core.sim.scenario import obstacle_positions  # noqa: E402
from spsoipf_ros.ros import convert  # noqa: E402

FRAME_PERIOD = 0.2
"""Simulated time [s] between two frames (5 frames a simulated second)."""


class Views:
    """What the planner showed, by simulated time [s] (the node's clock): ``plan``,
    ``guidance`` (P, 2) paths, ``swarm`` (N, 2) rollout ends, ``tracks``
    {id: (centre, radius, velocity)}, ``scan`` core.perception.laser.Scan; each a sorted list of
    (time, value)."""

    def __init__(self, node):
        self.node = node
        self.plan, self.guidance, self.swarm, self.tracks, self.scan = [], [], [], [], []
        prefix = 'spsoipf_planner/'
        node.create_subscription(Path, prefix + 'plan', self._keep(self.plan, _points), 10)
        node.create_subscription(Path, prefix + 'guidance',
                                 self._keep(self.guidance, _points), 10)
        node.create_subscription(MarkerArray, prefix + 'swarm', self._keep(
            self.swarm, lambda m: np.array([[p.x, p.y] for p in m.markers[0].points])
            if m.markers else np.zeros((0, 2))), 10)
        node.create_subscription(MarkerArray, prefix + 'tracks',
                                 self._keep(self.tracks, convert.tracks_from_markers), 10)
        node.create_subscription(LaserScan, 'scan',
                                 self._keep(self.scan, convert.scan_from_message), 10)

    def _keep(self, into, convert_message):
        def keep(msg):
            into.append((self.node.get_clock().now().nanoseconds * 1e-9,
                         convert_message(msg)))
        return keep


class Recording:
    """A ``record`` hook for tools.run_scenario.run that keeps the run's :class:`Views`
    (``views``), and :meth:`write` to animate the run afterwards."""

    def __init__(self):
        self.views = None

    def __call__(self, node):
        self.views = Views(node)

    def write(self, scenario, trajectory_file, path):
        """The GIF of the run whose trajectory CSV is ``trajectory_file``; returns the
        number of frames."""
        from spsoipf_ros.tools.plot import read_trajectory
        return animate(scenario, read_trajectory(trajectory_file), self.views, path)


def _points(msg):
    return np.array([[p.pose.position.x, p.pose.position.y] for p in msg.poses]
                    ).reshape(-1, 2)


def _latest(series, t):
    """The newest value of a (time, value) list at or before t, or None."""
    i = bisect.bisect_right([s[0] for s in series], t + 1e-9) - 1
    return series[i][1] if i >= 0 else None


def frame_times(traj, period=FRAME_PERIOD):
    """Simulated times [s] of the frames of a run whose rows are traj (T, 6)."""
    return np.arange(0.0, float(traj[-1, 0]) + 1e-9, period)


def animate(scenario, traj, views, path, period=FRAME_PERIOD, fps=10):
    """Write the GIF of a run: scenario (core.sim.scenario.Scenario), traj (T, 6) the world's
    rows t, x, y, yaw, v, w, views (:class:`Views`, or None for the trajectory alone),
    into ``path``; one frame every ``period`` of simulated time, shown at ``fps``.
    Returns the number of frames."""
    times = frame_times(traj, period)
    fig, ax = plt.subplots(figsize=(7, 5.5))
    xs = np.concatenate([traj[:, 1], [scenario.goal[0]]])
    ys = np.concatenate([traj[:, 2], [scenario.goal[1]]])
    for o in scenario.obstacles:
        c = np.array([obstacle_positions([o], t)[0] for t in times])
        xs, ys = np.concatenate([xs, c[:, 0]]), np.concatenate([ys, c[:, 1]])
        if o.moving:
            ax.plot(c[:, 0], c[:, 1], color='tab:red', alpha=0.25, lw=0.8)
    if scenario.map is not None:
        for x0, y0, x1, y1 in scenario.map.cell_boxes():
            ax.add_patch(Rectangle((x0, y0), x1 - x0, y1 - y0, color='0.25'))
            xs, ys = np.append(xs, [x0, x1]), np.append(ys, [y0, y1])
    pad = 1.0
    ax.set_xlim(xs.min() - pad, xs.max() + pad)
    ax.set_ylim(ys.min() - pad, ys.max() + pad)
    ax.set_aspect('equal')
    ax.grid(alpha=0.3)
    ax.add_patch(Circle(scenario.goal, scenario.goal_tolerance, color='tab:green', alpha=0.3))
    ax.plot(*scenario.goal, 'g*', markersize=12)
    discs = [ax.add_patch(Circle((0, 0), o.radius, color='tab:red' if o.moving else '0.4',
                                 alpha=0.7)) for o in scenario.obstacles]
    robot = ax.add_patch(Circle((0, 0), scenario.robot_radius, color='tab:blue', alpha=0.8))
    heading, = ax.plot([], [], color='white', lw=2)
    trail, = ax.plot([], [], color='tab:blue', lw=1)
    scan_pts, = ax.plot([], [], '.', color='tab:orange', ms=2)
    swarm_pts, = ax.plot([], [], '.', color='tab:purple', ms=3, alpha=0.6)
    plan_line, = ax.plot([], [], color='tab:blue', lw=2, alpha=0.6)
    guide_line, = ax.plot([], [], '--', color='tab:green', lw=1)
    track_pts, = ax.plot([], [], 'x', color='black', ms=6)
    title = ax.set_title('')

    def draw(t):
        i = min(bisect.bisect_right(traj[:, 0], t + 1e-9), len(traj)) - 1
        x, y, yaw = traj[max(i, 0), 1:4]
        robot.center = (x, y)
        heading.set_data([x, x + scenario.robot_radius * np.cos(yaw)],
                         [y, y + scenario.robot_radius * np.sin(yaw)])
        trail.set_data(traj[:i + 1, 1], traj[:i + 1, 2])
        for disc, c in zip(discs, obstacle_positions(scenario.obstacles, t)):
            disc.center = tuple(c)
        for line, series in ((plan_line, views and views.plan),
                             (guide_line, views and views.guidance),
                             (swarm_pts, views and views.swarm)):
            pts = _latest(series, t) if series else None
            line.set_data(*(pts.T if pts is not None and len(pts) else ([], [])))
        tracks = _latest(views.tracks, t) if views and views.tracks else None
        c = np.array([v[0] for v in tracks.values()]).reshape(-1, 2) if tracks else \
            np.zeros((0, 2))
        track_pts.set_data(c[:, 0], c[:, 1])
        scan = _latest(views.scan, t) if views and views.scan else None
        if scan is not None:
            j = min(bisect.bisect_right(traj[:, 0], scan.stamp + 1e-9), len(traj)) - 1
            pts, _ = scan.points(traj[max(j, 0), 1:4])
            scan_pts.set_data(pts[:, 0], pts[:, 1])
        title.set_text(f'{scenario.name}  t = {t:5.1f} s  v = {traj[max(i, 0), 4]:.2f} m/s')
        return ()

    anim = FuncAnimation(fig, draw, frames=times, blit=False)
    anim.save(path, writer=PillowWriter(fps=fps))
    plt.close(fig)
    return len(times)
