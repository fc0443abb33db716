"""Restoring analysis: offset-force-tension curves about the no-load equilibrium."""

from __future__ import annotations

import math

import numpy as np

from engine.mooring.equilibrium import restoring_curve
from engine.mooring.system import mooring_loads
from moorlab.analysis.common import (
    Report,
    lines_summary,
    position_json,
    single_state_statistics,
    state_channels,
    state_values,
    stiffness_summary,
)
from moorlab.analysis.static import solve_rest
from moorlab.analysis.translate import resolve_mooring
from moorlab.case import Case, RestoringAnalysis
from moorlab.results import AnalysisResult, ChannelInfo, SeriesBlock


def block_name(direction_deg: float) -> str:
    """Series block name of a translation curve, e.g. ``restoring.dir67.5``."""
    return f"restoring.dir{direction_deg % 360.0:g}"


#: Fractions of the curve's offset range summarised in ``curves[].points``.
POINT_FRACTIONS = (0.0, 0.25, 0.5, 0.75, 1.0)


def curve_points(curve, offsets: np.ndarray, names: list[str]) -> list[dict[str, object]]:  # type: ignore[no-untyped-def]
    """The curve at a few offsets (ends, quarters, rest): restoring force or moment and the
    largest line tension with its line."""
    out: list[dict[str, object]] = []
    for f in POINT_FRACTIONS:
        j = int(round(f * (len(offsets) - 1)))
        k = int(np.argmax(curve.tension[j]))
        out.append(
            {
                "offset": float(offsets[j]),
                "restoring": float(curve.restoring[j]),
                "largest_tension_n": float(curve.tension[j, k]),
                "largest_tension_line": names[k],
            }
        )
    return out


def run(case: Case, spec: RestoringAnalysis, report: Report) -> AnalysisResult:
    """Run the restoring analysis ``spec`` (``case.analysis``) of ``case``."""
    resolved = resolve_mooring(case)
    system = resolved.system
    rest = solve_rest(resolved)
    report(0.1, "rest equilibrium found")

    line_channels = [
        ChannelInfo(f"line.{n}.tension", "N", f"Line {n} fairlead tension per leg")
        for n in resolved.names
    ]
    curves: list[tuple[str, float | str, np.ndarray, ChannelInfo, ChannelInfo]] = []
    n = spec.n_points
    translation = np.linspace(-spec.max_offset_m, spec.max_offset_m, n)
    for d in spec.directions_deg:
        curves.append(
            (
                block_name(d),
                math.radians(d),
                translation,
                ChannelInfo("offset", "m", f"Translation from rest along {d:g} deg (earth frame)"),
                ChannelInfo("restoring_force", "N", "Mooring force opposing the offset"),
            )
        )
    if spec.include_yaw:
        yaw = np.linspace(-spec.max_yaw_deg, spec.max_yaw_deg, n)
        curves.append(
            (
                "restoring.yaw",
                "yaw",
                yaw,
                ChannelInfo("yaw", "deg", "Rotation from rest about the CoG"),
                ChannelInfo("restoring_moment", "N m", "Mooring yaw moment opposing the rotation"),
            )
        )

    blocks, extremes = [], []
    for i, (name, direction, offsets, axis, restoring_info) in enumerate(curves):
        engine_offsets = np.radians(offsets) if direction == "yaw" else offsets
        curve = restoring_curve(system, rest, direction, engine_offsets)
        channels = [
            restoring_info,
            ChannelInfo("mooring.fx", "N", "Mooring force on the vessel along earth X"),
            ChannelInfo("mooring.fy", "N", "Mooring force on the vessel along earth Y"),
            ChannelInfo("mooring.mz", "N m", "Mooring yaw moment on the vessel about the CoG"),
            *line_channels,
        ]
        values = np.column_stack(
            [
                curve.restoring,
                curve.force[:, 0],
                curve.force[:, 1],
                curve.force[:, 2],
                curve.tension,
            ]
        ).T[None]
        blocks.append(SeriesBlock(name, axis, offsets, channels, values))
        k_max = int(np.argmax(curve.tension.max(axis=0)))
        j = int(np.argmax(curve.tension[:, k_max]))
        extremes.append(
            {
                "block": name,
                "direction": direction
                if isinstance(direction, str)
                else float(math.degrees(direction)),
                "largest_tension_n": float(curve.tension[j, k_max]),
                "largest_tension_line": resolved.names[k_max],
                "at_offset": float(offsets[j]),
                "offset_unit": axis.unit,
                "restoring_at_max_offset": float(curve.restoring[-1]),
                "restoring_at_min_offset": float(curve.restoring[0]),
                "restoring_unit": restoring_info.unit,
                "points": curve_points(curve, offsets, resolved.names),
            }
        )
        report(0.1 + 0.8 * (i + 1) / len(curves), f"curve {name} done")

    state = state_channels(case, resolved)
    values = state_values(case, resolved, rest, rest)
    summary = {
        "analysis": "restoring",
        "rest": position_json(rest),
        "stiffness_at_rest": stiffness_summary(system, rest),
        "curves": extremes,
        "lines": lines_summary(case, resolved, mooring_loads(system, rest)),
    }
    return AnalysisResult(
        analysis="restoring",
        channels=state,
        statistics=single_state_statistics(state, values),
        summary=summary,
        series=blocks,
    )
