"""The HTTP side of the CLI: submit a case to a running service and follow the job."""

from __future__ import annotations

import sys
import time
import uuid
from typing import Any, TextIO

import httpx

from moorlab import exit_codes
from moorlab.cli.headlines import result_text

FINISHED = ("succeeded", "failed", "cancelled")


class ServiceError(Exception):
    """The service answered a problem (or could not be reached); the message says which."""

    def __init__(
        self,
        message: str,
        *,
        status: int | None = None,
        errors: list[Any] | None = None,
        unreachable: bool = False,
    ):
        super().__init__(message)
        self.status = status
        self.errors = errors or []
        self.unreachable = unreachable


def _problem(r: httpx.Response) -> ServiceError:
    try:
        body = r.json()
    except ValueError:
        return ServiceError(f"HTTP {r.status_code}: {r.text[:300]}", status=r.status_code)
    detail = body.get("detail") if isinstance(body, dict) else None
    errors = body.get("errors") if isinstance(body, dict) else None
    return ServiceError(
        f"HTTP {r.status_code}: {detail or body}", status=r.status_code, errors=errors
    )


def progress_bar(job: dict[str, Any], width: int = 30) -> str:
    frac = min(1.0, max(0.0, float(job.get("progress") or 0.0)))
    done = int(round(frac * width))
    return (
        f"\r[{'#' * done}{'.' * (width - done)}] {frac:4.0%} {job.get('state', '?'):9s} "
        f"{(job.get('progress_message') or '')[:40]:40s}"
    )


def submit(client: httpx.Client, case: dict[str, Any]) -> dict[str, Any]:
    """POST the case as a job (with an Idempotency-Key, so a retry cannot queue it twice)."""
    key = uuid.uuid4().hex
    for attempt in range(3):
        try:
            r = client.post("/v1/jobs", json={"case": case}, headers={"Idempotency-Key": key})
        except httpx.TransportError as exc:
            if attempt == 2:
                raise ServiceError(
                    f"cannot reach {client.base_url}: {exc}", unreachable=True
                ) from exc
            time.sleep(1.0)
            continue
        if r.status_code != 202:
            raise _problem(r)
        return r.json()  # type: ignore[no-any-return]
    raise AssertionError("unreachable")


def wait(
    client: httpx.Client,
    job_id: str,
    *,
    err: TextIO = sys.stderr,
    poll_s: float = 0.3,
    timeout_s: float | None = None,
) -> dict[str, Any]:
    """Poll the job until it finishes, drawing a progress bar on ``err``."""
    t0 = time.monotonic()
    while True:
        r = client.get(f"/v1/jobs/{job_id}")
        if r.status_code != 200:
            raise _problem(r)
        job: dict[str, Any] = r.json()
        err.write(progress_bar(job))
        err.flush()
        if job["state"] in FINISHED:
            err.write("\n")
            return job
        if timeout_s is not None and time.monotonic() - t0 > timeout_s:
            err.write("\n")
            raise ServiceError(f"job {job_id} did not finish within {timeout_s:g} s")
        time.sleep(poll_s)


def fetch_results(client: httpx.Client, job_id: str) -> tuple[dict[str, Any], list[dict[str, Any]]]:
    """The job's result metadata and its statistics rows."""
    meta = client.get(f"/v1/jobs/{job_id}/result")
    if meta.status_code != 200:
        raise _problem(meta)
    stats = client.get(f"/v1/jobs/{job_id}/statistics")
    if stats.status_code != 200:
        raise _problem(stats)
    return meta.json(), stats.json()["rows"]


def print_results(
    meta: dict[str, Any], rows: list[dict[str, Any]], out: TextIO, *, statistics: bool = True
) -> None:
    text = result_text(
        str(meta.get("analysis", "")), meta.get("summary", {}), rows, statistics=statistics
    )
    out.write("\n" + text)


def submit_and_follow(
    base_url: str,
    case: dict[str, Any],
    *,
    out: TextIO = sys.stdout,
    err: TextIO = sys.stderr,
    timeout_s: float | None = None,
    statistics: bool = True,
) -> tuple[int, dict[str, Any] | None]:
    """Submit, follow and print; returns (exit code, the final job or None)."""
    with httpx.Client(base_url=base_url, timeout=30.0) as client:
        try:
            job = submit(client, case)
            err.write(f"job {job['id']} queued: {base_url}/v1/jobs/{job['id']}\n")
            job = wait(client, job["id"], err=err, timeout_s=timeout_s)
            if job["state"] != "succeeded":
                error = job.get("error") or {}
                err.write(
                    f"error: job {job['id']} {job['state']}: "
                    f"{error.get('message', 'no message')} ({error.get('kind', '-')})\n"
                )
                return exit_codes.FAILED, job
            meta, rows = fetch_results(client, job["id"])
        except ServiceError as exc:
            err.write(f"error: {exc}\n")
            for e in exc.errors:
                err.write(f"  {e.get('field')}: {e.get('reason')}\n")
            if exc.unreachable:
                return exit_codes.UNREACHABLE, None
            return (exit_codes.BAD_INPUT if exc.status == 422 else exit_codes.FAILED), None
        except httpx.TransportError as exc:
            err.write(f"\nerror: cannot reach {base_url}: {exc}\n")
            return exit_codes.UNREACHABLE, None
        except httpx.HTTPError as exc:
            err.write(f"\nerror: {base_url}: {exc}\n")
            return exit_codes.FAILED, None
    print_results(meta, rows, out, statistics=statistics)
    return exit_codes.OK, job
