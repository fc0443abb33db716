"""The default RK4 step: T_min/30, the forcing's Nyquist limit on the half steps, the stability
limit, commensurate with the output interval; and RK4's period error at T/30 (closed form)."""

import math

import numpy as np
import pytest

from engine.errors import EngineInputError
from engine.solver.setup import STEPS_PER_PERIOD, choose_dt


def test_default_step_is_a_thirtieth_of_the_shortest_period():
    assert choose_dt(None, 0.5, 123.4, 0.0) == 4.0  # 4.11 s rounded down to 0.5 s multiples
    assert choose_dt(None, 0.5, 1000.0, 0.0) == 5.0  # the 5 s cap
    assert choose_dt(None, 1.0, 12.0, 0.0) == 1.0 / math.ceil(1.0 / 0.4)  # divides the output


def test_forcing_and_stability_limits():
    # slow drift with a 1.34 rad/s difference band: half steps at its Nyquist rate or faster
    assert choose_dt(None, 0.5, 300.0, 0.0, 1.34) == 4.5
    assert choose_dt(None, 0.5, 300.0, 0.0, 2.0) == 3.0
    assert choose_dt(None, 0.5, 300.0, 1.0, 0.0) == 0.5  # 0.5 / rate
    with pytest.raises(EngineInputError, match="unstable"):
        choose_dt(10.0, 0.5, 300.0, 1.0)


def test_rk4_period_error_at_the_default_step():
    """Undamped oscillator x'' = -w^2 x stepped by RK4 at T/30: one step multiplies the state by
    R(i w h); its phase gives the numerical period, within (w h)^4/120 of the exact one."""
    wh = 2 * math.pi / STEPS_PER_PERIOD
    z = 1j * wh
    r = 1 + z + z**2 / 2 + z**3 / 6 + z**4 / 24
    period_ratio = wh / np.angle(r)
    assert abs(period_ratio - 1) < 2e-5
    assert period_ratio - 1 == pytest.approx(wh**4 / 120, rel=0.05)
    assert 1 - abs(r) < 1e-6  # numerical damping per step
