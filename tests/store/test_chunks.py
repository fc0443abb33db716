"""Array encoding: dtype choice, chunking and compression."""

from __future__ import annotations

import numpy as np
import pytest

from store import chunks


def test_float32_only_when_lossless() -> None:
    exact = np.array([0.5, -2.25, 1e6, np.nan, np.inf])
    assert chunks.storage_dtype(exact) == chunks.FLOAT32
    assert chunks.storage_dtype(np.array([0.1])) == chunks.FLOAT64
    assert chunks.storage_dtype(np.array([1e300])) == chunks.FLOAT64


def test_split_and_decode_round_trip() -> None:
    v = np.random.default_rng(0).normal(size=10_000)
    parts = list(chunks.split(v, chunk_samples=4096))
    assert [(p.chunk_index, p.start, p.count) for p in parts] == [
        (0, 0, 4096),
        (1, 4096, 4096),
        (2, 8192, 1808),
    ]
    back = np.concatenate([chunks.decode(p.data, p.dtype, p.count) for p in parts])
    np.testing.assert_array_equal(back, v)
    assert parts[0].axis_min is None


def test_axis_chunks_are_float64_with_bounds() -> None:
    t = np.arange(5000) * 0.5  # float32 would be exact, but an abscissa is always float64
    parts = list(chunks.split(t, is_axis=True, chunk_samples=4096))
    assert {p.dtype for p in parts} == {chunks.FLOAT64}
    assert (parts[1].axis_min, parts[1].axis_max) == (2048.0, 2499.5)


def test_empty_array_and_corrupt_chunk() -> None:
    (only,) = chunks.split(np.zeros(0))
    assert only.count == 0 and chunks.decode(only.data, only.dtype, 0).shape == (0,)
    with pytest.raises(ValueError, match="corrupt"):
        chunks.decode(chunks.encode(np.zeros(3), "<f8"), "<f8", 4)
    with pytest.raises(ValueError, match="1-D"):
        list(chunks.split(np.zeros((2, 2))))
