"""The Alembic migrations build exactly the schema the models describe."""

from __future__ import annotations

import threading

from alembic import command
from alembic.autogenerate import compare_metadata
from alembic.migration import MigrationContext
from alembic.script import ScriptDirectory
from sqlalchemy import inspect

from store.db import alembic_config, create_db_engine, migrate
from store.models import Base


def test_migrated_schema_matches_the_models(db_engine) -> None:
    with db_engine.connect() as conn:
        ctx = MigrationContext.configure(conn, opts={"compare_type": True})
        diff = compare_metadata(ctx, Base.metadata)
        head = ScriptDirectory.from_config(alembic_config()).get_current_head()
        assert ctx.get_current_revision() == head
    assert diff == []


def test_migrate_is_idempotent(db_engine) -> None:
    migrate(db_engine)
    migrate(db_engine)
    names = set(inspect(db_engine).get_table_names())
    assert {"cases", "jobs", "job_results", "result_chunks", "alembic_version"} <= names


def test_downgrade_to_base_and_back(tmp_path) -> None:
    engine = create_db_engine(f"sqlite:///{tmp_path / 'm.db'}")
    migrate(engine)
    cfg = alembic_config(engine)
    with engine.begin() as conn:
        cfg.attributes["connection"] = conn
        command.downgrade(cfg, "base")
    assert set(inspect(engine).get_table_names()) <= {"alembic_version"}
    migrate(engine)
    assert "result_chunks" in inspect(engine).get_table_names()
    engine.dispose()


def test_concurrent_migrations_on_a_fresh_sqlite_file(tmp_path) -> None:
    url = f"sqlite:///{tmp_path / 'race.db'}"
    errors: list[BaseException] = []

    def run() -> None:
        engine = create_db_engine(url)
        try:
            migrate(engine)
        except BaseException as exc:  # noqa: BLE001 - reported below
            errors.append(exc)
        finally:
            engine.dispose()

    threads = [threading.Thread(target=run) for _ in range(4)]
    for t in threads:
        t.start()
    for t in threads:
        t.join(30)
    assert not errors
    engine = create_db_engine(url)
    assert "jobs" in inspect(engine).get_table_names()
    engine.dispose()
