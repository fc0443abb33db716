"""Setup of a simulation: everything built once before the step loop.

- the force model (:class:`engine.solver.forces.ForceModel`) with the loop mooring tables;
- natural periods and the step-size check from the linearised right-hand side;
- the state-independent series on the half-step grid: load ramp, gust speed, slow drift,
  external force.
"""

from __future__ import annotations

import math
from typing import cast

import numpy as np
from numpy.typing import NDArray

from engine.environment.realisation import WaveComponents
from engine.environment.wind import wind_speed_series
from engine.errors import EngineInputError
from engine.loads.coefficients import coefficient_table
from engine.loads.current import TankerHull, leite_coefficients
from engine.loads.slow_drift import slow_drift_direct, slow_drift_newman
from engine.mooring.line import LineSpec
from engine.mooring.system import MooringSystem, TableLine, mooring_loads, stiffness_matrix
from engine.mooring.tables import build_line_table
from engine.solver.forces import ForceModel, LoopMooring, drift_table_array, periodic_table
from engine.solver.integrate import RK4_STEP_LIMIT
from engine.solver.problem import FlowLoadModel, TimeDomainProblem, WaveModel
from engine.solver.wave_frequency import span_margin

FloatArray = NDArray[np.float64]
TABLE_LINE_CELLS = 4096
#: Half-step of the central difference of the drift coefficients in heading (rad): small beside
#: the curvature scale of a hull's drift in heading (tens of degrees), large beside rounding.
SLOW_DRIFT_DBETA_RAD = math.radians(1.0)
RK4_LIMIT = RK4_STEP_LIMIT  # |lambda dt| allowed (engine.solver.integrate)


def leite_flow_model(
    hull: TankerHull,
    reference_speed_m_s: float,
    *,
    density_kg_m3: float = 1025.0,
    midship_x_m: float = 0.0,
    n_angles: int = 721,
) -> FlowLoadModel:
    """The short-wing current model of :func:`engine.loads.current.current_loads_leite` as a
    table (its friction coefficient evaluated at ``reference_speed_m_s``: the ITTC line varies
    slowly with the Reynolds number). Equal to it for r = 0 at the reference speed."""
    gamma = np.linspace(0.0, 2.0 * np.pi, n_angles)[:-1]  # "from" angle = psi_c + pi
    c1, c2, c6 = leite_coefficients(hull, gamma - np.pi, max(reference_speed_m_s, 1e-3))
    # X = q L T C1, Y = q L T C2, N = q L^2 T C6 (moment about amidships)
    table = coefficient_table(np.degrees(gamma), c1, c2, c6)
    return FlowLoadModel(
        table,
        density_kg_m3,
        hull.length_m * hull.draft_m,
        hull.length_m * hull.draft_m,
        hull.length_m,
        midship_x_m,
    )


def reference_position(problem: TimeDomainProblem) -> FloatArray:
    if problem.reference_position is not None:
        return np.asarray(problem.reference_position, dtype=float).reshape(3)
    return np.broadcast_to(np.asarray(problem.initial_position, float), (problem.n_batch, 3))[0]


def loop_mooring(
    system: MooringSystem, q_ref: FloatArray, margin: float | None, rtol: float
) -> LoopMooring:
    """Line tables of H(span) at each LF fairlead height, spans q_ref's +- margin (m)."""
    loads = mooring_loads(system, q_ref)
    span0, z0 = loads.span, loads.z_span
    m = span_margin(system, margin)
    cells, nx = [], []
    lo = np.maximum(span0 - m, 1e-3 * span0)
    hi = span0 + m
    x0, dx = np.empty(system.n_lines), np.empty(system.n_lines)
    for k, line in enumerate(system.lines):
        if isinstance(line, LineSpec):
            tab = build_line_table(line, (lo[k], hi[k]), float(z0[k]), rtol)
            cells.append(tab.cells[:4])
            x0[k], dx[k] = tab.x_min, tab.dx
        elif isinstance(line, TableLine):
            xs = np.linspace(lo[k], hi[k], TABLE_LINE_CELLS + 1)
            h = line.respond(xs)["h"]
            cells.append(np.stack([h[:-1], np.diff(h), 0 * h[:-1], 0 * h[:-1]]))
            x0[k], dx[k] = xs[0], xs[1] - xs[0]
        nx.append(cells[-1].shape[1])
    sizes = np.array(nx)
    return LoopMooring(
        cells=np.ascontiguousarray(np.concatenate(cells, axis=1)),
        offset=np.concatenate([[0], np.cumsum(sizes)[:-1]]).astype(np.intp),
        n_cell_m1=(sizes - 1).astype(np.intp),
        x0=x0,
        inv_dx=1.0 / dx,
        count=system.lineset.count.copy(),
        anchor_x=system.anchors[:, 0].copy(),
        anchor_y=system.anchors[:, 1].copy(),
        fair_x=system.fairleads[:, 0].copy(),
        fair_y=system.fairleads[:, 1].copy(),
        span_lo=lo,
        span_hi=hi,
    )


def build_force_model(problem: TimeDomainProblem, line_damping: FloatArray | None) -> ForceModel:
    p = problem
    inertia = p.inertia
    m_tot = inertia.total
    cur = p.current
    current_xy = (0.0, 0.0)
    current_tab = strips = None
    if cur is not None:
        current_xy = (
            cur.speed_m_s * math.cos(cur.direction_rad),
            cur.speed_m_s * math.sin(cur.direction_rad),
        )
        if cur.loads is not None:
            current_tab = periodic_table(cur.loads)
        if cur.yaw_rate is not None:
            ys = cur.yaw_rate
            strips = (
                np.asarray(ys.x_m, float),
                0.5
                * ys.density_kg_m3
                * np.asarray(ys.draft_m)
                * np.asarray(ys.cd)
                * np.asarray(ys.dx_m),
            )
    wind_tab, wind_dir = None, (1.0, 0.0)
    if p.wind is not None:
        wind_tab = periodic_table(p.wind.loads)
        wind_dir = (math.cos(p.wind.direction_rad), math.sin(p.wind.direction_rad))
    drift_tab, dirs, wts, damping = None, np.zeros(1), np.ones(1), False
    w = p.waves
    if w is not None and w.drift_table is not None:
        drift_tab = drift_table_array(w.drift_table)
        dirs, wts = wave_directions(problem)
        damping = w.wave_drift_damping
    moor = p.mooring
    loop = None
    q_ref = reference_position(p)
    if moor.system is not None:
        loop = loop_mooring(moor.system, q_ref, moor.span_margin_m, moor.table_rtol)
    lin = None if p.linear_damping is None else np.asarray(p.linear_damping, float)
    if lin is not None and lin.shape != (3, 3):
        raise EngineInputError("linear_damping must be (3, 3), body frame (N s/m, ...)")
    ext = p.external_force
    return ForceModel(
        # numpy's stubs type inv() of a float64 matrix as floating[Any]
        m_inv=cast(FloatArray, np.linalg.inv(m_tot)),
        m_rb=inertia.rigid,
        m_a=inertia.added_mass if p.added_mass_coriolis else None,
        current_xy=current_xy,
        current_tab=current_tab,
        strips=strips,
        wind_dir_xy=wind_dir,
        wind_tab=wind_tab,
        drift_tab=drift_tab,
        drift_dirs=dirs,
        drift_weights=wts,
        drift_damping=damping,
        mooring=loop,
        spring_k=None if moor.spring is None else moor.spring.stiffness,
        spring_eta0=None if moor.spring is None else moor.spring.rest_position[:, None],
        line_damping=line_damping,
        linear_damping=lin,
        external_body=ext is not None and ext.frame == "body",
        slow_psi_ref=float(q_ref[2]),
    )


def wave_directions(problem: TimeDomainProblem) -> tuple[FloatArray, FloatArray]:
    w = problem.waves
    assert w is not None
    if w.directions is None:
        return np.array([float(w.components.direction[0, 0])]), np.ones(1)
    d = np.asarray(w.directions, float).ravel()
    wt = np.ones_like(d) if w.weights is None else np.asarray(w.weights, float).ravel()
    if wt.shape != d.shape:
        raise EngineInputError("waves.weights must have one value per direction")
    return d, wt


def natural_periods(problem: TimeDomainProblem, q_ref: FloatArray) -> FloatArray:
    """Undamped LF natural periods (3,), s, from the mooring (and spring) stiffness at q_ref in
    body axes and the total inertia; inf for a mode without restoring."""
    k = np.zeros((3, 3))
    if problem.mooring.system is not None:
        k += stiffness_matrix(problem.mooring.system, q_ref)
    if problem.mooring.spring is not None:
        k += problem.mooring.spring.stiffness
    c, s = math.cos(q_ref[2]), math.sin(q_ref[2])
    t = np.array([[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]])  # d eta = T d(body offset)
    kb = t.T @ k @ t
    kb = 0.5 * (kb + kb.T)
    lam = np.linalg.eigvals(np.linalg.solve(problem.inertia.total, kb)).real
    lam = np.sort(lam)[::-1]
    with np.errstate(divide="ignore"):
        return np.where(lam > 0, 2 * np.pi / np.sqrt(np.abs(lam)), np.inf)


def jacobian_rate(model: ForceModel, y0: FloatArray, series: dict[str, FloatArray | None]) -> float:
    """Largest |eigenvalue| of the right-hand side's Jacobian at member 0 of y0 (1/s), by
    central differences, with the environmental loads at full strength."""
    y = np.array(y0, dtype=float)
    scale = np.array([1.0, 1.0, 1e-3, 0.1, 0.1, 1e-3])
    jac = np.empty((6, 6))
    g = None if series["gust"] is None else series["gust"][-1]
    sl = None if series["slow"] is None else series["slow"][-1]
    ex = None if series["ext"] is None else series["ext"][-1]
    for i in range(6):
        h = 1e-4 * scale[i] * 10.0
        yp, ym = y.copy(), y.copy()
        yp[i, 0] += h
        ym[i, 0] -= h
        jac[:, i] = (model.rhs(yp, 1.0, g, sl, ex) - model.rhs(ym, 1.0, g, sl, ex))[:, 0] / (2 * h)
    return float(np.max(np.abs(np.linalg.eigvals(jac))))


#: Default RK4 steps per smallest LF natural period. RK4's relative period error is
#: (omega dt)^4 / 120 and its numerical damping ratio about (omega dt)^5 / (144 * 2 pi) per
#: period: at 30 steps 1.6e-5 and 3e-6 of critical, far below any physical damping; a 3-hour
#: FPSO run (bench/time_domain.py problem) changed its statistics by < 3e-6 between dt 1 s
#: and 4 s (T_min 123 s).
STEPS_PER_PERIOD = 30


def forcing_omega_max(problem: TimeDomainProblem) -> float:
    """Highest frequency (rad/s) of the state-independent load series the loop samples on its
    half steps: the slow drift's largest difference frequency (max - min of each member's
    wave frequencies) and the gusts' highest frequency; 0 without either."""
    top = 0.0
    w = problem.waves
    if w is not None and w.slow_drift != "none":
        om = w.components.omega
        top = max(top, float(np.max(np.max(om, axis=1) - np.min(om, axis=1))))
    if problem.wind is not None and problem.wind.gust is not None:
        top = max(top, float(problem.wind.gust.omega_max))
    return top


def choose_dt(
    dt: float | None,
    output_interval: float,
    t_min: float,
    rate: float,
    omega_forcing: float = 0.0,
) -> float:
    """The step: the user's (checked against RK4's stability limit), or the smallest of
    T_min / STEPS_PER_PERIOD, 0.5 / rate (rate: the largest |eigenvalue| of the linearised
    equations), 5 s and 2 pi / omega_forcing (the half step then samples the fastest load
    series at or above its Nyquist rate: dt = 5 s with a 1.34 rad/s difference-frequency band
    showed the aliasing, 4 s did not), made commensurate with the output interval.

    One step serves the whole batch, set by its most demanding member (the line damping and
    the wave band differ a little between seeds): give ``dt`` to make a member's run
    independent of the batch in every case."""
    limit = RK4_LIMIT / rate if rate > 0 else math.inf
    if dt is not None:
        if not (dt > 0 and math.isfinite(dt)):
            raise EngineInputError(f"dt_s must be > 0 (s), got {dt!r}")
        if dt >= limit:
            raise EngineInputError(
                f"dt_s = {dt:g} s is unstable for RK4 here: the fastest mode of the linearised "
                f"equations has |lambda| = {rate:.4g} 1/s, so dt must be < {limit:.4g} s "
                f"(smallest LF natural period {t_min:.4g} s; T_min/{STEPS_PER_PERIOD} = "
                f"{t_min / STEPS_PER_PERIOD:.4g} s is the recommended step)"
            )
        return float(dt)
    target = min(
        t_min / STEPS_PER_PERIOD,
        0.5 / rate if rate > 0 else math.inf,
        5.0,
        2.0 * math.pi / omega_forcing if omega_forcing > 0 else math.inf,
    )
    if target >= output_interval:
        return output_interval * math.floor(target / output_interval)
    return output_interval / math.ceil(output_interval / target)


def cosine_ramp(t: FloatArray, ramp_s: float) -> FloatArray:
    """``0.5 (1 - cos(pi t / T))`` for t < T, 1 after (T = ramp_s, s)."""
    if ramp_s <= 0:
        return np.ones_like(t)
    return np.where(t < ramp_s, 0.5 * (1.0 - np.cos(np.pi * np.minimum(t, ramp_s) / ramp_s)), 1.0)


def series(
    problem: TimeDomainProblem, t_half: FloatArray, q_ref: FloatArray
) -> dict[str, FloatArray | None]:
    """State-independent series on the half-step grid: gust (n_h, B), slow drift (n_h, 3, B)
    in body axes at the reference heading, followed for ``slow_drift_heading='linear'`` by its
    heading derivative d/dbeta (3 more rows: (n_h, 6, B)); each with its realisation mean
    removed (the mean comes from the Aranha table at the instantaneous heading); external force
    (n_h, 3, 1)."""
    p, n_b = problem, problem.n_batch
    out: dict[str, FloatArray | None] = {"gust": None, "slow": None, "ext": None}
    if p.wind is not None:
        g = p.wind.gust
        if g is None:
            out["gust"] = np.full((t_half.size, n_b), float(p.wind.mean_speed_m_s))
        else:
            if len(g.seeds) != n_b:
                raise EngineInputError(
                    f"wind.gust.seeds must have one seed per batch member ({n_b}), "
                    f"got {len(g.seeds)}"
                )
            u = wind_speed_series(
                g.spectrum,
                mean_speed=p.wind.mean_speed_m_s,
                t=t_half,
                n_components=g.n_components,
                omega_min=g.omega_min,
                omega_max=g.omega_max,
                seeds=list(g.seeds),
                spectrum_params=dict(g.spectrum_params),
            )
            out["gust"] = np.ascontiguousarray(u.T)
    w = p.waves
    # Newman without drift coefficients: no drift forces at all (e.g. RAO motion only)
    if (
        w is not None
        and w.slow_drift != "none"
        and not (w.slow_drift == "newman" and w.drift is None)
    ):
        out["slow"] = slow_drift_series(w, n_b, t_half, q_ref)
    ext = p.external_force
    if ext is not None:
        tt = np.asarray(ext.times_s, float)
        ff = np.asarray(ext.force, float)
        if tt.ndim != 1 or ff.shape != (tt.size, 3) or np.any(np.diff(tt) <= 0):
            raise EngineInputError("external_force needs increasing times_s (n,) and force (n, 3)")
        out["ext"] = np.stack([np.interp(t_half, tt, ff[:, i]) for i in range(3)], axis=1)[
            :, :, None
        ]
    return out


def slow_drift_series(w: WaveModel, n_b: int, t_half: FloatArray, q_ref: FloatArray) -> FloatArray:
    """Slow drift (n_h, 3 or 6, B) in body axes at the reference heading (and its heading
    derivative: rows 3-5 for ``slow_drift_heading='linear'``), realisation mean removed.

    Newman (arithmetic rule, from ``w.drift``) or the full QTF (``w.qtf``, all pairs of
    components, :func:`engine.loads.slow_drift_direct`, one member at a time so that a member's
    series does not depend on the batch). The heading derivative is the slow drift of the
    central difference of the coefficients in heading (both syntheses are linear in them)."""
    if w.slow_drift not in ("newman", "full_qtf"):
        raise EngineInputError(
            f"waves.slow_drift must be 'newman', 'full_qtf' or 'none', got {w.slow_drift!r}"
        )
    if w.slow_drift_heading not in ("linear", "reference"):
        raise EngineInputError(
            f"waves.slow_drift_heading must be 'linear' or 'reference', "
            f"got {w.slow_drift_heading!r}"
        )
    full = w.slow_drift == "full_qtf"
    if (w.qtf if full else w.drift) is None:
        need = "waves.qtf (a full QTF function)" if full else "waves.drift"
        raise EngineInputError(f"slow_drift {w.slow_drift!r} needs {need}")
    comp = w.components
    if comp.n_seeds != n_b:
        raise EngineInputError(
            f"waves.components has {comp.n_seeds} rows; the batch has {n_b} members"
        )
    linear = w.slow_drift_heading == "linear"
    h = SLOW_DRIFT_DBETA_RAD
    phase = wave_phase_at(comp, q_ref)
    dh = float(t_half[1] - t_half[0])
    total = np.zeros((n_b, t_half.size, 6 if linear else 3))
    for d in np.unique(comp.direction[0]):
        sel = comp.direction[0] == d
        om, amp, ph = comp.omega[:, sel], comp.amplitude[:, sel], phase[:, sel]
        beta = d - q_ref[2]

        def coeffs(b: float, om: FloatArray = om) -> FloatArray:
            """The full QTF (B, N, N, 3) or the drift diagonal (B, N, 3) at heading b."""
            if full:
                assert w.qtf is not None
                return np.asarray(w.qtf(om, b))
            assert w.drift is not None
            return np.asarray(w.drift(om, np.full(om.shape, b)))

        c = coeffs(beta)
        want = om.shape + ((om.shape[1], 3) if full else (3,))
        if c.shape != want:
            what = "qtf" if full else "drift"
            raise EngineInputError(
                f"waves.{what}(omega, beta) must return shape {want}, got {c.shape}"
            )
        if linear:  # and the heading derivative, by central differences
            c = np.concatenate([c, (coeffs(beta + h) - coeffs(beta - h)) / (2.0 * h)], axis=-1)
        if full:  # one member at a time: a member's series does not depend on the batch
            f = np.concatenate(
                [
                    slow_drift_direct(om[b], amp[b : b + 1], ph[b : b + 1], c[b], t_half)
                    for b in range(n_b)
                ]
            )
            diag = np.diagonal(c, axis1=1, axis2=2).real.transpose(0, 2, 1)  # (B, N, K)
        else:
            f = slow_drift_newman(om, amp, ph, c, dt=dh, n_t=t_half.size)
            diag = c
        mean = np.einsum("sn,snk->sk", amp**2, diag)
        total += f - mean[:, None, :]
    return np.ascontiguousarray(np.transpose(total, (1, 2, 0)))


def wave_phase_at(comp: WaveComponents, q_ref: FloatArray) -> FloatArray:
    """Component phases at the reference position: ``eps - k (X cos beta + Y sin beta)``."""
    k = comp.wavenumber
    d = comp.direction
    return comp.phase - k * (q_ref[0] * np.cos(d) + q_ref[1] * np.sin(d))
