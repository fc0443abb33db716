"""Stable explicit steps against closed forms.

References: for ``x'' + 2 zeta omega x' + omega**2 x = 0``, velocity Verlet with the half-step
velocity in the damping is stable for ``omega h <= 2 (sqrt(1 + zeta**2) - zeta)`` (from its
3x3 step map: the undamped limit 2 and, for pure damping, ``h <= 2/gamma``); the explicit
midpoint rule is stable on the negative real axis for ``h lambda >= -2`` (Hairer, Norsett &
Wanner 1993, section IV.2).
"""

from __future__ import annotations

import math

import numpy as np
import pytest

from engine.mooring.dynamic.stability import stable_step


@pytest.mark.parametrize("zeta", [0.0, 0.2, 0.8, 2.0])
def test_verlet_limit_matches_closed_form(zeta: float) -> None:
    omega = 7.0
    h = stable_step(np.array([omega**2]), np.array([2 * zeta * omega]), "verlet")
    expected = 2.0 * (math.sqrt(1.0 + zeta**2) - zeta) / omega
    assert h == pytest.approx(expected, rel=0.01)


def test_pure_damping_limits() -> None:
    gamma = 150.0
    for scheme in ("verlet", "rk2"):
        h = stable_step(np.array([0.0]), np.array([gamma]), scheme)
        assert h == pytest.approx(2.0 / gamma, rel=0.01)


def test_rk2_needs_damping_and_takes_the_smallest_oscillator() -> None:
    undamped = stable_step(np.array([1.0]), np.array([0.0]), "rk2")
    damped = stable_step(np.array([1.0]), np.array([1.6]), "rk2")
    assert undamped < 0.05 < 2.0 < damped
    both = stable_step(np.array([1.0, 100.0]), np.array([1.6, 16.0]), "rk2")
    assert both == pytest.approx(damped / 10.0, rel=0.01)
