"""Shared helpers of the coupled-model tests: steady-state harmonic fits and the frequency-domain
reference (the database's RAO equation with the same external matrices)."""

from __future__ import annotations

import math

import numpy as np
from numpy.typing import NDArray

from engine.environment.regular import regular_wave
from engine.hydro.compute import critical_roll_damping, motion_raos
from engine.hydro.database import HydroDatabase
from engine.hydro.interpolation import excitation_at
from engine.solver.coupled import CoupledProblem, CoupledResult, CoupledSettings, simulate_coupled
from engine.solver.elements import LinearDamping, LinearSpring6

FloatArray = NDArray[np.float64]
DOFS = ("x", "y", "z", "roll", "pitch", "heading")
#: Period of the soft horizontal springs (s) and their damping ratio: they hold the free surge,
#: sway and yaw (no hydrostatic restoring) against drifting off the RAO heading.
SPRING_PERIOD_S = 120.0
SPRING_DAMPING_RATIO = 0.5


def harmonic(t: FloatArray, y: FloatArray, omega: float) -> complex:
    """Z with ``y ~ c0 + c1 t + Re[Z exp(i omega t)]`` by least squares."""
    a = np.stack([np.ones_like(t), t, np.cos(omega * t), np.sin(omega * t)], axis=1)
    cf = np.linalg.lstsq(a, y, rcond=None)[0]
    return complex(cf[2], -cf[3])


def external_matrices(db: HydroDatabase) -> tuple[FloatArray, FloatArray]:
    """(damping, stiffness) (6, 6): 5 % critical roll damping (the database RAOs' own) and soft
    horizontal springs with heavy damping."""
    m = db.inertia_matrix + db.added_mass[0]
    k = np.zeros((6, 6))
    d = np.zeros((6, 6))
    for i in (0, 1, 5):
        k[i, i] = m[i, i] * (2 * math.pi / SPRING_PERIOD_S) ** 2
        d[i, i] = 2 * SPRING_DAMPING_RATIO * math.sqrt(k[i, i] * m[i, i])
    d[3, 3] = 0.05 * critical_roll_damping(
        db.omega, db.inertia_matrix, db.added_mass, db.hydrostatics
    )
    return d, k


def reference_rao(
    db: HydroDatabase, iw: int, beta: float, damping: FloatArray, stiffness: FloatArray
) -> NDArray[np.complex128]:
    """[-w^2 (M + A) + i w (B + D) + C + K]^-1 X at database frequency index iw."""
    w = db.omega[iw : iw + 1]
    x = excitation_at(db, w, beta)[:, None, :]
    return motion_raos(
        w,
        db.inertia_matrix,
        db.added_mass[iw : iw + 1],
        db.radiation_damping[iw : iw + 1] + damping,
        db.hydrostatics + stiffness,
        x,
    )[0, 0]


def regular_wave_run(
    db: HydroDatabase, omega: float, beta: float, damping: FloatArray, stiffness: FloatArray
) -> CoupledResult:
    period = 2 * math.pi / omega
    comp = regular_wave(2.0, period, beta, depth_m=db.depth)
    elements = [LinearDamping(damping, name="damping"), LinearSpring6(stiffness)]
    problem = CoupledProblem(db, waves=comp, elements=elements)
    settings = CoupledSettings(
        duration_s=12 * period,
        transient_s=max(400.0, 25 * period),
        ramp_s=10 * period,
        output_interval_s=period / 32,
    )
    return simulate_coupled(problem, settings)


def steady_raos(result: CoupledResult, omega: float) -> NDArray[np.complex128]:
    """Per DOF the steady-state complex amplitude per metre of wave amplitude (H = 2 m)."""
    t = result.time_s
    return np.array([harmonic(t, result[f"vessel.{n}"][0], omega) for n in DOFS])
