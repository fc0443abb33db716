"""One case row per owner and content: the (owner, content_hash) index becomes unique.

The case deduplication (``store.cases.insert_or_select_case``) inserts with ``ON CONFLICT DO
NOTHING`` against this index, so concurrent submissions of one new case share one row. Rows
duplicated before (the race this closes) are merged first: jobs and studies are pointed at the
oldest row of their owner and content, and the other rows are deleted.

Revision ID: 0003
Revises: 0002
Create Date: 2026-12-17
"""

from __future__ import annotations

import sqlalchemy as sa
from alembic import op

revision = "0003"
down_revision = "0002"
branch_labels = None
depends_on = None

INDEX = "ix_cases_owner_content_hash"

_FIRST = """(SELECT k.id FROM cases k JOIN cases c
    ON k.owner = c.owner AND k.content_hash = c.content_hash
    WHERE c.id = {column} ORDER BY k.created_at, k.id LIMIT 1)"""


def upgrade() -> None:
    op.execute(sa.text(f"UPDATE jobs SET case_id = {_FIRST.format(column='jobs.case_id')}"))
    op.execute(
        sa.text("UPDATE studies SET base_case_id = " + _FIRST.format(column="studies.base_case_id"))
    )
    op.execute(
        sa.text(
            "DELETE FROM cases WHERE id <> (SELECT k.id FROM cases k WHERE k.owner = cases.owner "
            "AND k.content_hash = cases.content_hash ORDER BY k.created_at, k.id LIMIT 1)"
        )
    )
    op.drop_index(INDEX, table_name="cases")
    op.create_index(INDEX, "cases", ["owner", "content_hash"], unique=True)


def downgrade() -> None:
    op.drop_index(INDEX, table_name="cases")
    op.create_index(INDEX, "cases", ["owner", "content_hash"])
