"""Slowly varying (difference-frequency) second-order wave drift force, synthesised in time.

Convention (that of :mod:`engine.hydro.database`). For the first-order wave elevation at the
body origin ``eta(t) = sum_i a_i cos(omega_i t + eps_i)`` (phases as in
:class:`engine.environment.WaveComponents`), the second-order difference-frequency force in
each horizontal DOF k (surge, sway, yaw) is

    F(t) = Re sum_i sum_j a_i a_j T_ij exp(i[(omega_i - omega_j) t + eps_i - eps_j])       (1)
         = sum_i sum_j a_i a_j [P_ij cos((omega_i - omega_j) t + eps_i - eps_j)
                                - Q_ij sin((omega_i - omega_j) t + eps_i - eps_j)]

with ``T_ij = P_ij + i Q_ij`` (N/m**2, N m/m**2) Hermitian, ``T_ji = conj(T_ij)``, summed over
BOTH triangles (no factor 2 in front, no 1/2 on the QTF). Its time mean is
``sum_i a_i**2 T_ii``: the diagonal is the mean drift coefficient D of :mod:`.drift` -- the
check to make before trusting any imported QTF (Pinkster 1980; the brief's "convention trap").

Convention traps. Pinkster (1980) and Faltinsen (1990, ch. 5) write the double sum as
``sum sum a_i a_j [P_ij cos(...) + Q_ij sin(...)]``. That is (1) with ``Q`` replaced by ``-Q``,
i.e. a QTF of the opposite phase convention (time factor exp(-i omega t)), or equivalently the
transpose of T. Pass ``T = P - i Q`` for such data. Codes that list only the upper triangle
(WAMIT .12d lists each (omega_i, omega_j) pair; RAFT fills the lower triangle by Hermitian
symmetry) must be completed to the full matrix first, and a code whose QTF is defined for a
force ``2 Re sum_{i<=j}`` (one triangle, doubled) needs its off-diagonal halved. None of these
readers live here: this module takes the full Hermitian matrix in convention (1).

Methods
-------
Full QTF, equally spaced frequencies ``omega_i = omega_0 + i domega`` (:func:`slow_drift_fft`).
    Grouping (1) by the difference index m = i - j,
    ``F(t) = Re[c_0 + 2 sum_{m>=1} c_m exp(i m domega t)]`` with
    ``c_m = sum_j a_{j+m} a_j T_{j+m,j} exp(i(eps_{j+m} - eps_j))`` (O(N**2) once per seed).
    On a uniform time grid ``t_n = t_0 + n dt`` the sum over m is a chirp z-transform
    (Bluestein's algorithm: three FFTs of length >= N + n_t, ``scipy.signal.czt``), which
    evaluates it EXACTLY at the requested times for any product ``domega dt`` (a plain inverse
    FFT would need ``2 pi / (domega dt)`` to be an integer). No O(N**2) work per time step.
Full QTF, any frequencies (:func:`slow_drift_direct`).
    ``F(t) = Re[z(t)^T T conj(z(t))]``, ``z_i = a_i exp(i(omega_i t + eps_i))``, in chunks of
    time as batched matrix products: O(N**2 n_t), i.e. N/log(N + n_t) times slower than the FFT
    route; for random-in-bin frequencies.
Newman's approximation (:func:`slow_drift_newman`), O(N n_t) or O((N + n_t) log) per seed.
    ``'arithmetic'`` rule ``T_ij = (T_ii + T_jj)/2``: (1) becomes exactly
    ``F(t) = Re[A(t) conj(B(t))]``, ``A = sum_i a_i T_ii exp(i(omega_i t + eps_i))``,
    ``B = sum_j a_j exp(i(omega_j t + eps_j))``, because the double sum of ``T_ii cos`` is
    symmetric in (i, j). Sign-preserving for negative T_ii, difference frequencies only, and
    exact for the rule: the form preferred here.
    ``'geometric'`` rule ``T_ij = sgn(T_ii) sqrt(T_ii T_jj)`` when the signs agree, 0 when they
    differ: ``F = |sum_{T_ii>0} a_i sqrt(T_ii) e^{i phi_i}|**2 - |sum_{T_ii<0} a_i
    sqrt(-T_ii) e^{i phi_i}|**2``. This is the difference-frequency part of Newman's classical
    ``2 [sum_i a_i sqrt(T_ii) cos(omega_i t + eps_i)]**2`` (valid for T_ii >= 0 only and
    carrying sum-frequency terms that need a low-pass filter); OrcaFlex's frequency-domain
    wave-drift spectrum uses the geometric mean.
Reference (:func:`slow_drift_reference`): (1) literally, P cos - Q sin over all pairs; for tests.

Headings. The QTF is taken at ONE relative heading per synthesis (e.g. the mean relative
heading of the sea, interpolated with :func:`qtf_at_heading`), because the slow-drift force is
synthesised before the time loop (the time-domain solver adds the series of the QTF's heading
derivative, so that its slow drift follows the instantaneous heading to first order:
:func:`engine.solver.setup.slow_drift_series`). A spread sea is synthesised per direction with that
direction's QTF and the results summed; pairs of components from different directions are not
coupled (this needs bi-directional QTFs, not supported).

References
----------
.. [1] Pinkster, J. A. (1980). Low frequency second order wave exciting forces on floating
   structures. PhD thesis, TU Delft (double sum with in-phase and quadrature parts P, Q).
.. [2] Newman, J. N. (1974). Second-order, slowly-varying forces on vessels in irregular waves.
   Proc. Int. Symp. Dynamics of Marine Vehicles and Structures in Waves, London, 182-186.
.. [3] Faltinsen, O. M. (1990). Sea Loads on Ships and Offshore Structures, ch. 5.
.. [4] Rabiner, L., Schafer, R., Rader, C. (1969). The chirp z-transform algorithm. IEEE Trans.
   Audio Electroacoustics 17(2), 86-92 (``scipy.signal.czt``).
.. [5] Orcina, OrcaFlex help, "Vessel types: Wave drift and sum frequency QTFs" and "Vessel
   theory: Frequency domain" (Newman's approximation with the geometric mean).
.. [6] WEC-Sim pull request 1242 (full QTF; a regular wave must raise) and 1461 (Newman).
"""

from __future__ import annotations

from typing import Literal

import numpy as np
from numpy.typing import ArrayLike, NDArray

from engine.errors import EngineInputError

FloatArray = NDArray[np.float64]
ComplexArray = NDArray[np.complex128]
Rule = Literal["arithmetic", "geometric"]
DEFAULT_CHUNK_BYTES = 100_000_000
_TWO_PI = 2.0 * np.pi

__all__ = [
    "newman_qtf",
    "qtf_at_frequencies",
    "qtf_at_heading",
    "slow_drift_direct",
    "slow_drift_fft",
    "slow_drift_newman",
    "slow_drift_reference",
    "time_grid",
]


# ----------------------------------------------------------------------------- inputs
def _components(
    omega: ArrayLike, amplitude: ArrayLike, phase: ArrayLike
) -> tuple[FloatArray, FloatArray, FloatArray]:
    """Check and broadcast components to (n_seeds, N)."""
    a = np.atleast_2d(np.asarray(amplitude, dtype=float))
    e = np.atleast_2d(np.asarray(phase, dtype=float))
    w = np.asarray(omega, dtype=float)
    if a.ndim != 2 or e.shape != a.shape:
        raise EngineInputError(
            f"amplitude and phase must both have shape (n_seeds, N); got {a.shape} and {e.shape}"
        )
    try:
        w = np.broadcast_to(np.atleast_2d(w), a.shape)
    except ValueError:
        raise EngineInputError(
            f"omega must have shape (N,) or (n_seeds, N) matching amplitude "
            f"{a.shape}, got {np.shape(omega)}"
        ) from None
    if a.shape[1] == 0:
        raise EngineInputError("there are no wave components (N = 0)")
    if not (np.all(np.isfinite(a)) and np.all(np.isfinite(e)) and np.all(np.isfinite(w))):
        raise EngineInputError("omega (rad/s), amplitude (m) and phase (rad) must be finite")
    if np.any(a < 0) or np.any(w <= 0):
        raise EngineInputError("amplitudes must be >= 0 (m) and frequencies > 0 (rad/s)")
    return w, a, e


def _qtf(qtf: ArrayLike, n_seeds: int, n: int, *, check_hermitian: bool = True) -> ComplexArray:
    """Check a QTF and broadcast it to (n_seeds or 1, N, N, K)."""
    t = np.asarray(qtf, dtype=complex)
    if t.ndim == 3:
        t = t[None]
    if t.ndim != 4 or t.shape[1:3] != (n, n) or t.shape[0] not in (1, n_seeds):
        raise EngineInputError(
            f"qtf must have shape (N, N, K) or (n_seeds, N, N, K) with "
            f"N = {n}, n_seeds = {n_seeds}; got {np.shape(qtf)}"
        )
    if not np.all(np.isfinite(t)):
        raise EngineInputError("qtf must be finite (N/m**2, N m/m**2)")
    if check_hermitian:
        scale = max(float(np.max(np.abs(t))), 1e-300)
        if np.max(np.abs(t - np.conj(np.swapaxes(t, 1, 2)))) > 1e-9 * scale:
            raise EngineInputError(
                "qtf must be Hermitian in its two frequency axes, "
                "T_ji = conj(T_ij) (fill the lower triangle from the upper)"
            )
    return t


def _need_pairs(n: int) -> None:
    if n < 2:
        raise EngineInputError(
            "a full-QTF slow drift needs an irregular sea (at least two wave frequencies); a "
            "regular wave has no difference frequency: use the mean drift a**2 D instead"
        )


def time_grid(dt: float, n_t: int, t0: float = 0.0) -> FloatArray:
    """The uniform time grid ``t0 + dt * arange(n_t)`` (s) used by the FFT routes."""
    if not (np.isfinite(dt) and dt > 0) or int(n_t) != n_t or n_t < 1 or not np.isfinite(t0):
        raise EngineInputError("dt must be > 0 (s), n_t a positive integer, t0 finite (s)")
    return float(t0) + float(dt) * np.arange(int(n_t), dtype=float)


def _uniform_spacing(w: FloatArray) -> tuple[float, float] | None:
    """(omega_0, domega) if every row of ``w`` is the same equally spaced grid, else None."""
    if w.shape[1] < 2 or np.any(np.abs(w - w[:1]) > 1e-12 * w.max()):
        return None
    row = w[0]
    dw = (row[-1] - row[0]) / (row.size - 1)
    if dw <= 0 or np.max(np.abs(np.diff(row) - dw)) > 1e-9 * dw:
        return None
    return float(row[0]), float(dw)


# ----------------------------------------------------------------------- harmonic sums
def _chirp_sum(c: ComplexArray, step: float, t0: float, dt: float, n_t: int) -> ComplexArray:
    """``sum_m c[..., m, :] exp(i m step t_n)`` at ``t_n = t0 + n dt``; shape (..., n_t, K).

    Chirp z-transform along m (Bluestein: FFTs of length >= M + n_t - 1), exact for any
    ``step * dt``.
    """
    m = np.arange(c.shape[-2])
    shifted = c * np.exp(1j * step * t0 * m)[:, None]
    from scipy.signal import czt  # lazy: scipy.signal imports scipy.stats (~1 s)

    out = czt(shifted, m=n_t, w=np.exp(1j * step * dt), a=1.0, axis=-2)
    return out


def _harmonic_sum(
    w: FloatArray, c: ComplexArray, t: FloatArray, max_chunk_bytes: int
) -> ComplexArray:
    """``sum_i c[s, i, k] exp(i w[s, i] t)`` for each seed s, time and column k: (S, n_t, K)."""
    n_s, n, k = c.shape
    shared = bool(np.all(w == w[:1]))
    out = np.empty((n_s, t.size, k), dtype=complex)
    rows = max(1, int(max_chunk_bytes // (16 * n * (1 if shared else n_s))))
    for start in range(0, t.size, rows):
        tc = t[start : start + rows]
        if shared:
            e = np.exp(1j * tc[:, None] * w[0][None, :])  # (n_tc, N)
            out[:, start : start + tc.size] = np.matmul(e[None], c)
        else:
            e = np.exp(1j * tc[None, :, None] * w[:, None, :])  # (S, n_tc, N)
            out[:, start : start + tc.size] = np.matmul(e, c)
    return out


# ------------------------------------------------------------------------- QTF helpers
def newman_qtf(diagonal: ArrayLike, *, rule: Rule = "arithmetic") -> ComplexArray:
    """Full QTF built from its diagonal by Newman's rule.

    Parameters
    ----------
    diagonal : (..., N, K) array_like
        Real diagonal T_ii (the mean drift coefficients at the component frequencies),
        N/m**2 and N m/m**2.
    rule : {'arithmetic', 'geometric'}
        ``(T_ii + T_jj)/2`` or ``sgn(T_ii) sqrt(T_ii T_jj)`` when ``T_ii T_jj > 0`` (else 0).

    Returns
    -------
    T : ndarray of complex, shape (..., N, N, K), real and symmetric.
    """
    d = np.asarray(diagonal, dtype=float)
    if d.ndim < 2 or not np.all(np.isfinite(d)):
        raise EngineInputError("diagonal must be finite with shape (..., N, K)")
    di, dj = d[..., :, None, :], d[..., None, :, :]
    if rule == "arithmetic":
        return (0.5 * (di + dj)).astype(complex)
    if rule == "geometric":
        same = di * dj > 0
        return np.where(same, np.sign(di) * np.sqrt(np.abs(di * dj)), 0.0).astype(complex)
    raise EngineInputError(f"rule must be 'arithmetic' or 'geometric', got {rule!r}")


def qtf_at_heading(headings: ArrayLike, qtf: ArrayLike, beta: float) -> ComplexArray:
    """Difference-frequency QTF at one relative heading, linear and periodic in heading.

    Parameters
    ----------
    headings : (n_b,) array_like
        Tabulated relative headings, rad, distinct modulo 2 pi (mirror port/starboard data
        first if only half the circle is given).
    qtf : (n_w, n_w, n_b, K) array_like
        Complex QTF per heading (layout of ``HydroDatabase.qtf_diff``), convention (1).
    beta : float
        Relative heading, rad (wave direction minus vessel heading). For the synthesis, the
        mean relative heading of the sea.

    Returns
    -------
    T : (n_w, n_w, K) complex
    """
    h = np.mod(np.asarray(headings, dtype=float), _TWO_PI)
    t = np.asarray(qtf, dtype=complex)
    if h.ndim != 1 or t.ndim != 4 or t.shape[2] != h.size or t.shape[0] != t.shape[1]:
        raise EngineInputError(
            f"qtf must have shape (n_w, n_w, n_b, K) with n_b = {h.size} headings; got {t.shape}"
        )
    if not np.isfinite(beta):
        raise EngineInputError("beta must be finite (rad)")
    order = np.argsort(h)
    h, t = h[order], t[:, :, order]
    if np.any(np.diff(h) <= 1e-12):
        raise EngineInputError("headings must be distinct modulo 2 pi")
    if h.size == 1:
        return t[:, :, 0]
    hh = np.append(h, h[0] + _TWO_PI)
    b = h[0] + np.mod(beta - h[0], _TWO_PI)
    j = int(np.clip(np.searchsorted(hh, b, side="right") - 1, 0, h.size - 1))
    s = (b - hh[j]) / (hh[j + 1] - hh[j])
    return (1 - s) * t[:, :, j] + s * t[:, :, (j + 1) % h.size]


def qtf_at_frequencies(omega_table: ArrayLike, qtf: ArrayLike, omega: ArrayLike) -> ComplexArray:
    """Bilinear interpolation of a QTF surface at every pair of component frequencies.

    Parameters
    ----------
    omega_table : (n_w,) array_like
        Tabulated frequencies, rad/s, strictly increasing.
    qtf : (n_w, n_w, K) array_like
        Complex QTF at one heading. Hermitian input gives a Hermitian result (the same weights
        apply to (i, j) and (j, i)).
    omega : (..., N) array_like
        Component frequencies, rad/s. Pairs with a frequency outside the table get 0.

    Returns
    -------
    T : (..., N, N, K) complex
    """
    wt = np.asarray(omega_table, dtype=float)
    t = np.asarray(qtf, dtype=complex)
    w = np.asarray(omega, dtype=float)
    if wt.ndim != 1 or wt.size < 2 or np.any(np.diff(wt) <= 0):
        raise EngineInputError("omega_table must be 1-D, strictly increasing, >= 2 values")
    if t.ndim != 3 or t.shape[:2] != (wt.size, wt.size):
        raise EngineInputError(f"qtf must have shape ({wt.size}, {wt.size}, K), got {t.shape}")
    inside = (w >= wt[0]) & (w <= wt[-1])
    wc = np.clip(w, wt[0], wt[-1])
    i = np.clip(np.searchsorted(wt, wc, side="right") - 1, 0, wt.size - 2)
    s = (wc - wt[i]) / (wt[i + 1] - wt[i])
    ii, jj = i[..., :, None], i[..., None, :]
    si, sj = s[..., :, None, None], s[..., None, :, None]
    out = (
        (1 - si) * (1 - sj) * t[ii, jj]
        + si * (1 - sj) * t[ii + 1, jj]
        + (1 - si) * sj * t[ii, jj + 1]
        + si * sj * t[ii + 1, jj + 1]
    )
    mask = (inside[..., :, None] & inside[..., None, :])[..., None]
    return np.where(mask, out, 0.0)


# ------------------------------------------------------------------------- synthesis
def slow_drift_fft(
    omega: ArrayLike,
    amplitude: ArrayLike,
    phase: ArrayLike,
    qtf: ArrayLike,
    *,
    dt: float,
    n_t: int,
    t0: float = 0.0,
    cutoff: float | None = None,
) -> FloatArray:
    """Full-QTF slow-drift force for equally spaced frequencies, by difference-index FFT.

    Parameters
    ----------
    omega : (N,) or (n_seeds, N) array_like
        Component frequencies, rad/s, ``omega_0 + i domega`` (the same for all seeds).
    amplitude, phase : (n_seeds, N) array_like
        Component amplitudes (m) and phases (rad) of ``eta = sum a cos(omega t + phase)``.
    qtf : (N, N, K) or (n_seeds, N, N, K) array_like
        Hermitian difference-frequency QTF at the component frequencies, convention (1) of
        the module docstring (N/m**2, N m/m**2); e.g. from :func:`qtf_at_frequencies`.
    dt : float
        Time step of the output, s.
    n_t : int
        Number of output times.
    t0 : float, optional
        First output time, s.
    cutoff : float, optional
        Low-pass: drop difference frequencies ``m domega > cutoff`` (rad/s).

    Returns
    -------
    F : ndarray, shape (n_seeds, n_t, K)
        Force (N) / moment (N m) at ``t0 + dt * arange(n_t)``, including the mean.

    Raises
    ------
    EngineInputError
        One component only (regular wave), unequal spacing, non-Hermitian QTF.
    """
    w, a, e = _components(omega, amplitude, phase)
    n_s, n = a.shape
    _need_pairs(n)
    spacing = _uniform_spacing(w)
    if spacing is None:
        raise EngineInputError(
            "slow_drift_fft needs equally spaced frequencies, the same for "
            "every seed; use slow_drift_direct for random-in-bin ones"
        )
    _, dw = spacing
    tq = _qtf(qtf, n_s, n)
    time_grid(dt, n_t, t0)
    z = a * np.exp(1j * e)  # (S, N)
    k = tq.shape[-1]
    c = np.empty((n_s, n, k), dtype=complex)
    for m in range(n):  # O(N**2) once
        diag = np.diagonal(tq, offset=-m, axis1=1, axis2=2)  # (S|1, K, N - m): T[j+m, j]
        prod = (z[:, m:] * np.conj(z[:, : n - m]))[:, None, :]  # (S, 1, N - m)
        c[:, m, :] = np.sum(prod * diag, axis=-1)
    c[:, 1:] *= 2.0
    if cutoff is not None:
        if not cutoff >= 0:
            raise EngineInputError("cutoff must be >= 0 (rad/s)")
        c[:, np.arange(n) * dw > cutoff] = 0.0
    return _chirp_sum(c, dw, t0, dt, int(n_t)).real


def slow_drift_direct(
    omega: ArrayLike,
    amplitude: ArrayLike,
    phase: ArrayLike,
    qtf: ArrayLike,
    t: ArrayLike,
    *,
    cutoff: float | None = None,
    max_chunk_bytes: int = DEFAULT_CHUNK_BYTES,
) -> FloatArray:
    """Full-QTF slow-drift force for any frequencies (e.g. random in bins), O(N**2) per time.

    ``F(t) = Re[z^T T conj(z)]`` with ``z_i(t) = a_i exp(i(omega_i t + eps_i))``, evaluated in
    chunks of time as batched matrix products, each temporary bounded by ``max_chunk_bytes``.
    Slower than :func:`slow_drift_fft` by a factor of order N / log(N + n_t).

    Parameters
    ----------
    omega : (N,) or (n_seeds, N) array_like
        rad/s, any values.
    amplitude, phase, qtf, cutoff
        As :func:`slow_drift_fft` (``cutoff`` drops pairs with ``|omega_i - omega_j| >
        cutoff``).
    t : (n_t,) array_like
        Times, s, any values.
    max_chunk_bytes : int, optional
        Bound on each temporary array.

    Returns
    -------
    F : ndarray, shape (n_seeds, n_t, K)
    """
    w, a, e = _components(omega, amplitude, phase)
    n_s, n = a.shape
    _need_pairs(n)
    tq = _qtf(qtf, n_s, n)
    tt = np.atleast_1d(np.asarray(t, dtype=float))
    if tt.ndim != 1 or not np.all(np.isfinite(tt)):
        raise EngineInputError("t must be a 1-D array of finite times (s)")
    if cutoff is not None:
        if not cutoff >= 0:
            raise EngineInputError("cutoff must be >= 0 (rad/s)")
        keep = np.abs(w[:, :, None] - w[:, None, :]) <= cutoff  # (S, N, N)
        tq = np.where(keep[..., None], tq, 0.0)
    tk = np.moveaxis(tq, -1, 1)  # (S|1, K, N, N)
    k = tk.shape[1]
    out = np.empty((n_s, tt.size, k))
    rows = max(1, int(max_chunk_bytes // (16 * n * n_s * (k + 1))))
    z0 = a * np.exp(1j * e)
    for start in range(0, tt.size, rows):
        tc = tt[start : start + rows]
        z = z0[:, None, :] * np.exp(1j * w[:, None, :] * tc[None, :, None])  # (S, n_tc, N)
        # y[s, k, t, i] = sum_j T[s, k, i, j] conj(z[s, t, j])
        y = np.matmul(np.conj(z)[:, None], np.swapaxes(tk, -1, -2))  # (S, K, n_tc, N)
        out[:, start : start + tc.size] = np.moveaxis(np.sum(z[:, None] * y, axis=-1).real, 1, -1)
    return out


def slow_drift_reference(
    omega: ArrayLike, amplitude: ArrayLike, phase: ArrayLike, qtf: ArrayLike, t: ArrayLike
) -> FloatArray:
    """Eq. (1) written out: ``sum_i sum_j a_i a_j [P_ij cos(...) - Q_ij sin(...)]``.

    Memory O(n_seeds N**2 n_t): a reference for tests of small size, not for production.
    Arguments and result as :func:`slow_drift_direct`.
    """
    w, a, e = _components(omega, amplitude, phase)
    n_s, n = a.shape
    _need_pairs(n)
    tq = _qtf(qtf, n_s, n)
    tt = np.atleast_1d(np.asarray(t, dtype=float))
    arg = (w[:, :, None] - w[:, None, :])[:, None] * tt[None, :, None, None] + (
        e[:, :, None] - e[:, None, :]
    )[:, None]  # (S, n_t, N, N)
    aa = (a[:, :, None] * a[:, None, :])[:, None, :, :, None]  # (S, 1, N, N, 1)
    p, q = tq.real[:, None], tq.imag[:, None]  # (S|1, 1, N, N, K)
    terms = aa * (p * np.cos(arg)[..., None] - q * np.sin(arg)[..., None])
    return np.sum(terms, axis=(2, 3))


def slow_drift_newman(
    omega: ArrayLike,
    amplitude: ArrayLike,
    phase: ArrayLike,
    diagonal: ArrayLike,
    *,
    dt: float,
    n_t: int,
    t0: float = 0.0,
    rule: Rule = "arithmetic",
    max_chunk_bytes: int = DEFAULT_CHUNK_BYTES,
) -> FloatArray:
    """Slow-drift force by Newman's approximation, O(N) work per time step (or FFT).

    Parameters
    ----------
    omega : (N,) or (n_seeds, N) array_like
        rad/s. Equally spaced frequencies shared by all seeds use the chirp z-transform
        (O((N + n_t) log)); others a chunked harmonic sum (O(N n_t)).
    amplitude, phase : (n_seeds, N) array_like
        m and rad, ``eta = sum a cos(omega t + phase)``.
    diagonal : (N, K) or (n_seeds, N, K) array_like
        Mean drift coefficients T_ii = D(omega_i, beta) at the component frequencies (real),
        N/m**2 and N m/m**2; any sign.
    dt, n_t, t0
        Uniform output times ``t0 + dt * arange(n_t)``, s.
    rule : {'arithmetic', 'geometric'}
        See the module docstring; both forms are sign-preserving and contain difference
        frequencies only. One component (a regular wave) gives the constant a**2 T_11.
    max_chunk_bytes : int, optional
        Bound on each temporary array of the harmonic sums.

    Returns
    -------
    F : ndarray, shape (n_seeds, n_t, K)
        Equal to :func:`slow_drift_fft` with ``qtf = newman_qtf(diagonal, rule=rule)``.
    """
    w, a, e = _components(omega, amplitude, phase)
    n_s, n = a.shape
    d = np.asarray(diagonal, dtype=float)
    if d.ndim == 2:
        d = d[None]
    if d.ndim != 3 or d.shape[1] != n or d.shape[0] not in (1, n_s):
        raise EngineInputError(
            f"diagonal must have shape (N, K) or (n_seeds, N, K) with N = "
            f"{n}; got {np.shape(diagonal)}"
        )
    if not np.all(np.isfinite(d)):
        raise EngineInputError("diagonal (drift coefficients) must be finite")
    d = np.broadcast_to(d, (n_s,) + d.shape[1:])
    k = d.shape[-1]
    z = (a * np.exp(1j * e))[..., None]  # (S, N, 1)
    if rule == "arithmetic":
        cols = np.concatenate([z * d, z], axis=-1)  # A_k (K columns) and B
    elif rule == "geometric":
        root = np.sqrt(np.abs(d))
        cols = np.concatenate([z * root * (d > 0), z * root * (d < 0)], axis=-1)
    else:
        raise EngineInputError(f"rule must be 'arithmetic' or 'geometric', got {rule!r}")
    tt = time_grid(dt, n_t, t0)
    spacing = _uniform_spacing(w)
    if spacing is not None:
        w0, dw = spacing
        sums = _chirp_sum(cols, dw, t0, dt, int(n_t)) * np.exp(1j * w0 * tt)[None, :, None]
    else:
        sums = _harmonic_sum(w, cols, tt, max_chunk_bytes)  # (S, n_t, 2K or K+1)
    if rule == "arithmetic":
        return (sums[..., :k] * np.conj(sums[..., k : k + 1])).real
    return np.abs(sums[..., :k]) ** 2 - np.abs(sums[..., k:]) ** 2
