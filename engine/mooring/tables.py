"""Fairlead-force tables: solve each line once on a grid, interpolate in the time loop.

Each table covers a rectangle of fairlead spans (x, z). Along x the grid is uniform and dense and
the interpolant is a cubic Hermite using the exact dH/dx and dV/dx from the solver; along z
(which changes only with the fairlead's wave-frequency heave and pitch) it is linear; a single z
value is allowed. The build measures the interpolation error against full solves at points off
the grid and refines until the error is below ``rtol`` times the local tension.

`LineTableSet` stacks the tables of all lines in one flat node array with per-line offsets, so
one vectorised gather serves spans of shape (..., n_lines).

References
----------
.. [1] Fritsch, F. N., Carlson, R. E. (1980). Monotone piecewise cubic interpolation. SIAM J.
   Numer. Anal. 17(2), 238-246 (cubic Hermite basis).
"""

from __future__ import annotations

import math
from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field, fields

import numpy as np
from numpy.typing import ArrayLike, NDArray

from engine.errors import ConvergenceError, EngineInputError
from engine.mooring.line import LineSpec, Segment, solve_line

FloatArray = NDArray[np.float64]
_GOLDEN = 0.6180339887498949
_N_VALUES = 6  # h, v, dh_dx, dv_dx, dh_dz, dv_dz per node


@dataclass(frozen=True)
class TableLookup:
    """Interpolated fairlead forces (N) and stiffness (N/m), all of the look-up shape."""

    h: FloatArray
    v_fairlead: FloatArray
    t_fairlead: FloatArray
    dh_dx: FloatArray
    dh_dz: FloatArray
    dv_dx: FloatArray
    dv_dz: FloatArray


def _cells(nodes: FloatArray, nx: int, nz: int, dx: float) -> FloatArray:
    """Per-cell cubic coefficients in t = (x - x_i)/dx for h and v, and the end values of
    dh/dz, dv/dz: shape (12, nz * (nx - 1)), from node values (nz * nx, 6)."""
    g = nodes.reshape(nz, nx, _N_VALUES)
    a, b = g[:, :-1], g[:, 1:]
    rows = []
    for j in (0, 1):  # h, v: Hermite from values and exact x-slopes
        f0, f1, s0, s1 = a[..., j], b[..., j], a[..., 2 + j] * dx, b[..., 2 + j] * dx
        rows += [f0, s0, 3.0 * (f1 - f0) - 2.0 * s0 - s1, 2.0 * (f0 - f1) + s0 + s1]
    for j in (4, 5):  # dh/dz, dv/dz: linear in x
        rows += [a[..., j], b[..., j] - a[..., j]]
    return np.stack([r.reshape(-1) for r in rows])


_CHUNK = 32768  # elements per block: keeps the temporaries in cache


def _lookup_block(
    cells: FloatArray, p: list[NDArray], x: FloatArray, z: FloatArray, any_z: bool, out: FloatArray
) -> None:
    """Interpolate one block; x, z (n_lines, m), per-line parameters p (n_lines, 1) each, into
    out (7, n_lines, m)."""
    offset, ncell, nz, x0, inv_dx, z0, inv_dz = p
    fx = (x - x0) * inv_dx
    ix = np.clip(fx.astype(np.intp), 0, ncell - 1)  # truncation = floor for fx >= 0
    t = fx - ix
    tc = np.clip(t, 0.0, 1.0)
    ext = t - tc  # cells beyond the end nodes (0 inside)
    idx = offset + ix
    if any_z:
        fz = np.clip((z - z0) * inv_dz, 0.0, nz - 1.0)
        iz = np.minimum(fz.astype(np.intp), np.maximum(nz - 2, 0))
        sz = fz - iz
        idx = idx + iz * ncell
        c = np.take(cells, idx, axis=1)
        hi = np.take(cells, idx + ncell * (nz > 1), axis=1)
        c += sz * (hi - c)
    else:
        c = np.take(cells, idx, axis=1)
    for k, (iv, isl) in zip((0, 4), ((0, 3), (1, 5)), strict=True):
        c0, c1, c2, c3 = c[k], c[k + 1], c[k + 2], c[k + 3]
        slope_t = c1 + tc * (2.0 * c2 + 3.0 * tc * c3)  # d/dt
        out[iv] = c0 + tc * (c1 + tc * (c2 + tc * c3)) + slope_t * ext
        out[isl] = slope_t * inv_dx
    out[2] = np.hypot(out[0], out[1])
    out[4] = c[8] + tc * c[9]
    out[6] = c[10] + tc * c[11]


def _lookup(
    cells: FloatArray,
    offset: ArrayLike,
    nx: ArrayLike,
    nz: ArrayLike,
    x0: ArrayLike,
    dx: ArrayLike,
    z0: ArrayLike,
    dz: ArrayLike,
    x: FloatArray,
    z: FloatArray,
    any_z: bool,
) -> TableLookup:
    """Hermite-in-x, linear-in-z interpolation of x, z of shape (..., n_lines).

    Per-line grids are described by (n_lines,) arrays. The work runs line-major in blocks so
    that temporaries stay in cache. Outside the tabulated range the end cells extend: the
    cubic is held at its end value plus the end slope times the distance in x; z is clamped.
    """
    n_lines = x.shape[-1] if x.ndim else 1
    lead = x.shape[:-1] if x.ndim else ()
    xt = np.ascontiguousarray(np.moveaxis(np.reshape(x, (-1, n_lines)), -1, 0))
    zt = np.ascontiguousarray(np.moveaxis(np.reshape(z, (-1, n_lines)), -1, 0))

    def col(a: ArrayLike, dtype: type = float) -> NDArray:
        return np.broadcast_to(np.asarray(a, dtype=dtype), (n_lines,)).reshape(n_lines, 1)

    p = [
        col(offset, np.intp),
        col(np.asarray(nx) - 1, np.intp),
        col(nz, np.intp),
        col(x0),
        col(1.0 / np.asarray(dx, float)),
        col(z0),
        col(1.0 / np.asarray(dz, float)),
    ]
    n = xt.shape[1]
    out = np.empty((7, n_lines, n))
    step = max(_CHUNK // n_lines, 1)
    for start in range(0, n, step):
        sl = slice(start, start + step)
        _lookup_block(cells, p, xt[:, sl], zt[:, sl], any_z, out[:, :, sl])
    res = np.moveaxis(out, 1, -1).reshape(7, *lead, n_lines) if x.ndim else out.reshape(7)
    return TableLookup(
        h=res[0],
        v_fairlead=res[1],
        t_fairlead=res[2],
        dh_dx=res[3],
        dh_dz=res[4],
        dv_dx=res[5],
        dv_dz=res[6],
    )


@dataclass(frozen=True)
class LineTable:
    """Fairlead-force table of one line over x in [x_min, x_max], z in [z_min, z_max] (m).

    nodes : (nz * nx, 6) values h, v, dh_dx, dv_dx, dh_dz, dv_dz at the grid nodes (row-major
        in z then x).
    cells : (12, nz * (nx - 1)) interpolation coefficients per cell (cubic in x for h and v,
        linear in x for dh_dz, dv_dz).
    max_rel_error : the largest interpolation error measured at the build, relative to the
        local tension (max over h and v).
    n_checked : number of off-grid points checked.
    """

    x_min: float
    x_max: float
    z_min: float
    z_max: float
    nx: int
    nz: int
    nodes: FloatArray
    max_rel_error: float
    n_checked: int
    cells: FloatArray = field(init=False, repr=False)

    def __post_init__(self) -> None:
        object.__setattr__(self, "cells", _cells(self.nodes, self.nx, self.nz, self.dx))

    @property
    def dx(self) -> float:
        return (self.x_max - self.x_min) / (self.nx - 1)

    @property
    def dz(self) -> float:
        return (self.z_max - self.z_min) / (self.nz - 1) if self.nz > 1 else 1.0

    def lookup(self, x: ArrayLike, z: ArrayLike) -> TableLookup:
        """Forces at fairlead spans x, z (m, broadcast together); see `_lookup`."""
        xa, za = np.broadcast_arrays(np.asarray(x, float), np.asarray(z, float))
        r = _lookup(
            self.cells,
            0,
            self.nx,
            self.nz,
            self.x_min,
            self.dx,
            self.z_min,
            self.dz,
            xa[..., None],
            za[..., None],
            self.nz > 1,
        )
        return TableLookup(*(getattr(r, f.name)[..., 0] for f in fields(TableLookup)))


def _as_spec(line: LineSpec | Segment | Mapping[str, float]) -> LineSpec:
    if isinstance(line, LineSpec):
        return line
    if isinstance(line, Segment):
        return LineSpec((line,))
    if isinstance(line, Mapping):
        return LineSpec((Segment(**line),))
    raise EngineInputError(
        "build_line_table needs a LineSpec, a Segment or a mapping with "
        f"length, w, ea (and cb); got {type(line).__name__}"
    )


def _grid_nodes(spec: LineSpec, xs: FloatArray, zs: FloatArray) -> FloatArray:
    r = solve_line(spec, xs[None, :], zs[:, None])
    return np.stack([r.h, r.v_fairlead, r.dh_dx, r.dv_dx, r.dh_dz, r.dv_dz], axis=-1).reshape(
        -1, _N_VALUES
    )


def _error(table: LineTable, spec: LineSpec, x: NDArray, z: NDArray) -> float:
    exact = solve_line(spec, x, z)
    got = table.lookup(x, z)
    scale = np.maximum(exact.t_fairlead, 1e-9 * float(np.max(exact.t_fairlead)) + 1e-300)
    err = np.maximum(np.abs(got.h - exact.h), np.abs(got.v_fairlead - exact.v_fairlead))
    return float(np.max(err / scale))


def _grid_errors(
    table: LineTable, spec: LineSpec, xs: FloatArray, zs: FloatArray, n_check: int
) -> tuple[float, float, float]:
    """Errors of a table with nodes xs, zs (m): in x with z on its nodes, in z with x on its
    nodes, then both off the grid, at ``n_check`` points each of a golden-ratio sequence."""
    nx, nz = xs.size, zs.size
    x_lo, x_hi, z_lo, z_hi = xs[0], xs[-1], zs[0], zs[-1]
    k = np.arange(1, n_check + 1)
    u_x, u_z = (k * _GOLDEN) % 1.0, (k * _GOLDEN * _GOLDEN + 0.5) % 1.0
    px = x_lo + u_x * (x_hi - x_lo)
    ex = _error(table, spec, px, zs[(k % nz)])
    ez = 0.0 if nz == 1 else _error(table, spec, xs[k % nx], z_lo + u_z * (z_hi - z_lo))
    both = _error(table, spec, px, z_lo + u_z * (z_hi - z_lo))
    return ex, ez, both


def _refinement(ex: float, ez: float, rtol: float, nz: int) -> tuple[bool, bool]:
    """Whether to refine x and z: the direction whose error exceeds half of rtol (both when
    both do or neither does)."""
    refine_x = ex > 0.5 * rtol or ez <= 0.5 * rtol
    refine_z = nz > 1 and (ez > 0.5 * rtol or ex <= 0.5 * rtol)
    return refine_x, refine_z


def _ranges(
    x_range: tuple[float, float],
    z_range: float | tuple[float, float],
    who: str,
    *,
    empty_x: bool = False,
) -> tuple[float, float, float, float]:
    """(x_lo, x_hi, z_lo, z_hi) from a span range and a height or height range (m), checked:
    ``0 <= x_lo < x_hi`` (``<=`` with ``empty_x``) and ``0 <= z_lo <= z_hi``."""
    x_lo, x_hi = (float(v) for v in x_range)
    z_pair = np.atleast_1d(np.asarray(z_range, dtype=float))
    z_lo, z_hi = float(z_pair[0]), float(z_pair[-1])
    x_ok = x_lo <= x_hi if empty_x else x_lo < x_hi
    if not (0 <= x_lo and x_ok) or not (0 <= z_lo <= z_hi):
        lt = "<=" if empty_x else "<"
        raise EngineInputError(
            f"{who} needs 0 <= x_min {lt} x_max and 0 <= z_min <= z_max (m); got "
            f"x_range={x_range}, z_range={z_range}"
        )
    return x_lo, x_hi, z_lo, z_hi


def build_line_table(
    line: LineSpec | Segment | Mapping[str, float],
    x_range: tuple[float, float],
    z_range: float | tuple[float, float],
    rtol: float = 1e-3,
    *,
    nx: int = 65,
    nz: int = 3,
    max_nodes: int = 2_000_000,
    n_check: int = 2000,
    strict: bool = True,
) -> LineTable:
    """Tabulate a line's fairlead forces and refine the grid until interpolation meets ``rtol``.

    Parameters
    ----------
    line : LineSpec, Segment or mapping
        The line (a Segment or a mapping of Segment fields means a single-segment line).
    x_range : (float, float)
        Horizontal fairlead-anchor spans to cover, m.
    z_range : float or (float, float)
        Fairlead height(s) above the anchor to cover, m; one value gives a table in x only.
    rtol : float
        Largest interpolation error allowed in h and v, relative to the local tension.
    nx, nz : int
        Starting grid; x doubles its intervals when the x error is too large, z likewise.
    max_nodes : int
        Refinement stops here; then a `ConvergenceError` is raised (or, with
        ``strict=False``, the table is returned with its measured ``max_rel_error``).
    n_check : int
        Off-grid check points (a deterministic golden-ratio sequence inside the cells).

    Returns
    -------
    LineTable
        With ``max_rel_error`` measured against full solves at off-grid points.
    """
    spec = _as_spec(line)
    x_lo, x_hi, z_lo, z_hi = _ranges(x_range, z_range, "build_line_table")
    nz = 1 if z_hi == z_lo else max(nz, 2)
    while True:
        xs, zs = np.linspace(x_lo, x_hi, nx), np.linspace(z_lo, z_hi, nz)
        table = LineTable(x_lo, x_hi, z_lo, z_hi, nx, nz, _grid_nodes(spec, xs, zs), np.nan, 0)
        ex, ez, both = _grid_errors(table, spec, xs, zs, n_check)
        err = max(ex, ez, both)
        if err <= rtol:
            return LineTable(x_lo, x_hi, z_lo, z_hi, nx, nz, table.nodes, err, 3 * n_check)
        refine_x, refine_z = _refinement(ex, ez, rtol, nz)
        new_nx = 2 * nx - 1 if refine_x else nx
        new_nz = 2 * nz - 1 if refine_z else nz
        if new_nx * new_nz > max_nodes:
            if strict:
                raise ConvergenceError(
                    f"line table error {err:.3g} of tension exceeds rtol={rtol} at {nx} x {nz} "
                    f"nodes and refining would pass max_nodes={max_nodes}; raise max_nodes, "
                    f"loosen rtol or narrow x_range/z_range"
                )
            return LineTable(x_lo, x_hi, z_lo, z_hi, nx, nz, table.nodes, err, 3 * n_check)
        nx, nz = new_nx, new_nz


def is_dyadic(step: float) -> bool:
    """True for a positive power of two (``2**p`` for an integer p, negative p allowed)."""
    return math.isfinite(step) and step > 0 and math.frexp(step)[0] == 0.5


def lattice_indices(lo: float, hi: float, step: float, margin: int = 1) -> tuple[int, int]:
    """First and last index i of the lattice nodes ``i * step`` (m) that cover [lo, hi] with
    ``margin`` nodes beyond each end (at least one interval; never below node 0)."""
    i0 = max(math.floor(lo / step) - margin, 0)
    i1 = max(math.ceil(hi / step) + margin, i0 + 1)
    return i0, i1


def _lattice_table(
    spec: LineSpec,
    x_range: tuple[float, float],
    z_range: float | tuple[float, float],
    dx: float,
    dz: float,
    margin: int,
    max_nodes: int,
    n_check: int,
) -> tuple[LineTable, float, float, float]:
    """The lattice table and its errors (x, z, both); see `build_lattice_table`."""
    if not is_dyadic(dx):
        raise EngineInputError(f"lattice spacing dx must be a power of two (m); got {dx!r}")
    x_lo, x_hi, z_lo, z_hi = _ranges(x_range, z_range, "build_lattice_table", empty_x=True)
    i0, i1 = lattice_indices(x_lo, x_hi, dx, margin)
    xs = dx * np.arange(i0, i1 + 1, dtype=np.float64)
    if z_hi == z_lo:
        zs = np.array([z_lo])
    else:
        if not is_dyadic(dz):
            raise EngineInputError(f"lattice spacing dz must be a power of two (m); got {dz!r}")
        j0, j1 = lattice_indices(z_lo, z_hi, dz, margin)
        zs = dz * np.arange(j0, j1 + 1, dtype=np.float64)
    nx, nz = xs.size, zs.size
    if nx * nz > max_nodes:
        raise ConvergenceError(
            f"a lattice table of {nx} x {nz} nodes (dx {dx:g} m, dz {dz:g} m over x "
            f"{x_lo:g}-{x_hi:g} m, z {z_lo:g}-{z_hi:g} m) exceeds max_nodes={max_nodes}; "
            "raise max_nodes, loosen rtol or narrow the ranges"
        )
    table = LineTable(xs[0], xs[-1], zs[0], zs[-1], nx, nz, _grid_nodes(spec, xs, zs), np.nan, 0)
    if table.dx != dx or (nz > 1 and table.dz != dz):
        raise EngineInputError(
            f"lattice spacing dx {dx!r} m, dz {dz!r} m is not exact over x {xs[-1]:g} m, z "
            f"{zs[-1]:g} m (spans too large for the spacing); use a coarser spacing"
        )
    ex, ez, both = _grid_errors(table, spec, xs, zs, n_check)
    err = max(ex, ez, both)
    checked = LineTable(xs[0], xs[-1], zs[0], zs[-1], nx, nz, table.nodes, err, 3 * n_check)
    return checked, ex, ez, both


def build_lattice_table(
    line: LineSpec | Segment | Mapping[str, float],
    x_range: tuple[float, float],
    z_range: float | tuple[float, float],
    dx: float,
    dz: float = 1.0,
    *,
    margin_nodes: int = 1,
    max_nodes: int = 2_000_000,
    n_check: int = 2000,
) -> LineTable:
    """Tabulate a line on the fixed lattice ``(i dx, j dz)`` over the nodes covering a range.

    Parameters
    ----------
    line : LineSpec, Segment or mapping
        As `build_line_table`.
    x_range : (float, float)
        Spans to cover, m (``0 <= x_min <= x_max``).
    z_range : float or (float, float)
        Heights to cover, m; one value (or equal ends) gives a table in x only at that height.
    dx, dz : float
        Lattice spacings, m: powers of two (``2**p``); dz is unused for a single height.
    margin_nodes : int
        Lattice nodes added beyond each end of the ranges (not below 0), so that every point
        of the ranges lies strictly inside the table.
    max_nodes : int
        A larger lattice raises `ConvergenceError`.
    n_check : int
        Off-grid check points (as `build_line_table`); the measured error is
        ``max_rel_error``; the table is returned whatever it is.

    Returns
    -------
    LineTable
        ``x_min``, ``z_min`` integer multiples of dx, dz and ``table.dx == dx``,
        ``table.dz == dz`` exactly.

    Notes
    -----
    Why tables over different ranges of one lattice interpolate bit-identically at a point
    (x, z) inside both: a node's values come from `solve_line` at the same (x, z), which solves
    each point on its own, and a cell's coefficients from its two nodes and dx only. In the
    look-up, ``x - x_min`` is exact (Sterbenz-like: for ``0 <= x_min <= x`` with x_min a multiple
    of dx >= ulp(x), the difference is a multiple of ulp(x) not above x) and the product with
    ``1/dx = 2**-p`` is exact, so ``f = (x - x_min)/dx`` differs between the tables by an exact
    integer, the cell index by that integer, and the local coordinate ``f - floor(f)`` (exact) not
    at all; likewise in z.
    """
    table, *_ = _lattice_table(
        _as_spec(line), x_range, z_range, dx, dz, margin_nodes, max_nodes, n_check
    )
    return table


def _refine_lattice(
    spec: LineSpec,
    x_range: tuple[float, float],
    z_range: float | tuple[float, float],
    dx: float,
    dz: float,
    rtol: float,
    margin: int,
    max_nodes: int,
    n_check: int,
) -> tuple[LineTable, bool]:
    """Halve dx and/or dz (as `build_line_table` refines) until the lattice table meets rtol;
    the last table and whether it does."""
    while True:
        table, ex, ez, _ = _lattice_table(
            spec, x_range, z_range, dx, dz, margin, max_nodes, n_check
        )
        if table.max_rel_error <= rtol:
            return table, True
        refine_x, refine_z = _refinement(ex, ez, rtol, table.nz)
        grow = (2 if refine_x else 1) * (2 if refine_z else 1)
        if table.nx * table.nz * grow > max_nodes:
            return table, False
        dx = 0.5 * dx if refine_x else dx
        dz = 0.5 * dz if refine_z else dz


def refine_lattice_table(
    line: LineSpec | Segment | Mapping[str, float],
    x_range: tuple[float, float],
    z_range: float | tuple[float, float],
    dx: float,
    dz: float,
    rtol: float,
    *,
    margin_nodes: int = 1,
    max_nodes: int = 2_000_000,
    n_check: int = 2000,
) -> LineTable:
    """`build_lattice_table` at dx, dz, then on the lattice halved in x and/or z (as
    `build_line_table` refines) until its measured error meets ``rtol`` or the next table would
    pass ``max_nodes``; the last table is returned (compare its ``max_rel_error`` with rtol)."""
    table, _ = _refine_lattice(
        _as_spec(line), x_range, z_range, dx, dz, rtol, margin_nodes, max_nodes, n_check
    )
    return table


def fit_lattice_spacing(
    line: LineSpec | Segment | Mapping[str, float],
    x_range: tuple[float, float],
    z_range: float | tuple[float, float],
    rtol: float = 1e-3,
    *,
    nx: int = 65,
    nz: int = 3,
    max_nodes: int = 2_000_000,
    n_check: int = 2000,
    strict: bool = True,
) -> LineTable:
    """The coarsest dyadic lattice whose table over a reference rectangle meets ``rtol``.

    Starts from spacings ``2**floor(log2(range / (n - 1)))`` (n = nx, nz nodes over the ranges)
    and halves dx and/or dz as `build_line_table` refines (the direction whose error exceeds
    half of rtol), measuring the lattice table over the rectangle (no margin nodes) each time.

    Parameters
    ----------
    line, x_range, z_range, rtol, max_nodes, n_check, strict
        As `build_line_table` (x_range must have x_min < x_max).
    nx, nz : int
        Starting node counts over the ranges.

    Returns
    -------
    LineTable
        The lattice table over the rectangle; its ``dx``, ``dz`` are the fitted spacings (m,
        powers of two; ``dz`` is 1.0 for a single height) and ``max_rel_error`` its measured error.
    """
    spec = _as_spec(line)
    x_lo, x_hi, z_lo, z_hi = _ranges(x_range, z_range, "fit_lattice_spacing")
    dx = 2.0 ** math.floor(math.log2((x_hi - x_lo) / max(nx - 1, 1)))
    dz = 1.0 if z_hi == z_lo else 2.0 ** math.floor(math.log2((z_hi - z_lo) / max(nz - 1, 1)))
    table, ok = _refine_lattice(
        spec, (x_lo, x_hi), (z_lo, z_hi), dx, dz, rtol, 0, max_nodes, n_check
    )
    if not ok and strict:
        raise ConvergenceError(
            f"lattice table error {table.max_rel_error:.3g} of tension exceeds rtol={rtol} at "
            f"dx {table.dx:g} m, dz {table.dz:g} m ({table.nx} x {table.nz} nodes) and refining "
            f"would pass max_nodes={max_nodes}; raise max_nodes, loosen rtol or narrow "
            "x_range/z_range"
        )
    return table


@dataclass(frozen=True)
class LineTableSet:
    """Tables of all lines of a system, looked up together.

    cells : (12, total cells) all tables' coefficients end to end.
    offset, nx, nz, x0, dx, z0, dz : (n_lines,) per-line grid descriptions (m).
    max_rel_error : (n_lines,) errors measured at the builds.
    """

    cells: FloatArray
    offset: NDArray[np.intp]
    nx: NDArray[np.intp]
    nz: NDArray[np.intp]
    x0: FloatArray
    dx: FloatArray
    z0: FloatArray
    dz: FloatArray
    max_rel_error: FloatArray

    @classmethod
    def from_tables(cls, tables: Sequence[LineTable]) -> LineTableSet:
        if len(tables) == 0:
            raise EngineInputError("LineTableSet needs at least one LineTable")
        sizes = np.array([t.cells.shape[1] for t in tables])
        offset = np.concatenate([[0], np.cumsum(sizes)[:-1]]).astype(np.intp)

        def col(name: str) -> FloatArray:
            return np.array([getattr(t, name) for t in tables], dtype=float)

        return cls(
            cells=np.concatenate([t.cells for t in tables], axis=1),
            offset=offset,
            nx=col("nx").astype(np.intp),
            nz=col("nz").astype(np.intp),
            x0=col("x_min"),
            dx=col("dx"),
            z0=col("z_min"),
            dz=col("dz"),
            max_rel_error=col("max_rel_error"),
        )

    @property
    def n_lines(self) -> int:
        return int(self.offset.size)

    def lookup(self, x: ArrayLike, z: ArrayLike) -> TableLookup:
        """Forces of every line at spans x, z of shape (..., n_lines) (m); one vectorised call."""
        xa, za = np.broadcast_arrays(np.asarray(x, float), np.asarray(z, float))
        if xa.ndim == 0 or xa.shape[-1] != self.n_lines:
            raise EngineInputError(
                f"LineTableSet.lookup needs spans of shape (..., {self.n_lines}); got {xa.shape}"
            )
        return _lookup(
            self.cells,
            self.offset,
            self.nx,
            self.nz,
            self.x0,
            self.dx,
            self.z0,
            self.dz,
            xa,
            za,
            bool(np.any(self.nz > 1)),
        )
