"""Supervision of ``moorlab serve``'s worker processes: reap, restart with backoff, report.

The serve process runs the API and a :class:`WorkerSupervisor`; its thread polls the worker
processes (``Popen.poll`` reaps a dead one, so none stays a zombie), logs each exit and starts a
replacement after a backoff that doubles while workers keep dying young (1 s up to 30 s) and
resets once one has lived a minute. The API reads the live count from the same object
(``/readyz``: the API and the supervisor share the serve process). Workers notice a dead parent
themselves (:func:`watch_parent`), so a SIGKILL of serve leaves no worker behind.
"""

from __future__ import annotations

import contextlib
import ctypes
import logging
import os
import signal
import subprocess
import sys
import threading
import time
from collections.abc import Callable
from dataclasses import dataclass, field

log = logging.getLogger("moorlab.cli.supervisor")

BACKOFF_FIRST_S = 1.0
BACKOFF_MAX_S = 30.0
HEALTHY_AFTER_S = 60.0
POLL_S = 0.25
PR_SET_PDEATHSIG = 1


@dataclass
class _Slot:
    proc: subprocess.Popen[bytes] | None
    started: float = field(default_factory=time.monotonic)
    backoff_s: float = BACKOFF_FIRST_S
    restart_at: float | None = None
    restarts: int = 0


class WorkerSupervisor:
    """Keep ``n`` processes from ``start()`` alive until :meth:`stop`."""

    def __init__(self, start: Callable[[], subprocess.Popen[bytes]], n: int) -> None:
        self._start = start
        self._lock = threading.Lock()
        self._slots = [_Slot(start()) for _ in range(n)]
        self._stop = threading.Event()
        self._thread = threading.Thread(target=self._run, name="worker-supervisor", daemon=True)
        self.expected = n

    def begin(self) -> None:
        self._thread.start()

    def live(self) -> int:
        """Workers running now."""
        with self._lock:
            return sum(1 for s in self._slots if s.proc is not None and s.proc.poll() is None)

    def pids(self) -> list[int]:
        with self._lock:
            return [s.proc.pid for s in self._slots if s.proc is not None]

    def restarts(self) -> int:
        with self._lock:
            return sum(s.restarts for s in self._slots)

    def _run(self) -> None:
        while not self._stop.wait(POLL_S):
            with self._lock:
                for i, slot in enumerate(self._slots):
                    self._check(i, slot)

    def _check(self, i: int, slot: _Slot) -> None:
        now = time.monotonic()
        if slot.proc is not None:
            code = slot.proc.poll()
            if code is None:
                if now - slot.started > HEALTHY_AFTER_S:
                    slot.backoff_s = BACKOFF_FIRST_S
                return
            lived = now - slot.started
            if lived > HEALTHY_AFTER_S:
                slot.backoff_s = BACKOFF_FIRST_S
            log.warning(
                "worker %d (pid %d) exited with %s after %.1f s; restarting in %.0f s",
                i,
                slot.proc.pid,
                _exit_text(code),
                lived,
                slot.backoff_s,
            )
            slot.proc = None
            slot.restart_at = now + slot.backoff_s
            slot.backoff_s = min(BACKOFF_MAX_S, slot.backoff_s * 2)
            return
        if slot.restart_at is not None and now >= slot.restart_at and not self._stop.is_set():
            slot.proc = self._start()
            slot.started = now
            slot.restart_at = None
            slot.restarts += 1
            log.info("worker %d restarted (pid %d)", i, slot.proc.pid)

    def stop(self) -> list[subprocess.Popen[bytes]]:
        """Stop supervising; the processes still running (for the caller to stop)."""
        self._stop.set()
        if self._thread.is_alive():
            self._thread.join(timeout=5)
        with self._lock:
            return [s.proc for s in self._slots if s.proc is not None]


def _exit_text(code: int) -> str:
    if code < 0:
        with contextlib.suppress(ValueError):
            return f"signal {signal.Signals(-code).name}"
    return f"code {code}"


def watch_parent(poll_s: float = 1.0) -> None:
    """Stop this process (SIGTERM to itself, so it shuts down in order) when its parent dies.

    Linux: ``PR_SET_PDEATHSIG`` delivers SIGTERM at once; everywhere, a daemon thread also
    polls ``getppid()`` (a re-parented process has another parent), which covers the
    death-signal's limits (it follows the parent *thread*)."""
    parent = os.getppid()
    if sys.platform.startswith("linux"):
        with contextlib.suppress(OSError, AttributeError):
            libc = ctypes.CDLL(None, use_errno=True)
            libc.prctl(PR_SET_PDEATHSIG, signal.SIGTERM, 0, 0, 0)
    if os.getppid() != parent or parent == 1:
        os.kill(os.getpid(), signal.SIGTERM)

    def poll() -> None:
        while True:
            time.sleep(poll_s)
            if os.getppid() != parent:
                log.warning("the serve process (pid %d) is gone; stopping", parent)
                os.kill(os.getpid(), signal.SIGTERM)
                return

    threading.Thread(target=poll, name="parent-watch", daemon=True).start()
