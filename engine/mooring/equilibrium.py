"""Static equilibrium of a moored vessel and offset-force-tension (restoring) curves."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from numpy.typing import ArrayLike, NDArray
from scipy.optimize import root

from engine.errors import ConvergenceError, EngineError, EngineInputError
from engine.mooring.system import MooringSystem, mooring_loads, stiffness_matrix

FloatArray = NDArray[np.float64]


@dataclass(frozen=True)
class Equilibrium:
    """position (3,) X m, Y m, psi rad; residual (3,) F_moor + load (N, N, N m);
    tension (n_lines,) per leg, N; iterations: function evaluations used."""

    position: FloatArray
    residual: FloatArray
    tension: FloatArray
    iterations: int


def _scales(system: MooringSystem) -> tuple[float, float]:
    """Force scale (N) and lever scale (m) that make the residual components comparable."""
    lever = float(max(np.max(np.hypot(system.fairleads[:, 0], system.fairleads[:, 1])), 1.0))
    h0 = mooring_loads(system, np.zeros(3)).h * system.lineset.count
    force = float(max(np.nansum(np.abs(h0)), 1.0))
    return force, lever


START_ZERO_M = 1e-6
"""Starts closer than this to the origin (m, and m of lever times yaw) start at the origin."""


def solve_equilibrium(
    system: MooringSystem,
    steady_load: ArrayLike,
    initial: ArrayLike | None = None,
    *,
    tol: float = 1e-10,
    check_mbl: bool = True,
) -> Equilibrium:
    """Vessel position where the mooring balances a steady load: F_moor(q) + load = 0.

    Parameters
    ----------
    system : MooringSystem
    steady_load : array_like, (3,)
        Fx, Fy (N) and Mz (N m) of the environment on the vessel, earth frame.
    initial : array_like, (3,), optional
        Starting position (X m, Y m, psi rad); default the origin.
    tol : float
        Tolerance of the scaled residual (force over the sum of horizontal line pulls at the
        origin; moment over that force times the largest fairlead lever).
    check_mbl : bool
        Treat an equilibrium with a fairlead tension above a line's MBL (where the segments give
        one) as a failure: the mooring cannot hold the load.

    Returns
    -------
    Equilibrium

    Raises
    ------
    ConvergenceError
        When scipy's root finder (MINPACK hybrid Powell, analytic Jacobian -K; Levenberg-Marquardt
        as fallback) does not reach the tolerance, when a line cannot reach the fairlead on the
        way, or when the equilibrium breaks a line.
    """
    load = np.asarray(steady_load, dtype=float)
    if load.shape != (3,) or not np.all(np.isfinite(load)):
        raise EngineInputError(f"steady_load must be (Fx N, Fy N, Mz N m), got {load!r}")
    q0 = np.zeros(3) if initial is None else np.asarray(initial, dtype=float)
    f_scale, lever = _scales(system)
    scale = np.array([f_scale, f_scale, f_scale * lever])
    q_scale = np.array([1.0, 1.0, 1.0 / lever])  # unknowns: X, Y and lever * psi (m)

    def fun(p: FloatArray) -> FloatArray:
        return (mooring_loads(system, p * q_scale).force + load) / scale

    def jac(p: FloatArray) -> FloatArray:
        return -stiffness_matrix(system, p * q_scale) * q_scale[None, :] / scale[:, None]

    p0 = q0 / q_scale
    if np.max(np.abs(p0)) < START_ZERO_M:
        # MINPACK bounds the first step by ``factor * |x0|`` (by ``factor`` only when x0 is 0):
        # a start a rounding error away from the origin (a rest position of 1e-14 m) would
        # allow steps of 1e-12 m and stall. Within a micrometre, start at the origin itself.
        p0 = np.zeros(3)
    failure: EngineError | None = None
    best = None
    for method in ("hybr", "lm"):
        try:
            sol = root(fun, p0, jac=jac, method=method, options={"xtol": 1e-13})
        except EngineError as exc:  # a trial position beyond a line's reach
            failure = failure or exc
            continue
        if np.all(np.isfinite(sol.fun)) and np.max(np.abs(sol.fun)) <= tol:
            q = sol.x * q_scale
            loads = mooring_loads(system, q)
            _check_tension(system, loads.tension, load, check_mbl)
            return Equilibrium(
                position=q,
                residual=loads.force + load,
                tension=loads.tension,
                iterations=int(sol.nfev),
            )
        if best is None or np.nanmax(np.abs(sol.fun)) < np.nanmax(np.abs(best.fun)):
            best = sol
    if best is None:
        raise ConvergenceError(
            f"no mooring equilibrium found for the load {load.tolist()} (N, N, N m): the search "
            f"left the range of the lines ({failure}); probably a load the mooring cannot hold"
        ) from failure
    raise ConvergenceError(
        f"no mooring equilibrium found for the load {load.tolist()} (N, N, N m): best scaled "
        f"residual {np.nanmax(np.abs(best.fun)):.3g} at position {(best.x * q_scale).tolist()} "
        f"after {best.nfev} evaluations ({best.message.strip()}); probably a load the mooring "
        "cannot hold, or start from a closer initial position"
    )


def _check_tension(
    system: MooringSystem, tension: FloatArray, load: FloatArray, check_mbl: bool
) -> None:
    mbl = system.lineset.mbl
    over = np.isfinite(mbl) & (tension > mbl)
    if check_mbl and over.any():
        k = int(np.flatnonzero(over)[0])
        raise ConvergenceError(
            f"the mooring cannot hold the load {load.tolist()} (N, N, N m): at equilibrium "
            f"{system.line_label(k)} carries {tension[k]:.6g} N per leg, "
            f"{tension[k] / mbl[k]:.2f} times its MBL {mbl[k]:.6g} N"
        )


@dataclass(frozen=True)
class RestoringCurve:
    """Offset-force-tension curve from a rest position.

    offsets (n,) m or rad; positions (n, 3); force (n, 3) mooring Fx, Fy, Mz on the vessel, earth
    frame; restoring (n,) the restoring component along the direction (-F . e for a translation,
    N; -Mz for 'yaw', N m: positive when it pushes back); tension (n, n_lines) per leg, N.
    """

    offsets: FloatArray
    positions: FloatArray
    force: FloatArray
    restoring: FloatArray
    tension: FloatArray


def restoring_curve(
    system: MooringSystem, rest_position: ArrayLike, direction: float | str, offsets: ArrayLike
) -> RestoringCurve:
    """Mooring force and line tensions along a translation or a yaw rotation from rest.

    Parameters
    ----------
    system : MooringSystem
    rest_position : array_like, (3,)
        X m, Y m, psi rad of the rest (usually the no-load equilibrium).
    direction : float or 'yaw'
        Horizontal angle of the translation in the earth frame (rad, heading fixed), or 'yaw'
        for a rotation about the reference point.
    offsets : array_like, (n,)
        Offsets along the direction, m (or rad for 'yaw').

    Returns
    -------
    RestoringCurve
        Net restoring force relative to the rest force is ``restoring - restoring[offset=0]``
        when the rest is not an equilibrium.
    """
    q0 = np.asarray(rest_position, dtype=float)
    off = np.asarray(offsets, dtype=float).ravel()
    if isinstance(direction, str):
        if direction != "yaw":
            raise EngineInputError(
                f"direction must be an angle in radians or 'yaw', got {direction!r}"
            )
        e = np.array([0.0, 0.0, 1.0])
    else:
        e = np.array([np.cos(direction), np.sin(direction), 0.0])
    positions = q0 + off[:, None] * e
    loads = mooring_loads(system, positions)
    return RestoringCurve(
        offsets=off,
        positions=positions,
        force=loads.force,
        restoring=-(loads.force @ e),
        tension=loads.tension,
    )
