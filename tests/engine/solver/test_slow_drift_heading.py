"""Slow drift that follows the heading: the first-order series in heading against a synthesis at
the actual heading (Newman's arithmetic rule is linear in the drift coefficients, so the heading
derivative series is exact to O(dpsi^2)); and its combination in the force model."""

import dataclasses
import math

import numpy as np
import pytest
import td_fixture

from engine.errors import EngineInputError
from engine.loads.slow_drift import newman_qtf
from engine.solver.setup import build_force_model, series


def slow_series(reference_heading: float, mode: str) -> np.ndarray:
    p = td_fixture.problem([7])
    p = dataclasses.replace(
        p,
        reference_position=np.array([0.0, 0.0, reference_heading]),
        waves=dataclasses.replace(p.waves, slow_drift_heading=mode),
    )
    t_half = 0.5 * np.arange(4001, dtype=float)
    return series(p, t_half, np.array([0.0, 0.0, reference_heading]))["slow"]


@pytest.mark.parametrize("dpsi_deg", [-6.0, 4.0])
def test_linear_in_heading_matches_the_synthesis_at_the_heading(dpsi_deg):
    dpsi = math.radians(dpsi_deg)
    lin = slow_series(0.0, "linear")  # (n_h, 6, 1): at heading 0 and d/dbeta
    assert lin.shape[1] == 6
    truth = slow_series(dpsi, "reference")[:, :3]
    predicted = lin[:, :3] + (0.0 - dpsi) * lin[:, 3:]
    reference_only = lin[:, :3]
    for k in (1, 2):  # sway and yaw: zero in head seas, so the reference heading misses them
        scale = np.std(truth[:, k])
        assert scale > 0
        assert np.max(np.abs(predicted[:, k] - truth[:, k])) < 0.05 * np.max(np.abs(truth[:, k]))
        assert np.std(reference_only[:, k] - truth[:, k]) > 0.9 * scale
    # surge: cos(beta) has no first-order term at head seas, the error is 1 - cos(dpsi)
    err = np.max(np.abs(predicted[:, 0] - truth[:, 0])) / np.max(np.abs(truth[:, 0]))
    assert err < 2.0 * (1.0 - math.cos(dpsi)) + 1e-9


def test_reference_mode_keeps_three_rows_and_equals_the_linear_rows():
    ref = slow_series(0.1, "reference")
    lin = slow_series(0.1, "linear")
    assert ref.shape[1] == 3
    assert np.allclose(lin[:, :3], ref, rtol=0, atol=1e-9 * np.max(np.abs(ref)))


def test_force_model_applies_the_heading_change():
    p = td_fixture.problem([7])
    model = build_force_model(p, None)
    y = np.zeros((6, 1))
    y[2] = math.radians(3.0)
    slow6 = np.arange(6.0).reshape(6, 1) * 1e5
    with_lin, _ = model.forces(y, 1.0, np.full(1, 12.0), slow6, None)
    without, _ = model.forces(y, 1.0, np.full(1, 12.0), slow6[:3], None)
    expect = (model.slow_psi_ref - y[2]) * slow6[3:]
    assert np.allclose(with_lin["drift"] - without["drift"], expect, rtol=1e-12, atol=1e-6)


def full_qtf_problem(mode: str, *, qtf=None):
    p = td_fixture.problem([7, 8])
    if qtf is None:

        def qtf(om, beta):  # Newman's arithmetic rule written out as a full QTF
            return newman_qtf(td_fixture.drift(om, np.full(om.shape, beta)))

    waves = dataclasses.replace(p.waves, slow_drift="full_qtf", qtf=qtf, slow_drift_heading=mode)
    return dataclasses.replace(p, waves=waves)


@pytest.mark.parametrize("mode", ["reference", "linear"])
def test_full_qtf_of_newmans_rule_equals_the_newman_series(mode):
    t_half = 0.5 * np.arange(1601, dtype=float)
    q_ref = np.array([0.0, 0.0, 0.05])
    full = series(full_qtf_problem(mode), t_half, q_ref)["slow"]
    p = td_fixture.problem([7, 8])
    newman = series(
        dataclasses.replace(p, waves=dataclasses.replace(p.waves, slow_drift_heading=mode)),
        t_half,
        q_ref,
    )["slow"]
    assert full.shape == newman.shape == (t_half.size, 6 if mode == "linear" else 3, 2)
    scale = np.max(np.abs(newman), axis=(0, 2), keepdims=True)
    assert np.max(np.abs(full - newman) / scale) < 1e-9


def test_full_qtf_with_an_off_diagonal_part_differs_from_newman_and_keeps_its_mean_out():
    def qtf(om, beta):  # Newman plus an imaginary, Hermitian part: changes the fluctuation only
        t = newman_qtf(td_fixture.drift(om, np.full(om.shape, beta)))
        dw = om[:, :, None] - om[:, None, :]
        return t + 1j * 2e3 * np.sin(dw * 40.0)[..., None] * np.array([1.0, 1.0, 1e5])

    t_half = 0.5 * np.arange(1601, dtype=float)
    q_ref = np.zeros(3)
    full = series(full_qtf_problem("reference", qtf=qtf), t_half, q_ref)["slow"]
    newman = series(full_qtf_problem("reference"), t_half, q_ref)["slow"]
    assert np.max(np.abs(full - newman)) > 1e-3 * np.max(np.abs(newman))
    # the synthesis removes the realisation mean sum a_i^2 T_ii: the series is a fluctuation
    assert np.all(np.abs(full.mean(axis=0)) < 0.2 * full.std(axis=0))


def test_full_qtf_without_a_qtf_is_an_error():
    p = td_fixture.problem([7])
    waves = dataclasses.replace(p.waves, slow_drift="full_qtf")
    with pytest.raises(EngineInputError, match="waves.qtf"):
        series(dataclasses.replace(p, waves=waves), 0.5 * np.arange(11.0), np.zeros(3))
