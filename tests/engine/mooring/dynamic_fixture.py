"""Lines shared by the dynamic-line tests (test data only).

FPSO single 84 mm chain: R3 studless, 1910 m, depth 300 m, fairlead 20 m below the surface,
1010 kN fairlead pretension (the S lines of ``examples/fpso_dicas_static.yaml``, issue 16).
Chain-polyester-chain: a generic taut-ish leg with a clump weight at the lower joint.
"""

from __future__ import annotations

from functools import cache

import numpy as np
from scipy.optimize import brentq

from engine.mooring import LineSpec, Segment, material, solve_line
from engine.mooring.dynamic import default_coefficients

DEPTH = 300.0
FAIRLEAD_Z = -20.0
PRETENSION = 1010e3
CHAIN84 = material("chain_studless", 0.084)
CHAIN_COEF = default_coefficients("chain_studless")


def chain_segment(length: float, mat=CHAIN84) -> Segment:  # type: ignore[no-untyped-def]
    return Segment(length, mat.w, mat.ea, mass_per_length=mat.mass_per_length, diameter=0.084)


FPSO_LINE = LineSpec((chain_segment(1910.0),))


@cache
def fpso_span() -> float:
    """Horizontal span giving the pretension (quasi-static), m."""
    z = FAIRLEAD_Z + DEPTH
    return float(
        brentq(lambda x: float(solve_line(FPSO_LINE, x, z).t_fairlead) - PRETENSION, 1700, 1900)
    )


def chain_kwargs() -> dict[str, float]:
    c = CHAIN_COEF
    return {
        "cd_normal": c.cd_normal,
        "cd_axial": c.cd_axial,
        "ca_normal": c.ca_normal,
        "ca_axial": c.ca_axial,
        "diameter_m": 0.084,
    }


def fairlead_path(t: np.ndarray, x_amp: float = 0.0, period: float = 12.0) -> np.ndarray:
    """(n_t, 3) fairlead positions: the pretension point plus x_amp sin(2 pi t / period)."""
    x = fpso_span() + x_amp * np.sin(2.0 * np.pi * t / period)
    return np.stack([x, np.zeros_like(t), np.full_like(t, FAIRLEAD_Z)], axis=-1)
