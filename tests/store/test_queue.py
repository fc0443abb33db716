"""Queue contract, run against a SQLite file and the PostgreSQL server (``database_url``)."""

from __future__ import annotations

import threading
import time
from datetime import timedelta

import pytest
from sqlalchemy import func, select
from sqlalchemy.exc import IntegrityError

from store import cases, jobs, queue, records
from store.models import JobResultRow, JobRow, ResultChunkRow, utcnow

OWNER = "alice"
LEASE_S = 30.0


@pytest.fixture
def case_id(db_session, fpso_case) -> str:  # type: ignore[no-untyped-def]
    return cases.create_case(session=db_session, owner=OWNER, case=fpso_case).id


def _submit(session, case_id: str, **kw) -> str:  # type: ignore[no-untyped-def]
    job, created = jobs.submit_job(session=session, owner=OWNER, case_id=case_id, **kw)
    assert created
    return job.id


def _job(session, job_id: str):  # type: ignore[no-untyped-def]
    return jobs.get_job(session=session, owner=OWNER, job_id=job_id)


def _count(session, model, job_id: str) -> int:  # type: ignore[no-untyped-def]
    n = session.scalar(select(func.count()).select_from(model).where(model.job_id == job_id))
    session.commit()  # end the read: on SQLite it holds the write lock (BEGIN IMMEDIATE)
    return n


def test_claims_in_submission_order_and_then_nothing(db_engine, db_session, case_id) -> None:
    ids = [_submit(db_session, case_id) for _ in range(3)]
    claimed = [
        queue.claim_next(engine=db_engine, worker_id="w", lease_seconds=LEASE_S) for _ in range(3)
    ]
    assert [c.id for c in claimed] == ids
    assert all(c.attempts == 1 for c in claimed)
    assert len({c.lease_token for c in claimed}) == 3
    assert claimed[0].case["name"].startswith("FPSO")
    assert queue.claim_next(engine=db_engine, worker_id="w", lease_seconds=LEASE_S) is None
    job = _job(db_session, ids[0])
    assert job.state == "running" and job.worker_id == "w" and job.started_at is not None


def test_concurrent_claims_never_hand_out_a_job_twice(db_engine, db_session, case_id) -> None:
    ids = {_submit(db_session, case_id) for _ in range(24)}
    n_threads = 6
    barrier = threading.Barrier(n_threads)
    got: list[list[str]] = [[] for _ in range(n_threads)]
    errors: list[BaseException] = []

    def claimer(k: int) -> None:
        try:
            barrier.wait()
            while (
                c := queue.claim_next(engine=db_engine, worker_id=f"w{k}", lease_seconds=LEASE_S)
            ) is not None:
                got[k].append(c.id)
        except BaseException as exc:  # noqa: BLE001 - reported below
            errors.append(exc)

    threads = [threading.Thread(target=claimer, args=(k,)) for k in range(n_threads)]
    for t in threads:
        t.start()
    for t in threads:
        t.join(30)
    assert not errors
    flat = [j for g in got for j in g]
    assert sorted(flat) == sorted(ids)  # every job claimed, none twice
    attempts = db_session.scalars(select(JobRow.attempts).where(JobRow.id.in_(ids))).all()
    assert set(attempts) == {1}


def test_expired_lease_is_reclaimed_and_the_old_token_is_fenced(
    db_engine, db_session, case_id, result
) -> None:
    job_id = _submit(db_session, case_id)
    t0 = utcnow()
    first = queue.claim_next(engine=db_engine, worker_id="dead", lease_seconds=LEASE_S, now=t0)
    assert first is not None
    # Within the lease nobody else gets it.
    assert (
        queue.claim_next(
            engine=db_engine,
            worker_id="w2",
            lease_seconds=LEASE_S,
            now=t0 + timedelta(seconds=LEASE_S - 1),
        )
        is None
    )
    second = queue.claim_next(
        engine=db_engine,
        worker_id="w2",
        lease_seconds=LEASE_S,
        now=t0 + timedelta(seconds=LEASE_S + 1),
    )
    assert second is not None and second.id == job_id
    assert second.attempts == 2 and second.lease_token != first.lease_token

    old = dict(engine=db_engine, job_id=job_id, lease_token=first.lease_token)
    assert queue.heartbeat(**old, lease_seconds=LEASE_S) == queue.Heartbeat(held=False)
    assert queue.complete(**old, result=result) is False
    assert queue.fail(**old, error="x", error_kind="internal") is False
    assert queue.release(**old) is False
    assert _count(db_session, ResultChunkRow, job_id) == 0

    new = dict(engine=db_engine, job_id=job_id, lease_token=second.lease_token)
    assert queue.heartbeat(**new, lease_seconds=LEASE_S, progress=0.5).held
    assert queue.complete(**new, result=result) is True
    assert queue.complete(**new, result=result) is False  # never stored twice
    assert queue.complete(**old, result=result) is False
    assert _count(db_session, JobResultRow, job_id) == 1
    n_chunks = _count(db_session, ResultChunkRow, job_id)
    # time block: axis 3 chunks + 2 channels x 3 seeds x 3 chunks, and one min/max envelope row
    # per channel and seed; curve block: axis + 1 channel; spectra: axis + 3 seeds, plus the
    # mean over seeds; statistics split by seed: the aggregate part and the per-seed part.
    assert n_chunks == (3 + 2 * 3 * 3 + 2 * 3) + (1 + 1) + (1 + 3 + 1) + 2
    job = _job(db_session, job_id)
    assert (job.state, job.attempts, job.worker_id, job.progress) == ("succeeded", 2, "w2", 1.0)


def test_retry_limit_fails_the_job_as_lost(db_engine, db_session, case_id) -> None:
    job_id = _submit(db_session, case_id, max_attempts=2)
    t0 = utcnow()
    for k in range(2):
        c = queue.claim_next(
            engine=db_engine,
            worker_id="w",
            lease_seconds=LEASE_S,
            now=t0 + timedelta(seconds=k * (LEASE_S + 1)),
        )
        assert c is not None and c.attempts == k + 1
    later = t0 + timedelta(seconds=3 * (LEASE_S + 1))
    assert (
        queue.claim_next(engine=db_engine, worker_id="w", lease_seconds=LEASE_S, now=later) is None
    )
    job = _job(db_session, job_id)
    assert (job.state, job.error_kind, job.attempts) == ("failed", "lost", 2)
    assert "not retried" in job.error and "Traceback" not in job.error
    assert job.finished_at is not None


def test_idempotency_key(db_session, case_id, fpso_case) -> None:
    a, created_a = jobs.submit_job(
        session=db_session, owner=OWNER, case_id=case_id, idempotency_key="k1"
    )
    b, created_b = jobs.submit_job(
        session=db_session, owner=OWNER, case_id=case_id, idempotency_key="k1"
    )
    assert created_a and not created_b and a.id == b.id
    other_case = cases.create_case(
        session=db_session, owner=OWNER, case=fpso_case.model_copy(update={"name": "other"})
    ).id
    with pytest.raises(records.IdempotencyConflict):
        jobs.submit_job(session=db_session, owner=OWNER, case_id=other_case, idempotency_key="k1")
    # The key is per owner.
    bob_case = cases.create_case(session=db_session, owner="bob", case=fpso_case).id
    c, created_c = jobs.submit_job(
        session=db_session, owner="bob", case_id=bob_case, idempotency_key="k1"
    )
    assert created_c and c.id != a.id
    assert jobs.list_jobs(session=db_session, owner=OWNER)[1] == 1


def test_cancel_queued_job_at_once(db_engine, db_session, case_id) -> None:
    job_id = _submit(db_session, case_id)
    job = jobs.request_cancel(session=db_session, owner=OWNER, job_id=job_id)
    assert (job.state, job.error_kind) == ("cancelled", "cancelled")
    assert job.finished_at is not None
    assert queue.claim_next(engine=db_engine, worker_id="w", lease_seconds=LEASE_S) is None
    assert jobs.request_cancel(session=db_session, owner="bob", job_id=job_id) is None


def test_cancel_running_job_reaches_the_worker(db_engine, db_session, case_id) -> None:
    job_id = _submit(db_session, case_id)
    c = queue.claim_next(engine=db_engine, worker_id="w", lease_seconds=LEASE_S)
    job = jobs.request_cancel(session=db_session, owner=OWNER, job_id=job_id)
    assert job.state == "running" and job.cancel_requested
    beat = queue.heartbeat(
        engine=db_engine, job_id=job_id, lease_token=c.lease_token, lease_seconds=LEASE_S
    )
    assert beat == queue.Heartbeat(held=True, cancel_requested=True)
    assert queue.fail(
        engine=db_engine,
        job_id=job_id,
        lease_token=c.lease_token,
        error="cancelled on request",
        error_kind="cancelled",
    )
    job = _job(db_session, job_id)
    assert (job.state, job.error_kind) == ("cancelled", "cancelled")
    # Cancelling a finished job changes nothing.
    assert jobs.request_cancel(session=db_session, owner=OWNER, job_id=job_id) == job


def test_cancel_requested_job_of_a_dead_worker_is_not_rerun(db_engine, db_session, case_id):
    job_id = _submit(db_session, case_id)
    t0 = utcnow()
    queue.claim_next(engine=db_engine, worker_id="dead", lease_seconds=LEASE_S, now=t0)
    jobs.request_cancel(session=db_session, owner=OWNER, job_id=job_id)
    assert (
        queue.claim_next(
            engine=db_engine,
            worker_id="w",
            lease_seconds=LEASE_S,
            now=t0 + timedelta(seconds=LEASE_S + 1),
        )
        is None
    )
    assert _job(db_session, job_id).state == "cancelled"


def test_release_requeues_without_counting_the_attempt(db_engine, db_session, case_id) -> None:
    job_id = _submit(db_session, case_id)
    c = queue.claim_next(engine=db_engine, worker_id="w", lease_seconds=LEASE_S)
    assert queue.release(engine=db_engine, job_id=job_id, lease_token=c.lease_token)
    job = _job(db_session, job_id)
    assert (job.state, job.attempts, job.worker_id) == ("queued", 0, None)
    again = queue.claim_next(engine=db_engine, worker_id="w2", lease_seconds=LEASE_S)
    assert again.id == job_id and again.attempts == 1


def test_complete_is_all_or_nothing(db_engine, db_session, case_id, result) -> None:
    job_id = _submit(db_session, case_id)
    c = queue.claim_next(engine=db_engine, worker_id="w", lease_seconds=LEASE_S)
    # A stray result row makes the last insert of complete() fail after the chunks went in.
    db_session.add(JobResultRow(job_id=job_id, meta={}, summary={}, statistics=[]))
    db_session.commit()
    with pytest.raises(IntegrityError):
        queue.complete(engine=db_engine, job_id=job_id, lease_token=c.lease_token, result=result)
    db_session.expire_all()
    assert _count(db_session, ResultChunkRow, job_id) == 0
    job = _job(db_session, job_id)
    assert job.state == "running" and job.finished_at is None
    db_session.delete(db_session.get(JobResultRow, job_id))
    db_session.commit()
    assert queue.complete(engine=db_engine, job_id=job_id, lease_token=c.lease_token, result=result)
    assert _job(db_session, job_id).state == "succeeded"


def test_fail_records_kind_and_message(db_engine, db_session, case_id) -> None:
    job_id = _submit(db_session, case_id)
    c = queue.claim_next(engine=db_engine, worker_id="w", lease_seconds=LEASE_S)
    assert queue.fail(
        engine=db_engine,
        job_id=job_id,
        lease_token=c.lease_token,
        error="line 3: length too short",
        error_kind="input",
    )
    job = _job(db_session, job_id)
    assert (job.state, job.error_kind, job.error) == ("failed", "input", "line 3: length too short")
    assert jobs.queue_counts(session=db_session) == {
        "queued": 0,
        "running": 0,
        "succeeded": 0,
        "failed": 1,
        "cancelled": 0,
    }


def _wakes(waiter: queue.QueueWaiter) -> bool:
    """Whether the waiter returns long before a 60 s timeout (it returns at once when woken)."""
    t0 = time.monotonic()
    waiter.wait(60.0, threading.Event())
    return time.monotonic() - t0 < 30.0


def test_a_submission_and_a_release_wake_a_waiting_worker(db_engine, db_session, case_id) -> None:
    waiter = queue.QueueWaiter(db_engine)
    try:
        first = _submit(db_session, case_id)  # NOTIFY at commit (PostgreSQL), a commit (SQLite)
        assert _wakes(waiter)
        claimed = queue.claim_next(engine=db_engine, worker_id="w", lease_seconds=LEASE_S)
        assert claimed is not None and claimed.id == first
        waiter.close()
        waiter = queue.QueueWaiter(db_engine)
        assert queue.release(engine=db_engine, job_id=first, lease_token=claimed.lease_token)
        assert _wakes(waiter)
    finally:
        waiter.close()


def test_a_waiting_worker_returns_at_its_timeout_or_when_stopped(db_engine) -> None:
    waiter = queue.QueueWaiter(db_engine)
    stop = threading.Event()
    try:
        t0 = time.monotonic()
        waiter.wait(0.2, stop)  # nothing happens: back after the timeout
        assert time.monotonic() - t0 >= 0.2
        stop.set()
        t0 = time.monotonic()
        waiter.wait(60.0, stop)
        assert time.monotonic() - t0 < 30.0
    finally:
        waiter.close()
