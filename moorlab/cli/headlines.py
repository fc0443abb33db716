"""The headline numbers of a result for the command line, per analysis kind, in kN / m / deg / s.

``moorlab run`` and ``moorlab submit`` print :func:`headlines` first (from the result's summary
and statistics rows, which both have), then the statistics, then :func:`warnings_and_notes`.

- static: the equilibrium, the offset from rest and the line tensions;
- restoring: the stiffness at rest and each curve at a few offsets (force, largest tension);
- decay: the damped and undamped period and the damping ratio of the released DOF, and the
  undamped periods of the three low-frequency modes;
- time domain: mean, std, max and MPM of the main channels (vessel position and heading,
  reported-point offsets, line tensions), the line design check (MPM, safety factor,
  utilisations) and the natural periods;
- study: the comparison table of ``moorlab.analysis.study.format_comparison``.
"""

from __future__ import annotations

import fnmatch
import math
from collections.abc import Mapping, Sequence
from typing import Any

from moorlab.cli.format import results_report, statistics_table, table

#: Display units: the SI unit of a value and (display unit, factor to multiply by).
DISPLAY_UNITS: dict[str, tuple[str, float]] = {
    "N": ("kN", 1e-3),
    "N m": ("kN m", 1e-3),
    "N/m": ("kN/m", 1e-3),
    "N m/m": ("kN m/m", 1e-3),
    "rad": ("deg", 180.0 / math.pi),
}
#: The time-domain channels an engineer reads first (glob patterns, in this order).
MAIN_CHANNELS: tuple[str, ...] = (
    "vessel.x",
    "vessel.y",
    "vessel.heading",
    "point.*.offset",
    "line.*.tension",
)
DESIGN_COLUMNS: tuple[tuple[str, str], ...] = (
    ("utilisation_api_intact_dynamic", "util API"),
    ("utilisation_dnv_uls_cc1", "util DNV CC1"),
    ("utilisation_dnv_uls_cc2", "util DNV CC2"),
)


def display(value: Any, unit: str) -> tuple[Any, str]:
    """A value in its display unit (N as kN, rad as deg); other units unchanged."""
    to = DISPLAY_UNITS.get(unit)
    if to is None or not isinstance(value, (int, float)) or isinstance(value, bool):
        return value, DISPLAY_UNITS[unit][0] if unit in DISPLAY_UNITS else unit
    return float(value) * to[1], to[0]


def _r(x: Any, digits: int = 2) -> Any:
    """Round for display (None stays None)."""
    if not isinstance(x, (int, float)) or isinstance(x, bool) or not math.isfinite(x):
        return x
    return round(float(x), digits) + 0.0  # + 0.0: no -0


def _pct(x: Any) -> str:
    return "-" if not isinstance(x, (int, float)) else f"{100.0 * float(x):.2f} %"


def _periods(periods: Sequence[Any]) -> str:
    finite = sorted((float(p) for p in periods if isinstance(p, (int, float))), reverse=True)
    n_inf = len(periods) - len(finite)
    text = ", ".join(f"{p:.1f}" for p in finite) + " s, longest first"
    return text + (f" ({n_inf} without restoring)" if n_inf else "")


def decay_headlines(summary: Mapping[str, Any]) -> str:
    d = summary.get("decay") or {}
    unit = d.get("unit", "")
    n_cycles = len(d.get("damping_ratio") or [])
    parts = [
        f"decay in {d.get('dof')} from {d.get('initial_offset')} {unit}",
        table(
            ["quantity", "value", "unit"],
            [
                ["damped period (peaks)", _r(d.get("period_s")), "s"],
                ["damped period (troughs)", _r(d.get("period_troughs_s")), "s"],
                ["natural period (undamped)", _r(d.get("natural_period_s")), "s"],
                [
                    f"damping ratio (mean of {n_cycles} cycles)",
                    _pct(d.get("damping_ratio_mean")),
                    "",
                ],
            ],
        ),
    ]
    periods = summary.get("undamped_natural_periods_s")
    if isinstance(periods, list) and periods:
        parts.append(
            "undamped natural periods of the LF modes (mooring stiffness, rigid + added mass): "
            + _periods(periods)
        )
    return "\n".join(parts)


def restoring_headlines(summary: Mapping[str, Any]) -> str:
    parts: list[str] = []
    k = (summary.get("stiffness_at_rest") or {}).get("matrix")
    if isinstance(k, list) and len(k) == 3:
        rows = [
            ["surge  Kxx", _r(k[0][0] / 1e3, 1), "kN/m"],
            ["sway   Kyy", _r(k[1][1] / 1e3, 1), "kN/m"],
            ["yaw    Kpsi", _r(k[2][2] / 1e3 * math.pi / 180.0, 1), "kN m/deg"],
        ]
        parts += ["stiffness at rest (earth frame)", table(["dof", "stiffness", "unit"], rows)]
    for c in summary.get("curves") or []:
        points = c.get("points")
        if not points:
            continue
        yaw = c.get("direction") == "yaw"
        what = "yaw" if yaw else f"translation along {c.get('direction'):g} deg"
        unit = c.get("offset_unit", "deg" if yaw else "m")
        f_unit = c.get("restoring_unit", "N m" if yaw else "N")
        rows = []
        for p in points:
            force, shown = display(p.get("restoring"), f_unit)
            rows.append(
                [
                    _r(p.get("offset"), 2),
                    _r(force, 1),
                    _r(p.get("largest_tension_n", math.nan) / 1e3, 1),
                    p.get("largest_tension_line"),
                ]
            )
        parts += [
            "",
            f"{c.get('block')}: {what}",
            table([f"offset [{unit}]", f"restoring [{shown}]", "max tension [kN]", "line"], rows),
        ]
    rest = results_report(summary)
    if rest:
        parts += ["", rest.lstrip("\n")]
    return "\n".join(parts)


def _aggregates(rows: Sequence[Mapping[str, Any]]) -> dict[str, Mapping[str, Any]]:
    seeds = {str(r.get("seed")) for r in rows}
    want = "all" if "all" in seeds else next(iter(seeds), "all")
    return {str(r["channel"]): r for r in rows if str(r.get("seed")) == want}


def time_domain_headlines(summary: Mapping[str, Any], rows: Sequence[Mapping[str, Any]]) -> str:
    agg = _aggregates(rows)
    main = [n for p in MAIN_CHANNELS for n in agg if fnmatch.fnmatchcase(n, p)]
    seen: set[str] = set()
    body = []
    for name in main:
        if name in seen:
            continue
        seen.add(name)
        r = agg[name]
        unit = str(r.get("unit", ""))
        vals = [display(r.get(k), unit)[0] for k in ("mean", "std", "max", "mpm")]
        body.append([name, display(0.0, unit)[1], *(_r(v, 2) for v in vals)])
    n_seeds = len(summary.get("seeds") or []) or 1
    parts = [
        f"main channels ({n_seeds} seed{'s' * (n_seeds != 1)}; MPM: "
        f"{next((r.get('mpm_method') for r in agg.values() if r.get('mpm_method')), '-')})",
        table(["channel", "unit", "mean", "std", "max", "MPM"], body)
        if body
        else "(no main channel in the outputs)",
    ]
    design = [r for r in agg.values() if r.get("safety_factor") is not None]
    if design:
        drows = [
            [
                r["channel"],
                _r(display(r.get("mbl"), "N")[0], 0),
                _r(display(r.get("mpm"), "N")[0], 0),
                _r(r.get("safety_factor"), 2),
                *(_r(r.get(key), 3) for key, _ in DESIGN_COLUMNS),
            ]
            for r in design
        ]
        verified = all(r.get("design_factors_verified") for r in design)
        parts += [
            "",
            "line design check (MPM per leg; utilisation > 1 fails)"
            + ("" if verified else ": the factors are not yet checked against the standards"),
            table(
                ["line", "MBL [kN]", "MPM [kN]", "safety factor", *(h for _, h in DESIGN_COLUMNS)],
                drows,
            ),
        ]
    periods = summary.get("natural_periods_s")
    if isinstance(periods, list) and periods:
        parts.append("\nundamped LF natural periods: " + _periods(periods))
    spectra = summary.get("spectra")
    if isinstance(spectra, Mapping):
        for name, m in spectra.items():
            if isinstance(m, Mapping) and m.get("resolution_hz"):
                parts.append(
                    f"{name}: Welch segment {m.get('segment_s', 0):g} s, resolution "
                    f"{1e3 * m['resolution_hz']:.3g} mHz, {m.get('n_segments')} averages"
                    + (
                        ""
                        if m.get("resolves_lowest_natural_frequency") is not False
                        else " (coarser than a quarter of the lowest natural frequency)"
                    )
                )
    return "\n".join(parts)


def study_headlines(summary: Mapping[str, Any]) -> str:
    from moorlab.analysis.study import format_comparison

    rows = summary.get("comparison")
    if not isinstance(rows, list):
        return str(summary.get("comparison_table", "(no comparison)"))
    variants = [str(summary.get("base", "base"))] + [
        str(v.get("name")) for v in summary.get("variants") or [] if isinstance(v, Mapping)
    ]
    shown = []
    for r in rows:
        unit = str(r.get("unit", ""))
        to = DISPLAY_UNITS.get(unit)
        if to is not None:
            values = {
                k: (None if v is None else v * to[1]) for k, v in (r.get("values") or {}).items()
            }
            r = {**r, "unit": to[0], "values": values}
        shown.append(r)
    member = summary.get("member_analysis", "")
    return (
        f"comparison of {len(variants)} variants ({member}; % difference from "
        f"{variants[0]})\n" + format_comparison(shown, variants)
    )


def headlines(analysis: str, summary: Mapping[str, Any], rows: Sequence[Mapping[str, Any]]) -> str:
    """The numbers an engineer looks for first in a result of ``analysis``."""
    if analysis == "decay":
        return decay_headlines(summary)
    if analysis == "restoring":
        return restoring_headlines(summary)
    if analysis == "time_domain":
        return time_domain_headlines(summary, rows)
    if analysis == "study":
        return study_headlines(summary)
    return results_report(summary)


def warnings_and_notes(summary: Mapping[str, Any]) -> str:
    """The result's warnings and notes, or ''; a study's are its members', each labelled with
    the variants it concerns (none when it concerns all)."""
    parts: list[str] = []
    members = summary.get("members")
    sources: list[tuple[str, Mapping[str, Any]]] = [("", summary)]
    if isinstance(members, Mapping):
        sources += [(str(k), v) for k, v in members.items() if isinstance(v, Mapping)]
    n_members = len(sources) - 1
    for key in ("warnings", "notes"):
        where: dict[str, list[str]] = {}
        for label, s in sources:
            for text in s.get(key) or []:
                if text:
                    where.setdefault(str(text), []).append(label)
        items = []
        for text, labels in where.items():
            named = [lb for lb in labels if lb]
            if not named or len(named) == n_members:
                items.append(f"  - {text}")
            else:
                items.append(f"  - {', '.join(named)}: {text}")
        if items:
            parts += [f"{key} ({len(items)})", *items]
    return "\n".join(parts)


def result_text(
    analysis: str,
    summary: Mapping[str, Any],
    rows: Sequence[Mapping[str, Any]],
    *,
    statistics: bool = True,
) -> str:
    """What ``run`` and ``submit`` print: the headlines, the statistics (not for a study: its
    comparison is the table), then the warnings and notes."""
    parts = [f"{analysis} analysis"]
    head = headlines(analysis, summary, rows)
    if head:
        parts += [head, ""]
    if analysis == "study":
        parts += ["(per-variant statistics: statistics.csv, each row names its variant)", ""]
    elif statistics or not head:
        parts += ["statistics", statistics_table(rows), ""]
    notes = warnings_and_notes(summary)
    if notes:
        parts += [notes, ""]
    return "\n".join(parts)
