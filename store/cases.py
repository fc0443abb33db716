"""Store service functions for cases: a case is stored once per owner and content.

Keyword-only arguments; every function is one transaction (``store.db.transactional``).
"""

from __future__ import annotations

import hashlib
import json
from typing import Any

from sqlalchemy import select
from sqlalchemy.orm import Session

from moorlab.case import Case
from store.db import transactional
from store.models import CaseRow
from store.records import CaseRecord

__all__ = ["canonical_json", "content_hash", "create_case", "get_case"]


def canonical_json(data: Any) -> str:
    """Canonical JSON text: sorted keys, no insignificant whitespace, UTF-8."""
    return json.dumps(data, sort_keys=True, separators=(",", ":"), ensure_ascii=False)


def content_hash(case_json: dict[str, Any]) -> str:
    """sha256 (hex) of the canonical JSON of a case."""
    return hashlib.sha256(canonical_json(case_json).encode("utf-8")).hexdigest()


@transactional
def create_case(*, session: Session, owner: str, case: Case) -> CaseRecord:
    """Store a validated case as its canonical JSON with its content hash.

    A case whose content the owner has stored before returns that record: one case, one id, so
    a retried inline job submission with an Idempotency-Key finds its earlier job.
    """
    data = json.loads(canonical_json(case.model_dump(mode="json")))
    digest = content_hash(data)
    existing = session.scalars(
        select(CaseRow)
        .where(CaseRow.owner == owner, CaseRow.content_hash == digest)
        .order_by(CaseRow.created_at)
    ).first()
    if existing is not None:
        return CaseRecord.from_row(existing)
    row = CaseRow(owner=owner, name=case.name, content_hash=digest, case_json=data)
    session.add(row)
    session.flush()
    return CaseRecord.from_row(row)


@transactional
def get_case(*, session: Session, owner: str, case_id: str) -> CaseRecord | None:
    """The owner's case, or None (another owner's case is None too)."""
    row = session.get(CaseRow, case_id)
    return CaseRecord.from_row(row) if row is not None and row.owner == owner else None
