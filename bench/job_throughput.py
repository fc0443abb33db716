"""Benchmark: static FPSO jobs through a real ``moorlab serve`` with 2 workers (issue 20).

Run ``python bench/job_throughput.py [--jobs 200] [--database sqlite|postgres|both]`` from the
repository root. It starts ``moorlab serve --workers 2`` on a temporary SQLite file or on a fresh
database of the local PostgreSQL server (created and dropped here; ``--postgres-url`` names the
server), waits until the service is ready and its workers have started, submits ``--jobs``
copies of ``examples/fpso_dicas_static.yaml`` over HTTP (each with a distinct name, so each is
its own case), waits until all have succeeded, then one time-domain job (the test-342 case cut to
one seed of ``--td-duration`` s). It prints:

- jobs per second: jobs / (last ``finished_at`` - first ``created_at``),
- per-job overhead: ``finished_at - started_at`` (claim to stored result) minus the engine time
  the job child records in the result summary (``engine_time_s``), median and p95,
- submission to ``succeeded``: ``finished_at - created_at``, p50 and p95,
- the time-domain job's overhead as a percentage of its engine time.

Not a test: timing only. Figures depend on the machine's load.
"""

from __future__ import annotations

import argparse
import contextlib
import os
import socket
import subprocess
import sys
import tempfile
import time
import uuid
from collections.abc import Iterator
from datetime import datetime
from pathlib import Path
from typing import Any

import httpx
import numpy as np
import yaml

REPO = Path(__file__).resolve().parents[1]
STATIC = REPO / "examples/fpso_dicas_static.yaml"
TIME_DOMAIN = REPO / "examples/fpso_dicas_test342.yaml"
DEFAULT_POSTGRES = "postgresql+psycopg://postgres@127.0.0.1:5432/test"
ENGINE_TIME_KEY = "engine_time_s"


def _ts(value: str) -> float:
    return datetime.fromisoformat(value.replace("Z", "+00:00")).timestamp()


@contextlib.contextmanager
def _postgres_database(server_url: str) -> Iterator[str]:
    from sqlalchemy import create_engine, text

    from store.db import normalise_url

    admin_url = normalise_url(server_url)
    admin = create_engine(admin_url, isolation_level="AUTOCOMMIT")
    name = f"moorlab_bench_{uuid.uuid4().hex[:10]}"
    with admin.connect() as conn:
        conn.execute(text(f'CREATE DATABASE "{name}"'))
    try:
        yield admin_url.set(database=name).render_as_string(hide_password=False)
    finally:
        with admin.connect() as conn:
            conn.execute(text(f'DROP DATABASE IF EXISTS "{name}" WITH (FORCE)'))
        admin.dispose()


@contextlib.contextmanager
def _sqlite_database() -> Iterator[str]:
    with tempfile.TemporaryDirectory(prefix="moorlab-bench-") as tmp:
        yield f"sqlite:///{Path(tmp) / 'bench.db'}"


def _free_port() -> int:
    with socket.socket(socket.AF_INET, socket.SOCK_STREAM) as s:
        s.bind(("127.0.0.1", 0))
        return int(s.getsockname()[1])


def _wait_ready(base: str, proc: subprocess.Popen[bytes], timeout_s: float) -> None:
    deadline = time.monotonic() + timeout_s
    while time.monotonic() < deadline:
        if proc.poll() is not None:
            raise RuntimeError(f"moorlab serve exited with code {proc.returncode}")
        with contextlib.suppress(httpx.HTTPError):
            if httpx.get(f"{base}/readyz", timeout=2.0).status_code == 200:
                return
        time.sleep(0.2)
    raise RuntimeError("moorlab serve did not become ready")


@contextlib.contextmanager
def _service(database_url: str, workers: int, log_path: Path) -> Iterator[str]:
    port = _free_port()
    base = f"http://127.0.0.1:{port}"
    cmd = [sys.executable, "-P", "-m", "moorlab.cli", "serve", "--host", "127.0.0.1"]
    cmd += ["--port", str(port), "--workers", str(workers), "--database", database_url]
    env = {**os.environ, "PYTHONSAFEPATH": "1"}
    with open(log_path, "wb") as log:
        proc = subprocess.Popen(cmd, stdout=log, stderr=subprocess.STDOUT, env=env, cwd="/")
        try:
            _wait_ready(base, proc, timeout_s=600)
            _wait_workers_started(log_path, workers)
            yield base
        finally:
            proc.terminate()
            try:
                proc.wait(30)
            except subprocess.TimeoutExpired:
                proc.kill()
                proc.wait()


def _wait_workers_started(log_path: Path, workers: int, timeout_s: float = 600) -> None:
    deadline = time.monotonic() + timeout_s
    while time.monotonic() < deadline:
        if log_path.read_text(errors="replace").count(" started (lease") >= workers:
            return
        time.sleep(0.2)
    raise RuntimeError("the workers did not start")


def _submit(client: httpx.Client, case: dict[str, Any]) -> str:
    r = client.post("/v1/jobs", json={"case": case})
    if r.status_code != 202:
        raise RuntimeError(f"submission refused ({r.status_code}): {r.text[:2000]}")
    return str(r.json()["id"])


def _unfinished(client: httpx.Client) -> int:
    return sum(
        int(client.get("/v1/jobs", params={"state": st, "limit": 1}).json()["total"])
        for st in ("queued", "running")
    )


def _wait_done(client: httpx.Client, ids: list[str], timeout_s: float) -> list[dict[str, Any]]:
    """Wait until no job is queued or running (two cheap counts a second: on SQLite every read
    takes the write lock, so polling each job would slow the workers), then read the jobs."""
    deadline = time.monotonic() + timeout_s
    while _unfinished(client) and time.monotonic() < deadline:
        time.sleep(0.5)
    done = [client.get(f"/v1/jobs/{jid}").json() for jid in ids]
    pending = [j for j in done if j["state"] in ("queued", "running")]
    if pending:
        raise RuntimeError(f"{len(pending)} jobs did not finish in {timeout_s:g} s")
    bad = [j for j in done if j["state"] != "succeeded"]
    if bad:
        raise RuntimeError(f"{len(bad)} jobs did not succeed, e.g. {bad[0]}")
    return done


def _engine_time(client: httpx.Client, job_id: str) -> float:
    summary = client.get(f"/v1/jobs/{job_id}/result").json()["summary"]
    if ENGINE_TIME_KEY in summary:
        return float(summary[ENGINE_TIME_KEY])
    return float("nan")  # a worker that does not record it


def _time_domain_case(duration_s: float) -> dict[str, Any]:
    case = yaml.safe_load(TIME_DOMAIN.read_text())
    case["analysis"]["seeds"] = [1]
    case["analysis"]["duration_s"] = duration_s
    case["name"] = f"{case['name']} (bench, 1 seed, {duration_s:g} s)"
    return case


def run(database: str, n_jobs: int, postgres_url: str, td_duration_s: float) -> dict[str, float]:
    ctx = _postgres_database(postgres_url) if database == "postgres" else _sqlite_database()
    base_case = yaml.safe_load(STATIC.read_text())
    with ctx as url, tempfile.TemporaryDirectory() as tmp:
        log_path = Path(tmp) / "serve.log"
        try:
            with (
                _service(url, 2, log_path) as base,
                httpx.Client(base_url=base, timeout=60) as client,
            ):
                ids = [
                    _submit(client, {**base_case, "name": f"{base_case['name']} #{i}"})
                    for i in range(n_jobs)
                ]
                jobs = _wait_done(client, ids, timeout_s=60 + 10 * n_jobs)
                engine = np.array([_engine_time(client, j) for j in ids])
                td_id = _submit(client, _time_domain_case(td_duration_s))
                (td_job,) = _wait_done(client, [td_id], timeout_s=1800)
                td_engine = _engine_time(client, td_id)
        except BaseException:
            sys.stderr.write(log_path.read_text(errors="replace")[-4000:])
            raise
    created = np.array([_ts(j["created_at"]) for j in jobs])
    started = np.array([_ts(j["started_at"]) for j in jobs])
    finished = np.array([_ts(j["finished_at"]) for j in jobs])
    overhead = finished - started - engine
    latency = finished - created
    td_wall = _ts(td_job["finished_at"]) - _ts(td_job["started_at"])
    return {
        "jobs_per_s": n_jobs / (finished.max() - created.min()),
        "overhead_median_ms": 1e3 * float(np.median(overhead)),
        "overhead_p95_ms": 1e3 * float(np.percentile(overhead, 95)),
        "engine_median_ms": 1e3 * float(np.median(engine)),
        "latency_p50_s": float(np.median(latency)),
        "latency_p95_s": float(np.percentile(latency, 95)),
        "td_engine_s": td_engine,
        "td_overhead_pct": 100.0 * (td_wall - td_engine) / td_engine,
    }


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--jobs", type=int, default=200)
    parser.add_argument("--database", choices=("sqlite", "postgres", "both"), default="both")
    parser.add_argument("--postgres-url", default=DEFAULT_POSTGRES)
    parser.add_argument("--td-duration", type=float, default=3600.0, help="s simulated")
    args = parser.parse_args(argv)
    for name in ("OMP_NUM_THREADS", "OPENBLAS_NUM_THREADS", "MKL_NUM_THREADS"):
        os.environ.setdefault(name, "1")
    databases = ("sqlite", "postgres") if args.database == "both" else (args.database,)
    print(
        f"{args.jobs} static FPSO jobs, 2 workers; targets: overhead < 100 ms median, >= 8 jobs/s, "
        "time-domain overhead < 2 %"
    )
    for db in databases:
        f = run(db, args.jobs, args.postgres_url, args.td_duration)
        line = (
            "{db:9s} {jobs_per_s:6.2f} jobs/s | overhead median {overhead_median_ms:6.0f} ms, "
            "p95 {overhead_p95_ms:6.0f} ms (engine median {engine_median_ms:.0f} ms) | "
            "submit->succeeded p50 {latency_p50_s:6.2f} s, p95 {latency_p95_s:6.2f} s | "
            "time domain: engine {td_engine_s:.1f} s, overhead {td_overhead_pct:.2f} %"
        )
        print(line.format(db=db, **f), flush=True)
    return 0


if __name__ == "__main__":
    sys.exit(main())
