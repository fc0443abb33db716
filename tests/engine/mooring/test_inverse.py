"""position_from_tensions: the round trip through the static solve, and its input errors."""

import numpy as np
import pytest

from engine.errors import EngineInputError
from engine.mooring.inverse import position_from_tensions
from engine.mooring.line import LineSpec, Segment
from engine.mooring.system import MooringSystem, mooring_loads


def spread(n: int = 6) -> MooringSystem:
    seg = Segment(length=1200.0, w=1500.0, ea=8e8)
    az = np.radians(np.arange(n) * 360.0 / n + 15.0)
    fair = np.column_stack([100 * np.cos(az), 20 * np.sin(az), np.full(n, -12.0)])
    anchors = fair[:, :2] + 1080.0 * np.column_stack([np.cos(az), np.sin(az)])
    return MooringSystem(fair, anchors, tuple(LineSpec((seg,)) for _ in range(n)), 250.0)


@pytest.mark.parametrize("pose", [(12.0, -7.0, np.radians(4.0)), (-20.0, 15.0, np.radians(-9.0))])
def test_round_trip_recovers_the_position(pose):
    system = spread()
    t = mooring_loads(system, np.array(pose)).tension
    got = position_from_tensions(system, t)
    assert got.success
    assert np.allclose(got.position[:2], pose[:2], atol=1e-5)
    assert abs(got.position[2] - pose[2]) < 1e-7
    assert got.rms_relative_error < 1e-9
    assert got.conditioning.shape == (3,) and got.conditioning[-1] > 0


def test_a_line_left_out_by_weight():
    system = spread()
    pose = np.array([8.0, 5.0, np.radians(2.0)])
    t = mooring_loads(system, pose).tension
    t[2] *= 1.5  # a wrong reading, left out
    w = np.ones_like(t)
    w[2] = 0.0
    got = position_from_tensions(system, t, weights=w)
    assert np.allclose(got.position[:2], pose[:2], atol=1e-4)
    assert got.relative_error[2] == pytest.approx(1 / 1.5 - 1, rel=1e-4)


def test_bad_input_is_named():
    system = spread()
    with pytest.raises(EngineInputError, match="one value per line"):
        position_from_tensions(system, np.ones(3))
    with pytest.raises(EngineInputError, match="positive"):
        position_from_tensions(system, -np.ones(6))
    with pytest.raises(EngineInputError, match="three lines"):
        position_from_tensions(system, np.ones(6), weights=[1, 1, 0, 0, 0, 0])
