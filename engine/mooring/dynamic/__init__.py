"""Lumped-mass dynamic mooring lines (MoorDyn-type; Hall and Goupee 2015).

Sub-modules: ``model`` (per-segment and per-node arrays of a batch of lines, axial models),
``coefficients`` (per-material drag, added-mass and seabed defaults), ``reference`` (plain numpy
right-hand side), ``kernel`` (the compiled stepping kernel), ``state`` (the batch state and its
vessel-step API), ``prescribed`` (`simulate_prescribed`).
"""

from engine.mooring.dynamic.coefficients import (
    SEABED_DAMPING_PA_S_M,
    SEABED_STIFFNESS_PA_M,
    HydroCoefficients,
    default_coefficients,
)
from engine.mooring.dynamic.model import DynamicLines, build_line, stack_lines
from engine.mooring.dynamic.prescribed import PrescribedResult, simulate_prescribed
from engine.mooring.dynamic.reference import reference_rhs
from engine.mooring.dynamic.state import LineBatch, hermite_path, initial_positions

__all__ = [
    "SEABED_DAMPING_PA_S_M",
    "SEABED_STIFFNESS_PA_M",
    "DynamicLines",
    "HydroCoefficients",
    "LineBatch",
    "PrescribedResult",
    "build_line",
    "default_coefficients",
    "hermite_path",
    "initial_positions",
    "reference_rhs",
    "simulate_prescribed",
    "stack_lines",
]
