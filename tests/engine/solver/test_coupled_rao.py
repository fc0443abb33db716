"""Coupled model in regular waves: steady-state amplitude and phase of each DOF against the
database's RAO equation (2 %, 3 deg) at five frequencies across the band.

Reference: the database RAO is ``[-w^2 (M + A) + i w (B + B_roll) + C]^-1 X`` (how the bundled
FPSO's RAOs were computed, engine.hydro.compute.motion_raos, checked first); the runs add soft,
damped horizontal springs (free surge, sway and yaw would drift off the heading), so both sides
carry the same springs. Without them the reference reproduces the stored RAO.
"""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pytest
from coupled_fixture import (
    external_matrices,
    reference_rao,
    regular_wave_run,
    steady_raos,
)

from engine.io.npz import load_npz

FPSO = Path(__file__).resolve().parents[3] / "moorlab" / "data" / "hydro" / "fpso_dicas.npz"
FPSO_FREQUENCY_INDICES = (5, 8, 12, 16, 22)  # 0.35, 0.5, 0.7, 0.9, 1.2 rad/s
BETA = math.radians(150.0)


@pytest.fixture(scope="module")
def fpso():  # type: ignore[no-untyped-def]
    return load_npz(FPSO)


def test_reference_reproduces_the_stored_rao(fpso) -> None:  # type: ignore[no-untyped-def]
    d, _ = external_matrices(fpso)
    roll_only = np.zeros((6, 6))
    roll_only[3, 3] = d[3, 3]
    ib = int(np.argmin(np.abs(fpso.headings - math.radians(135.0))))
    for iw in FPSO_FREQUENCY_INDICES:
        ref = reference_rao(fpso, iw, float(fpso.headings[ib]), roll_only, np.zeros((6, 6)))
        np.testing.assert_allclose(ref, fpso.rao[iw, ib], rtol=1e-6, atol=1e-12)


@pytest.mark.parametrize("iw", FPSO_FREQUENCY_INDICES)
def test_fpso_regular_wave_matches_rao(fpso, iw: int) -> None:  # type: ignore[no-untyped-def]
    d, k = external_matrices(fpso)
    w = float(fpso.omega[iw])
    result = regular_wave_run(fpso, w, BETA, d, k)
    got = steady_raos(result, w)
    ref = reference_rao(fpso, iw, BETA, d, k)
    for j in range(6):
        assert abs(got[j]) == pytest.approx(abs(ref[j]), rel=0.02), j
        phase = math.degrees(abs(np.angle(got[j] / ref[j])))
        assert phase < 3.0, j
