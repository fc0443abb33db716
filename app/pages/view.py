"""What the pages show, in display form: job states and errors in plain words, the case summary,
numbers, times and durations. No I/O; the routes pass records and mappings in."""

from __future__ import annotations

import math
from collections.abc import Mapping
from datetime import UTC, datetime
from typing import Any

from moorlab.states import ERROR_ADVICE

STATE_TEXT = {
    "queued": "Queued: waiting for a worker",
    "running": "Running",
    "succeeded": "Done",
    "failed": "Failed",
    "cancelled": "Cancelled",
}


def explain_error(kind: str | None, message: str | None) -> dict[str, str]:
    """A heading, the job's own message and what to do next."""
    kind = kind or "error"
    return {
        "kind": kind,
        "message": message or "the job failed without a message",
        "advice": ERROR_ADVICE.get(
            kind, "The job did not finish. The message above says why; submit it again to retry."
        ),
    }


def fmt_number(value: Any) -> str:
    """A number for a table cell: thousands grouped above 10^4, six significant digits else."""
    if value is None:
        return "–"
    if isinstance(value, bool) or not isinstance(value, (int, float)):
        return str(value)
    v = float(value)
    if not math.isfinite(v):
        return "–"
    a = abs(v)
    if a == 0.0:
        return "0"
    if a >= 1e4 and a < 1e15:
        return f"{v:,.0f}".replace(",", "\u202f")
    if a < 1e-3:
        return f"{v:.3e}"
    return f"{v:.6g}"


def fmt_sig(value: Any, digits: int = 4) -> str:
    """A number for a table of engineering values: ``digits`` significant figures, no
    exponent between 10^-3 and 10^15 (integers grouped by thin spaces from 10^4 on), trailing
    zeros dropped: 2740, 45.32, 0.4521, 12 346 (thin spaces), 1.23e-05."""
    if value is None:
        return "–"
    if isinstance(value, bool) or not isinstance(value, (int, float)):
        return str(value)
    v = float(value)
    if not math.isfinite(v):
        return "–"
    a = abs(v)
    if a == 0.0:
        return "0"
    if a >= 10.0**digits and a < 1e15:
        return f"{v:,.0f}".replace(",", "\u202f")
    if a < 1e-3:
        return f"{v:.{max(1, digits - 1)}g}"
    text = f"{v:.{digits}g}"
    if "e" in text:  # 9999.6 rounds up to 1e+04 at four figures
        return f"{v:,.0f}".replace(",", "\u202f")
    return text


def quantity(value: Any, unit: str, decimals: int | None = None) -> str:
    """A number and its unit joined by a no-break space; ``decimals`` fixes the decimals (for
    positions and angles, where 7e-14 m is round-off, not information)."""
    if decimals is not None and isinstance(value, (int, float)) and math.isfinite(value):
        text = f"{value:,.{decimals}f}".replace(",", "\u202f")
        if float(text.replace("\u202f", "")) == 0.0:
            text = text.lstrip("-")
    else:
        text = fmt_number(value)
    return f"{text}\u00a0{unit}"


def _pose(p: Mapping[str, Any]) -> str:
    return (
        f"X {quantity(p.get('x_m'), 'm', 2)}, Y {quantity(p.get('y_m'), 'm', 2)}, "
        f"heading {quantity(p.get('heading_deg'), 'deg', 3)}"
    )


def fmt_time(dt: datetime | None) -> str:
    """UTC date and time to the second, e.g. 2026-12-13 08:49:14 UTC."""
    if dt is None:
        return "–"
    if dt.tzinfo is None:
        dt = dt.replace(tzinfo=UTC)
    return dt.astimezone(UTC).strftime("%Y-%m-%d %H:%M:%S UTC")


def iso(dt: datetime | None) -> str:
    if dt is None:
        return ""
    if dt.tzinfo is None:
        dt = dt.replace(tzinfo=UTC)
    return dt.isoformat()


def fmt_duration(seconds: float | None) -> str:
    """0.4 s, 12.3 s, 4 min 05 s, 2 h 03 min."""
    if seconds is None:
        return "–"
    s = float(seconds)
    if s < 60:
        return f"{s:.1f} s"
    if s < 3600:
        return f"{int(s // 60)} min {int(s % 60):02d} s"
    return f"{int(s // 3600)} h {int(s % 3600 // 60):02d} min"


def case_summary(case: Mapping[str, Any]) -> list[tuple[str, str]]:
    """(label, text) pairs describing a case: vessel, mooring, site and analysis, with units."""
    vessel = case.get("vessel", {})
    lines = case.get("mooring", {}).get("lines", [])
    env = case.get("environment", {})
    analysis = case.get("analysis", {})
    rows = [
        ("Vessel", str(vessel.get("name", "–"))),
        (
            "Main dimensions",
            f"length {fmt_number(vessel.get('length_m'))} m, breadth "
            f"{fmt_number(vessel.get('breadth_m'))} m, draft {fmt_number(vessel.get('draft_m'))} m",
        ),
        ("Mass", f"{fmt_number(vessel.get('mass_kg'))} kg"),
        (
            "Mooring",
            f"{len(lines)} lines ({sum(int(ln.get('count', 1)) for ln in lines)} legs)",
        ),
        ("Water depth", f"{fmt_number(env.get('water_depth_m'))} m"),
        ("Analysis", str(analysis.get("kind", "–"))),
    ]
    if analysis.get("kind") == "restoring":
        dirs = ", ".join(f"{float(d):g}" for d in analysis.get("directions_deg", []))
        rows.append(("Directions", f"{dirs} deg"))
        rows.append(("Largest offset", f"{fmt_number(analysis.get('max_offset_m'))} m"))
        if analysis.get("include_yaw"):
            rows.append(("Largest yaw", f"{fmt_number(analysis.get('max_yaw_deg'))} deg"))
    load = analysis.get("steady_load")
    if isinstance(load, Mapping):
        rows.append(
            (
                "Steady load",
                f"Fx {fmt_number(load.get('fx_n'))} N, Fy {fmt_number(load.get('fy_n'))} N, "
                f"Mz {fmt_number(load.get('mz_n_m'))} N m",
            )
        )
    return rows


def summary_facts(analysis: str, summary: Mapping[str, Any]) -> list[tuple[str, str]]:
    """The headline numbers of a result summary, with units (empty for unknown analyses)."""
    facts = []
    rest = summary.get("rest")
    if isinstance(rest, Mapping):
        facts.append(("Rest position", _pose(rest)))
    eq = summary.get("equilibrium")
    if isinstance(eq, Mapping):
        facts.append(("Equilibrium", _pose(eq)))
    off = summary.get("offset_from_rest")
    if isinstance(off, Mapping):
        facts.append(
            (
                "Offset from rest",
                f"{quantity(off.get('horizontal_m'), 'm', 2)} horizontal, "
                f"{quantity(off.get('heading_deg'), 'deg', 3)} in heading",
            )
        )
    for c in summary.get("curves", []) or []:
        direction = c.get("direction")
        where = "yaw" if direction == "yaw" else f"{fmt_number(direction)} deg"
        facts.append(
            (
                f"Curve {c.get('block')} ({where})",
                f"largest tension {quantity(c.get('largest_tension_n'), 'N')} (line "
                f"{c.get('largest_tension_line')}) at "
                f"{quantity(c.get('at_offset'), str(c.get('offset_unit', '')))}",
            )
        )
    return facts
