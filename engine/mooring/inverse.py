"""The vessel position implied by measured line tensions (the inverse of the static problem).

Given the mean top tensions ``T_m`` of the lines of a spread (N per leg) and the mooring system,
find the vessel position ``q = (X, Y, psi)`` whose quasi-static tensions ``T(q)`` match them in
the least-squares sense of the RELATIVE error,

    min_q  sum_i ((T_i(q) - T_m,i) / T_m,i)^2 w_i^2,

solved with :func:`scipy.optimize.least_squares` (trust-region reflective, Jacobian by finite
differences of the full catenary solve). With three or more lines pulling in directions that are
not all parallel, ``T(q)`` determines the three coordinates; the Jacobian's singular values say
how well (``conditioning``).

Use: a model test or a field record gives tensions and a position measured at some point; the
position that the tensions imply, through the same line model as a simulation, separates an
error of the LOADS (the simulation's tensions and position both off) from an inconsistency of
the mooring data or of the measured point with the tensions (the tensions match, the position
does not). The mean of a tension record is not exactly the tension at the mean position (the
tension is convex in the offset); for slow motions of a few metres the difference is small and
it pulls the implied position towards the origin.

References
----------
.. [1] Nocedal, J., Wright, S. J. (2006). Numerical Optimization, 2nd ed., Springer, ch. 10
   (nonlinear least squares); SciPy ``least_squares`` documentation for the method used.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from numpy.typing import ArrayLike, NDArray
from scipy.optimize import least_squares

from engine.errors import EngineInputError
from engine.mooring.system import MooringSystem, mooring_loads

FloatArray = NDArray[np.float64]


@dataclass(frozen=True)
class ImpliedPosition:
    """Result of :func:`position_from_tensions`.

    position : (3,) X, Y (m) and heading psi (rad), earth frame.
    tension : (n_lines,) the quasi-static tensions per leg at that position, N.
    relative_error : (n_lines,) (T(q) - T_m) / T_m.
    rms_relative_error : root mean square of relative_error.
    conditioning : (3,) singular values of the Jacobian of the relative residuals with respect
        to (X/1 m, Y/1 m, psi/1 rad), largest first; a small last value means a poorly
        determined direction.
    success : whether the optimiser met its tolerances.
    """

    position: FloatArray
    tension: FloatArray
    relative_error: FloatArray
    rms_relative_error: float
    conditioning: FloatArray
    success: bool


def position_from_tensions(
    system: MooringSystem,
    tensions: ArrayLike,
    initial: ArrayLike | None = None,
    *,
    weights: ArrayLike | None = None,
    starts: ArrayLike | None = None,
) -> ImpliedPosition:
    """The vessel position whose quasi-static line tensions best match ``tensions``.

    Parameters
    ----------
    system : MooringSystem
    tensions : array_like, (n_lines,)
        Measured top tension per leg of each line, N (> 0).
    initial : array_like, (3,), optional
        Starting position (X m, Y m, psi rad); default the origin.
    weights : array_like, (n_lines,), optional
        Weights of the relative residuals (default 1; 0 leaves a line out).
    starts : array_like, (k, 3), optional
        Further starting positions; the best solution of all starts is returned (the problem
        can have local minima when few lines carry the load).

    Returns
    -------
    ImpliedPosition
    """
    t_m = np.asarray(tensions, dtype=float)
    if t_m.shape != (system.n_lines,):
        raise EngineInputError(
            f"tensions must have one value per line ({system.n_lines}), got shape {t_m.shape}"
        )
    if np.any(~np.isfinite(t_m)) or np.any(t_m <= 0):
        raise EngineInputError("tensions must be finite and positive (N per leg)")
    w = np.ones_like(t_m) if weights is None else np.asarray(weights, dtype=float)
    if w.shape != t_m.shape or np.any(w < 0) or np.count_nonzero(w) < 3:
        raise EngineInputError(
            "weights must be non-negative, one per line, with at least three lines weighted: "
            "three tensions are needed to fix X, Y and the heading"
        )
    first = np.zeros(3) if initial is None else np.asarray(initial, dtype=float).reshape(3)
    guesses = [first]
    if starts is not None:
        guesses += list(np.asarray(starts, dtype=float).reshape(-1, 3))

    def residual(q: FloatArray) -> FloatArray:
        return w * (mooring_loads(system, q).tension - t_m) / t_m

    best = None
    for g in guesses:
        sol = least_squares(
            residual, g, x_scale=np.array([1.0, 1.0, 0.01]), xtol=1e-12, ftol=1e-14, gtol=1e-14
        )
        if best is None or sol.cost < best.cost:
            best = sol
    assert best is not None
    q = np.asarray(best.x, dtype=float)
    t = mooring_loads(system, q).tension
    rel = (t - t_m) / t_m
    return ImpliedPosition(
        position=q,
        tension=t,
        relative_error=rel,
        rms_relative_error=float(np.sqrt(np.mean(rel[w > 0] ** 2))),
        conditioning=np.linalg.svd(best.jac, compute_uv=False),
        success=bool(best.success),
    )
