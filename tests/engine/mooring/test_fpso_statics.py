"""Statics of the DICAS FPSO (../shared/cases/fpso_dicas.json, Brinati et al. 1997).

Assumptions (fairleads, chain grade, reading of the pretension of the double lines) are stated in
``fpso_fixture.py`` next to this file. Reference figures: the case file's balance note (the
pretensions pull about 520 kN forward at zero offset; with every fairlead at one point the
no-load equilibrium sits about 17 m ahead). Run with ``-s`` to print the figures.
"""

import importlib.util
import sys
from pathlib import Path

import numpy as np
import pytest

from engine.mooring.equilibrium import restoring_curve, solve_equilibrium
from engine.mooring.system import mooring_loads, stiffness_fd, stiffness_matrix
from tests.shared_folder import SHARED, require


@pytest.fixture(autouse=True)
def _shared_case_folder() -> None:
    """Skip where ../shared is absent; fail under CI."""
    require(SHARED, "shared case folder")


def _fixture_module():
    spec = importlib.util.spec_from_file_location(
        "fpso_fixture", Path(__file__).with_name("fpso_fixture.py")
    )
    module = importlib.util.module_from_spec(spec)
    sys.modules.setdefault("fpso_fixture", module)
    spec.loader.exec_module(module)
    return module


@pytest.fixture(scope="module")
def fx():
    return _fixture_module()


@pytest.fixture(scope="module")
def fpso(fx):
    return fx.build(fx.load_case(SHARED / "cases/fpso_dicas.json"))


@pytest.fixture(scope="module")
def rest(fpso):
    return solve_equilibrium(fpso.system, np.zeros(3))


def test_pretensions_reproduced_at_anchor_solve_position(fpso):
    loads = mooring_loads(fpso.system, np.zeros(3))
    assert loads.tension == pytest.approx(fpso.pretension_per_leg, rel=1e-6)
    assert np.rad2deg(loads.angle) % 360 == pytest.approx(np.rad2deg(fpso.azimuth) % 360)
    radius = np.hypot(fpso.anchors.anchors[:, 0], fpso.anchors.anchors[:, 1])
    print("\nFPSO anchor spans from fairleads (m):", np.round(fpso.anchors.spans, 1))
    print("FPSO anchor radii from the origin (m):", np.round(radius, 1))
    print("FPSO horizontal pull per leg at the origin (kN):", np.round(loads.h / 1e3, 1))
    assert np.all((fpso.anchors.spans > 1500) & (fpso.anchors.spans < 1910))


def test_pretension_imbalance_matches_case_note(fpso):
    f = mooring_loads(fpso.system, np.zeros(3)).force
    print(
        f"\nFPSO mooring force at zero offset: Fx {f[0] / 1e3:.1f} kN, Fy {f[1] / 1e3:.3g} kN, "
        f"Mz {f[2] / 1e6:.3g} MN m (case note: about 520 kN forward)"
    )
    assert f[0] == pytest.approx(520e3, rel=0.10)
    assert abs(f[1]) < 1e-6 * f[0]  # the layout is symmetric port/starboard
    assert abs(f[2]) < 1e-6 * f[0] * 120


def test_single_point_rest_matches_case_note(fx, fpso):
    """The case note's 'all fairleads at one point' equilibrium: about 17 m ahead."""
    case = fx.load_case(SHARED / "cases/fpso_dicas.json")
    point = fx.build(case, np.tile([0.0, 0.0, fx.FAIRLEAD_Z_M], (9, 1)))
    eq = solve_equilibrium(point.system, np.zeros(3))
    print(f"\nFPSO single-point no-load equilibrium: X = {eq.position[0]:.2f} m (case note ~17 m)")
    assert eq.position[0] == pytest.approx(17.0, rel=0.2)


def test_rest_equilibrium(fpso, rest):
    f = mooring_loads(fpso.system, rest.position).force
    print(
        f"\nFPSO no-load rest: X {rest.position[0]:.3f} m, Y {rest.position[1]:.2e} m, psi "
        f"{np.rad2deg(rest.position[2]):.2e} deg; tensions per leg (kN) "
        f"{np.round(rest.tension / 1e3, 1)}"
    )
    assert np.max(np.abs(f[:2])) < 1e-3 and abs(f[2]) < 1e-1
    assert 10.0 < rest.position[0] < 30.0  # the forward pull moves the ship ahead
    assert abs(rest.position[1]) < 1e-6 and abs(rest.position[2]) < 1e-8
    # Bow lines slacken, stern lines tighten as the ship moves ahead.
    assert np.all(rest.tension[[0, 1, 7, 8]] < fpso.pretension_per_leg[[0, 1, 7, 8]])
    assert np.all(rest.tension[3:6] > fpso.pretension_per_leg[3:6])


def test_stiffness_at_rest(fpso, rest):
    k = stiffness_matrix(fpso.system, rest.position)
    k_fd = stiffness_fd(fpso.system, rest.position)
    np.set_printoptions(precision=4)
    print("\nFPSO stiffness at rest, rows (Fx, Fy, Mz), columns (X, Y, psi), N/m N/rad N m/rad:")
    print(k)
    assert np.allclose(k, k.T, rtol=1e-9, atol=1e-9 * np.abs(k).max())
    assert np.all(np.linalg.eigvalsh(k) > 0)  # positive definite
    assert np.max(np.abs(k[:2, :2] - k_fd[:2, :2])) <= 1e-4 * np.abs(k[:2, :2]).max()
    assert np.max(np.abs(k[:, 2] - k_fd[:, 2])) <= 1e-4 * np.abs(k[:, 2]).max()
    # DICAS: sway stiffer than surge (the bow lines spread sideways).
    assert k[1, 1] > k[0, 0] > 0


@pytest.mark.parametrize(
    "direction, offsets, unit",
    [
        (0.0, np.linspace(-30.0, 30.0, 7), "m"),
        (np.pi / 2, np.linspace(-30.0, 30.0, 7), "m"),
        ("yaw", np.deg2rad(np.linspace(-30.0, 30.0, 7)), "rad"),
    ],
)
def test_restoring_curves(fpso, rest, direction, offsets, unit):
    curve = restoring_curve(fpso.system, rest.position, direction, offsets)
    name = {0.0: "surge", np.pi / 2: "sway"}.get(direction, "yaw")
    print(f"\nFPSO {name} restoring curve ({unit}; kN or kN m; max tension kN):")
    for o, r, t in zip(offsets, curve.restoring, curve.tension.max(axis=1), strict=True):
        shown = np.rad2deg(o) if unit == "rad" else o
        print(f"  {shown:7.1f}  {r / 1e3:12.1f}  {t / 1e3:8.1f}")
    assert curve.restoring[len(offsets) // 2] == pytest.approx(0.0, abs=1e-3)
    assert np.all(np.diff(curve.restoring) > 0)  # it always pushes back, harder further out
    k = stiffness_matrix(fpso.system, rest.position)
    axis = {"surge": 0, "sway": 1, "yaw": 2}[name]
    small = restoring_curve(
        fpso.system, rest.position, direction, [-1e-3, 1e-3] if unit == "m" else [-1e-6, 1e-6]
    )
    slope = np.diff(small.restoring)[0] / np.diff(small.offsets)[0]
    assert slope == pytest.approx(k[axis, axis], rel=1e-4)
