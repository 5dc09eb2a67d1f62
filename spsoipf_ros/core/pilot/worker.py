"""Guidance searches off the control path, in a worker process.

A thread would share the interpreter lock with the control tick: measured on these
machines (docs/benchmark.md), a search running in a thread beside the tick took its p99
from 7 to 10.5 ms and its worst from 7 to 38 ms. A process does not: the tick hands it
the static world and goes on; a reader thread (blocked in the pipe, so without the lock)
takes the result when it comes.

Requests coalesce: while a search runs, a newer request replaces the one queued. A search
that raises is reported as no path, with the error logged; a process that dies is started
again on the next request and logged; :meth:`GuidanceWorker.close` stops and joins it.
"""
import multiprocessing
import os
import queue
import signal
import threading
import time
from dataclasses import dataclass, replace

import numpy as np

from ..guidance.replan import search as guidance_search
from ..method.config import PlannerConfig
from .warm import warm_up


@dataclass
class Request:
    """One search: for ``goal`` (2,) from ``position`` (2,) [m] through ``world``
    (core.guidance.static_world.StaticWorld) with ``cfg`` (PlannerConfig), asked at ``stamp`` [s]
    (the navigator's clock)."""

    stamp: float
    position: np.ndarray
    goal: np.ndarray
    world: object
    cfg: object


@dataclass
class Result:
    """A finished search: its request (None as the process sends it back: the caller
    fills in its own), (path (P, 2) or None, field or None), the wall time it took [s]
    and the error it raised ('' if none)."""

    request: Request
    path: object
    field: object
    seconds: float
    error: str = ''


READY = 'ready'
"""What the worker process says once it is warm, before it serves requests."""
SAME_WALLS = 'the walls of the request before'
"""What a request's world carries to the process instead of a map
(core.guidance.map_field.MapField) it was sent the last time (a map's clearance field is half a
megabyte or more: pickled and pushed through the pipe on every replan, it slowed the ticks around
it)."""
LAUNCH_WAIT = 30.0
"""Longest wait [s] on close for a process still starting (the fork server's first start
imports the core: a second on an idle machine, several on a loaded one; given up on
sooner, the process started after close and was never joined)."""
REAP_TIMEOUT = 5.0
"""Longest wait [s], in the reader thread, for a process whose pipe closed to be reaped."""
_QUIT = object()
"""What ends a writer thread without a word to its process (which died)."""
NICENESS = 10
"""How far below the node's the worker process's scheduling priority is (``os.nice``):
where busy processes outnumber the cores, the control tick runs before the search."""


def _serve(conn, search):
    """The worker process: ignore Ctrl-C (a terminal sends it to the whole process group:
    the node ends the worker through :meth:`GuidanceWorker.close`), lower its priority,
    warm up, say READY, then search each request received until None or the pipe
    closes."""
    signal.signal(signal.SIGINT, signal.SIG_IGN)
    try:
        os.nice(NICENESS)
    except (AttributeError, OSError):    # pragma: no cover - no nice here: as it is
        pass
    warm_up(PlannerConfig())    # the kernels a search calls (sight lines, the map's
    conn.send(READY)            # clearance): their first call in a process costs ~0.4 s
    walls = None
    while True:
        try:
            request = conn.recv()
        except (EOFError, OSError):
            return
        if request is None:
            return
        if isinstance(getattr(request.world, 'walls', None), str):      # SAME_WALLS
            request = replace(request, world=replace(request.world, walls=walls))
        walls = getattr(request.world, 'walls', None)
        t0 = time.perf_counter()
        try:
            path, field, _ = search(request.cfg, request.position, request.goal, request.world)
            error = ''
        except Exception as exc:          # a bad search is a result, not the worker's end
            path, field, error = None, None, f'{type(exc).__name__}: {exc}'
        conn.send(Result(None, path, field, time.perf_counter() - t0, error))  # not the
        # request back: the caller holds it (its world with a map is half a megabyte)


class GuidanceWorker:
    """A process running guidance searches. search: the function run there,
    (cfg, position, goal, world) -> (path, field, cells), picklable by reference
    (core.guidance.replan.search; a test double in tests); log: called with a message when a
    search fails or the process had to be restarted."""

    def __init__(self, search=guidance_search, log=print):
        self._search, self._log = search, log
        self._cond = threading.Condition()
        self._busy = self._queued = self._done = self._proc = self._conn = None
        self._outbox = None             # what the writer thread is to send the process
        self._ended = None              # the pipe the reader found closed at its far end
        self._walls_sent = None         # the map the process has (from the last request)
        self.restarts = 0
        self._closed = self._launching = self._ready = False
        self.failed = False             # the process could not start: search inline
        self._launch()

    def _launch(self):
        """With the lock held (or from the constructor): start the process from a thread,
        so that no caller waits for it (the first start of the fork server, which imports
        the core, takes about a second); requests wait queued meanwhile."""
        self._launching = True
        threading.Thread(target=self._start, daemon=True).start()

    def _start(self):
        """Start the process (forked from a fork server that was started fresh with the
        core imported, so no process with DDS threads is forked and a second worker starts
        in milliseconds), then hand it what is queued."""
        ctx = multiprocessing.get_context('forkserver')
        ctx.set_forkserver_preload(['spsoipf_ros.core.guidance.replan'])
        conn, child = ctx.Pipe()
        proc = ctx.Process(target=_serve, args=(child, self._search), daemon=True,
                           name='spsoipf-guidance')
        try:
            proc.start()
        except Exception as exc:             # e.g. a __main__ that cannot be re-imported
            self._log(f'guidance worker could not start ({type(exc).__name__}: {exc}); '
                      'the guidance searches inline')
            with self._cond:
                self.failed, self._launching = True, False
                self._cond.notify_all()
            return
        child.close()
        outbox = queue.SimpleQueue()
        threading.Thread(target=self._read, args=(conn, proc), daemon=True).start()
        threading.Thread(target=self._write, args=(conn, outbox), daemon=True).start()
        with self._cond:
            self._proc, self._conn, self._outbox, self._launching = proc, conn, outbox, False
            self._walls_sent = None                          # a new process has none
            if self._closed:
                outbox.put(None)
            elif self._queued is not None:
                self._send(self._queued)
            self._cond.notify_all()

    def _read(self, conn, proc):
        """The reader thread of one process: takes its results; when its pipe closes (the
        process ended or died), reaps it, so that its exit code is known (see _alive)."""
        while True:
            try:
                result = conn.recv()
            except (EOFError, OSError):    # closed, or the process died: see _alive
                proc.join(REAP_TIMEOUT)
                with self._cond:
                    self._ended = conn
                return
            if result == READY:
                with self._cond:
                    self._ready = True
                    self._cond.notify_all()
                continue
            if result.error:
                self._log(f'guidance search failed: {result.error}')
            with self._cond:
                result.request = self._busy        # the one request the process had
                self._done, self._busy = result, None
                if self._queued is not None:
                    self._send(self._queued)
                self._cond.notify_all()

    def _write(self, conn, outbox):
        """The writer thread of one process: sends it what :meth:`_send` and
        :meth:`close` queue (pickling a static world with a map's clearance field and
        pushing half a megabyte through the pipe while the process reads it took 1-3 ms:
        never in the tick); ends with None sent, or _QUIT."""
        while True:
            item = outbox.get()
            if item is _QUIT:
                return
            try:
                conn.send(item)
            except (OSError, ValueError):
                return                     # the process died: see _alive
            if item is None:
                return

    def _send(self, request):
        """With the lock held: hand ``request`` to the process (through the writer), its
        world's map as SAME_WALLS if the process has it already."""
        self._busy, self._queued = request, None
        walls = getattr(request.world, 'walls', None)
        if walls is not None and walls is self._walls_sent:
            request = replace(request, world=replace(request.world, walls=SAME_WALLS))
        self._walls_sent = walls
        self._outbox.put(request)

    def _alive(self):
        """With the lock held: restart a process that died (its pipe's far end closed, as
        the reader found: asking the process itself costs the tick about 0.1 ms through
        the fork server's sentinel), handing its work back to the new one (queued until
        it is up)."""
        if self._launching or self.failed or self._closed or self._ended is not self._conn:
            return
        self.restarts += 1
        self._log(f'guidance worker died (exit code {self._proc.exitcode}); restarted')
        self._outbox.put(_QUIT)
        self._conn.close()
        lost, self._busy = self._busy, None
        self._queued = self._queued or lost
        self._launch()

    def wait_ready(self, timeout):
        """Wait up to ``timeout`` [s] until the process is up and warm (its first search
        then takes what a search takes); True if it is, False if not yet or it failed."""
        with self._cond:
            self._cond.wait_for(lambda: self._ready or self.failed, timeout)
            return self._ready

    @property
    def idle(self):
        """True when no search runs, none waits to run and no finished one waits to be
        taken (a result not yet visible on the caller's clock, see :meth:`take`, is work
        in hand: asking again for the same would search twice)."""
        with self._cond:
            return self._busy is None and self._queued is None and self._done is None

    def wait_finished(self, timeout):
        """Wait up to ``timeout`` [s] of wall time until a finished Result waits to be
        taken, without taking it; True if one does."""
        with self._cond:
            return self._cond.wait_for(lambda: self._done is not None, timeout)

    def submit(self, request):
        """Search ``request`` (a Request) as soon as the process is free; a request still
        queued is replaced."""
        with self._cond:
            if self._closed:
                raise RuntimeError('guidance worker: closed')
            self._alive()
            if self._busy is None and not self._launching:
                self._send(request)
            else:
                self._queued = request

    def take(self, now=None, wait=0.0):
        """The newest finished Result, once (None if none): waiting for one up to ``wait``
        [s]; with ``now`` [s], only once now has reached its request's stamp plus the time
        the search took (so a run faster than real time sees it no sooner than a robot
        would)."""
        with self._cond:
            self._alive()
            if self._done is None and wait > 0:
                self._cond.wait_for(lambda: self._done is not None, wait)
            done = self._done
            if done is None or (now is not None
                                and now < done.request.stamp + done.seconds):
                return None
            self._done = None
            return done

    def close(self, timeout=2.0):
        """Stop the process and join it (terminated if it does not stop in ``timeout``
        [s]); one still starting is waited for up to LAUNCH_WAIT first."""
        with self._cond:
            if self._closed:
                return
            self._closed = True
            if self._launching:               # let the start finish, then stop it
                self._cond.wait_for(lambda: not self._launching, LAUNCH_WAIT)
            proc = self._proc
            if self._outbox is not None:
                self._outbox.put(None)
        if proc is None:
            return
        proc.join(timeout)
        if proc.is_alive():
            proc.terminate()
            proc.join(timeout)
        self._conn.close()
