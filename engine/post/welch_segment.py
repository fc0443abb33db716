"""The Welch segment length of a record: fine enough for its lowest natural frequency.

A Welch estimate trades resolution ``df = 1 / (nperseg dt)`` against the number of segments it
averages. A moored vessel's slow-drift response is a narrow peak at each low-frequency natural
frequency (0.003-0.011 Hz for a spread-moored FPSO), so the default segment is chosen to put
``bins_per_peak`` bins below the lowest natural frequency, ``df <= f_n,min / bins_per_peak``,
and capped so that the record still gives at least ``min_segments`` averages: the normalised
random error of a density averaged over K independent segments is ``1 / sqrt(K)`` ([2]), 0.35
for 8 (50 %-overlapped Hann segments are nearly independent [1], so slightly more).

References
----------
.. [1] Welch, P.D. (1967) "The use of fast Fourier transform for the estimation of power
   spectra", IEEE Trans. Audio Electroacoustics 15(2), 70-73 (variance of the averaged
   modified periodogram with overlapping segments).
.. [2] Bendat, J.S., Piersol, A.G. (2010) Random Data, 4th ed., Wiley, ch. 8 (random error of
   a PSD estimate averaged over n_d segments, 1/sqrt(n_d)).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

from engine.errors import EngineInputError

#: Bins below the lowest natural frequency (``df <= f_n,min / BINS_PER_PEAK``).
BINS_PER_PEAK = 4
#: Fewest Welch segments the default segment leaves in a record.
MIN_SEGMENTS = 8
#: Shortest segment, samples (also the shortest record a spectrum is taken of).
MIN_NPERSEG = 16


@dataclass(frozen=True)
class SegmentChoice:
    """A Welch segment length and why it was chosen.

    Attributes
    ----------
    nperseg : int
        Segment length, samples.
    segment_s : float
        ``nperseg dt``, s.
    resolution_hz : float
        ``1 / (nperseg dt)``, Hz.
    n_segments : int
        Segments averaged in a record of ``n_samples`` with the overlap.
    target_resolution_hz : float or None
        ``f_n,min / bins_per_peak``; None without a natural frequency.
    resolved : bool or None
        Whether ``resolution_hz <= target_resolution_hz`` (None without a target).
    reason : str
        One sentence for the result: the rule that set the length.
    """

    nperseg: int
    segment_s: float
    resolution_hz: float
    n_segments: int
    target_resolution_hz: float | None
    resolved: bool | None
    reason: str


def n_segments(n_samples: int, nperseg: int, overlap: float = 0.5) -> int:
    """Segments of ``nperseg`` samples with ``floor(overlap nperseg)`` shared, in a record."""
    step = nperseg - int(math.floor(overlap * nperseg))
    return 1 + (n_samples - nperseg) // step


def choose_segment(
    n_samples: int,
    dt: float,
    lowest_natural_frequency_hz: float | None = None,
    *,
    bins_per_peak: int = BINS_PER_PEAK,
    min_segments: int = MIN_SEGMENTS,
    overlap: float = 0.5,
) -> SegmentChoice:
    """The default Welch segment (a power of two, samples) of a record.

    The shortest power of two with ``1 / (nperseg dt) <= f_n,min / bins_per_peak``, capped at
    the longest power of two that leaves ``min_segments`` segments in the record (never below
    ``MIN_NPERSEG`` or above the record). Without a natural frequency (None, or not finite and
    positive), the cap itself: the finest resolution that keeps ``min_segments`` averages.

    Parameters
    ----------
    n_samples : int
        Record length, samples (at least ``MIN_NPERSEG``).
    dt : float
        Sample interval, s.
    lowest_natural_frequency_hz : float, optional
        The system's lowest natural frequency ``f_n,min = 1 / T_n,max``, Hz.
    bins_per_peak : int, optional
        Frequency bins below ``f_n,min`` (default 4).
    min_segments : int, optional
        Fewest segments to average (default 8).
    overlap : float, optional
        Segment overlap fraction in [0, 1) (default 0.5, as :func:`welch_spectrum`).

    Returns
    -------
    SegmentChoice
    """
    if n_samples < MIN_NPERSEG:
        raise EngineInputError(f"n_samples must be at least {MIN_NPERSEG}, got {n_samples}")
    if not (math.isfinite(dt) and dt > 0):
        raise EngineInputError(f"dt must be a finite time step > 0 (s), got {dt!r}")
    if bins_per_peak < 1 or min_segments < 1:
        raise EngineInputError(
            f"bins_per_peak and min_segments must be >= 1, got {bins_per_peak}, {min_segments}"
        )
    if not 0.0 <= overlap < 1.0:
        raise EngineInputError(f"overlap must be in [0, 1), got {overlap!r}")
    cap = MIN_NPERSEG
    while 2 * cap <= n_samples and n_segments(n_samples, 2 * cap, overlap) >= min_segments:
        cap *= 2
    cap = min(cap, n_samples)
    f_n = lowest_natural_frequency_hz
    if f_n is None or not (math.isfinite(f_n) and f_n > 0):
        return _choice(
            n_samples, dt, cap, overlap, None,
            f"no finite natural frequency: the longest power-of-two segment that leaves "
            f"{min_segments} Welch segments in the record",
        )  # fmt: skip
    target = f_n / bins_per_peak
    need = MIN_NPERSEG
    while 1.0 / (need * dt) > target:
        need *= 2
    if need <= cap:
        return _choice(
            n_samples, dt, need, overlap, target,
            f"the shortest power-of-two segment with {bins_per_peak} bins below the lowest "
            f"natural frequency {f_n:.4g} Hz (resolution <= {target:.3g} Hz)",
        )  # fmt: skip
    record_s = n_samples * dt
    needed_s = (need + (min_segments - 1) * (need - int(math.floor(overlap * need)))) * dt
    return _choice(
        n_samples, dt, cap, overlap, target,
        f"limited by the record ({record_s:g} s): {bins_per_peak} bins below the lowest natural "
        f"frequency {f_n:.4g} Hz need {need * dt:g} s segments, and {min_segments} of them need "
        f"a record of {needed_s:g} s (a longer record, or fewer averages, resolves it)",
    )  # fmt: skip


def _choice(
    n: int, dt: float, nperseg: int, overlap: float, target: float | None, reason: str
) -> SegmentChoice:
    res = 1.0 / (nperseg * dt)
    return SegmentChoice(
        nperseg=nperseg,
        segment_s=nperseg * dt,
        resolution_hz=res,
        n_segments=n_segments(n, nperseg, overlap),
        target_resolution_hz=target,
        resolved=None if target is None else bool(res <= target * (1 + 1e-12)),
        reason=reason,
    )
