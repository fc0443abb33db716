"""Shared test fixtures: databases.

``database_url`` is parametrised over a fresh SQLite file and a real PostgreSQL server, so a test
that takes it (or ``db_engine`` / ``db_session``) runs against both. The PostgreSQL server comes
from ``MOORLAB_TEST_POSTGRES_URL`` (default ``postgresql+psycopg://postgres@127.0.0.1:5432/test``);
each test session creates its own uniquely named database there and drops it afterwards. When
the server is unreachable the PostgreSQL tests FAIL with a message saying so; they never skip.
"""

from __future__ import annotations

import os
import uuid
from collections.abc import Iterator

import pytest
from sqlalchemy import create_engine, inspect, text
from sqlalchemy.engine import make_url

POSTGRES_URL_ENV = "MOORLAB_TEST_POSTGRES_URL"
DEFAULT_POSTGRES_URL = "postgresql+psycopg://postgres@127.0.0.1:5432/test"


@pytest.fixture(scope="session")
def postgres_url() -> Iterator[str]:
    """URL of an empty, migrated PostgreSQL database private to this test session."""
    from store.db import create_db_engine, migrate, normalise_url

    admin_url = normalise_url(os.environ.get(POSTGRES_URL_ENV, DEFAULT_POSTGRES_URL))
    admin = create_engine(admin_url, isolation_level="AUTOCOMMIT")
    problem = None
    try:
        conn = admin.connect()
    except Exception as exc:  # noqa: BLE001 - any failure to connect is reported the same way
        problem = f"{type(exc).__name__}: {exc}"
    if problem is not None:
        admin.dispose()
        pytest.fail(
            f"PostgreSQL is required for the tests marked 'postgres' but the server at "
            f"{admin_url.render_as_string()} is unreachable ({problem}). "
            f"Start PostgreSQL or point {POSTGRES_URL_ENV} at one; these tests never skip.",
            pytrace=False,
        )
    name = f"moorlab_test_{uuid.uuid4().hex[:12]}"
    conn.execute(text(f'CREATE DATABASE "{name}"'))
    url = admin_url.set(database=name).render_as_string(hide_password=False)
    try:
        engine = create_db_engine(url)
        migrate(engine)
        engine.dispose()
        yield url
    finally:
        conn.execute(text(f'DROP DATABASE IF EXISTS "{name}" WITH (FORCE)'))
        conn.close()
        admin.dispose()


def _empty_postgres(url: str) -> None:
    engine = create_engine(make_url(url))
    with engine.begin() as conn:
        tables = [t for t in inspect(conn).get_table_names() if t != "alembic_version"]
        if tables:
            conn.execute(text("TRUNCATE " + ", ".join(f'"{t}"' for t in tables) + " CASCADE"))
    engine.dispose()


@pytest.fixture(
    params=["sqlite", pytest.param("postgresql", marks=pytest.mark.postgres)],
)
def database_url(request: pytest.FixtureRequest, tmp_path) -> str:  # type: ignore[no-untyped-def]
    """URL of an empty, migrated database: a SQLite file, or the session's PostgreSQL database."""
    if request.param == "sqlite":
        from store.db import create_db_engine, migrate

        url = f"sqlite:///{tmp_path / 'moorlab.db'}"
        engine = create_db_engine(url)
        migrate(engine)
        engine.dispose()
        return url
    url = request.getfixturevalue("postgres_url")
    _empty_postgres(url)
    return url


@pytest.fixture
def sqlite_url(tmp_path) -> str:  # type: ignore[no-untyped-def]
    """URL of an empty, migrated SQLite file database (for tests that need only one backend)."""
    from store.db import create_db_engine, migrate

    url = f"sqlite:///{tmp_path / 'moorlab.db'}"
    engine = create_db_engine(url)
    migrate(engine)
    engine.dispose()
    return url


@pytest.fixture
def db_engine(database_url: str):  # type: ignore[no-untyped-def]
    """A ``store.db`` engine on ``database_url`` (disposed afterwards)."""
    from store.db import create_db_engine

    engine = create_db_engine(database_url)
    yield engine
    engine.dispose()


@pytest.fixture
def db_session(db_engine):  # type: ignore[no-untyped-def]
    """A session on ``db_engine`` (closed afterwards; store functions commit their own work)."""
    from store.db import make_session_factory

    session = make_session_factory(db_engine)()
    yield session
    session.close()


@pytest.fixture(scope="session")
def fpso_case():  # type: ignore[no-untyped-def]
    """The FPSO DICAS static example case (``examples/fpso_dicas_static.yaml``)."""
    from pathlib import Path

    from moorlab.case import load_case

    return load_case(Path(__file__).resolve().parents[1] / "examples" / "fpso_dicas_static.yaml")
