"""The storage layer shared by the API and the workers: the database and everything kept in it.

``store.db`` opens the database (SQLite or PostgreSQL) and migrates it (``store/migrations``,
Alembic), ``store.models`` holds the tables and ``store.records`` the plain records and errors
the store returns. Service functions, one transaction each: ``store.cases`` and ``store.jobs``
(the API's side of the queue), ``store.studies`` (fan-out and comparison), ``store.queue`` (the
workers' side: claim, lease, heartbeat, complete), ``store.result_writes`` and
``store.result_reads`` (results as JSON parts and compressed array chunks, ``store.chunks``).

This package imports ``moorlab`` (the case and result models) and never the web layer, the
workers or the engine.
"""
