"""Wave-frequency (WF) motion superposed on the low-frequency (LF) solution, after the loop.

The 6-DOF WF motion ``xi(t)`` (surge, sway, heave in m; roll, pitch, yaw in rad; body axes of
the RAOs) is linear in the RAOs, so it is synthesised BEFORE it is needed and independently of
the step: ``xi_j(t) = Re sum_c a_c RAO_j(omega_c, beta_c - psi) exp(i(omega_c t + eps_c'))`` with
the phases at the reference position (:func:`engine.solver.setup.wave_phase_at`), at the output
times, for a few headings psi_b ("bins", spacing <= ``wf_heading_bin_rad``) spanning the LF
headings that the simulation actually reached. Each output then interpolates linearly between
the two bins around its LF heading: since xi is linear in the RAO, this equals using RAOs
interpolated linearly in heading, so the only error beyond the database's own heading
interpolation is the RAOs' curvature over one bin (a few per cent of the heading-dependent part
for 5-degree bins on a ship). The wave phase is referenced to the reference position and not
to the instantaneous LF position (the usual quasi-static convention: it shifts the WF phase by
``k dX`` but leaves its statistics unchanged).

A body point r (body frame) moves by ``r_WF = xi_t + theta x r`` (small rotations); its earth
position is ``(X, Y) + R(psi_LF)(r + r_WF)_xy`` and height ``r_z + r_WF,z``. Fairleads move the
same way, and the TOTAL line tensions come from the total fairlead positions (tables in span and
height over the range reached), the LF tensions from the LF positions only.

Batch independence: a member's outputs are bit-identical whether it runs alone or in a batch.
The bins sit on the fixed grid ``k * wf_heading_bin_rad`` and each heading's bin and weight come
from that heading alone; the tension tables of a line all take their nodes from one lattice of
power-of-two spacings fitted over reference ranges decided by the problem alone
(:class:`TensionTables`), so tables over different reached ranges interpolate identically.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Sequence
from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray

from engine.environment.harmonics import harmonic_sum
from engine.environment.realisation import WaveComponents
from engine.errors import ConvergenceError, EngineInputError
from engine.mooring.catenary import DEFAULT_MAX_STRAIN
from engine.mooring.line import LineSpec, solve_line
from engine.mooring.system import MooringSystem, TableLine, mooring_loads
from engine.mooring.tables import (
    LineTableSet,
    build_lattice_table,
    fit_lattice_spacing,
    refine_lattice_table,
)

FloatArray = NDArray[np.float64]
#: Heights of the tension tables' reference ranges: the reference height +- this x depth.
HEAVE_MARGIN_FRACTION = 0.05
#: Taut cap of the reference spans without a known MBL: this x the reference tension.
TAUT_TENSION_FACTOR = 5.0
#: ... and never below this x the reference tension (a line already near its MBL).
MIN_CAP_FACTOR = 2.0
#: Heights of the first lattice tried over the reference heights (dz = 2**floor(log2(
#: height range / (n - 1)))): finer than a table's usual start, since a z node costs little
#: beside the off-grid checks of one more refinement.
FIT_START_NZ = 5
RaoFunction = Callable[[FloatArray, FloatArray], NDArray[np.complex128]]


def heading_bins(psi_lf: FloatArray, max_spacing: float) -> tuple[int, int]:
    """First and last integer k of the bins ``psi_k = k * max_spacing`` (rad) around the LF
    headings: every heading lies in [psi_k, psi_(k+1)) of a bin pair of the range. A fixed grid
    makes each member's WF motion independent of the rest of the batch."""
    q = np.floor(np.asarray(psi_lf, dtype=float) / max_spacing)
    return int(np.min(q)), int(np.max(q)) + 1


def wf_motion(
    comp: WaveComponents,
    phase: FloatArray,
    rao: RaoFunction,
    t: FloatArray,
    psi_lf: FloatArray,
    max_spacing: float,
) -> FloatArray:
    """WF motion (6, n_t, B) at the output times, interpolated by the LF heading (n_t, B).

    The bin below a heading and its weight come from that heading alone, ``q = psi / spacing``,
    ``k = floor(q)``, ``w = q - k``, and bin k's motion from ``psi_k = spacing * k`` and the
    member's own components (:func:`engine.environment.harmonics.harmonic_sum` sums each
    member on its own): so a member's WF motion is bit-identical alone or in any batch.
    """
    k_lo, k_hi = heading_bins(psi_lf, max_spacing)
    z = comp.amplitude * np.exp(1j * phase)  # (B, n)
    per_bin = []
    for k in range(k_lo, k_hi + 1):
        psi_b = max_spacing * float(k)
        r = np.asarray(rao(comp.omega, comp.direction - psi_b))  # (B, n, 6)
        if r.shape != comp.omega.shape + (6,):
            raise EngineInputError(
                f"waves.rao(omega, beta) must return shape {comp.omega.shape + (6,)}, got {r.shape}"
            )
        coeff = np.transpose(r, (0, 2, 1)) * z[:, None, :]
        per_bin.append(harmonic_sum(comp.omega, coeff, t))  # (B, 6, n_t)
    q = psi_lf / max_spacing  # (n_t, B)
    iq = np.floor(q)
    w = q - iq
    i = iq.astype(np.intp) - k_lo
    stack = np.stack(per_bin)  # (n_bins, B, 6, n_t)
    b_idx = np.arange(psi_lf.shape[1])[None, :]
    t_idx = np.arange(psi_lf.shape[0])[:, None]
    lo = stack[i, b_idx, :, t_idx]  # (n_t, B, 6)
    hi = stack[i + 1, b_idx, :, t_idx]
    return np.transpose(lo + w[..., None] * (hi - lo), (2, 0, 1))


def point_displacement(xi: FloatArray, r_body: FloatArray) -> FloatArray:
    """``xi_t + theta x r`` (3, ..., n_pts) for WF motion xi (6, ...) and body points (n_pts, 3)."""
    r = np.asarray(r_body, dtype=float)
    tx, ty, tz = (xi[k][..., None] for k in range(3))
    rx, ry, rz = (xi[k][..., None] for k in range(3, 6))
    return np.stack(
        [
            tx + ry * r[:, 2] - rz * r[:, 1],
            ty + rz * r[:, 0] - rx * r[:, 2],
            tz + rx * r[:, 1] - ry * r[:, 0],
        ]
    )


def earth_points(eta: FloatArray, r_body: FloatArray, disp: FloatArray | None) -> FloatArray:
    """Earth positions (3, ..., n_pts) of body points at LF positions eta (3, ...) plus an
    optional WF displacement (3, ..., n_pts) in body axes."""
    r = np.asarray(r_body, dtype=float)
    bx, by, bz = r[:, 0], r[:, 1], r[:, 2] + 0 * eta[0][..., None]
    if disp is not None:
        bx, by, bz = bx + disp[0], by + disp[1], bz + disp[2]
    c, s = np.cos(eta[2])[..., None], np.sin(eta[2])[..., None]
    return np.stack([eta[0][..., None] + c * bx - s * by, eta[1][..., None] + s * bx + c * by, bz])


def wf_along_line_velocity_std(
    comp: WaveComponents,
    rao: RaoFunction,
    psi_ref: float,
    fairleads: FloatArray,
    direction_body: FloatArray,
) -> FloatArray:
    """Standard deviation (n_batch, n_lines) of each fairlead's WF horizontal velocity along
    its line, m/s, from the RAOs at the reference heading and each member's components:
    ``sigma**2 = sum_c a_c**2 omega_c**2 |u . D_c|**2 / 2``."""
    r = np.asarray(rao(comp.omega, comp.direction - psi_ref))  # (B, n, 6)
    f = np.asarray(fairleads, dtype=float)
    dx = r[..., 0:1] + r[..., 4:5] * f[:, 2] - r[..., 5:6] * f[:, 1]  # (B, n, n_lines)
    dy = r[..., 1:2] + r[..., 5:6] * f[:, 0] - r[..., 3:4] * f[:, 2]
    along = np.cos(direction_body) * dx + np.sin(direction_body) * dy
    var = 0.5 * np.sum((comp.amplitude * comp.omega)[..., None] ** 2 * np.abs(along) ** 2, axis=1)
    return np.sqrt(var)


def taut_span(line: LineSpec, z: float, t_cap: float, x_lo: float, x_hi: float) -> float:
    """The span (m) in [x_lo, x_hi] at height z (m) where the fairlead tension first exceeds
    ``t_cap`` (N), from below to (x_hi - x_lo)/4096: two grids of 65 full solves (the tension
    rises with the span). The upper end (x_hi, or the longest span the line reaches at its
    largest strain) when the cap is not reached; x_lo when it is exceeded there already."""
    reach = sum(sg.length * (1.0 + DEFAULT_MAX_STRAIN) for sg in line.segments)
    a = x_lo
    b = min(x_hi, math.sqrt(max(reach * reach - z * z, 0.0)) * (1.0 - 1e-9))
    if b <= a:
        return a
    for _ in range(2):
        xs = np.linspace(a, b, 65)
        over = solve_line(line, xs, z).t_fairlead > t_cap
        if not over.any():  # only at the first level: the second grid ends on an "over" node
            return b
        j = int(np.argmax(over))
        if j == 0:
            return a
        a, b = float(xs[j - 1]), float(xs[j])
    return a


@dataclass(frozen=True)
class ReferenceRange:
    """Where a line's post-loop tension lattice is fitted (see :func:`reference_ranges`).

    span, height : (lo, hi) m.  z0 : the reference height, m.  t_cap : the taut cap, N.
    """

    span: tuple[float, float]
    height: tuple[float, float]
    z0: float
    t_cap: float

    def holds(self, x_lo: float, x_hi: float, z_lo: float, z_hi: float) -> bool:
        """True when the spans [x_lo, x_hi] and heights [z_lo, z_hi] (m) lie inside."""
        (a, b), (c, d) = self.span, self.height
        return a <= x_lo and x_hi <= b and c <= z_lo and z_hi <= d


#: Default half-width of the spans tabulated around each line's reference span, x depth.
SPAN_MARGIN_DEPTHS = 0.3


def span_margin(system: MooringSystem, margin_m: float | None) -> float:
    """Half-width (m) of the tabulated spans: ``margin_m``, default SPAN_MARGIN_DEPTHS x depth
    (the loop tables and the post-loop tension tables use the same)."""
    return SPAN_MARGIN_DEPTHS * system.depth if margin_m is None else float(margin_m)


def reference_ranges(
    system: MooringSystem, q_ref: FloatArray, span_margin_m: float | None
) -> list[ReferenceRange | None]:
    """Per line, the span and height ranges over which the lattice of its post-loop tension
    table is fitted, from the problem alone (None for a table line).

    Spans ``span0 +- margin`` (the loop tables' margin: ``span_margin_m``, default 0.3 x depth),
    at least ``1e-3 span0``, and no further than the taut cap: the span at which the fairlead
    tension at the highest height reaches the line's MBL (the smallest known segment MBL), or
    ``TAUT_TENSION_FACTOR`` x the reference tension T0 when no MBL is known, and never below
    ``MIN_CAP_FACTOR`` x T0 (an almost inextensible line cannot be tabulated far into its taut
    range: the tension there rises by orders of magnitude within centimetres). Heights
    ``z0 +- HEAVE_MARGIN_FRACTION x depth`` (not below 0). span0, z0, T0 at the reference
    position q_ref.
    """
    loads = mooring_loads(system, q_ref)
    m = span_margin(system, span_margin_m)
    dz_m = HEAVE_MARGIN_FRACTION * system.depth
    out: list[ReferenceRange | None] = []
    for k, line in enumerate(system.lines):
        if not isinstance(line, LineSpec):
            out.append(None)
            continue
        span0, z0, t0 = float(loads.span[k]), float(loads.z_span[k]), float(loads.tension[k])
        mbls = [sg.mbl for sg in line.segments if math.isfinite(sg.mbl) and sg.mbl > 0]
        t_cap = min(mbls) if mbls else TAUT_TENSION_FACTOR * t0
        t_cap = max(t_cap, MIN_CAP_FACTOR * t0)
        height = (max(z0 - dz_m, 0.0), z0 + dz_m)
        x_cap = taut_span(line, height[1], t_cap, span0, span0 + m)
        span = (max(span0 - m, 1e-3 * span0), max(x_cap, span0 + 1e-3 * m))
        out.append(ReferenceRange(span, height, z0, t_cap))
    return out


class TensionTables:
    """Tables of every catenary line over the spans and heights reached (built once, after the
    loop; full solves only at the nodes and the checks); table lines are used as given.

    Each line's table has its nodes on a fixed lattice ``(i dx, j dz)`` of power-of-two
    spacings fitted to ``rtol`` over the line's reference ranges (:func:`reference_ranges`,
    from the problem alone) and covers the lattice nodes around the range reached, one node of
    margin each side (:func:`engine.mooring.tables.build_lattice_table`). Tables of one lattice
    interpolate bit-identically wherever both are defined, so a member's tensions do not depend
    on the ranges the rest of its batch reached. Only when the reached range leaves the
    reference ranges and the measured error there exceeds rtol is the lattice refined (halved),
    with a message in ``warnings``. A single height (no WF heave) gives a table in span only,
    its spacing fitted at the reference height.
    """

    def __init__(
        self,
        system: MooringSystem,
        span_lo: FloatArray,
        span_hi: FloatArray,
        z_lo: FloatArray,
        z_hi: FloatArray,
        rtol: float,
        *,
        q_ref: FloatArray,
        span_margin_m: float | None = None,
        names: Sequence[str] | None = None,
    ):
        self.system = system
        self.cat = [k for k, ln in enumerate(system.lines) if isinstance(ln, LineSpec)]
        self.max_rel_error = 0.0
        self.warnings: list[str] = []
        names = names or tuple(str(k + 1) for k in range(system.n_lines))
        ref = reference_ranges(system, q_ref, span_margin_m)
        tables = []
        for k in self.cat:
            line, rr = system.lines[k], ref[k]
            assert isinstance(line, LineSpec) and rr is not None  # catenary lines only
            single = bool(z_hi[k] - z_lo[k] < 1e-9)
            try:
                fit = fit_lattice_spacing(
                    line, rr.span, rr.z0 if single else rr.height, rtol, nz=FIT_START_NZ
                )
            except ConvergenceError as exc:
                raise ConvergenceError(
                    f"line {names[k]}: the tension table over spans {rr.span[0]:.1f}-"
                    f"{rr.span[1]:.1f} m, heights {rr.height[0]:.1f}-{rr.height[1]:.1f} m: {exc}"
                    "; in a simulation loosen mooring.table_rtol or lower mooring.span_margin_m"
                ) from exc
            xr = (float(span_lo[k]), float(span_hi[k]))
            zr = (float(z_lo[k]), float(z_hi[k]))
            z_arg: float | tuple[float, float] = zr[0] if single else zr
            if rr.holds(*xr, *zr) and (not single or zr[0] == rr.z0):
                # the fitted table itself: same lattice, so the same look-ups as a table over
                # the reached range, and its error is measured over a rectangle that holds it
                self.max_rel_error = max(self.max_rel_error, fit.max_rel_error)
                tables.append(fit)
                continue
            tab = build_lattice_table(line, xr, z_arg, fit.dx, fit.dz)
            if tab.max_rel_error > rtol and not rr.holds(*xr, *zr):
                err0 = tab.max_rel_error
                tab = refine_lattice_table(line, xr, z_arg, fit.dx, fit.dz, rtol)
                self.warnings.append(
                    f"line {names[k]}: the spans {xr[0]:.1f}-{xr[1]:.1f} m and heights "
                    f"{zr[0]:.1f}-{zr[1]:.1f} m reached left the reference range of its tension "
                    f"table (spans {rr.span[0]:.1f}-{rr.span[1]:.1f} m, heights "
                    f"{rr.height[0]:.1f}-{rr.height[1]:.1f} m) with an error {err0:.2g} above "
                    f"mooring.table_rtol {rtol:g}; refined to dx {tab.dx:g} m, dz {tab.dz:g} m "
                    f"(error {tab.max_rel_error:.2g}), so its tensions may differ in the last "
                    "digits between a batch and its members run alone"
                )
            self.max_rel_error = max(self.max_rel_error, tab.max_rel_error)
            tables.append(tab)
        self.tset = LineTableSet.from_tables(tables) if tables else None

    def tension(self, span: FloatArray, z_span: FloatArray) -> FloatArray:
        """Fairlead tension per leg (..., n_lines), N."""
        out = np.empty(span.shape)
        if self.tset is not None:
            out[..., self.cat] = self.tset.lookup(
                span[..., self.cat], z_span[..., self.cat]
            ).t_fairlead
        for k, line in enumerate(self.system.lines):
            if isinstance(line, TableLine):
                r = line.respond(span[..., k])
                out[..., k] = np.hypot(r["h"], r["v_fairlead"])
        return out


def spans(system: MooringSystem, fair_xyz: FloatArray) -> tuple[FloatArray, FloatArray]:
    """Horizontal span and height above the anchor (..., n_lines) of earth fairleads (3, ...)."""
    sp = np.hypot(system.anchors[:, 0] - fair_xyz[0], system.anchors[:, 1] - fair_xyz[1])
    zs = fair_xyz[2] - system.anchors[:, 2]
    if np.any(zs < 0):
        raise EngineInputError("a fairlead moved below its anchor (WF heave too large?)")
    return sp, zs
