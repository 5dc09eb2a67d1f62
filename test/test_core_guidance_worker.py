"""The guidance worker process: the caller never waits, requests coalesce, failures and
deaths are survived, close joins; the navigator adopts its results when they come."""
import os
import signal
import threading
import time
from dataclasses import replace

import guidance_doubles
import numpy as np

from spsoipf_ros.core.base.types import RobotState, Tracks
from spsoipf_ros.core.guidance.map_field import MapField
from spsoipf_ros.core.guidance.replan import search
from spsoipf_ros.core.guidance.static_world import StaticWorld
from spsoipf_ros.core.method.config import PlannerConfig
from spsoipf_ros.core.pilot.navigator import Navigator
from spsoipf_ros.core.pilot.worker import NICENESS, GuidanceWorker, Request, Result
from spsoipf_ros.core.sim.scenario import load_scenario
from spsoipf_ros.core.sim.world import World

CFG = PlannerConfig()
WAIT = 30.0
"""Longest wait [s] of wall time for the worker (its process starts slowly on a loaded
machine); the loops end as soon as it answers."""


QUIET = replace(CFG, guidance_replan_period=600.0, blocked_timeout=600.0)
"""A navigator that replans only when asked, new goal or answer: no periodic replan, and no
recovery of a robot that never moves (these tests' robots stand still while their ticks'
clock runs ahead of the wall's; on a loaded machine a third of blocked_timeout passed
before the worker's first answer, and the recovery rightly asked for another)."""


def request(stamp, goal, world=None):
    return Request(stamp, np.zeros(2), np.array(goal, float), world, CFG)


def wait_for(worker, seconds=WAIT, now=None):
    t0 = time.monotonic()
    while time.monotonic() - t0 < seconds:
        done = worker.take(now, wait=0.05)
        if done is not None:
            return done
    return None


def test_a_slow_search_does_not_hold_the_caller_and_newer_requests_coalesce():
    worker = GuidanceWorker(guidance_doubles.slow_search)
    try:
        worker.submit(request(0.0, [1.0, 1.0]))       # once the process is up (queued till)
        assert wait_for(worker).request.goal.tolist() == [1.0, 1.0]
        for k in range(3):                    # the second is superseded by the third
            worker.submit(request(float(k), [5.0, k]))
        assert worker.take() is None and not worker.idle     # back before any finished
        first, last = wait_for(worker), wait_for(worker)
        assert first.request.goal.tolist() == [5.0, 0.0]
        assert last.request.goal.tolist() == [5.0, 2.0]
        assert last.seconds >= 0.6 and last.path[-1].tolist() == [5.0, 2.0]
        assert worker.idle
    finally:
        worker.close()


def test_a_result_counts_no_sooner_than_its_search_took_on_the_callers_clock():
    worker = GuidanceWorker(guidance_doubles.slow_search)
    try:
        worker.submit(request(10.0, [5.0, 0.0]))
        assert worker.wait_finished(WAIT)                 # the search is done
        assert worker.take(now=10.3) is None          # a run faster than real time
        assert not worker.idle                        # its answer is work in hand
        done = worker.take(now=10.7)
        assert done is not None and done.request.stamp == 10.0
    finally:
        worker.close()


def test_failed_search_is_logged_and_a_dead_worker_is_restarted(tmp_path):
    logged = []
    worker = GuidanceWorker(guidance_doubles.failing_search, log=logged.append)
    try:
        worker.submit(request(0.0, [1.0, 0.0]))
        done = wait_for(worker)
        assert done.path is None and 'no luck' in done.error
        assert any('no luck' in m for m in logged)
    finally:
        worker.close()
    logged = []
    worker = GuidanceWorker(guidance_doubles.dying_search, log=logged.append)
    try:
        worker.submit(request(0.0, [1.0, 0.0], str(tmp_path)))   # it dies on this one
        done = wait_for(worker)                       # restarted, handed it again
        assert done is not None and done.path[-1].tolist() == [1.0, 0.0]
        assert worker.restarts == 1 and any('exit code 3' in m for m in logged)
    finally:
        worker.close()
    assert not worker._proc.is_alive()
    assert worker.take() is None and worker.restarts == 1    # closed: not started again


def test_submit_never_waits_for_the_process_to_read_a_large_world():
    """A static world with a map is half a megabyte to pickle and push through the pipe;
    the process reads it only when the scheduler lets it. With the process stopped, a
    submit of ten megabytes returns at once (it once wrote the pipe itself and waited),
    and the search is done once the process runs again."""
    worker = GuidanceWorker(guidance_doubles.slow_search)
    try:
        assert worker.wait_ready(30.0)
        os.kill(worker._proc.pid, signal.SIGSTOP)
        big = np.zeros(1_250_000)                                   # 10 MB
        sent = threading.Thread(target=worker.submit, args=(request(0.0, [2.0, 1.0], big),))
        sent.start()
        sent.join(5.0)
        returned = not sent.is_alive()
        os.kill(worker._proc.pid, signal.SIGCONT)
        assert returned
        done = wait_for(worker)
        assert done is not None and done.path[-1].tolist() == [2.0, 1.0]
        assert done.request.world is big                 # the caller's own, not a copy
    finally:
        worker.close()


def test_a_map_sent_once_serves_the_requests_after_it():
    """The map's clearance field goes to the process with the first request that has it;
    the next requests with the same map carry a marker instead, and the search still
    gets the map; a new map goes whole."""
    first, second = (MapField(np.eye(40, dtype=bool) if k else np.ones((20, 20), bool), 0.1,
                              (0.0, 0.0)) for k in range(2))
    worker = GuidanceWorker(guidance_doubles.walls_search)
    try:
        for walls in (first, first, second):
            world = StaticWorld(np.zeros((0, 2)), np.zeros(0), walls.boxes, walls)
            worker.submit(request(0.0, [1.0, 1.0], world))
            done = wait_for(worker)
            assert done.path[0].tolist() == [walls.field.sum(), walls.resolution]
            assert done.request.world.walls is walls
    finally:
        worker.close()


def test_close_joins_the_process_even_mid_search():
    worker = GuidanceWorker(guidance_doubles.slow_search)
    worker.submit(request(0.0, [1.0, 0.0]))
    worker.close()
    assert not worker._proc.is_alive()


def test_navigator_ticks_without_waiting_and_adopts_the_path_when_it_comes():
    # a rock between robot and goal, so a search is needed; the double answers straight
    # after 0.6 s: the ticks meanwhile aim at the goal itself, then follow the path
    worker = GuidanceWorker(guidance_doubles.slow_search)
    nav = Navigator(QUIET, np.random.default_rng(0), worker)
    nav.set_goal([6.0, 0.0])
    rock = Tracks([[3.0, 0.0]], [0.5])
    try:
        state = RobotState(0.0, 0.0, 0.0)
        t, adopted, unguided = 0.0, None, 0
        t0 = time.monotonic()
        while time.monotonic() - t0 < WAIT and adopted is None:
            d = nav.tick(t, state, Tracks(), rock, period=0.1)
            assert d.mode == 'plan'
            if d.info['guided']:
                adopted = t
            else:
                unguided += 1
            t += 0.1
            time.sleep(0.05)
        assert adopted is not None and adopted >= 0.6          # not before it was done
        assert unguided >= 6                # planned on meanwhile, straight at the goal
        assert nav.guidance.path[-1].tolist() == [6.0, 0.0]
    finally:
        worker.close()


def asking_navigator():
    """(worker, navigator to (6, 0) with it, the stamps of the searches asked for, a rock
    on the way): the worker's searches take 0.6 s, the navigator is QUIET."""
    worker = GuidanceWorker(guidance_doubles.slow_search)
    asked, submit = [], worker.submit
    worker.submit = lambda r: (asked.append(r.stamp), submit(r))
    nav = Navigator(QUIET, np.random.default_rng(0), worker)
    nav.set_goal([6.0, 0.0])
    return worker, nav, asked, Tracks([[3.0, 0.0]], [0.5])


def test_the_first_search_is_asked_for_as_the_goal_comes_and_only_once():
    # plan_ahead hands the search over with the goal; the ticks meanwhile ask for no other
    # (none runs twice for one world) and take it up when it is done (QUIET: see there)
    worker, nav, asked, rock = asking_navigator()
    try:
        nav.plan_ahead(0.0, np.zeros(2), rock)
        assert asked == [0.0] and not worker.idle
        t, t0 = 0.1, time.monotonic()
        while time.monotonic() - t0 < WAIT and nav.guidance.path is None:
            nav.tick(t, RobotState(0.0, 0.0, 0.0), Tracks(), rock, period=0.1)
            t += 0.1
            time.sleep(0.05)
        assert nav.guidance.path is not None and nav.guidance.planned_at == 0.0
        assert asked == [0.0]
    finally:
        worker.close()


def test_a_search_done_but_not_yet_due_on_the_navigators_clock_is_not_asked_again():
    # the search finished in wall time, but its answer counts only from stamp + the time
    # it took on the navigator's clock: a tick before then finds the worker with nothing
    # to run, yet the answer is in hand; it was asked for a second time (QUIET: see there)
    worker, nav, asked, rock = asking_navigator()
    try:
        nav.plan_ahead(0.0, np.zeros(2), rock)
        assert worker.wait_finished(WAIT)
        nav.tick(0.1, RobotState(0.0, 0.0, 0.0), Tracks(), rock, period=0.1)
        assert asked == [0.0] and nav.guidance.path is None
        nav.tick(30.0, RobotState(0.0, 0.0, 0.0), Tracks(), rock, period=0.1)
        assert nav.guidance.path is not None and nav.guidance.planned_at == 0.0
        assert asked == [0.0]
    finally:
        worker.close()


def test_a_worker_process_ignores_ctrl_c_and_ends_when_closed():
    # Ctrl-C in a terminal reaches the whole process group: the worker leaves it to its
    # node (it printed a KeyboardInterrupt traceback and died); close() still ends it
    worker = GuidanceWorker(guidance_doubles.slow_search)
    try:
        assert worker.wait_ready(WAIT)
        os.kill(worker._proc.pid, signal.SIGINT)
        worker.submit(request(0.0, [1.0, 2.0]))
        done = wait_for(worker)
        assert done is not None and done.path[-1].tolist() == [1.0, 2.0]
        assert worker.restarts == 0 and worker._proc.is_alive()
    finally:
        worker.close()
    assert not worker._proc.is_alive() and worker._proc.exitcode == 0


def test_plan_ahead_does_nothing_without_a_goal_or_a_worker():
    nav = Navigator(CFG, np.random.default_rng(0))             # inline: the tick's own
    nav.set_goal([6.0, 0.0])
    nav.plan_ahead(0.0, np.zeros(2), Tracks())
    assert nav.guidance.path is None and nav.asked is None
    worker = GuidanceWorker(guidance_doubles.slow_search)
    try:
        nav = Navigator(CFG, np.random.default_rng(0), worker)
        nav.plan_ahead(0.0, np.zeros(2), Tracks())
        assert nav.asked is None and worker.idle
    finally:
        worker.close()


class LateWorker:
    """A worker whose searches (the real one, run at once) come back only from navigator
    time ``late`` [s] on: a worker process still starting when the goal came."""

    failed, idle = False, True

    def __init__(self, late):
        self.late, self.done = late, None

    def submit(self, request):
        path, field, _ = search(request.cfg, request.position, request.goal, request.world)
        self.done = Result(request, path, field, 0.0)

    def take(self, now=None, wait=0.0):
        done, ready = self.done, now is not None and now >= self.late
        if ready:
            self.done = None
        return done if ready else None


def test_a_first_route_that_comes_late_does_not_count_as_lost_progress(scenario_dir):
    """Without guidance the robot creeps up the dead end towards the goal behind it (the
    straight line shrinks); the route round, come 10 s later, is 13 m long: progress is
    measured along it from there, not against the straight line, so the robot is not
    declared blocked while it drives out and round (it was, at 26 s)."""
    scn = load_scenario(scenario_dir / 'dead_end.yaml')
    spec = scn.robots[0]
    cfg = CFG.with_values(robot_radius=spec.radius, goal_tolerance=spec.goal_tolerance)
    nav = Navigator(cfg, np.random.default_rng(0), LateWorker(late=10.0))
    nav.set_goal(spec.goal)
    world, walls = World(scn), MapField.from_grid_map(scn.map)
    statuses = set()
    while world.status == 'running':
        b = world.bodies[0]
        d = nav.tick(world.t, RobotState(b.x, b.y, b.yaw, b.v, b.w), Tracks(), Tracks(),
                     walls, 0.1, 0.1)
        statuses.add(d.status)
        if d.status != 'navigating':
            break
        world.advance_all([d.command], 0.1)
    assert 'blocked' not in statuses and world.status == 'success'


def test_the_worker_says_when_it_is_up_and_warm_runs_below_the_tick_and_serves_after():
    worker = GuidanceWorker(guidance_doubles.slow_search)
    try:
        assert worker.wait_ready(30.0)
        own = os.getpriority(os.PRIO_PROCESS, 0)              # the worker yields the CPU
        assert os.getpriority(os.PRIO_PROCESS, worker._proc.pid) == min(own + NICENESS, 19)
        worker.submit(request(0.0, [1.0, 2.0]))
        done = wait_for(worker)
        assert done is not None and done.path[-1].tolist() == [1.0, 2.0]
    finally:
        worker.close()
