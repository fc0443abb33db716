"""Writing analysis results: JSON parts in ``job_results``, arrays in chunks.

``write_result`` runs on the caller's connection inside the caller's transaction (the queue
writes a result in the same transaction as the job's final state). The storage layout (row
kinds, the abscissa and seed-mean markers) is defined here; :mod:`store.result_reads` reads it.
"""

from __future__ import annotations

import json
import zlib
from collections.abc import Iterable
from typing import Any

import numpy as np
from sqlalchemy import Connection, Table, insert

from moorlab.export import jsonable
from moorlab.results import AnalysisResult, SeriesBlock
from store import chunks
from store.models import JobResultRow, ResultChunkRow, utcnow

AXIS = -1
"""``seed`` and ``channel_index`` of the chunks holding a block's abscissa."""
SEED_MEAN = -2
"""``seed`` of a spectra block's mean over seeds (stored when it has several seeds)."""
STATISTICS = "statistics"
"""``kind`` of the rows holding the statistics table split by seed (``seed`` N: the rows of seed
N, ``seed`` -1: the rows aggregated over seeds), zlib-compressed JSON, so a table of one seed or
the aggregated table parses a few kB instead of the whole table."""
ENVELOPE = "envelope"
"""``kind`` of the rows holding a series record's min/max envelope (one row per seed and channel,
``count`` runs of ``chunks.ENVELOPE_SAMPLES`` samples)."""
ATTACHMENT = "attachment"
"""``kind`` of the rows holding a result's binary attachments: ``block`` the file name, one row
each, zlib-compressed bytes, ``count`` the uncompressed size."""

CHUNKS: Table = ResultChunkRow.__table__  # type: ignore[assignment]
RESULTS: Table = JobResultRow.__table__  # type: ignore[assignment]
_INSERT_BATCH = 500


def _block_rows(job_id: str, kind: str, block: SeriesBlock) -> Iterable[dict[str, Any]]:
    base = {"job_id": job_id, "kind": kind, "block": block.name}
    for c in chunks.split(block.axis_values, is_axis=True):
        yield {**base, "seed": AXIS, "channel_index": AXIS, **_chunk_columns(c)}
    n = block.axis_values.shape[0]
    for ci in range(len(block.channels)):
        dtype = chunks.storage_dtype(block.values[:, ci, :])
        for seed in range(block.n_seeds):
            record = block.values[seed, ci, :]
            for c in chunks.split(record, dtype=dtype):
                yield {**base, "seed": seed, "channel_index": ci, **_chunk_columns(c)}
            if kind == "series" and n > chunks.ENVELOPE_SAMPLES:
                yield _envelope_row(base, seed, ci, record, dtype)
        if kind == "spectra" and block.n_seeds > 1:
            mean = block.values[:, ci, :].mean(axis=0)
            for c in chunks.split(mean):
                yield {**base, "seed": SEED_MEAN, "channel_index": ci, **_chunk_columns(c)}


def _chunk_columns(c: chunks.EncodedChunk) -> dict[str, Any]:
    return {
        "chunk_index": c.chunk_index,
        "start": c.start,
        "count": c.count,
        "dtype": c.dtype,
        "axis_min": c.axis_min,
        "axis_max": c.axis_max,
        "data": c.data,
    }


def _statistics_rows(job_id: str, rows: list[dict[str, Any]]) -> list[dict[str, Any]]:
    by_seed: dict[int, list[Any]] = {}
    for row in rows:
        seed = row.get("seed")
        key = AXIS if seed == "all" else seed
        if isinstance(key, int) and not isinstance(key, bool):
            by_seed.setdefault(key, []).append(jsonable(row))
    return [
        {
            "job_id": job_id,
            "kind": STATISTICS,
            "block": "",
            "seed": seed,
            "channel_index": AXIS,
            "chunk_index": 0,
            "start": 0,
            "count": len(part),
            "dtype": "json",
            "axis_min": None,
            "axis_max": None,
            "data": zlib.compress(json.dumps(part, separators=(",", ":")).encode(), 6),
        }
        for seed, part in sorted(by_seed.items())
    ]


def _envelope_row(
    base: dict[str, Any], seed: int, ci: int, record: np.ndarray, dtype: str
) -> dict[str, Any]:
    count, data = chunks.encode_envelope(record, dtype)
    return {
        **base,
        "kind": ENVELOPE,
        "seed": seed,
        "channel_index": ci,
        "chunk_index": 0,
        "start": 0,
        "count": count,
        "dtype": dtype,
        "axis_min": None,
        "axis_max": None,
        "data": data,
    }


def _attachment_rows(job_id: str, attachments: dict[str, bytes]) -> list[dict[str, Any]]:
    return [
        {
            "job_id": job_id,
            "kind": ATTACHMENT,
            "block": name,
            "seed": AXIS,
            "channel_index": AXIS,
            "chunk_index": 0,
            "start": 0,
            "count": len(data),
            "dtype": "zlib",
            "axis_min": None,
            "axis_max": None,
            "data": zlib.compress(bytes(data), 6),
        }
        for name, data in attachments.items()
    ]


def write_result(conn: Connection, *, job_id: str, result: AnalysisResult) -> int:
    """Insert a result's chunks and JSON parts on ``conn`` (no commit); returns chunks written.

    The ``job_results`` row goes last: its primary key makes a second write of the same job fail
    as a whole when the caller's transaction rolls back.
    """
    n = 0
    batch: list[dict[str, Any]] = []
    for kind, blocks in (("series", result.series), ("spectra", result.spectra)):
        for block in blocks:
            for row in _block_rows(job_id, kind, block):
                batch.append(row)
                if len(batch) >= _INSERT_BATCH:
                    conn.execute(insert(CHUNKS), batch)
                    n += len(batch)
                    batch = []
    batch.extend(_statistics_rows(job_id, result.statistics))
    batch.extend(_attachment_rows(job_id, result.attachments))
    if batch:
        conn.execute(insert(CHUNKS), batch)
        n += len(batch)
    conn.execute(
        insert(RESULTS).values(
            job_id=job_id,
            meta=jsonable(result.meta()),
            summary=jsonable(result.summary),
            statistics=jsonable(result.statistics),
            created_at=utcnow(),
        )
    )
    return n
