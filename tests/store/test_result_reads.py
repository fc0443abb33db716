"""Reads of a stored time-domain result: windows, strides, envelopes, spectra means, statistics.

The result is synthetic but complete: a ``time`` block of several seeds spanning several chunks,
its statistics from ``moorlab.analysis.post.time_statistics`` and its spectra from
``time_spectra``, stored through the real queue on SQLite and PostgreSQL. Every read is compared
with numpy slicing of the arrays that were stored.
"""

from __future__ import annotations

import json

import numpy as np
import pytest
from sqlalchemy import delete, update

from moorlab.analysis.post import time_spectra, time_statistics
from moorlab.case import Case
from moorlab.export import jsonable
from moorlab.results import AnalysisResult, ChannelInfo, SeriesBlock
from store import cases, chunks, jobs, queue, result_reads, result_writes
from store.db import make_session_factory
from store.models import ResultChunkRow

OWNER = "public"
CHANNELS = [
    ChannelInfo("vessel.x", "m", "surge of the reference point"),
    ChannelInfo("vessel.y", "m", "sway of the reference point"),
    ChannelInfo("line.1.tension", "N", "fairlead tension of line 1"),
    ChannelInfo("line.2.tension", "N", "fairlead tension of line 2"),
    ChannelInfo("point.bow.x", "m", "x of the bow point"),
    ChannelInfo("force.mooring.x", "N", "mooring force along x"),
]


def make_time_result(
    n_seeds: int = 3, n_samples: int = 10_000, dt_s: float = 0.5
) -> AnalysisResult:
    """A time-domain result: slow drift plus wave-frequency motion per seed, several chunks.

    ``vessel.y`` is float32-representable (stored as float32); the rest need float64.
    """
    rng = np.random.default_rng(2024)
    t = np.arange(n_samples) * dt_s
    values = np.empty((n_seeds, len(CHANNELS), n_samples))
    for s in range(n_seeds):
        phases = rng.uniform(0, 2 * np.pi, size=(len(CHANNELS), 2))
        lf = np.sin(2 * np.pi * t / 120.0 + phases[:, :1])
        wf = np.sin(2 * np.pi * t / 11.0 + phases[:, 1:])
        noise = rng.normal(size=(len(CHANNELS), n_samples))
        values[s] = 3.0 * lf + wf + 0.3 * noise
    values[:, 2:4] = 1.0e6 + 5.0e4 * values[:, 2:4]
    values[:, 5] *= 2.0e5
    values[:, 1] = values[:, 1].astype(np.float32)
    block = SeriesBlock("time", ChannelInfo("time", "s", "Time"), t, CHANNELS, values)
    spectra, method = time_spectra(block)
    return AnalysisResult(
        analysis="dynamic",
        channels=list(CHANNELS),
        statistics=time_statistics(block),
        summary={"spectra": {spectra.name: method}, "duration_s": float(n_samples * dt_s)},
        series=[block],
        spectra=[spectra],
    )


def store_result(engine, session, case: Case, result: AnalysisResult) -> str:  # type: ignore[no-untyped-def]
    """A succeeded job holding ``result``, stored through the queue; returns its id."""
    rec = cases.create_case(session=session, owner=OWNER, case=case)
    job, _ = jobs.submit_job(session=session, owner=OWNER, case_id=rec.id)
    claim = queue.claim_next(engine=engine, worker_id="w", lease_seconds=30)
    assert claim is not None and claim.id == job.id
    assert queue.complete(
        engine=engine, job_id=job.id, lease_token=claim.lease_token, result=result
    )
    return job.id


@pytest.fixture(scope="module")
def time_result() -> AnalysisResult:
    return make_time_result()


@pytest.fixture
def job(db_engine, db_session, fpso_case, time_result) -> str:  # type: ignore[no-untyped-def]
    return store_result(db_engine, db_session, fpso_case, time_result)


def _corrupt(session, job_id: str, *where) -> None:  # type: ignore[no-untyped-def]
    session.execute(
        update(ResultChunkRow)
        .where(ResultChunkRow.job_id == job_id, *where)
        .values(data=b"garbage")
    )
    session.commit()


NAMES = [c.name for c in CHANNELS]


@pytest.mark.parametrize(
    ("start", "end", "step"),
    [(None, None, 1), (100.0, 4321.7, 3), (2047.5, 2048.5, 1), (0.0, 4999.5, 4096), (10.0, 9.0, 1)],
)
def test_windows_and_strides_are_numpy_slices(
    db_session, job, time_result, start, end, step
) -> None:
    block = time_result.block("time")
    t = block.axis_values
    axis, values = result_reads.read_series(
        session=db_session,
        job_id=job,
        block="time",
        channels=NAMES,
        start=start,
        end=end,
        step=step,
    )
    keep = np.ones(t.shape, bool)
    if start is not None:
        keep &= t >= start
    if end is not None:
        keep &= t <= end
    sel = np.flatnonzero(keep)[::step]
    np.testing.assert_array_equal(axis, t[sel])
    for i, name in enumerate(NAMES):
        np.testing.assert_array_equal(values[name], block.values[:, i, sel])


def test_points_caps_the_number_of_samples(db_session, job, time_result) -> None:
    t = time_result.block("time").axis_values
    axis, values = result_reads.read_series(
        session=db_session, job_id=job, block="time", channels=["vessel.x"], points=1000, seed=1
    )
    step = int(np.ceil(t.size / 1000))
    np.testing.assert_array_equal(axis, t[::step])
    assert axis.size <= 1000
    np.testing.assert_array_equal(
        values["vessel.x"], time_result.block("time").values[1, 0, ::step]
    )


def _check_envelope(env, block: SeriesBlock, names: list[str], seeds: list[int]) -> None:  # type: ignore[no-untyped-def]
    """Every bin's min and max against numpy over the bin's samples first..last."""
    assert np.all(env.last >= env.first) and np.all(env.first[1:] == env.last[:-1] + 1)
    np.testing.assert_array_equal(env.axis_first, block.axis_values[env.first])
    np.testing.assert_array_equal(env.axis_last, block.axis_values[env.last])
    for name in names:
        i = block.channel_index(name)
        lo = np.atleast_2d(env.minima[name])
        hi = np.atleast_2d(env.maxima[name])
        for k, (a, b) in enumerate(zip(env.first, env.last, strict=True)):
            part = block.values[seeds, i, a : b + 1]
            np.testing.assert_array_equal(lo[:, k], part.min(axis=-1))
            np.testing.assert_array_equal(hi[:, k], part.max(axis=-1))


def test_envelope_of_small_bins_from_samples(db_session, job, time_result) -> None:
    block = time_result.block("time")
    env = result_reads.read_envelope(
        session=db_session,
        job_id=job,
        block="time",
        channels=["line.1.tension"],
        start=123.25,
        end=3210.0,
        points=500,
    )
    assert not env.stored and env.bin_samples == int(np.ceil(6174 / 500))
    assert env.first[0] == 247 and env.last[-1] == 6420
    assert len(env.first) <= 500
    _check_envelope(env, block, ["line.1.tension"], [0, 1, 2])


def test_envelope_of_the_whole_record_reads_no_sample(db_session, job, time_result) -> None:
    # Corrupt every data chunk of the channels: a coarse envelope needs none of them.
    _corrupt(db_session, job, ResultChunkRow.kind == "series", ResultChunkRow.channel_index >= 0)
    block = time_result.block("time")
    env = result_reads.read_envelope(
        session=db_session, job_id=job, block="time", channels=["vessel.x", "vessel.y"], points=50
    )
    assert env.stored and env.bin_samples % chunks.ENVELOPE_SAMPLES == 0
    assert env.bin_samples >= 10_000 / 50 and len(env.first) <= 50
    assert env.first[0] == 0 and env.last[-1] == 9999
    _check_envelope(env, block, ["vessel.x", "vessel.y"], [0, 1, 2])


def test_envelope_of_a_window_reads_only_its_end_chunks(db_session, job, time_result) -> None:
    # Samples 70..9000: the partial runs at both ends lie in chunks 0 and 2; chunk 1 is corrupt.
    _corrupt(
        db_session,
        job,
        ResultChunkRow.kind == "series",
        ResultChunkRow.chunk_index == 1,
        ResultChunkRow.channel_index >= 0,
    )
    block = time_result.block("time")
    env = result_reads.read_envelope(
        session=db_session,
        job_id=job,
        block="time",
        channels=["force.mooring.x"],
        start=35.0,
        end=4500.0,
        points=40,
        seed=2,
    )
    assert env.stored and env.first[0] == 70 and env.last[-1] == 9000
    assert env.minima["force.mooring.x"].shape == (len(env.first),)
    _check_envelope(env, block, ["force.mooring.x"], [2])


def test_iter_series_pieces_are_the_window(db_engine, db_session, job, time_result) -> None:
    factory = make_session_factory(db_engine, read_only=True)
    names = ["line.2.tension", "point.bow.x"]
    want_x, want = result_reads.read_series(
        session=db_session,
        job_id=job,
        block="time",
        channels=names,
        start=300.0,
        end=4400.0,
        step=5,
    )
    pieces = list(
        result_reads.iter_series(
            session_factory=factory,
            job_id=job,
            block="time",
            channels=names,
            start=300.0,
            end=4400.0,
            step=5,
            seeds=[2, 0],
        )
    )
    assert [p[0] for p in pieces] == [2, 2, 2, 0, 0, 0]  # seed by seed, chunk by chunk
    for seed in (2, 0):
        mine = [p for p in pieces if p[0] == seed]
        np.testing.assert_array_equal(np.concatenate([p[1] for p in mine]), want_x)
        for name in names:
            got = np.concatenate([p[2][name] for p in mine])
            np.testing.assert_array_equal(got, want[name][seed])


def test_spectra_mean_over_seeds(db_session, job, time_result) -> None:
    spec = time_result.spectra[0]
    f, mean = result_reads.read_spectra(
        session=db_session,
        job_id=job,
        block=spec.name,
        channels=["vessel.x", "line.1.tension"],
        mean_over_seeds=True,
    )
    np.testing.assert_array_equal(f, spec.axis_values)
    np.testing.assert_allclose(mean["vessel.x"], spec.values[:, 0].mean(axis=0), rtol=1e-15)
    np.testing.assert_allclose(mean["line.1.tension"], spec.values[:, 2].mean(axis=0), rtol=1e-15)
    # A result stored without the mean rows gets it from the seeds.
    db_session.execute(
        delete(ResultChunkRow).where(
            ResultChunkRow.job_id == job, ResultChunkRow.seed == result_writes.SEED_MEAN
        )
    )
    db_session.commit()
    _, again = result_reads.read_spectra(
        session=db_session,
        job_id=job,
        block=spec.name,
        channels=["vessel.x"],
        mean_over_seeds=True,
    )
    np.testing.assert_allclose(again["vessel.x"], mean["vessel.x"], rtol=1e-14)


def test_statistics_are_stored_once_and_read_without_chunks(db_session, job, time_result) -> None:
    _corrupt(db_session, job)  # every chunk: statistics and meta must not need any
    rows = result_reads.get_statistics(session=db_session, job_id=job)
    assert rows == json.loads(json.dumps(jsonable(time_result.statistics)))
    per_seed = [r for r in rows if r["seed"] != "all"]
    aggregated = [r for r in rows if r["seed"] == "all"]
    assert len(per_seed) == 3 * len(CHANNELS) and len(aggregated) == len(CHANNELS)
    assert all(r["mpm_method"] == "gumbel_mle" for r in aggregated)
    meta = result_reads.get_result_meta(session=db_session, job_id=job)
    assert meta["summary"]["spectra"]["spectra.time"]["method"] == "welch"


def test_statistics_of_one_seed_or_aggregated_come_from_their_own_part(
    db_session, job, time_result
) -> None:
    every = result_reads.get_statistics(session=db_session, job_id=job)
    parts = {
        seed: result_reads.get_statistics(session=db_session, job_id=job, seed=seed)
        for seed in ("all", 0, 2)
    }
    for seed, rows in parts.items():
        assert rows == [r for r in every if r["seed"] == seed] and len(rows) == len(CHANNELS)
    assert result_reads.get_statistics(session=db_session, job_id=job, seed="*") == every
    assert result_reads.get_statistics(session=db_session, job_id=job, seed=7) == []
    # a result stored without the parts: the same rows, filtered from the whole table
    db_session.execute(
        delete(ResultChunkRow).where(
            ResultChunkRow.job_id == job, ResultChunkRow.kind == result_writes.STATISTICS
        )
    )
    db_session.commit()
    for seed, rows in parts.items():
        assert result_reads.get_statistics(session=db_session, job_id=job, seed=seed) == rows


def test_load_result_ignores_envelopes_and_means(db_session, job, time_result) -> None:
    back = result_reads.load_result(session=db_session, job_id=job)
    assert back.meta() == time_result.meta()
    for got, want in zip(
        back.series + back.spectra, time_result.series + time_result.spectra, strict=True
    ):
        np.testing.assert_array_equal(got.values, want.values)


def test_envelope_rows_are_small(db_session, job) -> None:
    from sqlalchemy import func, select

    sizes = dict(
        db_session.execute(
            select(ResultChunkRow.kind, func.sum(func.length(ResultChunkRow.data)))
            .where(ResultChunkRow.job_id == job)
            .group_by(ResultChunkRow.kind)
        ).all()
    )
    db_session.commit()
    # 2 x 157 runs per record against 10,000 samples: about 3 % of the series bytes
    assert sizes["envelope"] < 0.05 * sizes["series"]
