"""A study's comparison table: one statistic per channel and variant, with % differences.

The one comparison of a study, used by ``moorlab run`` (:mod:`moorlab.analysis.study`) and by
``/v1/studies`` (:mod:`store.studies`). ``difference_pct = 100 (value - base) / |base|`` (the
definition of ``engine.post.percent_difference``); it is ``None`` where that is undefined (a
base of 0 with another value, or a missing value), because the tables are JSON (no NaN); a base
of 0 and a value of 0 differ by 0 %. Pure Python: the web layer reads it and must not import
the engine.
"""

from __future__ import annotations

import csv
import io
import math
from collections.abc import Mapping, Sequence
from dataclasses import dataclass


def finite_or_none(value: object) -> float | None:
    """``value`` as a float, or None when it is missing, not a number, or not finite."""
    if value is None or isinstance(value, bool):
        return None
    try:
        x = float(value)  # type: ignore[arg-type]
    except (TypeError, ValueError):
        return None
    return x if math.isfinite(x) else None


def percent_difference(value: float | None, base: float | None) -> float | None:
    """``100 (value - base) / |base|``; None when either is None, or when the base is 0 and the
    value is not (a relative difference is undefined); 0 when both are 0 (no difference), as
    ``engine.post.percent_difference`` defines it."""
    if value is None or base is None:
        return None
    if base == 0.0:
        return 0.0 if value == 0.0 else None
    return 100.0 * (value - base) / abs(base)


@dataclass(frozen=True)
class ComparisonRow:
    """One channel: its unit, each variant's value and the non-base variants' % differences."""

    channel: str
    unit: str
    values: dict[str, float | None]
    difference_pct: dict[str, float | None]


def comparison_rows(
    values: Mapping[str, Mapping[str, float | None]],
    *,
    variants: Sequence[str],
    channels: Sequence[str],
    units: Mapping[str, str],
) -> list[ComparisonRow]:
    """Rows of ``channels`` from ``values[variant][channel]``; ``variants[0]`` is the base.

    A channel a variant lacks has the value None there (and no difference).
    """
    base = variants[0]
    rows = []
    for ch in channels:
        vals = {v: finite_or_none(values.get(v, {}).get(ch)) for v in variants}
        pct = {v: percent_difference(vals[v], vals[base]) for v in variants[1:]}
        rows.append(ComparisonRow(ch, units.get(ch, ""), vals, pct))
    return rows


def _cell(x: float | None) -> str:
    return "" if x is None else repr(x)  # shortest round-trip form, as every moorlab CSV


def comparison_csv(rows: Sequence[ComparisonRow], variants: Sequence[str]) -> str:
    """The table as CSV: ``channel``, ``unit``, each variant's value, then for each non-base
    variant ``<variant> vs <base> [%]``; an empty cell is a missing value."""
    base = variants[0]
    out = io.StringIO()
    writer = csv.writer(out, lineterminator="\n")
    writer.writerow(["channel", "unit", *variants, *(f"{v} vs {base} [%]" for v in variants[1:])])
    for r in rows:
        writer.writerow(
            [
                r.channel,
                r.unit,
                *(_cell(r.values[v]) for v in variants),
                *(_cell(r.difference_pct[v]) for v in variants[1:]),
            ]
        )
    return out.getvalue()
