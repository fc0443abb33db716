"""The default Welch segment: 4 bins below the lowest natural frequency, >= 8 averages.

The rule is checked as a rule (the segment is the shortest that meets the resolution and the
longest that keeps the averages), and on records with two known tones 1.5 mHz apart at
slow-drift frequencies (an FPSO's 0.003-0.011 Hz): the chosen segment separates them, the
previous default (a power of two near an eighth of the record) does not.
"""

from __future__ import annotations

import numpy as np
import pytest

from engine.errors import EngineInputError
from engine.post.spectra import default_nperseg, welch_spectrum
from engine.post.welch_segment import MIN_SEGMENTS, choose_segment, n_segments

DT = 0.5
N_3H = int(3 * 3600 / DT) + 1
F1, F2 = 0.0030, 0.0045  # Hz, two slow-drift tones


def _two_tones(n: int) -> np.ndarray:
    t = np.arange(n) * DT
    rng = np.random.default_rng(7)
    return (
        np.sin(2 * np.pi * F1 * t) + np.sin(2 * np.pi * F2 * t + 1.0) + 0.1 * rng.standard_normal(n)
    )


def _separated(x: np.ndarray, nperseg: int) -> bool:
    """A dip of at least a factor 2 in the PSD between the two tones' bins."""
    w = welch_spectrum(x, DT, nperseg=nperseg)
    f, p = w.frequency_hz, w.psd_per_hz
    k1, k2 = int(np.argmin(abs(f - F1))), int(np.argmin(abs(f - F2)))
    if k2 - k1 < 2:
        return False
    dip = float(p[k1 + 1 : k2].min())
    return dip < 0.5 * min(float(p[k1]), float(p[k2]))


@pytest.mark.parametrize("n", [2_000, 7_201, N_3H, 100_000])
@pytest.mark.parametrize("f_n", [0.003, 0.011, 0.05])
def test_shortest_segment_that_resolves_capped_by_the_averages(n: int, f_n: float) -> None:
    c = choose_segment(n, DT, f_n)
    seg = c.nperseg
    assert seg & (seg - 1) == 0 and c.n_segments == n_segments(n, seg) >= MIN_SEGMENTS
    assert c.resolution_hz == pytest.approx(1 / (seg * DT)) and c.segment_s == seg * DT
    assert c.target_resolution_hz == pytest.approx(f_n / 4)
    if c.resolved:
        assert c.resolution_hz <= f_n / 4
        assert seg == 16 or 1 / (seg / 2 * DT) > f_n / 4  # half the segment would not resolve
    else:
        assert c.resolution_hz > f_n / 4 and "limited by the record" in c.reason
        assert n_segments(n, 2 * seg) < MIN_SEGMENTS  # twice the segment averages too few


def test_fpso_three_hours_resolves_two_slow_drift_tones() -> None:
    x = _two_tones(N_3H)
    c = choose_segment(N_3H, DT, F1)
    assert c.resolved and c.n_segments >= MIN_SEGMENTS
    assert _separated(x, c.nperseg)
    assert not _separated(x, default_nperseg(N_3H))  # the previous default: 0.98 mHz bins


def test_a_short_record_says_what_it_needs() -> None:
    c = choose_segment(1801, DT, 0.003)  # 900 s
    assert c.resolved is False and c.n_segments >= MIN_SEGMENTS
    assert "900.5 s" in c.reason and "2048 s segments" in c.reason


def test_without_a_natural_frequency_the_finest_that_keeps_the_averages() -> None:
    for f in (None, float("inf"), 0.0, float("nan")):
        c = choose_segment(N_3H, DT, f)
        assert c.target_resolution_hz is None and c.resolved is None
        assert c.n_segments >= MIN_SEGMENTS > n_segments(N_3H, 2 * c.nperseg)


def test_bad_inputs_are_named() -> None:
    with pytest.raises(EngineInputError, match="n_samples"):
        choose_segment(10, DT, 0.01)
    with pytest.raises(EngineInputError, match="dt"):
        choose_segment(1000, 0.0, 0.01)
    with pytest.raises(EngineInputError, match="overlap"):
        choose_segment(1000, DT, 0.01, overlap=1.0)
