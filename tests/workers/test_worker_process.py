"""End-to-end: real ``python -m workers`` processes on a SQLite file, killed and cancelled.

The job child sleeps first (``MOORLAB_DEBUG_JOB_DELAY_S``, a test-only switch of the worker) so a
job runs long enough to be killed or cancelled mid-run; the lease is 2 s so a dead worker's job is
reclaimed quickly.
"""

from __future__ import annotations

import os
import signal
import subprocess
import sys
import time
from collections.abc import Callable, Iterator
from pathlib import Path

import pytest
from sqlalchemy import func, select

from store import cases, jobs, result_reads
from store.db import create_db_engine, make_session_factory
from store.models import JobResultRow
from store.records import JobRecord
from tests.hooks import slow_job_env
from tests.store.conftest import REPO

pytestmark = pytest.mark.e2e

OWNER = "public"


def _proc_state(pid: int) -> str | None:
    """The /proc state letter of ``pid`` (None when it no longer exists)."""
    try:
        stat = Path(f"/proc/{pid}/stat").read_text()
    except OSError:
        return None
    return stat.rsplit(")", 1)[1].split()[0]


def _alive(pid: int) -> bool:
    return _proc_state(pid) not in (None, "Z", "X")


def _stat_fields(d: Path) -> list[str] | None:
    try:
        return (d / "stat").read_text().rsplit(")", 1)[1].split()
    except OSError:
        return None


def _descendants(pid: int) -> list[int]:
    """Live descendants of ``pid`` (children, grandchildren, ...)."""
    parent_of: dict[int, int] = {}
    for d in Path("/proc").iterdir():
        if d.name.isdigit() and (fields := _stat_fields(d)) and fields[0] not in ("Z", "X"):
            parent_of[int(d.name)] = int(fields[1])
    found: list[int] = []
    frontier = {pid}
    while frontier:
        frontier = {p for p, pp in parent_of.items() if pp in frontier}
        found += sorted(frontier)
    return found


def _children(pid: int) -> list[int]:
    """Live job child processes of worker ``pid``: forked by its forkserver, each the leader of
    its own process group (the forkserver is a group leader too, but the worker's child)."""
    kids = []
    for k in _descendants(pid):
        fields = _stat_fields(Path(f"/proc/{k}"))
        if fields is not None and int(fields[1]) != pid and int(fields[2]) == k:
            kids.append(k)
    return kids


def _wait_for(what: str, pred: Callable[[], object], timeout_s: float) -> object:
    t_end = time.monotonic() + timeout_s
    while time.monotonic() < t_end:
        value = pred()
        if value:
            return value
        time.sleep(0.1)
    raise AssertionError(f"timed out after {timeout_s} s waiting for {what}")


class Workers:
    """Starts worker processes and makes sure they are gone afterwards."""

    def __init__(self, url: str, log_dir: Path) -> None:
        self.url, self.log_dir = url, log_dir
        self.procs: list[subprocess.Popen[bytes]] = []

    def start(self, *, delay_s: float) -> subprocess.Popen[bytes]:
        env = os.environ | slow_job_env(delay_s) | {"MOORLAB_LEASE_SECONDS": "2"}
        log = open(self.log_dir / f"worker{len(self.procs)}.log", "wb")  # noqa: SIM115
        proc = subprocess.Popen(
            [sys.executable, "-m", "workers", "--database", self.url, "--poll-interval", "0.2"],
            cwd=REPO,
            env=env,
            stdout=log,
            stderr=subprocess.STDOUT,
        )
        log.close()
        self.procs.append(proc)
        return proc

    def logs(self) -> str:
        return "\n".join(p.read_text(errors="replace") for p in sorted(self.log_dir.glob("*.log")))

    def cleanup(self) -> None:
        for p in self.procs:
            kids = _descendants(p.pid)
            if p.poll() is None:
                p.kill()
                p.wait(10)
            for k in kids:
                if _alive(k):
                    os.kill(k, signal.SIGKILL)


@pytest.fixture
def env(sqlite_url, tmp_path, fpso_case) -> Iterator[tuple[Workers, object, str]]:  # type: ignore[no-untyped-def]
    """Worker launcher, a session, and the id of a queued FPSO job."""
    engine = create_db_engine(sqlite_url)
    session = make_session_factory(engine)()
    case_id = cases.create_case(session=session, owner=OWNER, case=fpso_case).id
    job_id = jobs.submit_job(session=session, owner=OWNER, case_id=case_id)[0].id
    workers = Workers(sqlite_url, tmp_path)
    try:
        yield workers, session, job_id
    except BaseException:
        print(workers.logs())
        raise
    finally:
        workers.cleanup()
        session.close()
        engine.dispose()


def _job(session, job_id: str) -> JobRecord:  # type: ignore[no-untyped-def]
    return jobs.get_job(session=session, owner=OWNER, job_id=job_id)


def _running_in_child(session, job_id: str, worker) -> list[int]:  # type: ignore[no-untyped-def]
    """Wait until the job's child is in its debug delay; returns the worker's children."""
    _wait_for(
        "the job to run in its child",
        lambda: "debug delay" in _job(session, job_id).progress_message,
        20,
    )
    kids = _children(worker.pid)
    assert kids, "the worker has no child process while the job runs"
    return kids


def test_killed_worker_job_is_reclaimed_and_completes_once(env) -> None:  # type: ignore[no-untyped-def]
    workers, session, job_id = env
    first = workers.start(delay_s=3)
    kids = _running_in_child(session, job_id, first)
    helpers = _descendants(first.pid)  # the job child, the forkserver, the resource tracker
    first.send_signal(signal.SIGKILL)
    first.wait(10)
    _wait_for("the orphaned job child to die", lambda: not any(map(_alive, kids)), 5)
    _wait_for("the worker's other processes to exit", lambda: not any(map(_alive, helpers)), 5)
    job = _job(session, job_id)
    assert (job.state, job.attempts) == ("running", 1)

    second = workers.start(delay_s=3)
    job = _wait_for(
        "the job to succeed",
        lambda: (j := _job(session, job_id)).state not in ("queued", "running") and j,
        40,
    )
    assert (job.state, job.attempts, job.error) == ("succeeded", 2, None), workers.logs()
    assert job.worker_id.endswith(f":{second.pid}")
    n_results = session.scalar(
        select(func.count()).select_from(JobResultRow).where(JobResultRow.job_id == job_id)
    )
    session.commit()
    assert n_results == 1
    result = result_reads.load_result(session=session, job_id=job_id)
    assert result.analysis == "static" and result.statistics

    second.send_signal(signal.SIGTERM)
    assert second.wait(10) == 0


def test_cancel_running_job_stops_it_within_seconds(env) -> None:  # type: ignore[no-untyped-def]
    workers, session, job_id = env
    worker = workers.start(delay_s=60)
    kids = _running_in_child(session, job_id, worker)
    t0 = time.monotonic()
    job = jobs.request_cancel(session=session, owner=OWNER, job_id=job_id)
    assert job.state == "running" and job.cancel_requested
    job = _wait_for(
        "the job to be cancelled",
        lambda: (j := _job(session, job_id)).state == "cancelled" and j,
        5,
    )
    assert time.monotonic() - t0 < 5
    assert job.error_kind == "cancelled" and job.finished_at is not None
    _wait_for("the job child to exit", lambda: not any(map(_alive, kids)), 5)
    assert worker.poll() is None  # the worker carries on

    worker.send_signal(signal.SIGTERM)
    assert worker.wait(10) == 0


def test_sigterm_puts_the_running_job_back_in_the_queue(env) -> None:  # type: ignore[no-untyped-def]
    workers, session, job_id = env
    worker = workers.start(delay_s=60)
    kids = _running_in_child(session, job_id, worker)
    worker.send_signal(signal.SIGTERM)
    assert worker.wait(10) == 0
    assert not any(map(_alive, kids))
    job = _job(session, job_id)
    assert (job.state, job.attempts, job.worker_id) == ("queued", 0, None)


def test_crashed_job_child_fails_the_job_not_the_worker(env, fpso_case) -> None:  # type: ignore[no-untyped-def]
    workers, session, job_id = env
    worker = workers.start(delay_s=3)
    (kid,) = _running_in_child(session, job_id, worker)
    next_job = jobs.submit_job(session=session, owner=OWNER, case_id=_job(session, job_id).case_id)[
        0
    ].id
    os.kill(kid, signal.SIGSEGV)  # as if the engine had crashed
    job = _wait_for(
        "the crashed job to fail", lambda: (j := _job(session, job_id)).state == "failed" and j, 10
    )
    assert job.error_kind == "internal" and "SIGSEGV" in job.error
    assert "Traceback" not in job.error
    assert worker.poll() is None
    job = _wait_for(
        "the next job to succeed",
        lambda: (j := _job(session, next_job)).state == "succeeded" and j,
        20,
    )
    worker.send_signal(signal.SIGTERM)
    assert worker.wait(10) == 0
