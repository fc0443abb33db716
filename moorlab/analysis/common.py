"""Pieces shared by the quasi-static analyses: channel sets, statistics rows, summaries."""

from __future__ import annotations

import math
from collections.abc import Callable
from typing import Any

import numpy as np

from engine.mooring.system import MooringLoads, mooring_loads, stiffness_matrix
from moorlab.analysis.translate import ResolvedMooring
from moorlab.case import Case
from moorlab.export import json_number
from moorlab.results import ChannelInfo

Report = Callable[[float, str], None]


def state_channels(case: Case, resolved: ResolvedMooring) -> list[ChannelInfo]:
    """Channels describing one quasi-static state of the moored vessel."""
    chans = [
        ChannelInfo("vessel.x", "m", "Earth-frame X of the reference point"),
        ChannelInfo("vessel.y", "m", "Earth-frame Y of the reference point"),
        ChannelInfo("vessel.heading", "deg", "Heading, anticlockwise from earth X"),
        ChannelInfo("vessel.offset", "m", "Horizontal offset of the reference point from rest"),
    ]
    for p in case.vessel.reported_points:
        chans += [
            ChannelInfo(f"point.{p.name}.x", "m", f"Earth-frame X of point {p.name}"),
            ChannelInfo(f"point.{p.name}.y", "m", f"Earth-frame Y of point {p.name}"),
            ChannelInfo(
                f"point.{p.name}.offset", "m", f"Horizontal offset of point {p.name} from rest"
            ),
        ]
    chans += [
        ChannelInfo("mooring.fx", "N", "Mooring force on the vessel along earth X"),
        ChannelInfo("mooring.fy", "N", "Mooring force on the vessel along earth Y"),
        ChannelInfo("mooring.mz", "N m", "Mooring yaw moment on the vessel about the CoG"),
    ]
    for name in resolved.names:
        chans += [
            ChannelInfo(f"line.{name}.tension", "N", f"Line {name} fairlead tension per leg"),
            ChannelInfo(
                f"line.{name}.horizontal_force", "N", f"Line {name} horizontal force per leg"
            ),
            ChannelInfo(
                f"line.{name}.anchor_uplift", "N", f"Line {name} vertical pull on the anchor"
            ),
            ChannelInfo(
                f"line.{name}.laid_length", "m", f"Line {name} unstretched length on the seabed"
            ),
            ChannelInfo(
                f"line.{name}.utilisation", "-", f"Line {name} tension over its weakest MBL"
            ),
        ]
    return chans


def state_values(
    case: Case, resolved: ResolvedMooring, position: np.ndarray, rest: np.ndarray
) -> np.ndarray:
    """Values of :func:`state_channels` at positions ``(..., 3)``; shape (..., n_channels)."""
    q = np.asarray(position, dtype=float)
    loads: MooringLoads = mooring_loads(resolved.system, q)
    cols = [
        q[..., 0],
        q[..., 1],
        np.degrees(q[..., 2]),
        np.hypot(q[..., 0] - rest[0], q[..., 1] - rest[1]),
    ]
    for p in case.vessel.reported_points:
        px, py = _point_xy(q, p.x_m, p.y_m)
        px0, py0 = _point_xy(rest, p.x_m, p.y_m)
        cols += [px, py, np.hypot(px - px0, py - py0)]
    cols += [loads.force[..., 0], loads.force[..., 1], loads.force[..., 2]]
    with np.errstate(invalid="ignore"):
        util = loads.tension / resolved.mbl_n
    for k in range(len(resolved.names)):
        cols += [
            loads.tension[..., k],
            loads.h[..., k],
            loads.v_anchor[..., k],
            loads.laid_length[..., k],
            util[..., k],
        ]
    return np.stack(cols, axis=-1)


def _point_xy(q: np.ndarray, x_b: float, y_b: float) -> tuple[np.ndarray, np.ndarray]:
    c, s = np.cos(q[..., 2]), np.sin(q[..., 2])
    return q[..., 0] + c * x_b - s * y_b, q[..., 1] + s * x_b + c * y_b


def single_state_statistics(
    channels: list[ChannelInfo], values: np.ndarray
) -> list[dict[str, Any]]:
    """Statistics rows of a deterministic state: one sample, so mean = min = max, std = 0."""
    rows = []
    for ch, v in zip(channels, np.asarray(values, dtype=float), strict=True):
        val = json_number(v)
        rows.append(
            {
                "channel": ch.name,
                "unit": ch.unit,
                "seed": "all",
                "mean": val,
                "std": 0.0 if val is not None else None,
                "min": val,
                "max": val,
            }
        )
    return rows


def stiffness_summary(system, position: np.ndarray) -> dict[str, Any]:
    """The 3x3 restoring stiffness at a position, with its units, as JSON."""
    k = stiffness_matrix(system, position)
    return {
        "dofs": ["x", "y", "yaw"],
        "matrix": [[json_number(v) for v in row] for row in k],
        "units": [["N/m", "N/m", "N/rad"], ["N/m", "N/m", "N/rad"], ["N m/m", "N m/m", "N m/rad"]],
        "frame": "earth",
    }


def position_json(q: np.ndarray) -> dict[str, float]:
    return {"x_m": float(q[0]), "y_m": float(q[1]), "heading_deg": math.degrees(float(q[2]))}


def lines_summary(
    case: Case, resolved: ResolvedMooring, loads_rest: MooringLoads
) -> list[dict[str, Any]]:
    """Per line: material, anchor, span and tension at rest."""
    out = []
    sysm = resolved.system
    for k, ln in enumerate(case.mooring.lines):
        out.append(
            {
                "name": ln.name,
                "count": ln.count,
                "length_m": ln.length_m,
                "segments": [
                    {
                        "length_m": p.length_m,
                        "material": p.label,
                        "submerged_weight_n_m": p.w_n_m,
                        "ea_n": p.ea_n,
                        "mbl_n": json_number(p.mbl_n),
                        "mass_kg_m": json_number(p.mass_kg_m),
                    }
                    for p in resolved.props[k]
                ],
                "anchor": {
                    "x_m": float(sysm.anchors[k, 0]),
                    "y_m": float(sysm.anchors[k, 1]),
                    "z_m": float(sysm.anchors[k, 2]),
                },
                "mbl_n": json_number(resolved.mbl_n[k]),
                "rest": {
                    "tension_n": float(loads_rest.tension[k]),
                    "horizontal_span_m": float(loads_rest.span[k]),
                    "laid_length_m": float(loads_rest.laid_length[k]),
                },
            }
        )
    return out
