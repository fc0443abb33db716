"""Reading request bodies: size limit (413), media type (415) and syntax (400).

The document itself is parsed by the one case-document reader (:mod:`moorlab.case.io`).

The case and job endpoints read their bodies here rather than through FastAPI's body parsing so
that a case may come as YAML and every failure is a precise problem detail.
"""

from __future__ import annotations

from typing import Any

from fastapi import Request

from app.problems import ProblemError
from moorlab.case.io import JSON_MEDIA_TYPES, YAML_MEDIA_TYPES, CaseFileError, parse_document

JSON_TYPES = JSON_MEDIA_TYPES
YAML_TYPES = YAML_MEDIA_TYPES


def media_type(request: Request) -> str:
    """The request's media type without parameters, lower case ('' when absent)."""
    return request.headers.get("content-type", "").split(";")[0].strip().lower()


async def read_limited(request: Request, max_bytes: int) -> bytes:
    """The whole body, or a 413 problem as soon as it grows past ``max_bytes``."""
    declared = request.headers.get("content-length")
    if declared is not None and declared.isdigit() and int(declared) > max_bytes:
        raise _too_large(max_bytes)
    chunks: list[bytes] = []
    size = 0
    async for chunk in request.stream():
        size += len(chunk)
        if size > max_bytes:
            raise _too_large(max_bytes)
        chunks.append(chunk)
    return b"".join(chunks)


def _too_large(max_bytes: int) -> ProblemError:
    return ProblemError(413, f"the request body is larger than the limit of {max_bytes} bytes")


async def read_document(request: Request, *, max_bytes: int, allow_yaml: bool) -> dict[str, Any]:
    """Parse a JSON (or, when allowed, YAML) object from the body."""
    mtype = media_type(request) or "application/json"
    is_json = mtype in JSON_TYPES or mtype.endswith("+json")
    is_yaml = allow_yaml and mtype in YAML_TYPES
    if not (is_json or is_yaml):
        accepted = "application/json" + (", application/yaml or text/yaml" if allow_yaml else "")
        raise ProblemError(
            415,
            f"unsupported content type {mtype!r}; send {accepted}",
            headers={
                "Accept-Post": ", ".join(sorted(JSON_TYPES | (YAML_TYPES if allow_yaml else set())))
            },
        )
    raw = await read_limited(request, max_bytes)
    try:
        return parse_document(raw, fmt="json" if is_json else "yaml", subject="the request body")
    except CaseFileError as exc:
        if exc.kind == "not-a-mapping":
            raise ProblemError(
                422,
                "the request body must be an object",
                kind="validation-error",
                errors=[{"field": "body", "reason": "expected an object"}],
            ) from exc
        raise ProblemError(400, str(exc), kind="malformed-body") from exc
