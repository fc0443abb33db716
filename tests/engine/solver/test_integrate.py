"""RK4's stability limits, which set every fixed step of the time domains."""

from __future__ import annotations


def test_rk4_stability_limits_are_the_boundaries_of_its_amplification() -> None:
    """|R(z)| = 1 for RK4's R(z) = 1 + z + z^2/2 + z^3/6 + z^4/24 at z = i 2.8284 and z = -2.7853
    (its stability boundary on the imaginary and negative real axes); the step limit the solvers
    use lies inside both."""
    from engine.solver.integrate import RK4_IMAGINARY_LIMIT, RK4_REAL_LIMIT, RK4_STEP_LIMIT

    def amplification(z: complex) -> float:
        return abs(1 + z + z**2 / 2 + z**3 / 6 + z**4 / 24)

    assert abs(amplification(1j * RK4_IMAGINARY_LIMIT) - 1.0) < 1e-4
    assert abs(amplification(-RK4_REAL_LIMIT) - 1.0) < 1e-4
    assert RK4_STEP_LIMIT < min(RK4_IMAGINARY_LIMIT, RK4_REAL_LIMIT)
    assert amplification(1j * RK4_STEP_LIMIT) < 1.0 and amplification(-RK4_STEP_LIMIT) < 1.0
