"""Benchmark: results post-processing, 50 channels x 100 seeds x 3 h at 0.5 s.

Run ``python bench/results.py`` from the repository root. Times (median over repeats) the
statistics of every record (:func:`engine.post.record_statistics`), their aggregation over
seeds and the seed-averaged Welch spectra (:func:`engine.post.welch_spectrum`) of a
(100, 50, 21600) float64 array (864 MB). Target: under 10 s for statistics plus spectra.
The records are synthesised once, outside the timing: per seed a JONSWAP wave-frequency and a
slow-drift Gaussian record, combined per channel with different weights and a mean, so the
cycle counts are those of mooring responses rather than of white noise.
BLAS and OpenMP threads are pinned to one unless the environment sets them.

Then :func:`read_latency` post-processes the same records as the analyses do, stores them as one
job in a SQLite file and times reads through the HTTP API: the statistics table (target < 20 ms)
and a 10,000-point decimated window of the 100-seed job (target < 100 ms), medians over 100
requests. ``python bench/results.py read [DATABASE_URL]`` runs only that part (PostgreSQL: give
the URL of an empty database).
"""

from __future__ import annotations

import os

for _var in ("OMP_NUM_THREADS", "OPENBLAS_NUM_THREADS", "MKL_NUM_THREADS"):
    os.environ.setdefault(_var, "1")

import math  # noqa: E402
import statistics  # noqa: E402
import time  # noqa: E402
from typing import Any  # noqa: E402

import numpy as np  # noqa: E402

from engine.environment import wave_components, wave_elevation, wave_spectrum  # noqa: E402
from engine.post import aggregate_over_seeds, record_statistics, welch_spectrum  # noqa: E402

DURATION_S = 3 * 3600.0
DT_S = 0.5
N_SEEDS = 100
N_CHANNELS = 50
REPEATS = 3
TARGET_S = 10.0


def synthetic_records() -> np.ndarray:
    """(N_SEEDS, N_CHANNELS, n_t) records: mean + a WF + b LF per channel."""
    t = np.arange(0.0, DURATION_S, DT_S)
    seeds = list(range(N_SEEDS))

    def wf(w: np.ndarray) -> np.ndarray:
        return wave_spectrum("jonswap", w, hs=3.27, tp=13.4, gamma=3.3)

    def lf(w: np.ndarray) -> np.ndarray:  # slow drift near a 120 s natural period
        wn, width = 2 * np.pi / 120.0, 0.01
        return np.exp(-0.5 * ((w - wn) / width) ** 2) / (width * np.sqrt(2 * np.pi))

    kw = {"duration": DURATION_S, "seeds": seeds}
    eta_wf = wave_elevation(
        wave_components(wf, n_components=200, omega_min=0.2, omega_max=2.5, **kw), t
    )
    eta_lf = wave_elevation(
        wave_components(
            lf,
            n_components=100,
            omega_min=0.005,
            omega_max=0.11,
            seeds=[s + 1000 for s in seeds],
            duration=DURATION_S,
        ),
        t,
    )
    rng = np.random.default_rng(0)
    a, b = rng.uniform(0.2, 2.0, N_CHANNELS), rng.uniform(0.2, 2.0, N_CHANNELS)
    mean = rng.uniform(-1.0, 1.0, N_CHANNELS) * 10.0
    out = np.empty((N_SEEDS, N_CHANNELS, t.size))
    for c in range(N_CHANNELS):
        out[:, c, :] = mean[c] + a[c] * eta_wf + b[c] * eta_lf
    return out


READ_REQUESTS = 100
STATS_TARGET_S = 0.020
WINDOW_TARGET_S = 0.100
WINDOW_POINTS = 10_000


def _store_job(url: str, x: np.ndarray) -> tuple[str, float, float]:
    """Post-process ``x`` as the analyses do and store it through the queue in one transaction.

    Returns the job id, the post-processing time and the storage time (s).
    """
    from moorlab.analysis.post import time_spectra, time_statistics
    from moorlab.case import load_case
    from moorlab.results import AnalysisResult, ChannelInfo, SeriesBlock
    from store import cases, jobs, queue
    from store.db import create_db_engine, make_session_factory, migrate

    names = [
        f"{g}.{k}.{q}"
        for g, q, n in (("line", "tension", 20), ("point", "z", 20))
        for k in range(n)
    ]
    names += [f"vessel.{d}" for d in ("x", "y", "heading", "vx", "vy")]
    names += [f"force.{f}.{d}" for f in ("wind", "drift") for d in ("x", "y")] + ["force.current.x"]
    channels = [ChannelInfo(n, "N" if n.startswith(("line", "force")) else "m", n) for n in names]
    t0 = time.perf_counter()
    block = SeriesBlock(
        "time", ChannelInfo("time", "s", "Time"), np.arange(x.shape[-1]) * DT_S, channels, x
    )
    spectra, method = time_spectra(block)
    result = AnalysisResult(
        "dynamic",
        channels,
        time_statistics(block),
        {"spectra": {spectra.name: method}},
        [block],
        [spectra],
    )
    t_post = time.perf_counter() - t0
    engine = create_db_engine(url)
    migrate(engine)
    session = make_session_factory(engine)()
    case = cases.create_case(
        session=session, owner="public", case=load_case("examples/fpso_dicas_static.yaml")
    )
    job, _ = jobs.submit_job(session=session, owner="public", case_id=case.id)
    claim = queue.claim_next(engine=engine, worker_id="bench", lease_seconds=3600)
    assert claim is not None
    t0 = time.perf_counter()
    assert queue.complete(
        engine=engine, job_id=job.id, lease_token=claim.lease_token, result=result
    )
    t_store = time.perf_counter() - t0
    session.close()
    engine.dispose()
    return job.id, t_post, t_store


def _median_request(client: Any, url: str, n: int = READ_REQUESTS) -> tuple[float, int]:
    """Median wall time of ``n`` GETs (after one warm-up) and the response size in bytes."""
    r = client.get(url)
    assert r.status_code == 200, r.text
    times = []
    for _ in range(n):
        t0 = time.perf_counter()
        r = client.get(url)
        times.append(time.perf_counter() - t0)
        assert r.status_code == 200
    return statistics.median(times), len(r.content)


def read_latency(x: np.ndarray | None = None, database_url: str | None = None) -> None:
    """Read latency of a 100-seed, 50-channel, 3-hour job through the HTTP API (TestClient).

    The job is stored in a fresh SQLite file (or at ``database_url``, e.g. a PostgreSQL database;
    the URL's database must be empty), then each request is timed ``READ_REQUESTS`` times without
    ``If-None-Match``. Targets: the statistics table under 20 ms, a 10,000-point decimated window
    under 100 ms (medians).
    """
    import tempfile
    import warnings
    from pathlib import Path

    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        from fastapi.testclient import TestClient

    from app.main import create_app
    from moorlab.settings import Settings

    records = synthetic_records() if x is None else x
    with tempfile.TemporaryDirectory() as tmp:
        url = database_url or f"sqlite:///{Path(tmp) / 'bench.sqlite'}"
        job, t_post, t_store = _store_job(url, records)
        size = Path(tmp, "bench.sqlite").stat().st_size / 1e6 if database_url is None else math.nan
        print(
            f"read latency ({url.split(':')[0]}): job stored in {t_store:.1f} s "
            f"(post-processing {t_post:.1f} s; database {size:.0f} MB for "
            f"{records.nbytes / 1e6:.0f} MB of float64 samples), median over {READ_REQUESTS} "
            "requests:"
        )
        base = f"/v1/jobs/{job}"
        end = (2 * WINDOW_POINTS - 1) * DT_S
        cases = [
            (
                "statistics table, aggregated (?seed=all, 50 rows)",
                f"{base}/statistics?seed=all",
                STATS_TARGET_S,
            ),
            ("statistics table, every seed (5050 rows)", f"{base}/statistics", None),
            ("statistics table, CSV aggregated", f"{base}/statistics?seed=all&format=csv", None),
            (
                f"{WINDOW_POINTS}-point window, one channel and seed (step 2 over 0..{end:g} s)",
                f"{base}/timeseries?channels=line.0.tension&seed=0&start=0&end={end}&step=2",
                WINDOW_TARGET_S,
            ),
            (
                f"{WINDOW_POINTS}-point window as CSV",
                f"{base}/timeseries?channels=line.0.tension&seed=0&start=0&end={end}&step=2&format=csv",
                None,
            ),
            (
                "envelope of the whole record, 100 seeds, 200 bins",
                f"{base}/timeseries?channels=line.0.tension&mode=envelope&points=200",
                None,
            ),
            ("seed-averaged spectra, all 50 channels", f"{base}/spectra?seed=all", None),
        ]
        with TestClient(create_app(Settings(database_url=url))) as client:
            for label, path, target in cases:
                med, nbytes = _median_request(client, path)
                ratio = f"; target {target * 1e3:g} ms, ratio {med / target:.2f}" if target else ""
                print(f"  {label}: {med * 1e3:.1f} ms ({nbytes / 1e3:.0f} kB){ratio}")


def main() -> None:
    t0 = time.perf_counter()
    x = synthetic_records()
    print(
        f"post-processing: {N_SEEDS} seeds x {N_CHANNELS} channels x {x.shape[-1]} samples "
        f"({DURATION_S / 3600:g} h at {DT_S} s, {x.nbytes / 1e6:.0f} MB), "
        f"threads={os.environ['OMP_NUM_THREADS']}; records made in {time.perf_counter() - t0:.1f} s"
    )
    t_stats, t_spec = [], []
    for _ in range(REPEATS):
        t0 = time.perf_counter()
        per_seed = record_statistics(x, DT_S)
        aggregate_over_seeds(per_seed)
        t_stats.append(time.perf_counter() - t0)
        t0 = time.perf_counter()
        spec = welch_spectrum(x, DT_S, seed_axis=0)
        t_spec.append(time.perf_counter() - t0)
    total = [a + b for a, b in zip(t_stats, t_spec, strict=True)]
    med = statistics.median(total)
    print(f"  statistics + aggregation: median {statistics.median(t_stats):.2f} s")
    print(
        f"  Welch spectra (nperseg {spec.nperseg}, {spec.n_segments} segments, "
        f"df {spec.resolution_hz * 1e3:.3f} mHz, seed-averaged): "
        f"median {statistics.median(t_spec):.2f} s"
    )
    print(
        f"  total: median {med:.2f} s over {REPEATS} repeats (min {min(total):.2f}, max "
        f"{max(total):.2f}); target {TARGET_S:g} s, ratio {med / TARGET_S:.2f}"
    )
    print(f"  mean Tz {np.mean(per_seed.tz_s):.1f} s, mean cycles {np.mean(per_seed.n_cycles):.0f}")
    read_latency(x)


if __name__ == "__main__":
    import sys

    if sys.argv[1:2] == ["read"]:  # python bench/results.py read [DATABASE_URL]
        read_latency(database_url=sys.argv[2] if len(sys.argv) > 2 else None)
    else:
        main()
