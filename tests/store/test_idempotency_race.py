"""Concurrent retries of one submission (one Idempotency-Key, one new case) get the first job,
never a conflict, and leave one case row: on SQLite and on PostgreSQL (issue 14, item 5)."""

from __future__ import annotations

import threading

import pytest
from sqlalchemy import func, select

from moorlab.case import Case
from store import cases, jobs
from store.db import create_db_engine, make_session_factory
from store.models import CaseRow, JobRow

N_THREADS = 12
ROUNDS = 3


def _retry_storm(url: str, case: Case, key: str) -> tuple[list[str], list[BaseException]]:
    engine = create_db_engine(url)
    factory = make_session_factory(engine)
    barrier = threading.Barrier(N_THREADS)
    job_ids: list[str] = []
    errors: list[BaseException] = []
    lock = threading.Lock()

    def submit() -> None:
        session = factory()
        try:
            barrier.wait()
            case_id = cases.create_case(session=session, owner="o", case=case).id
            job, _ = jobs.submit_job(
                session=session, owner="o", case_id=case_id, idempotency_key=key
            )
            with lock:
                job_ids.append(job.id)
        except BaseException as exc:  # noqa: BLE001 - every failure is a finding
            with lock:
                errors.append(exc)
        finally:
            session.close()

    threads = [threading.Thread(target=submit) for _ in range(N_THREADS)]
    for t in threads:
        t.start()
    for t in threads:
        t.join(60)
    engine.dispose()
    return job_ids, errors


@pytest.mark.parametrize("round_", range(ROUNDS))
def test_concurrent_retries_share_one_job_and_one_case(
    database_url: str, fpso_case: Case, round_: int
) -> None:
    case = fpso_case.model_copy(update={"name": f"race {round_}"})
    job_ids, errors = _retry_storm(database_url, case, key=f"k-{round_}")
    assert errors == []
    assert len(job_ids) == N_THREADS
    assert len(set(job_ids)) == 1
    engine = create_db_engine(database_url)
    with engine.connect() as conn:
        n_cases = conn.scalar(select(func.count()).select_from(CaseRow))
        n_jobs = conn.scalar(select(func.count()).select_from(JobRow))
    engine.dispose()
    assert (n_cases, n_jobs) == (1, 1)
