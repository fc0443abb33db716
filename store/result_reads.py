"""Reading analysis results stored by :mod:`store.result_writes`.

Reads take a session. Seeds are positions ``0 .. n_seeds-1`` of a block; windows
``[start, end]`` are inclusive and in abscissa units (s for the ``time`` block). A window decodes
only the chunks it touches; envelopes and per-seed statistics have rows of their own.
"""

from __future__ import annotations

import json
import math
import zlib
from collections.abc import Callable, Iterator
from dataclasses import dataclass, replace
from typing import Any

import numpy as np
from sqlalchemy import select
from sqlalchemy.orm import Session

from moorlab.results import AnalysisResult, ChannelInfo, SeriesBlock
from store import chunks
from store.db import transactional
from store.models import CHUNK_KINDS
from store.records import ResultNotFound
from store.result_writes import (
    ATTACHMENT,
    AXIS,
    CHUNKS,
    ENVELOPE,
    RESULTS,
    SEED_MEAN,
    STATISTICS,
)


def _json_parts(session: Session, job_id: str, *columns: str) -> Any:
    """Only the named JSON columns of ``job_results`` (statistics are never parsed for meta)."""
    q = select(*(RESULTS.c[c] for c in columns)).where(RESULTS.c.job_id == job_id)
    return session.execute(q).first()


@transactional
def get_result_meta(*, session: Session, job_id: str) -> dict[str, Any] | None:
    """The result's ``AnalysisResult.meta()`` plus ``summary``; None when there is none."""
    row = _json_parts(session, job_id, "meta", "summary")
    return None if row is None else {**row.meta, "summary": row.summary}


@transactional
def get_statistics(
    *, session: Session, job_id: str, seed: int | str | None = None
) -> list[dict[str, Any]] | None:
    """The statistics rows of a result (stored once with it; no series is read); None if none.

    ``seed`` None or ``"*"``: every row; ``"all"``: the rows aggregated over seeds; N: the rows
    of seed N. A seed's rows are read from their own stored part when there is one.
    """
    if seed is not None and seed != "*":
        key = AXIS if seed == "all" else seed
        part = session.execute(
            select(CHUNKS.c.data).where(*_ident(job_id, STATISTICS, ""), CHUNKS.c.seed == key)
        ).first()
        if part is not None:
            return list(json.loads(zlib.decompress(part.data)))
    row = _json_parts(session, job_id, "statistics")
    if row is None:
        return None
    rows = list(row.statistics)
    return rows if seed is None or seed == "*" else [r for r in rows if r.get("seed") == seed]


@transactional
def read_series(
    *,
    session: Session,
    job_id: str,
    block: str,
    channels: list[str],
    start: float | None = None,
    end: float | None = None,
    step: int = 1,
    seed: int | None = None,
    points: int | None = None,
) -> tuple[np.ndarray, dict[str, np.ndarray]]:
    """Samples of ``channels`` of a series block in the window ``[start, end]``, every ``step``-th.

    ``points`` raises the step so that at most ``points`` samples are returned. Returns the
    abscissa, shape (n,), and per channel an array of shape (n_seeds, n), or (n,) when ``seed``
    is given. Only the chunks overlapping the window (and holding a selected sample) are read.
    Raises ``ResultNotFound`` (a ``KeyError``) for a job without result or an unknown block,
    ``KeyError`` for an unknown channel or seed, ``ValueError`` for ``step < 1``.
    """
    return _read_block(session, job_id, "series", block, channels, start, end, step, seed, points)


@transactional
def read_spectra(
    *,
    session: Session,
    job_id: str,
    block: str,
    channels: list[str],
    start: float | None = None,
    end: float | None = None,
    step: int = 1,
    seed: int | None = None,
    mean_over_seeds: bool = False,
) -> tuple[np.ndarray, dict[str, np.ndarray]]:
    """As :func:`read_series`, for spectra blocks (abscissa: frequency).

    ``mean_over_seeds`` returns, shape (n,) per channel, the mean of the per-seed spectra (stored
    with the result; computed from the seeds for results stored without it).
    """
    if not mean_over_seeds:
        return _read_block(session, job_id, "spectra", block, channels, start, end, step, seed)
    meta = _block_meta(session, job_id, "spectra", block)
    if int(meta["n_seeds"]) == 1:
        return _read_block(session, job_id, "spectra", block, channels, start, end, step, 0)
    ident = _ident(job_id, "spectra", block)
    stored = session.execute(
        select(CHUNKS.c.seed).where(*ident, CHUNKS.c.seed == SEED_MEAN).limit(1)
    ).first()
    if stored is None:
        x, data = _read_block(session, job_id, "spectra", block, channels, start, end, step, None)
        return x, {ch: v.mean(axis=0) for ch, v in data.items()}
    names = _channel_names(meta, channels)
    win = _window(session, ident, start, end, step)
    out = _read_values(session, ident, names, channels, [SEED_MEAN], win)
    return win.axis, {ch: v[0] for ch, v in out.items()}


@dataclass(frozen=True)
class Envelope:
    """Min/max per bin of a window: bin ``k`` holds samples ``first[k] .. last[k]`` (inclusive).

    ``minima[ch]`` and ``maxima[ch]`` have shape (n_seeds, n_bins), or (n_bins,) for one seed.
    ``bin_samples`` is the nominal bin length; ``stored`` says whether the stored envelope was
    used (bins then lie on multiples of ``bin_samples`` from the run holding the first sample).
    """

    first: np.ndarray
    last: np.ndarray
    axis_first: np.ndarray
    axis_last: np.ndarray
    minima: dict[str, np.ndarray]
    maxima: dict[str, np.ndarray]
    bin_samples: int
    stored: bool


@transactional
def read_envelope(
    *,
    session: Session,
    job_id: str,
    block: str,
    channels: list[str],
    start: float | None = None,
    end: float | None = None,
    points: int = 1000,
    seed: int | None = None,
) -> Envelope:
    """The min/max envelope of ``channels`` in ``[start, end]`` in at most about ``points`` bins.

    The bin length is ``ceil(n / points)`` samples for a window of n samples. Bins of at least
    ``chunks.ENVELOPE_SAMPLES`` samples are rounded up to a multiple of it and built from the
    envelope stored at write time (plus the raw samples of at most two partial runs at the window's
    ends), so a coarse view of a long record reads a few hundred bytes per record instead of it.
    """
    if points < 1:
        raise ValueError(f"points must be a positive integer, got {points}")
    meta = _block_meta(session, job_id, "series", block)
    names = _channel_names(meta, channels)
    seeds = _seeds(meta, block, seed)
    ident = _ident(job_id, "series", block)
    win = _window(session, ident, start, end, 1)
    n = win.pos.shape[0]
    size = max(1, math.ceil(n / points))
    contiguous = n > 0 and int(win.pos[-1]) - int(win.pos[0]) == n - 1
    env = None
    if size >= chunks.ENVELOPE_SAMPLES and contiguous:
        env = _stored_envelope(session, job_id, block, meta, names, channels, seeds, win, size)
    if env is None:
        values = _read_values(session, ident, names, channels, seeds, win)
        starts = np.arange(0, n, size)
        ends = np.append(starts[1:], n) - 1
        lo_hi = {ch: chunks.bin_envelope(v, starts) for ch, v in values.items()}
        env = Envelope(
            win.pos[starts] if n else starts,
            win.pos[ends] if n else ends,
            win.axis[starts] if n else np.zeros(0),
            win.axis[ends] if n else np.zeros(0),
            {ch: lh[0] for ch, lh in lo_hi.items()},
            {ch: lh[1] for ch, lh in lo_hi.items()},
            size,
            False,
        )
    if seed is not None:
        env = replace(
            env,
            minima={ch: v[0] for ch, v in env.minima.items()},
            maxima={ch: v[0] for ch, v in env.maxima.items()},
        )
    return env


def _stored_envelope(
    session: Session,
    job_id: str,
    block: str,
    meta: dict[str, Any],
    names: list[str],
    channels: list[str],
    seeds: list[int],
    win: _Window,
    size: int,
) -> Envelope | None:
    ident = _ident(job_id, "series", block)
    run = chunks.ENVELOPE_SAMPLES
    size = math.ceil(size / run) * run
    n_total = int(meta["n_samples"])
    i0, i1 = int(win.pos[0]), int(win.pos[-1]) + 1
    r0, r1 = i0 // run, math.ceil(i1 / run)
    wanted = sorted({names.index(ch) for ch in channels})
    env_ident = _ident(job_id, ENVELOPE, block)
    q = select(
        CHUNKS.c.seed,
        CHUNKS.c.channel_index,
        CHUNKS.c.count.label("n"),
        CHUNKS.c.dtype,
        CHUNKS.c.data,
    ).where(*env_ident, CHUNKS.c.channel_index.in_(wanted), CHUNKS.c.seed.in_(seeds))
    lo = np.full((len(seeds), len(wanted), r1 - r0), np.nan)
    hi = lo.copy()
    found = 0
    for r in session.execute(q):
        mins, maxs = chunks.decode_envelope(r.data, r.dtype, r.n)
        k, c = seeds.index(r.seed), wanted.index(r.channel_index)
        lo[k, c], hi[k, c] = mins[r0:r1], maxs[r0:r1]
        found += 1
    if found < len(seeds) * len(wanted):
        return None  # a result stored before envelopes existed: read the samples
    # Runs cut by the window's ends: their min/max from the samples inside the window.
    partial = [
        (r, max(i0, r * run), min(i1, (r + 1) * run, n_total))
        for r in sorted({r0, r1 - 1})
        if max(i0, r * run) != r * run
        or min(i1, (r + 1) * run, n_total) != min((r + 1) * run, n_total)
    ]
    if partial:
        pos = np.concatenate([np.arange(a, b) for _, a, b in partial])
        sub = _Window(pos, win.axis[pos - i0], win.starts, win.chunk_ids)
        values = _read_values(session, ident, names, [names[i] for i in wanted], seeds, sub)
        offset = 0
        for k_run, a, b in partial:
            for c, i in enumerate(wanted):
                part = values[names[i]][:, offset : offset + b - a]
                lo[:, c, k_run - r0] = np.fmin.reduce(part, axis=-1)
                hi[:, c, k_run - r0] = np.fmax.reduce(part, axis=-1)
            offset += b - a
    per_bin = size // run
    bin_runs = np.arange(0, r1 - r0, per_bin)
    mins, _ = chunks.bin_envelope(lo, bin_runs)
    _, maxs = chunks.bin_envelope(hi, bin_runs)
    first = np.maximum(i0, (r0 + bin_runs) * run)
    last = np.minimum(i1, (r0 + bin_runs + per_bin) * run) - 1
    return Envelope(
        first,
        last,
        win.axis[first - i0],
        win.axis[last - i0],
        {ch: mins[:, wanted.index(names.index(ch))] for ch in channels},
        {ch: maxs[:, wanted.index(names.index(ch))] for ch in channels},
        size,
        True,
    )


def iter_series(
    *,
    session_factory: Callable[[], Session],
    job_id: str,
    block: str,
    channels: list[str],
    start: float | None = None,
    end: float | None = None,
    step: int = 1,
    seeds: list[int] | None = None,
    points: int | None = None,
) -> Iterator[tuple[int, np.ndarray, dict[str, np.ndarray]]]:
    """A window of a series block piece by piece: ``(seed, abscissa (m,), {channel: (m,)})``.

    Seed by seed, one stored chunk at a time, each read in its own short transaction, so a
    streamed CSV of a long multi-seed record holds one chunk of the selected channels in memory.
    ``seeds`` None means all. The pieces concatenate to what :func:`read_series` returns.
    """
    with session_factory() as session:
        meta, names, win, ident = _plan(session, job_id, block, channels, start, end, step, points)
        session.commit()
    for s in seeds if seeds is not None else range(int(meta["n_seeds"])):
        _seeds(meta, block, s)
        for k in range(len(win.chunk_ids)):
            lo, hi = np.searchsorted(win.pos, [win.starts[k], _chunk_end(win, k)])
            if lo == hi:
                continue
            piece = _Window(win.pos[lo:hi], win.axis[lo:hi], win.starts, win.chunk_ids)
            with session_factory() as session:
                values = _read_values(session, ident, names, channels, [s], piece)
                session.commit()
            yield s, piece.axis, {ch: v[0] for ch, v in values.items()}


def _chunk_end(win: _Window, k: int) -> int:
    return int(win.starts[k + 1]) if k + 1 < len(win.starts) else np.iinfo(np.int64).max


def _block_meta(session: Session, job_id: str, kind: str, block: str) -> dict[str, Any]:
    row = _json_parts(session, job_id, "meta")
    if row is None:
        raise ResultNotFound(f"job {job_id} has no stored result")
    for b in row.meta.get(kind, []):
        if b["name"] == block:
            return dict(b)
    raise ResultNotFound(f"job {job_id} has no {kind} block {block!r}")


def _ident(job_id: str, kind: str, block: str) -> tuple[Any, ...]:
    return (CHUNKS.c.job_id == job_id, CHUNKS.c.kind == kind, CHUNKS.c.block == block)


def _channel_names(meta: dict[str, Any], channels: list[str]) -> list[str]:
    names = [c["name"] for c in meta["channels"]]
    for ch in channels:
        if ch not in names:
            raise KeyError(f"block {meta['name']!r} has no channel {ch!r}")
    return names


def _seeds(meta: dict[str, Any], block: str, seed: int | None) -> list[int]:
    n_seeds = int(meta["n_seeds"])
    if seed is not None and not 0 <= seed < n_seeds:
        raise KeyError(f"block {block!r} has seeds 0..{n_seeds - 1}, not {seed}")
    return [seed] if seed is not None else list(range(n_seeds))


@dataclass(frozen=True)
class _Window:
    """Selected sample positions (n,) and abscissae (n,); starts (k,) and ids (k,) of the
    abscissa chunks overlapping the window, in order."""

    pos: np.ndarray
    axis: np.ndarray
    starts: np.ndarray
    chunk_ids: np.ndarray


def _window(
    session: Session,
    ident: tuple[Any, ...],
    start: float | None,
    end: float | None,
    step: int,
    points: int | None = None,
) -> _Window:
    """Decode the abscissa chunks overlapping ``[start, end]``; keep every step-th position."""
    if step < 1:
        raise ValueError(f"step must be a positive integer, got {step}")
    q = select(
        CHUNKS.c.chunk_index,
        CHUNKS.c.start,
        CHUNKS.c.count.label("n"),
        CHUNKS.c.dtype,
        CHUNKS.c.data,
    ).where(*ident, CHUNKS.c.seed == AXIS, CHUNKS.c.channel_index == AXIS)
    if start is not None:
        q = q.where(CHUNKS.c.axis_max >= start)
    if end is not None:
        q = q.where(CHUNKS.c.axis_min <= end)
    pos_parts, axis_parts, starts, ids = [], [], [], []
    for r in session.execute(q.order_by(CHUNKS.c.chunk_index)):
        a = chunks.decode(r.data, r.dtype, r.n)
        keep = np.ones(a.shape, dtype=bool)
        if start is not None:
            keep &= a >= start
        if end is not None:
            keep &= a <= end
        pos_parts.append(r.start + np.flatnonzero(keep))
        axis_parts.append(a[keep])
        starts.append(r.start)
        ids.append(r.chunk_index)
    pos = np.concatenate(pos_parts) if pos_parts else np.zeros(0, dtype=np.int64)
    axis = np.concatenate(axis_parts) if axis_parts else np.zeros(0)
    if points is not None:
        step = max(step, math.ceil(pos.shape[0] / max(points, 1)))
    return _Window(
        pos[::step], axis[::step], np.array(starts, dtype=np.int64), np.array(ids, dtype=np.int64)
    )


def _read_values(
    session: Session,
    ident: tuple[Any, ...],
    names: list[str],
    channels: list[str],
    seeds: list[int],
    win: _Window,
) -> dict[str, np.ndarray]:
    """Samples at ``win.pos`` of ``channels`` and ``seeds``: only the chunks holding one."""
    out = {ch: np.full((len(seeds), win.pos.shape[0]), np.nan) for ch in channels}
    if not win.pos.shape[0] or not channels:
        return out
    holder = np.searchsorted(win.starts, win.pos, "right") - 1
    needed = sorted({int(win.chunk_ids[k]) for k in np.unique(holder)})
    wanted = sorted({names.index(ch) for ch in channels})
    q = select(
        CHUNKS.c.seed,
        CHUNKS.c.channel_index,
        CHUNKS.c.start,
        CHUNKS.c.count.label("n"),
        CHUNKS.c.dtype,
        CHUNKS.c.data,
    ).where(
        *ident,
        CHUNKS.c.channel_index.in_(wanted),
        CHUNKS.c.seed.in_(seeds),
        CHUNKS.c.chunk_index.in_(needed),
    )
    by_index: dict[int, list[str]] = {}
    for ch in channels:
        by_index.setdefault(names.index(ch), []).append(ch)
    row_of_seed = {s: k for k, s in enumerate(seeds)}
    for row in session.execute(q):
        lo, hi = np.searchsorted(win.pos, [row.start, row.start + row.n])
        if lo == hi:
            continue
        values = chunks.decode(row.data, row.dtype, row.n)[win.pos[lo:hi] - row.start]
        for ch in by_index[row.channel_index]:
            out[ch][row_of_seed[row.seed], lo:hi] = values
    return out


def _plan(
    session: Session,
    job_id: str,
    block: str,
    channels: list[str],
    start: float | None,
    end: float | None,
    step: int,
    points: int | None,
) -> tuple[dict[str, Any], list[str], _Window, tuple[Any, ...]]:
    meta = _block_meta(session, job_id, "series", block)
    names = _channel_names(meta, channels)
    ident = _ident(job_id, "series", block)
    return meta, names, _window(session, ident, start, end, step, points), ident


def _read_block(
    session: Session,
    job_id: str,
    kind: str,
    block: str,
    channels: list[str],
    start: float | None,
    end: float | None,
    step: int,
    seed: int | None,
    points: int | None = None,
) -> tuple[np.ndarray, dict[str, np.ndarray]]:
    if step < 1:
        raise ValueError(f"step must be a positive integer, got {step}")
    meta = _block_meta(session, job_id, kind, block)
    names = _channel_names(meta, channels)
    seeds = _seeds(meta, block, seed)
    ident = _ident(job_id, kind, block)
    win = _window(session, ident, start, end, step, points)
    out = _read_values(session, ident, names, channels, seeds, win)
    if seed is not None:
        out = {ch: v[0] for ch, v in out.items()}
    return win.axis, out


def _assemble(meta: dict[str, Any], rows: list[Any]) -> SeriesBlock:
    n, n_seeds, n_ch = int(meta["n_samples"]), int(meta["n_seeds"]), len(meta["channels"])
    axis = np.zeros(n)
    values = np.zeros((n_seeds, n_ch, n))
    for r in rows:
        v = chunks.decode(r.data, r.dtype, r.n)
        if r.channel_index == AXIS:
            axis[r.start : r.start + r.n] = v
        else:
            values[r.seed, r.channel_index, r.start : r.start + r.n] = v
    return SeriesBlock(
        name=meta["name"],
        axis=ChannelInfo(**meta["axis"]),
        axis_values=axis,
        channels=[ChannelInfo(**c) for c in meta["channels"]],
        values=values,
    )


def _attachments(session: Session, job_id: str) -> dict[str, bytes]:
    q = select(CHUNKS.c.block, CHUNKS.c.data).where(
        CHUNKS.c.job_id == job_id, CHUNKS.c.kind == ATTACHMENT
    )
    return {r.block: zlib.decompress(r.data) for r in session.execute(q)}


@transactional
def get_attachments(*, session: Session, job_id: str) -> dict[str, bytes]:
    """A job's binary attachments by file name (empty when it has none)."""
    return _attachments(session, job_id)


@transactional
def load_result(*, session: Session, job_id: str) -> AnalysisResult | None:
    """The whole stored result of a job (for ``moorlab`` tools and tests; the download streams
    block by block instead), or None when there is none."""
    row = _json_parts(session, job_id, "meta", "summary", "statistics")
    if row is None:
        return None
    grouped: dict[tuple[str, str], list[Any]] = {}
    columns = [c for c in CHUNKS.c if c.name != "count"] + [CHUNKS.c.count.label("n")]
    q = select(*columns).where(
        CHUNKS.c.job_id == job_id, CHUNKS.c.kind.in_(CHUNK_KINDS), CHUNKS.c.seed >= AXIS
    )
    for r in session.execute(q):
        grouped.setdefault((r.kind, r.block), []).append(r)
    blocks = {
        kind: [_assemble(b, grouped.get((kind, b["name"]), [])) for b in row.meta.get(kind, [])]
        for kind in CHUNK_KINDS
    }
    return AnalysisResult(
        analysis=row.meta["analysis"],
        channels=[ChannelInfo(**c) for c in row.meta["channels"]],
        statistics=list(row.statistics),
        summary=dict(row.summary),
        series=blocks["series"],
        spectra=blocks["spectra"],
        attachments=_attachments(session, job_id),
    )
