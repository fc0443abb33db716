"""Plain-text tables for the command line: statistics and the analysis summary."""

from __future__ import annotations

import math
from collections.abc import Mapping, Sequence
from typing import Any


def fmt(x: Any) -> str:
    """A number to 6 significant digits; other values as text."""
    if isinstance(x, bool) or x is None:
        return "-" if x is None else str(x)
    if isinstance(x, (int, float)):
        f = float(x)
        if math.isnan(f):
            return "nan"
        return f"{f:.6g}"
    return str(x)


def table(headers: Sequence[str], rows: Sequence[Sequence[Any]]) -> str:
    """A left-aligned first column and right-aligned numeric columns."""
    cells = [[fmt(v) for v in row] for row in rows]
    widths = [max([len(h), *(len(r[i]) for r in cells)]) for i, h in enumerate(headers)]
    lines = [
        "  ".join(
            h.ljust(w) if i == 0 else h.rjust(w)
            for i, (h, w) in enumerate(zip(headers, widths, strict=True))
        )
    ]
    lines.append("  ".join("-" * w for w in widths))
    for r in cells:
        lines.append(
            "  ".join(
                c.ljust(w) if i == 0 else c.rjust(w)
                for i, (c, w) in enumerate(zip(r, widths, strict=True))
            )
        )
    return "\n".join(lines)


def statistics_table(rows: Sequence[Mapping[str, Any]]) -> str:
    """Channel, unit, mean, std, min and max; the aggregate rows when there are several seeds."""
    seeds = {str(r.get("seed")) for r in rows}
    chosen = [r for r in rows if str(r.get("seed")) == "all"] if len(seeds) > 1 else list(rows)
    if not chosen:
        return "(no statistics)"
    body = [
        [
            r.get("channel"),
            r.get("unit", ""),
            r.get("mean"),
            r.get("std"),
            r.get("min"),
            r.get("max"),
        ]
        for r in chosen
    ]
    return table(["channel", "unit", "mean", "std", "min", "max"], body)


def _get(d: Any, *keys: str) -> Any:
    for k in keys:
        if not isinstance(d, Mapping) or k not in d:
            return None
        d = d[k]
    return d


def _fx(x: Any, digits: int = 3) -> str:
    """Fixed-point, with round-off such as -1e-15 shown as 0."""
    if not isinstance(x, (int, float)) or isinstance(x, bool):
        return fmt(x)
    text = f"{float(x):.{digits}f}"
    return text[1:] if text.startswith("-") and float(text) == 0 else text


def results_report(summary: Mapping[str, Any]) -> str:
    """The equilibrium (position, heading, offset from rest) and a line table, when present."""
    parts: list[str] = []
    eq = summary.get("equilibrium")
    if isinstance(eq, Mapping):
        parts.append(
            f"equilibrium position  x {_fx(eq.get('x_m'))} m, y {_fx(eq.get('y_m'))} m, "
            f"heading {_fx(eq.get('heading_deg'))} deg"
        )
    off = summary.get("offset_from_rest")
    if isinstance(off, Mapping):
        parts.append(
            f"offset from rest      {_fx(off.get('horizontal_m'))} m horizontal "
            f"(x {_fx(off.get('x_m'))} m, y {_fx(off.get('y_m'))} m), "
            f"heading {_fx(off.get('heading_deg'))} deg"
        )
    lines = summary.get("lines")
    if isinstance(lines, list) and lines and all(isinstance(x, Mapping) for x in lines):
        state = "equilibrium" if any("equilibrium" in x for x in lines) else "rest"
        rows = []
        for ln in lines:
            t = _get(ln, state, "tension_n")
            rows.append(
                [
                    ln.get("name"),
                    ln.get("count"),
                    None if t is None else float(t) / 1e3,
                    _get(ln, state, "horizontal_span_m"),
                    _get(ln, state, "laid_length_m"),
                    _get(ln, state, "safety_factor"),
                ]
            )
        parts.append("")
        parts.append(f"line tensions at {state} (per leg)")
        parts.append(
            table(["line", "legs", "tension [kN]", "span [m]", "laid [m]", "safety factor"], rows)
        )
    return "\n".join(parts)
