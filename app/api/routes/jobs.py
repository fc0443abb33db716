"""Jobs: submit a case to the queue, follow it, list and cancel."""

from __future__ import annotations

from typing import Annotated, Any
from urllib.parse import urlencode

from fastapi import APIRouter, Header, Query, Request, Response
from pydantic import ValidationError
from sqlalchemy.orm import Session
from starlette.concurrency import run_in_threadpool

from app.api.body import read_document
from app.api.deps import MAX_OFFSET, CurrentOwner, SessionDep, SettingsDep
from app.api.models import JobCreate, JobErrorPublic, JobList, JobPublic, duration_seconds
from app.api.openapi_bodies import job_request_body
from app.problems import ProblemError, problem_responses, validation_problem
from moorlab.states import JobState
from store import cases, jobs, records

router = APIRouter(prefix="/v1/jobs", tags=["jobs"])


def job_links(job_id: str, case_id: str) -> dict[str, str]:
    base = f"/v1/jobs/{job_id}"
    return {
        "self": base,
        "case": f"/v1/cases/{case_id}",
        "cancel": f"{base}/cancel",
        "result": f"{base}/result",
        "statistics": f"{base}/statistics",
        "timeseries": f"{base}/timeseries",
        "spectra": f"{base}/spectra",
        "download": f"{base}/download",
    }


def job_public(rec: records.JobRecord) -> JobPublic:
    error = None
    if rec.error is not None or rec.state == "failed":
        error = JobErrorPublic(
            kind=rec.error_kind or "error", message=rec.error or "the job failed"
        )
    return JobPublic(
        id=rec.id,
        case_id=rec.case_id,
        analysis=rec.analysis,
        state=rec.state,  # type: ignore[arg-type]
        progress=min(1.0, max(0.0, float(rec.progress))),
        progress_message=rec.progress_message or "",
        created_at=rec.created_at,
        started_at=rec.started_at,
        finished_at=rec.finished_at,
        duration_s=duration_seconds(rec.started_at, rec.finished_at),
        attempts=rec.attempts,
        max_attempts=rec.max_attempts,
        cancel_requested=rec.cancel_requested,
        error=error,
        links=job_links(rec.id, rec.case_id),
    )


def find_job(session: Session, owner: str, job_id: str) -> records.JobRecord:
    rec = jobs.get_job(session=session, owner=owner, job_id=job_id)
    if rec is None:
        raise ProblemError(404, f"no job with id {job_id!r}", kind="job-not-found")
    return rec


@router.post(
    "",
    status_code=202,
    response_model=JobPublic,
    summary="Submit a job",
    description="Queue a run of a case given inline (`case`) or stored (`case_id`). Answers "
    "202 with Location /v1/jobs/{id}. With an `Idempotency-Key` header a retried submission "
    "returns the same job; the same key with a different case is a 409 problem.",
    responses=problem_responses(400, 409, 413, 415, 422),
    openapi_extra={"requestBody": job_request_body()},
)
async def submit_job(
    request: Request,
    response: Response,
    session: SessionDep,
    owner: CurrentOwner,
    settings: SettingsDep,
    idempotency_key: Annotated[
        str | None,
        Header(max_length=200, description="Makes a retried submission return the same job"),
    ] = None,
) -> JobPublic:
    body = await read_document(request, settings, allow_yaml=False, validate=_job_create)
    rec, created = await run_in_threadpool(
        _submit, session, owner, body, idempotency_key, settings.max_attempts
    )
    response.headers["Location"] = f"/v1/jobs/{rec.id}"
    if not created:
        response.headers["Idempotent-Replayed"] = "true"
    return job_public(rec)


def _job_create(data: dict[str, Any]) -> JobCreate:
    try:
        return JobCreate.model_validate(data)
    except ValidationError as exc:
        raise validation_problem(exc, data, prefix="case.") from exc


def _conflict(key: str | None) -> ProblemError:
    return ProblemError(
        409,
        f"the Idempotency-Key {key!r} was already used for a submission of a different "
        "case; use a new key for a new submission",
        kind="idempotency-conflict",
    )


def _submit(
    session: Session, owner: str, body: JobCreate, key: str | None, max_attempts: int
) -> tuple[records.JobRecord, bool]:
    if body.case is not None:
        case_id = cases.create_case(session=session, owner=owner, case=body.case).id
    else:
        assert body.case_id is not None
        if cases.get_case(session=session, owner=owner, case_id=body.case_id) is None:
            raise ProblemError(
                422,
                f"case_id: no case with id {body.case_id!r}",
                kind="validation-error",
                errors=[{"field": "case_id", "reason": f"no case with id {body.case_id!r}"}],
            )
        case_id = body.case_id
    try:
        return jobs.submit_job(
            session=session,
            owner=owner,
            case_id=case_id,
            idempotency_key=key,
            max_attempts=max_attempts,
        )
    except records.IdempotencyConflict as exc:
        raise _conflict(key) from exc
    except records.CaseNotFound as exc:
        raise ProblemError(
            422,
            f"case_id: no case with id {case_id!r}",
            kind="validation-error",
            errors=[{"field": "case_id", "reason": f"no case with id {case_id!r}"}],
        ) from exc


@router.get(
    "",
    response_model=JobList,
    summary="List jobs",
    description="Newest first, paginated with limit/offset; filter by state and case_id.",
    responses=problem_responses(422),
)
def list_jobs(
    request: Request,
    session: SessionDep,
    owner: CurrentOwner,
    state: Annotated[JobState | None, Query(description="Only jobs in this state")] = None,
    case_id: Annotated[
        str | None, Query(max_length=64, description="Only jobs of this case")
    ] = None,
    limit: Annotated[int, Query(ge=1, le=500, description="Page size")] = 50,
    offset: Annotated[int, Query(ge=0, le=MAX_OFFSET, description="Jobs to skip")] = 0,
) -> JobList:
    page, total = jobs.list_jobs(
        session=session, owner=owner, state=state, case_id=case_id, limit=limit, offset=offset
    )
    next_url = None
    if offset + len(page) < total:
        params = {k: v for k, v in (("state", state), ("case_id", case_id)) if v is not None}
        params.update(limit=str(limit), offset=str(offset + limit))
        next_url = f"{request.url.path}?{urlencode(params)}"
    return JobList(
        items=[job_public(r) for r in page],
        total=total,
        limit=limit,
        offset=offset,
        next=next_url,
    )


@router.get(
    "/{job_id}", response_model=JobPublic, summary="Read a job", responses=problem_responses(404)
)
def read_job(job_id: str, session: SessionDep, owner: CurrentOwner) -> JobPublic:
    return job_public(find_job(session, owner, job_id))


@router.post(
    "/{job_id}/cancel",
    status_code=202,
    response_model=JobPublic,
    summary="Cancel a job",
    description="A queued job is cancelled at once; a running job stops within a few seconds "
    "(its state turns cancelled). A job that already succeeded or failed is a 409 problem.",
    responses=problem_responses(404, 409),
)
def cancel_job(job_id: str, session: SessionDep, owner: CurrentOwner) -> JobPublic:
    rec = find_job(session, owner, job_id)
    if rec.state in ("succeeded", "failed"):
        raise ProblemError(
            409,
            f"job {job_id} already {rec.state}; there is nothing to cancel",
            kind="job-finished",
            extra={"state": rec.state},
        )
    updated = jobs.request_cancel(session=session, owner=owner, job_id=job_id)
    return job_public(updated or rec)
