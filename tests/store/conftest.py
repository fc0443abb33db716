"""Fixtures of the store tests: a synthetic multi-chunk result (the example case fixture,
``fpso_case``, is in ``tests/conftest.py``)."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from moorlab.results import AnalysisResult, ChannelInfo, SeriesBlock

REPO = Path(__file__).resolve().parents[2]
FPSO_CASE = REPO / "examples" / "fpso_dicas_static.yaml"

N_SAMPLES = 10_000  # three chunks of 4096, 4096 and 1808 samples
N_SEEDS = 3
DT_S = 0.1


def make_result() -> AnalysisResult:
    """A result with a 3-seed time block of several chunks, a curve block and a spectrum.

    ``vessel.surge`` holds float32-representable values (stored as float32, read back exactly);
    ``line.1.tension`` needs float64.
    """
    rng = np.random.default_rng(1234)
    t = np.arange(N_SAMPLES) * DT_S
    tension = rng.normal(1.0e6, 5.0e4, size=(N_SEEDS, N_SAMPLES))
    surge = rng.normal(0.0, 3.0, size=(N_SEEDS, N_SAMPLES)).astype(np.float32).astype(float)
    time_block = SeriesBlock(
        name="time",
        axis=ChannelInfo("time", "s", "time"),
        axis_values=t,
        channels=[
            ChannelInfo("line.1.tension", "N", "fairlead tension of line 1"),
            ChannelInfo("vessel.surge", "m", "surge of the CoG"),
        ],
        values=np.stack([tension, surge], axis=1),
    )
    offset = np.linspace(-30.0, 30.0, 41)
    curve = SeriesBlock(
        name="restoring.surge",
        axis=ChannelInfo("offset", "m", "offset along surge"),
        axis_values=offset,
        channels=[ChannelInfo("force.x", "N", "restoring force")],
        values=(-5.0e4 * offset - 10.0 * offset**3)[None, None, :],
    )
    freq = np.linspace(0.0, 0.5, 257)
    spectrum = SeriesBlock(
        name="time",
        axis=ChannelInfo("frequency", "Hz", "frequency"),
        axis_values=freq,
        channels=[ChannelInfo("vessel.surge", "m**2/Hz", "surge spectrum")],
        values=np.exp(-(((freq - 0.1) / 0.02) ** 2))[None, None, :].repeat(N_SEEDS, 0),
    )
    stats = [
        {
            "channel": "line.1.tension",
            "unit": "N",
            "seed": "all",
            "mean": float(tension.mean()),
            "std": float(tension.std()),
            "min": float(tension.min()),
            "max": float(tension.max()),
        },
        {
            "channel": "vessel.surge",
            "unit": "m",
            "seed": 0,
            "mean": np.float64(surge[0].mean()),
            "std": float("nan"),
            "min": 0.0,
            "max": 1.0,
        },
    ]
    return AnalysisResult(
        analysis="static",
        channels=time_block.channels + curve.channels,
        statistics=stats,
        summary={"converged": True, "iterations": np.int64(7), "residual": float("inf")},
        series=[time_block, curve],
        spectra=[spectrum],
    )


@pytest.fixture
def result() -> AnalysisResult:
    """A fresh synthetic result (see :func:`make_result`)."""
    return make_result()
