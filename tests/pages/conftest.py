"""A database with one job of each kind the pages show, and a TestClient on it."""

from __future__ import annotations

from collections.abc import Iterator
from typing import Any

import pytest

from moorlab.case import Case
from store import cases, jobs, queue
from store.db import create_db_engine, make_session_factory
from tests.app.conftest import make_client, run_one_job
from tests.pages.pages_data import (
    OWNER,
    STATIC_EXAMPLE,
    load_example,
    small_restoring_case,
    store_synthetic_job,
)


@pytest.fixture(scope="session")
def site(tmp_path_factory: pytest.TempPathFactory) -> Iterator[dict[str, Any]]:
    """Client and job ids: restoring, static (run for real), timed (synthetic time-domain
    result), failed (an input error) and queued."""
    url = f"sqlite:///{tmp_path_factory.mktemp('pages') / 'db.sqlite'}"
    with make_client(url) as c:
        ids: dict[str, Any] = {"client": c, "url": url}
        for kind, case in (
            ("restoring", small_restoring_case()),
            ("static", load_example(STATIC_EXAMPLE)),
        ):
            r = c.post("/v1/jobs", json={"case": case})
            assert r.status_code == 202, r.text
            run_one_job(url)
            ids[kind] = r.json()["id"]
            assert c.get(f"/v1/jobs/{ids[kind]}").json()["state"] == "succeeded"
        ids["timed"] = store_synthetic_job(url)
        engine = create_db_engine(url)
        session = make_session_factory(engine)()
        data = load_example(STATIC_EXAMPLE)
        case = cases.create_case(session=session, owner=OWNER, case=Case.model_validate(data))
        failed, _ = jobs.submit_job(session=session, owner=OWNER, case_id=case.id)
        claimed = queue.claim_next(engine=engine, worker_id="pages-test", lease_seconds=60)
        assert claimed is not None and claimed.id == failed.id
        queue.fail(
            engine=engine,
            job_id=failed.id,
            lease_token=claimed.lease_token,
            error="line 3: the equilibrium did not converge after 50 iterations",
            error_kind="convergence",
        )
        queued, _ = jobs.submit_job(session=session, owner=OWNER, case_id=case.id)
        session.close()
        engine.dispose()
        ids["failed"], ids["queued"] = failed.id, queued.id
        yield ids
