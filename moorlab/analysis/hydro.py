"""Hydro analysis: the vessel's first-order hydrodynamic database computed with Capytaine.

Builds the hull mesh (ship or barge from the main dimensions, or the inline GDF), runs
:func:`engine.hydro.compute.compute_hydro_database` in the environment's water depth and
density, and returns series blocks against frequency (added mass, damping, RAO amplitudes and
mean drift per heading), the hydrostatics as single-value statistics rows, a summary with the
checks (long-wave heave RAO, symmetry of A and B, the beam-sea short-wave drift limit
1/2 rho g L of a wall-sided body, Faltinsen 1990 sec. 5.3) and the database as an npz
attachment (``hydro_database.npz``, :func:`engine.io.parse_npz` reads it).

Capytaine's Green-function tabulation is kept in ``MOORLAB_HYDRO_CACHE_DIR`` (default
``~/.cache/moorlab/capytaine``): the analysis layer reads that setting, the engine gets a path.
"""

from __future__ import annotations

import math
import time
from pathlib import Path
from typing import Any

import numpy as np

from engine.hydro import HydroDatabase
from engine.hydro.compute import capytaine_module, compute_hydro_database
from engine.hydro.mesh import HullMesh, barge_hull, hydrostatic_properties, ship_hull
from engine.io.gdf import parse_gdf
from engine.io.npz import npz_bytes
from moorlab.analysis.common import Report, single_state_statistics
from moorlab.case import Case
from moorlab.case.hydro_analysis import BargeHull, HydroAnalysis, ShipHull
from moorlab.results import AnalysisResult, ChannelInfo, SeriesBlock
from moorlab.settings import get_settings

ATTACHMENT = "hydro_database.npz"
DOFS = ("surge", "sway", "heave", "roll", "pitch", "yaw")
_PAIRS = ((0, 0), (1, 1), (2, 2), (3, 3), (4, 4), (5, 5), (0, 4), (1, 3))
_MASS_UNITS = ("kg", "kg", "kg", "kg m^2", "kg m^2", "kg m^2", "kg m", "kg m")
_DAMPING_UNITS = (
    "N s/m", "N s/m", "N s/m", "N m s/rad", "N m s/rad", "N m s/rad", "N s/rad", "N s/rad"
)  # fmt: skip


def cache_dir() -> Path:
    """Where Capytaine's tabulation is kept: the ``hydro_cache_dir`` setting
    (``$MOORLAB_HYDRO_CACHE_DIR``) or the user cache."""
    configured = get_settings().hydro_cache_dir
    return configured if configured else Path.home() / ".cache" / "moorlab" / "capytaine"


def build_mesh(case: Case, analysis: HydroAnalysis) -> tuple[HullMesh, int | None]:
    """The hull mesh the analysis asks for, and its open-edge count (GDF meshes only)."""
    v, hull = case.vessel, analysis.hull
    if isinstance(hull, ShipHull):
        ship = ship_hull(
            v.length_m,
            v.breadth_m,
            v.draft_m,
            hull.block_coefficient,
            panel_size=analysis.panel_size_m,
            bilge_radius=hull.bilge_radius_m,
            parallel_midbody=hull.parallel_midbody,
        )
        return ship, None
    if isinstance(hull, BargeHull):
        barge = barge_hull(
            v.length_m,
            v.breadth_m,
            v.draft_m,
            panel_size=analysis.panel_size_m,
            bilge_radius=hull.bilge_radius_m,
        )
        return barge, None
    gdf = parse_gdf(hull.gdf, "analysis.hull.gdf")
    return gdf.hull_mesh(), gdf.open_edges


def _inputs(case: Case, a: HydroAnalysis) -> dict[str, Any]:
    v = case.vessel
    if a.kg_m is not None:
        cog_z, cog_from = a.kg_m - v.draft_m, f"kg_m {a.kg_m:g} m above the keel"
    elif a.cog_z_m is not None:
        cog_z, cog_from = a.cog_z_m, f"cog_z_m {a.cog_z_m:g} m above the waterline"
    else:
        cog_z, cog_from = 0.0, "default: on the waterline (give kg_m or cog_z_m)"
    radii = {
        "roll_m": a.roll_radius_of_gyration_m or 0.35 * v.breadth_m,
        "pitch_m": a.pitch_radius_of_gyration_m or 0.25 * v.length_m,
        "yaw_m": a.yaw_radius_of_gyration_m or v.yaw_radius_of_gyration_m or 0.25 * v.length_m,
    }
    stated = {
        "roll_m": "given" if a.roll_radius_of_gyration_m else "default 0.35 B",
        "pitch_m": "given" if a.pitch_radius_of_gyration_m else "default 0.25 L",
        "yaw_m": "given"
        if a.yaw_radius_of_gyration_m
        else ("vessel" if v.yaw_radius_of_gyration_m else "default 0.25 L"),
    }
    return {"cog": [0.0, 0.0, cog_z], "cog_from": cog_from, "radii": radii, "radii_from": stated}


def heading_label(deg: float) -> str:
    """``22.5deg``, ``90deg``: the block suffix of a heading."""
    return f"{deg:g}deg"


def run(case: Case, a: HydroAnalysis, report: Report) -> AnalysisResult:
    """Run the hydro analysis ``a`` (``case.analysis``) of ``case``."""
    env = case.environment
    rho, g = env.water_density_kg_m3, env.gravity_m_s2
    t0 = time.monotonic()
    mesh, open_edges = build_mesh(case, a)
    inputs = _inputs(case, a)
    props = hydrostatic_properties(mesh)
    t_mesh = time.monotonic() - t0
    report(0.05, f"mesh of {mesh.n_panels} panels built")
    headings_deg = sorted(a.headings_deg)
    omega = a.omegas()

    def progress(fraction: float, message: str) -> None:
        report(0.05 + 0.85 * fraction, message)

    t1 = time.monotonic()
    db = compute_hydro_database(
        mesh,
        omega=omega,
        headings=np.radians(headings_deg),
        depth=env.water_depth_m,
        rho=rho,
        g=g,
        cog=inputs["cog"],
        radii_of_gyration=list(inputs["radii"].values()),
        cache_dir=cache_dir(),
        lid=a.lid,
        max_panels=a.max_panels,
        time_limit_s=a.time_limit_s,
        clock=time.monotonic,
        drift=a.drift,
        roll_damping_ratio=a.roll_damping_ratio,
        progress=progress,
    )
    t_solve = time.monotonic() - t1
    blocks = _blocks(db, headings_deg)
    channels, values = _hydrostatic_rows(db, props.waterplane_area)
    data = npz_bytes(db)
    summary = {
        "analysis": "hydro",
        "mesh": {
            "name": mesh.name,
            "hull_panels": mesh.n_panels,
            "open_edges": open_edges,
            "source": db.source,
            "waterplane_area_m2": props.waterplane_area,
            "wetted_area_m2": props.wetted_area,
        },
        "capytaine_version": str(capytaine_module().__version__),
        "cog_m": inputs["cog"],
        "cog_from": inputs["cog_from"],
        "radii_of_gyration": {**inputs["radii"], "from": inputs["radii_from"]},
        "mass": {
            "rho_v_kg": float(db.inertia_matrix[0, 0]) if db.inertia_matrix is not None else None,
            "vessel_mass_kg": case.vessel.mass_kg,
            "note": "the database's mass is rho V of the mesh (free floating)",
        },
        "water_depth_m": env.water_depth_m,
        "checks": checks(db, mesh),
        "timings_s": {"mesh": t_mesh, "solve": t_solve, "total": time.monotonic() - t0},
        "attachments": [{"name": ATTACHMENT, "bytes": len(data), "format": "engine npz"}],
    }
    report(0.95, "database assembled")
    return AnalysisResult(
        analysis="hydro",
        channels=channels,
        statistics=single_state_statistics(channels, values),
        summary=summary,
        series=blocks,
        attachments={ATTACHMENT: data},
    )


def _omega_axis() -> ChannelInfo:
    return ChannelInfo("omega", "rad/s", "Wave frequency")


def _blocks(db: HydroDatabase, headings_deg: list[float]) -> list[SeriesBlock]:
    axis, w = _omega_axis(), db.omega
    names = [f"{i + 1}{j + 1}" for i, j in _PAIRS]
    added = [
        ChannelInfo(f"A{n}", u, f"Added mass A{n}, [force {n[0]}, motion {n[1]}]")
        for n, u in zip(names, _MASS_UNITS, strict=True)
    ]
    damping = [
        ChannelInfo(f"B{n}", u, f"Radiation damping B{n}, [force {n[0]}, motion {n[1]}]")
        for n, u in zip(names, _DAMPING_UNITS, strict=True)
    ]
    out = [
        SeriesBlock("hydro.added_mass", axis, w, added, _pairs(db.added_mass)),
        SeriesBlock("hydro.damping", axis, w, damping, _pairs(db.radiation_damping)),
    ]
    if db.rao is not None:
        rao_ch = [
            ChannelInfo(f"rao.{d}", "m/m" if k < 3 else "deg/m", f"|RAO| of {d} per unit amplitude")
            for k, d in enumerate(DOFS)
        ]
        scale = np.array([1.0, 1.0, 1.0, *(3 * [180.0 / math.pi])])
        for b, deg in enumerate(headings_deg):
            amp = np.abs(db.rao[:, b, :]) * scale  # (n_w, 6)
            name = f"hydro.rao.{heading_label(deg)}"
            out.append(SeriesBlock(name, axis, w, rao_ch, amp.T[None]))
    if db.mean_drift is not None:
        drift_ch = [
            ChannelInfo("drift.surge", "N/m^2", "Mean drift force along x per unit amplitude^2"),
            ChannelInfo("drift.sway", "N/m^2", "Mean drift force along y per unit amplitude^2"),
            ChannelInfo("drift.yaw", "N m/m^2", "Mean drift yaw moment per unit amplitude^2"),
        ]
        for b, deg in enumerate(headings_deg):
            name = f"hydro.drift.{heading_label(deg)}"
            out.append(SeriesBlock(name, axis, w, drift_ch, db.mean_drift[:, b, :].T[None]))
    return out


def _pairs(matrix: np.ndarray) -> np.ndarray:
    return np.stack([matrix[:, i, j] for i, j in _PAIRS])[None]


def _hydrostatic_rows(
    db: HydroDatabase, waterplane_area: float
) -> tuple[list[ChannelInfo], np.ndarray]:
    c = db.hydrostatics
    mass = db.inertia_matrix[0, 0] if db.inertia_matrix is not None else math.nan
    rows = [
        (ChannelInfo("hydro.displaced_volume", "m^3", "Displaced volume of the mesh"),
         db.displaced_volume),
        (ChannelInfo("hydro.waterplane_area", "m^2", "Waterplane area"), waterplane_area),
        (ChannelInfo("hydro.c33", "N/m", "Heave restoring stiffness"), c[2, 2]),
        (ChannelInfo("hydro.c44", "N m/rad", "Roll restoring stiffness (with the CoG term)"),
         c[3, 3]),
        (ChannelInfo("hydro.c55", "N m/rad", "Pitch restoring stiffness (with the CoG term)"),
         c[4, 4]),
        (ChannelInfo("hydro.mass", "kg", "Rigid-body mass rho V"), mass),
    ]  # fmt: skip
    return [r[0] for r in rows], np.array([float(r[1]) for r in rows])


def checks(db: HydroDatabase, mesh: HullMesh) -> dict[str, Any]:
    """Plausibility checks of a computed database (reported, not enforced).

    - heave RAO at the lowest frequency (head seas or the first heading): -> 1 in long waves;
    - symmetry of A and B (reciprocity, Newman 1977 sec. 6.17): max |M - M^T| / max |M|;
    - beam-sea short-wave drift: sway drift at the highest frequency over 1/2 rho g L_wl, L_wl
      the mesh's waterline length; -> 1 for a wall-sided body (Faltinsen 1990, sec. 5.3).
    """
    out: dict[str, Any] = {}
    if db.rao is not None:
        b0 = int(np.argmin(np.abs(db.headings)))
        out["long_wave_heave_rao"] = {
            "omega_rad_s": float(db.omega[0]),
            "heading_deg": float(np.degrees(db.headings[b0])),
            "value": float(np.abs(db.rao[0, b0, 2])),
            "expected": 1.0,
        }
    for key, m in (("added_mass", db.added_mass), ("damping", db.radiation_damping)):
        scale = float(np.max(np.abs(m))) or 1.0
        asym = float(np.max(np.abs(m - np.transpose(m, (0, 2, 1))))) / scale
        out[f"{key}_asymmetry"] = asym
    beam = np.flatnonzero(np.isclose(np.degrees(db.headings), 90.0, atol=1e-6))
    if db.mean_drift is not None and beam.size:
        x = mesh.vertices[:, 0]
        length = float(x.max() - x.min())
        limit = 0.5 * db.rho * db.g * length
        out["beam_sea_short_wave_drift"] = {
            "omega_rad_s": float(db.omega[-1]),
            "waterline_length_m": length,
            "ratio_to_half_rho_g_l": float(db.mean_drift[-1, int(beam[0]), 1] / limit),
            "expected": "-> 1 as omega grows (wall-sided body)",
        }
    return out
