"""Studies: the studies table, and jobs.study_id / jobs.variant.

SQLite cannot add a foreign key to an existing table with ALTER TABLE ... ADD CONSTRAINT, but it
can add a column that carries its own REFERENCES clause (its default being NULL), so the upgrade
never rebuilds ``jobs``. That key has no ON DELETE action, on every backend: SQLite does not
report the action of an inline key, so the models-versus-schema check could not confirm one.

Dropping that column needs a rebuild (SQLite refuses to drop a column used by a foreign key),
and with foreign keys enforced (``store.db`` turns them on; the pragma cannot change inside the
migration's transaction) dropping the old ``jobs`` deletes its rows first, cascading to
``job_results`` and ``result_chunks``: the SQLite downgrade keeps copies of those two tables and
puts them back after the rebuild.

Revision ID: 0002
Revises: 0001
Create Date: 2026-12-13
"""

from __future__ import annotations

import sqlalchemy as sa
from alembic import op

revision = "0002"
down_revision = "0001"
branch_labels = None
depends_on = None

TS = sa.DateTime(timezone=True)
FK_NAME = "fk_jobs_study_id_studies"
KEPT_TABLES = ("job_results", "result_chunks")


def upgrade() -> None:
    op.create_table(
        "studies",
        sa.Column("id", sa.String(32), nullable=False),
        sa.Column("owner", sa.String(200), nullable=False),
        sa.Column("name", sa.String(200), nullable=False),
        sa.Column("base_case_id", sa.String(32), nullable=False),
        sa.Column("variant_names", sa.JSON(), nullable=False),
        sa.Column("idempotency_key", sa.String(200), nullable=True),
        sa.Column("created_at", TS, nullable=False),
        sa.PrimaryKeyConstraint("id", name="pk_studies"),
        sa.ForeignKeyConstraint(
            ["base_case_id"],
            ["cases.id"],
            name="fk_studies_base_case_id_cases",
            ondelete="CASCADE",
        ),
        sa.UniqueConstraint("owner", "idempotency_key", name="uq_studies_owner_idempotency_key"),
    )
    op.create_index("ix_studies_owner_created_at", "studies", ["owner", "created_at"])

    if op.get_bind().dialect.name == "sqlite":
        op.execute(
            f"ALTER TABLE jobs ADD COLUMN study_id VARCHAR(32) CONSTRAINT {FK_NAME} "
            "REFERENCES studies (id)"
        )
    else:
        op.add_column("jobs", sa.Column("study_id", sa.String(32), nullable=True))
        op.create_foreign_key(FK_NAME, "jobs", "studies", ["study_id"], ["id"])
    op.add_column("jobs", sa.Column("variant", sa.String(200), nullable=True))
    op.create_index("ix_jobs_study_id", "jobs", ["study_id"])


def downgrade() -> None:
    op.drop_index("ix_jobs_study_id", table_name="jobs")
    if op.get_bind().dialect.name == "sqlite":
        for table in KEPT_TABLES:
            op.execute(f"CREATE TEMP TABLE _kept_{table} AS SELECT * FROM {table}")
        with op.batch_alter_table("jobs", recreate="always") as batch:
            batch.drop_column("variant")
            batch.drop_column("study_id")
        for table in KEPT_TABLES:
            op.execute(f"INSERT INTO {table} SELECT * FROM _kept_{table}")
            op.execute(f"DROP TABLE _kept_{table}")
    else:
        op.drop_constraint(FK_NAME, "jobs", type_="foreignkey")
        op.drop_column("jobs", "variant")
        op.drop_column("jobs", "study_id")
    op.drop_index("ix_studies_owner_created_at", table_name="studies")
    op.drop_table("studies")
