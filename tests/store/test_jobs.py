"""Store service functions and result storage, against SQLite and PostgreSQL."""

from __future__ import annotations

import json
import time
from datetime import UTC

import numpy as np
import pytest
from sqlalchemy import select, update

from store import cases, jobs, queue, records, result_reads
from store.db import create_db_engine, make_session_factory
from store.models import CaseRow, ResultChunkRow
from tests.store.conftest import N_SEEDS

OWNER = "alice"


@pytest.fixture
def stored(db_engine, db_session, fpso_case, result):  # type: ignore[no-untyped-def]
    """A succeeded job holding the synthetic ``result``; returns its id."""
    case = cases.create_case(session=db_session, owner=OWNER, case=fpso_case)
    job, _ = jobs.submit_job(session=db_session, owner=OWNER, case_id=case.id)
    c = queue.claim_next(engine=db_engine, worker_id="w", lease_seconds=30)
    assert queue.complete(engine=db_engine, job_id=job.id, lease_token=c.lease_token, result=result)
    return job.id


def test_case_round_trip_with_content_hash(db_session, fpso_case) -> None:
    rec = cases.create_case(session=db_session, owner=OWNER, case=fpso_case)
    again = cases.create_case(session=db_session, owner=OWNER, case=fpso_case)
    assert rec == again, "the same content is stored once per owner"
    renamed = cases.create_case(
        session=db_session, owner=OWNER, case=fpso_case.model_copy(update={"name": "renamed"})
    )
    assert renamed.id != rec.id and renamed.content_hash != rec.content_hash
    assert len(rec.content_hash) == 64 and rec.name == fpso_case.name
    assert rec.created_at.tzinfo is UTC
    got = cases.get_case(session=db_session, owner=OWNER, case_id=rec.id)
    assert got == rec
    assert type(fpso_case).model_validate(got.case) == fpso_case
    assert cases.content_hash(got.case) == rec.content_hash
    assert cases.get_case(session=db_session, owner="bob", case_id=rec.id) is None


def test_submit_unknown_or_foreign_case_raises(db_session, fpso_case) -> None:
    rec = cases.create_case(session=db_session, owner=OWNER, case=fpso_case)
    with pytest.raises(records.CaseNotFound):
        jobs.submit_job(session=db_session, owner="bob", case_id=rec.id)
    with pytest.raises(records.CaseNotFound):
        jobs.submit_job(session=db_session, owner=OWNER, case_id="0" * 32)


def test_list_jobs_newest_first_filtered_and_paginated(db_engine, db_session, fpso_case) -> None:
    c1 = cases.create_case(session=db_session, owner=OWNER, case=fpso_case).id
    c2 = cases.create_case(
        session=db_session, owner=OWNER, case=fpso_case.model_copy(update={"name": "second"})
    ).id
    ids = [
        jobs.submit_job(session=db_session, owner=OWNER, case_id=c)[0].id
        for c in (c1, c2, c1, c2, c1)
    ]
    jobs.submit_job(
        session=db_session,
        owner="bob",
        case_id=cases.create_case(session=db_session, owner="bob", case=fpso_case).id,
    )
    queue.claim_next(engine=db_engine, worker_id="w", lease_seconds=30)  # the oldest
    listed, total = jobs.list_jobs(session=db_session, owner=OWNER)
    assert total == 5 and [j.id for j in listed] == ids[::-1]
    listed, total = jobs.list_jobs(session=db_session, owner=OWNER, limit=2, offset=1)
    assert total == 5 and [j.id for j in listed] == ids[::-1][1:3]
    listed, total = jobs.list_jobs(session=db_session, owner=OWNER, case_id=c1)
    assert total == 3 and {j.case_id for j in listed} == {c1}
    listed, total = jobs.list_jobs(session=db_session, owner=OWNER, state="running")
    assert total == 1 and listed[0].id == ids[0]
    assert jobs.queue_counts(session=db_session)["queued"] == 5  # 4 of alice, 1 of bob


def test_result_meta_statistics_and_json_safety(db_session, stored, result) -> None:
    meta = result_reads.get_result_meta(session=db_session, job_id=stored)
    assert meta["analysis"] == "static"
    assert meta["series"] == json.loads(json.dumps(result.meta()["series"]))
    assert meta["summary"] == {"converged": True, "iterations": 7, "residual": None}
    stats = result_reads.get_statistics(session=db_session, job_id=stored)
    assert stats[1]["std"] is None and stats[0]["seed"] == "all"
    assert result_reads.get_result_meta(session=db_session, job_id="0" * 32) is None
    assert result_reads.get_statistics(session=db_session, job_id="0" * 32) is None


def test_load_result_rebuilds_everything(db_session, stored, result) -> None:
    back = result_reads.load_result(session=db_session, job_id=stored)
    assert back.meta() == result.meta()
    for got, want in zip(back.series + back.spectra, result.series + result.spectra, strict=True):
        assert got.name == want.name
        np.testing.assert_array_equal(got.axis_values, want.axis_values)
        np.testing.assert_array_equal(got.values, want.values)
    assert result_reads.load_result(session=db_session, job_id="0" * 32) is None


def test_read_series_window_stride_and_seed(db_session, stored, result) -> None:
    block = result.block("time")
    t = block.axis_values
    start, end, step = 400.0, 900.05, 7  # samples 4000..9000 span chunks 0, 1 and 2
    axis, values = result_reads.read_series(
        session=db_session,
        job_id=stored,
        block="time",
        channels=["line.1.tension", "vessel.surge"],
        start=start,
        end=end,
        step=step,
    )
    sel = np.flatnonzero((t >= start) & (t <= end))[::step]
    np.testing.assert_array_equal(axis, t[sel])
    assert values["line.1.tension"].shape == (N_SEEDS, sel.size)
    np.testing.assert_array_equal(values["line.1.tension"], block.values[:, 0, sel])
    np.testing.assert_array_equal(values["vessel.surge"], block.values[:, 1, sel])

    axis, one = result_reads.read_series(
        session=db_session,
        job_id=stored,
        block="time",
        channels=["vessel.surge"],
        start=None,
        end=None,
        seed=2,
    )
    np.testing.assert_array_equal(axis, t)
    np.testing.assert_array_equal(one["vessel.surge"], block.values[2, 1])

    axis, empty = result_reads.read_series(
        session=db_session,
        job_id=stored,
        block="time",
        channels=["vessel.surge"],
        start=5000.0,
        end=6000.0,
    )
    assert axis.shape == (0,) and empty["vessel.surge"].shape == (N_SEEDS, 0)


def test_float32_channels_are_stored_as_float32_and_read_exactly(db_session, stored) -> None:
    dtypes = dict(
        db_session.execute(
            select(ResultChunkRow.channel_index, ResultChunkRow.dtype).where(
                ResultChunkRow.job_id == stored,
                ResultChunkRow.block == "time",
                ResultChunkRow.kind == "series",
            )
        ).all()
    )
    db_session.commit()
    assert dtypes == {-1: "<f8", 0: "<f8", 1: "<f4"}


def test_a_window_reads_only_its_chunks(db_session, stored, result) -> None:
    # Corrupt every chunk after the first: a read of the first chunk must not touch them.
    db_session.execute(
        update(ResultChunkRow)
        .where(
            ResultChunkRow.job_id == stored,
            ResultChunkRow.block == "time",
            ResultChunkRow.chunk_index > 0,
        )
        .values(data=b"garbage")
    )
    db_session.commit()
    axis, values = result_reads.read_series(
        session=db_session,
        job_id=stored,
        block="time",
        channels=["line.1.tension"],
        start=10.0,
        end=20.0,
    )
    assert axis[0] == pytest.approx(10.0) and axis[-1] == pytest.approx(20.0)
    np.testing.assert_array_equal(
        values["line.1.tension"], result.block("time").values[:, 0, 100:201]
    )
    with pytest.raises(Exception, match="(?i)error|incorrect|invalid"):
        result_reads.read_series(
            session=db_session,
            job_id=stored,
            block="time",
            channels=["line.1.tension"],
            start=500.0,
            end=510.0,
        )


def test_a_stride_larger_than_a_chunk_skips_chunks(db_session, stored, result) -> None:
    db_session.execute(
        update(ResultChunkRow)
        .where(
            ResultChunkRow.job_id == stored,
            ResultChunkRow.channel_index == 0,
            ResultChunkRow.chunk_index == 1,
        )
        .values(data=b"garbage")
    )
    db_session.commit()
    # Samples 0 and 9000 lie in chunks 0 and 2: the corrupt chunk 1 is never read.
    axis, values = result_reads.read_series(
        session=db_session,
        job_id=stored,
        block="time",
        channels=["line.1.tension"],
        start=None,
        end=None,
        step=9000,
    )
    np.testing.assert_array_equal(axis, result.block("time").axis_values[[0, 9000]])
    np.testing.assert_array_equal(
        values["line.1.tension"], result.block("time").values[:, 0, [0, 9000]]
    )


def test_curve_and_spectra_blocks(db_session, stored, result) -> None:
    curve = result.block("restoring.surge")
    axis, values = result_reads.read_series(
        session=db_session,
        job_id=stored,
        block="restoring.surge",
        channels=["force.x"],
        start=-10.0,
        end=10.0,
        seed=0,
    )
    keep = (curve.axis_values >= -10) & (curve.axis_values <= 10)
    np.testing.assert_array_equal(axis, curve.axis_values[keep])
    np.testing.assert_array_equal(values["force.x"], curve.values[0, 0, keep])
    spec = result.spectra[0]
    f, s = result_reads.read_spectra(
        session=db_session,
        job_id=stored,
        block="time",
        channels=["vessel.surge"],
        start=0.05,
        end=0.15,
        step=2,
    )
    keep = np.flatnonzero((spec.axis_values >= 0.05) & (spec.axis_values <= 0.15))[::2]
    np.testing.assert_array_equal(f, spec.axis_values[keep])
    np.testing.assert_array_equal(s["vessel.surge"], spec.values[:, 0, keep])


def test_unknown_block_channel_seed_and_bad_step(db_session, stored) -> None:
    kw = dict(session=db_session, job_id=stored, start=None, end=None)
    with pytest.raises(records.ResultNotFound):
        result_reads.read_series(**kw, block="nope", channels=["vessel.surge"])
    with pytest.raises(records.ResultNotFound):
        result_reads.read_series(**kw | {"job_id": "0" * 32}, block="time", channels=[])
    with pytest.raises(KeyError, match="no channel"):
        result_reads.read_series(**kw, block="time", channels=["line.9.tension"])
    with pytest.raises(KeyError, match="seeds"):
        result_reads.read_series(**kw, block="time", channels=["vessel.surge"], seed=N_SEEDS)
    with pytest.raises(ValueError, match="step"):
        result_reads.read_series(**kw, block="time", channels=["vessel.surge"], step=0)
    with pytest.raises(records.ResultNotFound):
        result_reads.read_spectra(**kw, block="restoring.surge", channels=["force.x"])


def test_timestamps_are_timezone_aware_utc(db_session, stored) -> None:
    job = jobs.get_job(session=db_session, owner=OWNER, job_id=stored)
    for ts in (job.created_at, job.started_at, job.finished_at):
        assert ts.tzinfo is UTC
    assert job.created_at <= job.started_at <= job.finished_at
    row = db_session.scalars(select(CaseRow)).first()
    db_session.commit()
    assert row.created_at.tzinfo is UTC


def test_a_read_only_session_never_blocks_the_queue(sqlite_url, fpso_case) -> None:
    engine = create_db_engine(sqlite_url)
    writer = make_session_factory(engine)()
    reader = make_session_factory(engine, read_only=True)()
    try:
        case_id = cases.create_case(session=writer, owner=OWNER, case=fpso_case).id
        jobs.submit_job(session=writer, owner=OWNER, case_id=case_id)
        reader.execute(select(CaseRow.id)).all()  # a read transaction left open (a slow stream)
        assert reader.in_transaction()
        t0 = time.monotonic()
        assert queue.claim_next(engine=engine, worker_id="w", lease_seconds=30) is not None
        assert time.monotonic() - t0 < 1.0
    finally:
        reader.close()
        writer.close()
        engine.dispose()
