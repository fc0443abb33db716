"""Jobs for the page tests: real restoring and static runs, and a synthetic time-domain result.

The time-domain analyses do not exist yet; the synthetic job (a ``time`` block with vessel and
point tracks, two seeds, and a spectra block) is stored through the queue's own ``complete`` so
that the pages' generic handling of those blocks is exercised now.
"""

from __future__ import annotations

import math
from pathlib import Path
from typing import Any

import numpy as np
import yaml

from moorlab.analysis.post import add_tension_design_check, time_spectra, time_statistics
from moorlab.case import Case
from moorlab.results import AnalysisResult, ChannelInfo, SeriesBlock
from store import cases, jobs, queue
from store.db import create_db_engine, make_session_factory, migrate

ROOT = Path(__file__).resolve().parents[2]
RESTORING_EXAMPLE = ROOT / "examples" / "fpso_dicas_restoring.yaml"
STATIC_EXAMPLE = ROOT / "examples" / "fpso_dicas_static.yaml"
OWNER = "public"


def load_example(path: Path) -> dict[str, Any]:
    return yaml.safe_load(path.read_text(encoding="utf-8"))


def small_restoring_case() -> dict[str, Any]:
    case = load_example(RESTORING_EXAMPLE)
    case["analysis"].update(directions_deg=[0.0, 90.0], n_points=11)
    return case


def synthetic_time_result(case: dict[str, Any], n: int = 20_000) -> AnalysisResult:
    """Two seeds of slow surge/sway motion with tension, and a spectrum, on the case's lines."""
    t = np.linspace(0.0, 2000.0, n)
    seeds = []
    for k in range(2):
        x = 20.0 + 8.0 * np.sin(2 * np.pi * t / 120.0 + k)
        y = 3.0 * np.cos(2 * np.pi * t / 150.0 + k)
        bow_x, bow_y = x + 130.0, y
        tension = 1.2e6 + 2.0e5 * np.sin(2 * np.pi * t / 120.0 + k) + 3e4 * np.sin(t)
        seeds.append([x, y, bow_x, bow_y, tension])
    values = np.array(seeds)
    channels = [
        ChannelInfo("vessel.x", "m", "Earth-frame X of the reference point"),
        ChannelInfo("vessel.y", "m", "Earth-frame Y of the reference point"),
        ChannelInfo("point.bow.x", "m", "Earth-frame X of point bow"),
        ChannelInfo("point.bow.y", "m", "Earth-frame Y of point bow"),
        ChannelInfo("line.1.tension", "N", "Line 1 fairlead tension per leg"),
    ]
    time_block = SeriesBlock("time", ChannelInfo("time", "s", "Time"), t, channels, values)
    f = np.linspace(0.001, 0.5, 500)
    psd = (1e10 / (1 + ((f - 1 / 120.0) / 0.002) ** 2) + 1e7)[None, None, :]
    spectra = SeriesBlock(
        "psd",
        ChannelInfo("frequency", "Hz", "Frequency"),
        f,
        [ChannelInfo("line.1.tension", "N^2/Hz", "Spectral density of line 1 tension")],
        np.repeat(psd, 2, axis=0),
    )
    stats = []
    for seed in (0, 1, "all"):
        v = values if seed == "all" else values[[seed]]
        for i, ch in enumerate(channels):
            row = {
                "channel": ch.name,
                "unit": ch.unit,
                "seed": seed,
                "mean": float(v[:, i].mean()),
                "std": float(v[:, i].std()),
                "min": float(v[:, i].min()),
                "max": float(v[:, i].max()),
                "mpm": float(v[:, i].max() * 1.01),
            }
            if ch.name.endswith("tension"):
                row["utilisation"] = row["max"] / 1.0888e7
            stats.append(row)
    lines = []
    for ln in case["mooring"]["lines"]:
        az = math.radians(float(ln["anchor"]["azimuth_deg"]))
        fx, fy = ln["fairlead"]["x_m"], ln["fairlead"]["y_m"]
        lines.append(
            {
                "name": ln["name"],
                "count": ln.get("count", 1),
                "anchor": {
                    "x_m": fx + 1800 * math.cos(az),
                    "y_m": fy + 1800 * math.sin(az),
                    "z_m": -300.0,
                },
            }
        )
    summary = {"rest": {"x_m": 20.0, "y_m": 0.0, "heading_deg": 0.0}, "lines": lines}
    return AnalysisResult(
        analysis="time_domain",
        channels=channels,
        statistics=stats,
        summary=summary,
        series=[time_block],
        spectra=[spectra],
    )


def single_seed_time_result(case: dict[str, Any], n: int = 4_000) -> AnalysisResult:
    """One seed of a 3-hour-like record through the time-domain analysis' own post-processing
    (statistics with MPMs, the tension design check and the Welch spectra, whose first bin is
    0 Hz), on the case's lines: every column a real time-domain job's table has."""
    t = np.arange(n) * 0.5
    rng = np.random.default_rng(7)
    x = 20.0 + 8.0 * np.sin(2 * np.pi * t / 120.0) + 0.3 * rng.standard_normal(n)
    yaw = 1.5 * np.sin(2 * np.pi * t / 300.0) + 0.05 * rng.standard_normal(n)
    tension = 2.74e6 + 2.0e5 * np.sin(2 * np.pi * t / 120.0) + 4e4 * rng.standard_normal(n)
    channels = [
        ChannelInfo("vessel.x", "m", "Earth-frame X of the reference point"),
        ChannelInfo("vessel.yaw", "deg", "Yaw of the vessel"),
        ChannelInfo("line.1.tension", "N", "Line 1 fairlead tension per leg"),
        ChannelInfo("line.2.tension", "N", "Line 2 fairlead tension per leg"),
    ]
    values = np.array([[x, yaw, tension, 0.9 * tension]])
    block = SeriesBlock("time", ChannelInfo("time", "s", "Time"), t, channels, values)
    stats = time_statistics(block)
    add_tension_design_check(stats, {"line.1.tension": 1.0888e7, "line.2.tension": 1.0888e7})
    spectra, meta = time_spectra(block)
    result = synthetic_time_result(case, n=100)
    summary = {**result.summary, "spectra": {spectra.name: meta}}
    return AnalysisResult(
        analysis="time_domain",
        channels=channels,
        statistics=stats,
        summary=summary,
        series=[block],
        spectra=[spectra],
    )


def store_synthetic_job(url: str, make: Any = None) -> str:
    """Queue a job of the static example and complete it with a synthetic time result (``make``,
    default :func:`synthetic_time_result`)."""
    engine = create_db_engine(url)
    migrate(engine)
    session = make_session_factory(engine)()
    try:
        data = load_example(STATIC_EXAMPLE)
        data["name"] = "Synthetic time-domain result"
        case = cases.create_case(session=session, owner=OWNER, case=Case.model_validate(data))
        job, _ = jobs.submit_job(session=session, owner=OWNER, case_id=case.id)
    finally:
        session.close()
    claimed = queue.claim_next(engine=engine, worker_id="pages-test", lease_seconds=120)
    assert claimed is not None and claimed.id == job.id
    assert queue.complete(
        engine=engine,
        job_id=job.id,
        lease_token=claimed.lease_token,
        result=(make or synthetic_time_result)(case.case),
    )
    engine.dispose()
    return job.id
