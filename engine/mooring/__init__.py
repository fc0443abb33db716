"""Mooring lines: quasi-static elastic catenaries, multi-segment lines and interpolation tables.

Sub-modules: ``catenary`` (one elastic segment with seabed contact and friction), ``line``
(multi-segment lines with clump weights and buoys), ``profile`` (shape and tension along a line),
``tables`` (precomputed fairlead-force tables for the time loop), ``materials`` (per-diameter
line properties), ``system`` (a spread of lines on a vessel: loads and stiffness), ``equilibrium``
(static equilibrium and restoring curves), ``anchors`` (anchor placement from pretension).
"""

# --- catenary, line, profile, tables -------------------------------------------------------------
# --- materials, system, equilibrium, anchors -----------------------------------------------------
from engine.mooring.anchors import AnchorSolution, anchors_from_pretension
from engine.mooring.catenary import CatenaryResult, hanging_length, solve_catenary
from engine.mooring.equilibrium import (
    Equilibrium,
    RestoringCurve,
    restoring_curve,
    solve_equilibrium,
)
from engine.mooring.line import (
    LineArrays,
    LineResult,
    LineSpec,
    Segment,
    solve_line,
    solve_lines,
    stack_specs,
)
from engine.mooring.materials import KINDS as MATERIAL_KINDS
from engine.mooring.materials import LineMaterial, chain_mbl, material
from engine.mooring.profile import LineProfile, line_profile
from engine.mooring.system import (
    MooringLoads,
    MooringSystem,
    TableLine,
    mooring_loads,
    stiffness_fd,
    stiffness_matrix,
)
from engine.mooring.tables import (
    LineTable,
    LineTableSet,
    TableLookup,
    build_lattice_table,
    build_line_table,
    fit_lattice_spacing,
    refine_lattice_table,
)

__all__ = [
    # catenary, line, profile, tables
    "CatenaryResult",
    "LineArrays",
    "LineProfile",
    "LineResult",
    "LineSpec",
    "LineTable",
    "LineTableSet",
    "Segment",
    "TableLookup",
    "build_lattice_table",
    "build_line_table",
    "fit_lattice_spacing",
    "refine_lattice_table",
    "hanging_length",
    "line_profile",
    "solve_catenary",
    "solve_line",
    "solve_lines",
    "stack_specs",
    # materials, system, equilibrium, anchors
    "MATERIAL_KINDS",
    "AnchorSolution",
    "Equilibrium",
    "LineMaterial",
    "MooringLoads",
    "MooringSystem",
    "RestoringCurve",
    "TableLine",
    "anchors_from_pretension",
    "chain_mbl",
    "material",
    "mooring_loads",
    "restoring_curve",
    "solve_equilibrium",
    "stiffness_fd",
    "stiffness_matrix",
]
