"""Array encoding for stored results: chunking, dtype choice and zlib compression.

A channel is stored as float32 when that is lossless (every sample survives the round trip
float64 -> float32 -> float64 exactly, NaN included) and as float64 otherwise; an abscissa is
always float64. Samples are little-endian and zlib-compressed, ``CHUNK_SAMPLES`` per chunk, so
a time window or a decimated view decodes only the chunks it touches.

Each channel record also gets a min/max envelope at write time: the minimum and maximum of every
run of ``ENVELOPE_SAMPLES`` samples (runs aligned to multiples of ``ENVELOPE_SAMPLES`` from the
first sample, so no run crosses a chunk). A coarse envelope view (a plot of a whole 3-hour record)
reads these instead of the samples. NaN is ignored by the envelope unless a run is all NaN.
"""

from __future__ import annotations

import zlib
from collections.abc import Iterator
from dataclasses import dataclass

import numpy as np

CHUNK_SAMPLES = 4096
ENVELOPE_SAMPLES = 64
"""Samples per run of the stored min/max envelope (divides ``CHUNK_SAMPLES``)."""
ZLIB_LEVEL = 1
"""Fast deflate: on simulated records (noisy float64/float32 samples) level 6 compresses no better
(0.911 vs 0.910 of the raw bytes) and takes 1.6x as long; the values are lossless either way."""
FLOAT32 = "<f4"
FLOAT64 = "<f8"


@dataclass(frozen=True)
class EncodedChunk:
    """One compressed run of samples ``[start, start + count)``."""

    chunk_index: int
    start: int
    count: int
    dtype: str
    data: bytes
    axis_min: float | None = None
    axis_max: float | None = None


def storage_dtype(values: np.ndarray) -> str:
    """``<f4`` when float32 holds ``values`` exactly, else ``<f8``."""
    v = np.asarray(values, dtype=np.float64)
    with np.errstate(over="ignore", invalid="ignore"):
        as32 = v.astype(np.float32)
    return FLOAT32 if np.array_equal(as32.astype(np.float64), v, equal_nan=True) else FLOAT64


def encode(values: np.ndarray, dtype: str) -> bytes:
    """Compress a 1-D array as ``dtype`` (``<f4`` or ``<f8``)."""
    return zlib.compress(np.ascontiguousarray(values, dtype=dtype).tobytes(), ZLIB_LEVEL)


def decode(data: bytes, dtype: str, count: int) -> np.ndarray:
    """Decompress a chunk into float64 samples; checks the sample count."""
    out = np.frombuffer(zlib.decompress(data), dtype=dtype).astype(np.float64)
    if out.shape[0] != count:
        raise ValueError(f"corrupt result chunk: {out.shape[0]} samples, expected {count}")
    return out


def split(
    values: np.ndarray,
    *,
    dtype: str | None = None,
    is_axis: bool = False,
    chunk_samples: int = CHUNK_SAMPLES,
) -> Iterator[EncodedChunk]:
    """Encode a 1-D array as chunks of ``chunk_samples`` samples.

    ``dtype`` None chooses with :func:`storage_dtype` (once for the whole array, so all chunks
    of a channel agree). Axis chunks record their minimum and maximum for window queries.
    """
    v = np.asarray(values, dtype=np.float64)
    if v.ndim != 1:
        raise ValueError(f"expected a 1-D array, got shape {v.shape}")
    dt = FLOAT64 if is_axis else (dtype or storage_dtype(v))
    for k, start in enumerate(range(0, max(v.shape[0], 1), chunk_samples)):
        part = v[start : start + chunk_samples]
        lo = hi = None
        if is_axis and part.size and np.isfinite(part).any():
            lo, hi = float(np.nanmin(part)), float(np.nanmax(part))
        yield EncodedChunk(k, start, int(part.shape[0]), dt, encode(part, dt), lo, hi)


def bin_envelope(values: np.ndarray, starts: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Minimum and maximum of ``values[..., starts[k]:starts[k + 1]]`` (the last bin: to the end).

    ``values`` has shape (..., n); ``starts`` (n_bins,) are increasing positions in ``[0, n)``.
    NaN is ignored unless a bin holds nothing else (``numpy.fmin`` / ``fmax``), so the minimum of
    bins' minima is the minimum of their union: envelopes of envelopes are exact.
    """
    v = np.asarray(values, dtype=np.float64)
    idx = np.asarray(starts, dtype=np.intp)
    if idx.size == 0:
        empty = np.zeros((*v.shape[:-1], 0))
        return empty, empty.copy()
    return np.fmin.reduceat(v, idx, axis=-1), np.fmax.reduceat(v, idx, axis=-1)


def encode_envelope(values: np.ndarray, dtype: str) -> tuple[int, bytes]:
    """The stored envelope of a 1-D record: (number of runs, compressed interleaved min/max).

    Min and max of each run are samples of the record, so the record's ``dtype`` holds them exactly.
    """
    v = np.asarray(values, dtype=np.float64)
    lo, hi = bin_envelope(v, np.arange(0, v.shape[0], ENVELOPE_SAMPLES))
    return int(lo.shape[0]), encode(np.stack([lo, hi], axis=-1).reshape(-1), dtype)


def decode_envelope(data: bytes, dtype: str, count: int) -> tuple[np.ndarray, np.ndarray]:
    """Minima and maxima, shape (count,) each, of a stored envelope."""
    pairs = decode(data, dtype, 2 * count).reshape(count, 2)
    return pairs[:, 0], pairs[:, 1]
