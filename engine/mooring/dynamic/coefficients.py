"""Default hydrodynamic and seabed coefficients of dynamic lines, per material.

All drag coefficients refer to the NOMINAL diameter ``d`` (chain: bar diameter): the normal drag
per unit length is ``1/2 rho C_dn d |v_n| v_n`` and the tangential drag ``1/2 rho C_dt pi d
|v_t| v_t`` (the MoorDyn and OrcaFlex convention: the tangential area is the surface ``pi d``).
Added mass is ``rho A C_a`` per unit length with ``A`` the DISPLACED area of the line, derived
from its mass and submerged weight (``rho A = m - w/g``), so it does not depend on the drag
diameter.

====================  =====  =====  =====  =====
kind                  C_dn   C_dt   C_an   C_at
====================  =====  =====  =====  =====
chain (studless)      2.4    1.15   1.0    0.5
chain (studlink)      2.6    1.4    1.0    0.5
wire (six strand)     1.2    0.008  1.0    0.0
wire (spiral strand)  1.2    0.008  1.0    0.0
polyester             1.2    0.008  1.0    0.0
====================  =====  =====  =====  =====

Polyester has a static and a dynamic axial stiffness: the quasi-static ``Segment.ea`` (ABS lower
bound 10 MBL, `engine.mooring.materials`) and a dynamic stiffness, by default the ABS upper bound
30 MBL [4]_ (see `engine.mooring.dynamic.model` for the standard-linear-solid model that joins
them).

References
----------
.. [1] DNV-OS-E301 (2010). Position Mooring, ch. 2 sec. 2 table: normal drag coefficients on the
   nominal diameter, studless chain 2.4, studlink chain 2.6, six-strand and spiral-strand wire
   1.2 (quoted, not re-read here); fibre rope 1.2 is the value commonly used with it.
.. [2] Orcina, OrcaFlex help, "Chain" and "Line type wizard": axial drag 1.15 (studless) and
   1.4 (studlink) on the nominal diameter with the ``pi d`` area, added mass normal 1.0 and
   axial 0.5 for chain; ropes axial drag 0.008, axial added mass 0 (as transcribed in MoorPy
   ``MoorProps.py``, "Orcaflex-original" set; 1.15/1.8 = 0.639 there on the 1.8 d diameter).
.. [3] Hall, M., Goupee, A. (2015). Validation of a lumped-mass mooring line model with DeepCwind
   semisubmersible model test data. Ocean Engineering 104, 590-603 (seabed stiffness and damping
   per contact area, Pa/m and Pa s/m; MoorDyn defaults kBot 3e6 Pa/m, cBot 3e5 Pa s/m).
.. [4] ABS (2014). Guidance notes on the application of fiber rope for offshore mooring: static
   (offset) stiffness 10 MBL and dynamic (tension) stiffness 30 MBL bounds for polyester, as
   quoted by the SIMA fibre rope wizard (see `engine.mooring.materials`, [4]).
"""

from __future__ import annotations

from dataclasses import dataclass

from engine.errors import EngineInputError

#: Seabed contact stiffness per contact area, Pa/m, and damping, Pa s/m (MoorDyn defaults [3]).
SEABED_STIFFNESS_PA_M = 3.0e6
SEABED_DAMPING_PA_S_M = 3.0e5
#: Dynamic / quasi-static axial stiffness of polyester (30 MBL / 10 MBL, [4]).
POLYESTER_DYNAMIC_STIFFNESS_RATIO = 3.0


@dataclass(frozen=True)
class HydroCoefficients:
    """Drag on the nominal diameter (normal, tangential) and added mass (normal, tangential)."""

    cd_normal: float
    cd_axial: float
    ca_normal: float
    ca_axial: float


_DEFAULTS: dict[str, HydroCoefficients] = {
    "chain_studless": HydroCoefficients(2.4, 1.15, 1.0, 0.5),
    "chain_studlink": HydroCoefficients(2.6, 1.4, 1.0, 0.5),
    "wire_six_strand": HydroCoefficients(1.2, 0.008, 1.0, 0.0),
    "wire_spiral_strand": HydroCoefficients(1.2, 0.008, 1.0, 0.0),
    "polyester": HydroCoefficients(1.2, 0.008, 1.0, 0.0),
}


def default_coefficients(kind: str) -> HydroCoefficients:
    """Default coefficients of a material kind (see the module table and its sources)."""
    if kind not in _DEFAULTS:
        raise EngineInputError(
            f"no default dynamic-line coefficients for kind {kind!r}; known: {', '.join(_DEFAULTS)}"
        )
    return _DEFAULTS[kind]
