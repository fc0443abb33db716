"""Alembic environment for the moorlab store.

``store.db.migrate`` passes an open connection in ``config.attributes["connection"]``; the
command-line ``alembic`` (with ``-x url=...`` or ``MOORLAB_DATABASE_URL``) is supported for
writing new revisions: ``alembic -c store/migrations/alembic.ini revision --autogenerate``.
"""

from __future__ import annotations

import os

from alembic import context

from store.models import Base

config = context.config
target_metadata = Base.metadata


def _configure(connection) -> None:  # type: ignore[no-untyped-def]
    context.configure(
        connection=connection,
        target_metadata=target_metadata,
        render_as_batch=connection.dialect.name == "sqlite",
        compare_type=True,
    )


def run_migrations_online() -> None:
    """Run the migrations on the connection given, or on one opened from the URL."""
    connection = config.attributes.get("connection")
    if connection is not None:
        _configure(connection)
        with context.begin_transaction():
            context.run_migrations()
        return

    from store.db import create_db_engine

    url = (
        context.get_x_argument(as_dictionary=True).get("url")
        or config.get_main_option("sqlalchemy.url")
        or os.environ.get("MOORLAB_DATABASE_URL", "sqlite:///./moorlab.db")
    )
    engine = create_db_engine(url)
    with engine.begin() as conn:
        _configure(conn)
        context.run_migrations()
    engine.dispose()


if context.is_offline_mode():  # pragma: no cover - offline SQL generation is not used
    raise SystemExit("offline migrations are not supported; run against a database")
run_migrations_online()
