"""The queue protocol on the ``jobs`` table: claim, heartbeat, complete, fail, release.

A claim is one ``UPDATE ... RETURNING`` whose subquery picks the oldest claimable job: a queued
one, or a running one whose lease expired (its worker died) and that has attempts left. On
PostgreSQL the subquery locks with ``FOR UPDATE SKIP LOCKED`` so concurrent claimers skip each
other's rows; on SQLite the transaction starts with ``BEGIN IMMEDIATE`` (see ``store.db``), so
claims are serialised by the write lock. Each claim increments ``attempts`` and draws a fresh
random ``lease_token``; every later write by the worker is fenced by
``id = :id AND lease_token = :token AND state = 'running'``, so a worker that lost its lease
(it stalled and the job was claimed again) can no longer write anything.

Waking idle workers: a submission (``store.jobs``, ``store.studies``) and a release call
``notify_queued`` in their transaction: a ``NOTIFY`` on PostgreSQL, delivered at commit to the
workers waiting in ``QueueWaiter`` (``LISTEN``). On SQLite the waiter checks the file's
``PRAGMA data_version`` (it changes when another connection commits) every 50 ms instead.
"""

from __future__ import annotations

import secrets
import sqlite3
import threading
import time
from dataclasses import dataclass
from datetime import datetime, timedelta
from typing import Any

from sqlalchemy import Connection, Engine, Table, and_, or_, select, text, update
from sqlalchemy.orm import Session

from moorlab.results import AnalysisResult
from moorlab.states import ErrorKind
from store.models import CaseRow, JobRow, utcnow
from store.result_writes import write_result

LOST_MESSAGE = (
    "the job stopped without finishing on every attempt (its worker process died or lost "
    "contact with the database), so it was not retried again; if the case is large, try a "
    "shorter or smaller one"
)

NOTIFY_CHANNEL = "moorlab_jobs"
"""The PostgreSQL channel of ``notify_queued`` and ``QueueWaiter``."""
SQLITE_CHECK_S = 0.05
"""How often a waiting worker checks a SQLite file for commits, s."""

_JOBS: Table = JobRow.__table__  # type: ignore[assignment]


def notify_queued(db: Session | Connection) -> None:
    """Wake the waiting workers when the caller's transaction commits (PostgreSQL ``NOTIFY``).

    Nothing on SQLite, whose waiters see the commit itself.
    """
    bind = db.get_bind() if isinstance(db, Session) else db
    if bind.dialect.name == "postgresql":
        db.execute(text(f"NOTIFY {NOTIFY_CHANNEL}"))


class QueueWaiter:
    """Waits for a sign that a job may have been queued, for at most a timeout.

    PostgreSQL: a connection of its own (out of the pool, autocommit) that ``LISTEN``s on
    ``NOTIFY_CHANNEL``. SQLite: a connection of its own reading ``PRAGMA data_version`` every
    ``SQLITE_CHECK_S``. Either way a wake-up may be spurious (any commit, an old notification):
    the caller just tries to claim again.
    """

    def __init__(self, engine: Engine) -> None:
        self._pg: Any = None
        self._sqlite: sqlite3.Connection | None = None
        self._version: int | None = None
        backend = engine.dialect.name
        if backend == "postgresql":
            raw = engine.raw_connection()
            self._pg = raw.driver_connection
            raw.detach()  # a connection of its own: never returned to the pool
            self._pg.rollback()  # end the pool's ping transaction, if any
            self._pg.autocommit = True
            self._pg.execute(f"LISTEN {NOTIFY_CHANNEL}")
        elif backend == "sqlite" and engine.url.database not in (None, "", ":memory:"):
            self._sqlite = sqlite3.connect(engine.url.database, check_same_thread=False)
            self._version = self._data_version()

    def _data_version(self) -> int:
        assert self._sqlite is not None
        return int(self._sqlite.execute("PRAGMA data_version").fetchone()[0])

    def wait(self, timeout_s: float, stop: threading.Event) -> None:
        """Return after a notification or a commit by another connection, ``timeout_s``, or
        soon after ``stop`` is set (within 0.25 s)."""
        deadline = time.monotonic() + timeout_s
        while not stop.is_set() and (left := deadline - time.monotonic()) > 0:
            if self._pg is not None:
                if self._notified(min(left, 0.25)):
                    return
            elif self._sqlite is not None:
                stop.wait(min(left, SQLITE_CHECK_S))
                version = self._data_version()
                if version != self._version:
                    self._version = version
                    return
            else:
                stop.wait(left)

    def _notified(self, timeout_s: float) -> bool:
        got = False
        for _ in self._pg.notifies(timeout=timeout_s, stop_after=1):
            got = True
        if got:  # drain what else is pending: one claim answers them all
            for _ in self._pg.notifies(timeout=0):
                pass
        return got

    def close(self) -> None:
        """Close the waiter's own connection."""
        if self._pg is not None:
            self._pg.close()
            self._pg = None
        if self._sqlite is not None:
            self._sqlite.close()
            self._sqlite = None


@dataclass(frozen=True)
class ClaimedJob:
    """A job a worker holds: what to run, and the lease token that fences its writes."""

    id: str
    owner: str
    case_id: str
    analysis: str
    attempts: int
    max_attempts: int
    lease_token: str
    lease_expires_at: datetime
    time_limit_s: float | None
    case: dict[str, Any]


@dataclass(frozen=True)
class Heartbeat:
    """The answer to a heartbeat: whether the lease is still held, and whether to cancel."""

    held: bool
    cancel_requested: bool = False


def _fence(job_id: str, lease_token: str) -> Any:
    return and_(
        _JOBS.c.id == job_id, _JOBS.c.lease_token == lease_token, _JOBS.c.state == "running"
    )


def _reclaim(conn: Connection, now: datetime) -> int:
    expired = and_(_JOBS.c.state == "running", _JOBS.c.lease_expires_at < now)
    finished = {"finished_at": now, "lease_token": None, "lease_expires_at": None}
    n = conn.execute(
        update(_JOBS)
        .where(expired, _JOBS.c.cancel_requested.is_(True))
        .values(
            state="cancelled",
            error_kind="cancelled",
            error="cancelled on request",
            progress_message="cancelled",
            **finished,
        )
    ).rowcount
    n += conn.execute(
        update(_JOBS)
        .where(expired, _JOBS.c.attempts >= _JOBS.c.max_attempts)
        .values(state="failed", error_kind="lost", error=LOST_MESSAGE, **finished)
    ).rowcount
    return int(n)


def claim_next(
    *, engine: Engine, worker_id: str, lease_seconds: float, now: datetime | None = None
) -> ClaimedJob | None:
    """Claim the oldest claimable job for ``worker_id`` with a lease of ``lease_seconds``.

    Returns None when nothing is claimable. ``now`` (default: the clock) exists for tests.
    """
    now = now or utcnow()
    token = secrets.token_hex(16)
    lease_until = now + timedelta(seconds=lease_seconds)
    claimable = or_(
        _JOBS.c.state == "queued",
        and_(
            _JOBS.c.state == "running",
            _JOBS.c.lease_expires_at < now,
            _JOBS.c.attempts < _JOBS.c.max_attempts,
            _JOBS.c.cancel_requested.is_(False),
        ),
    )
    pick = (
        select(_JOBS.c.id)
        .where(claimable)
        .order_by(_JOBS.c.created_at, _JOBS.c.id)
        .limit(1)
        .with_for_update(skip_locked=True)
        .scalar_subquery()
    )
    stmt = (
        update(_JOBS)
        .where(_JOBS.c.id == pick)
        .values(
            state="running",
            attempts=_JOBS.c.attempts + 1,
            lease_token=token,
            lease_expires_at=lease_until,
            heartbeat_at=now,
            started_at=now,
            worker_id=worker_id,
            progress=0.0,
            progress_message="claimed",
        )
        .returning(
            _JOBS.c.id,
            _JOBS.c.owner,
            _JOBS.c.case_id,
            _JOBS.c.analysis,
            _JOBS.c.attempts,
            _JOBS.c.max_attempts,
            _JOBS.c.time_limit_s,
        )
    )
    with engine.begin() as conn:
        _reclaim(conn, now)
        row = conn.execute(stmt).first()
        if row is None:
            return None
        case = conn.execute(select(CaseRow.case_json).where(CaseRow.id == row.case_id)).scalar()
    return ClaimedJob(
        id=row.id,
        owner=row.owner,
        case_id=row.case_id,
        analysis=row.analysis,
        attempts=row.attempts,
        max_attempts=row.max_attempts,
        lease_token=token,
        lease_expires_at=lease_until,
        time_limit_s=row.time_limit_s,
        case=case or {},
    )


def heartbeat(
    *,
    engine: Engine,
    job_id: str,
    lease_token: str,
    lease_seconds: float,
    progress: float | None = None,
    progress_message: str | None = None,
) -> Heartbeat:
    """Renew the lease and record progress; reports whether cancellation was requested."""
    now = utcnow()
    values: dict[str, Any] = {
        "heartbeat_at": now,
        "lease_expires_at": now + timedelta(seconds=lease_seconds),
    }
    if progress is not None:
        values["progress"] = min(max(float(progress), 0.0), 1.0)
    if progress_message is not None:
        values["progress_message"] = progress_message[:500]
    with engine.begin() as conn:
        row = conn.execute(
            update(_JOBS)
            .where(_fence(job_id, lease_token))
            .values(**values)
            .returning(_JOBS.c.cancel_requested)
        ).first()
    return Heartbeat(False) if row is None else Heartbeat(True, bool(row.cancel_requested))


def complete(*, engine: Engine, job_id: str, lease_token: str, result: AnalysisResult) -> bool:
    """Mark the job succeeded and store its result, in one transaction, if the lease is held.

    Returns False (and writes nothing) when the lease is no longer held. Any failure while
    writing rolls the whole transaction back: the job stays running and no chunk is stored.
    """
    now = utcnow()
    with engine.begin() as conn:
        row = conn.execute(
            update(_JOBS)
            .where(_fence(job_id, lease_token))
            .values(
                state="succeeded",
                progress=1.0,
                progress_message="done",
                finished_at=now,
                lease_token=None,
                lease_expires_at=None,
                error=None,
                error_kind=None,
            )
            .returning(_JOBS.c.id)
        ).first()
        if row is None:
            return False
        write_result(conn, job_id=job_id, result=result)
    return True


def fail(
    *, engine: Engine, job_id: str, lease_token: str, error: str, error_kind: ErrorKind
) -> bool:
    """Finish the job as ``failed`` (or ``cancelled`` when ``error_kind='cancelled'``).

    ``error`` is the message shown to the user. Returns False when the lease is not held.
    """
    state = "cancelled" if error_kind == "cancelled" else "failed"
    with engine.begin() as conn:
        row = conn.execute(
            update(_JOBS)
            .where(_fence(job_id, lease_token))
            .values(
                state=state,
                error=error[:4000],
                error_kind=error_kind,
                progress_message=state,
                finished_at=utcnow(),
                lease_token=None,
                lease_expires_at=None,
            )
            .returning(_JOBS.c.id)
        ).first()
    return row is not None


def release(*, engine: Engine, job_id: str, lease_token: str) -> bool:
    """Give a job back to the queue (worker shutdown) without counting the attempt."""
    with engine.begin() as conn:
        row = conn.execute(
            update(_JOBS)
            .where(_fence(job_id, lease_token))
            .values(
                state="queued",
                attempts=_JOBS.c.attempts - 1,
                lease_token=None,
                lease_expires_at=None,
                worker_id=None,
                started_at=None,
                progress=0.0,
                progress_message="requeued: its worker shut down",
            )
            .returning(_JOBS.c.id)
        ).first()
        if row is not None:
            notify_queued(conn)
    return row is not None
