"""Harmonic superposition shared by wave and wind realisations.

A stationary Gaussian process with one-sided spectrum S(omega) is synthesised as
``x(t) = sum_i a_i cos(omega_i t + phase_i)`` with ``a_i = sqrt(2 S(omega_i) domega_i)`` and phases
uniform on [0, 2 pi) (the random-phase model; Tucker, Challenor & Carter 1984 discuss it against
the random-amplitude model). This module draws the frequencies and phases, one
``numpy.random.Generator`` per seed, and evaluates the sums for many seeds, points and times in
bounded memory.

Random draws, per seed and in this order (numpy's PCG64 stream and ``Generator.random`` are
platform independent, so a seed gives bit-identical frequencies, amplitudes and phases on every
machine; the summed record is bit-identical on one machine whatever other seeds share the batch,
and agrees to rounding, ~1e-13 relative, across CPUs and BLAS builds):

1. ``method='random_in_bins'`` only: ``n_frequencies`` values ``rng.random()``, the position of each
   frequency inside its bin;
2. ``n_frequencies * n_directions`` phases ``2 pi rng.random()``, frequency-major.

References
----------
.. [1] Tucker, M. J., Challenor, P. G., Carter, D. J. T. (1984). Numerical simulation of a random
   sea: a common error and its effect upon wave group statistics. Applied Ocean Research 6(2),
   118-122 (random phases, amplitude ``sqrt(2 S domega)``).
.. [2] Jonkman, J. M. et al. HydroDyn User's Guide and Theory Manual (NREL): ``domega = 2 pi /
   WaveTMax`` so the record does not repeat within the simulation.
.. [3] Orcina, OrcaFlex manual, "Waves: frequency spectrum discretisation" (frequencies chosen at
   random within each bin so that the record does not repeat).
"""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np
from numpy.typing import ArrayLike, NDArray

from engine.errors import EngineInputError

FloatArray = NDArray[np.float64]

#: Default bound on the temporary arrays of the harmonic sums together, bytes (the output aside).
DEFAULT_CHUNK_BYTES = 64_000_000

METHODS = ("random_in_bins", "equal_spacing")


def generators(
    seeds: int | Sequence[int] | None, rngs: Sequence[np.random.Generator] | None
) -> list[np.random.Generator]:
    """One ``numpy.random.Generator`` per seed: ``default_rng(seed)`` or the given generators.

    Exactly one of ``seeds`` (an int or a sequence of non-negative ints) and ``rngs`` (a sequence
    of Generators, used as they are and advanced by the draws) must be given.
    """
    if (seeds is None) == (rngs is None):
        raise EngineInputError(
            "give exactly one of seeds (ints) or rngs (numpy.random.Generator list)"
        )
    if rngs is not None:
        rng_list = list(rngs)
        if not rng_list or not all(isinstance(r, np.random.Generator) for r in rng_list):
            raise EngineInputError(
                "rngs must be a non-empty sequence of numpy.random.Generator objects"
            )
        return rng_list
    seed_list = [seeds] if isinstance(seeds, int | np.integer) else list(seeds)  # type: ignore[arg-type]
    if not seed_list:
        raise EngineInputError("seeds is empty; give at least one integer seed")
    for s in seed_list:
        if not isinstance(s, int | np.integer) or isinstance(s, bool) or s < 0:
            raise EngineInputError(f"each seed must be a non-negative integer, got {s!r}")
    return [np.random.default_rng(int(s)) for s in seed_list]


def frequency_grid(
    rngs: Sequence[np.random.Generator],
    *,
    n_frequencies: int,
    omega_min: float,
    omega_max: float,
    duration: float,
    method: str = "random_in_bins",
) -> tuple[FloatArray, FloatArray]:
    """Component frequencies and bin widths for each seed.

    Parameters
    ----------
    rngs : sequence of numpy.random.Generator, length n_seeds
        Used only by ``'random_in_bins'`` (``n_frequencies`` draws each).
    n_frequencies : int
        Number of frequency components N.
    omega_min, omega_max : float
        Frequency range covered, rad/s, ``0 <= omega_min < omega_max``.
    duration : float
        Length of the record that must not repeat, s.
    method : {'random_in_bins', 'equal_spacing'}
        ``'random_in_bins'``: N equal bins of width ``(omega_max - omega_min)/N``, one frequency
        uniformly at random inside each bin (incommensurate frequencies: no repeat period).
        ``'equal_spacing'``: bin centres of the same bins, the same for every seed; the record
        repeats after ``2 pi / domega``, so ``domega <= 2 pi / duration`` is required.

    Returns
    -------
    omega : ndarray, shape (n_seeds, N)
        Component frequencies, rad/s.
    domega : ndarray, shape (n_seeds, N)
        Bin widths, rad/s.
    """
    if method not in METHODS:
        raise EngineInputError(f"method must be one of {METHODS}, got {method!r}")
    if not isinstance(n_frequencies, int | np.integer) or n_frequencies < 1:
        raise EngineInputError(f"n_components must be a positive integer, got {n_frequencies!r}")
    if not (np.isfinite(omega_min) and np.isfinite(omega_max) and 0 <= omega_min < omega_max):
        raise EngineInputError(
            f"need 0 <= omega_min < omega_max (rad/s), got omega_min={omega_min!r}, "
            f"omega_max={omega_max!r}"
        )
    if not (np.isfinite(duration) and duration > 0):
        raise EngineInputError(f"duration must be a positive time in s, got {duration!r}")
    n_seeds = len(rngs)
    dw = (omega_max - omega_min) / n_frequencies
    edges = omega_min + dw * np.arange(n_frequencies)
    if method == "equal_spacing":
        dw_max = 2.0 * np.pi / duration
        if dw > dw_max * (1.0 + 1e-12):
            n_needed = int(np.ceil((omega_max - omega_min) / dw_max))
            raise EngineInputError(
                f"n_components={n_frequencies} is too small for method='equal_spacing': the "
                f"record must not repeat within duration={duration:g} s, so the spacing must be "
                f"<= 2 pi/duration = {dw_max:.4g} rad/s, and reaching omega_max={omega_max:g} "
                f"rad/s from omega_min={omega_min:g} rad/s then needs n_components >= "
                f"{n_needed}; raise n_components, narrow the range or use "
                f"method='random_in_bins'"
            )
        omega = np.broadcast_to(edges + 0.5 * dw, (n_seeds, n_frequencies)).copy()
    else:
        jitter = np.stack([rng.random(n_frequencies) for rng in rngs])
        omega = edges + dw * jitter
    return omega, np.full((n_seeds, n_frequencies), dw)


def random_phases(rngs: Sequence[np.random.Generator], n: int) -> FloatArray:
    """Phases uniform on [0, 2 pi), rad, shape (n_seeds, n): ``2 pi rng.random(n)`` per seed."""
    return np.stack([2.0 * np.pi * rng.random(n) for rng in rngs])


def _uniform_step(t: FloatArray) -> float | None:
    """The step of an evenly spaced, increasing time vector, or None."""
    if t.size < 3:
        return None
    dt = (t[-1] - t[0]) / (t.size - 1)
    if dt <= 0:
        return None
    scale = max(abs(t[0]), abs(t[-1]), dt)
    expected = t[0] + dt * np.arange(t.size)
    if np.max(np.abs(t - expected)) > 1e-9 * scale:
        return None
    return float(dt)


def harmonic_sum(
    omega: FloatArray,
    coeff: NDArray[np.complex128],
    t: ArrayLike,
    *,
    max_chunk_bytes: int = DEFAULT_CHUNK_BYTES,
) -> FloatArray:
    """``Re sum_c coeff[s, p, c] exp(i omega[s, c] t)`` for all seeds s, points p and times t.

    Parameters
    ----------
    omega : ndarray, shape (n_seeds, n_c)
        Component frequencies, rad/s.
    coeff : ndarray of complex, shape (n_seeds, n_points, n_c)
        Complex amplitudes ``a exp(i phase)`` at each point, units of the signal.
    t : array_like, shape (n_t,)
        Times, s.
    max_chunk_bytes : int, optional
        Bound on the temporary arrays together, bytes (the output itself is not counted).

    Returns
    -------
    x : ndarray, shape (n_seeds, n_points, n_t)

    Notes
    -----
    Evenly spaced times (the usual case) are split as ``t_m = t_0 + (q B + r) dt`` with
    ``B ~ sqrt(n_t)``, so ``exp(i omega t_m) = exp(i omega (t_0 + q B dt)) exp(i omega r dt)``:
    only ``n_c (Q + B)`` complex exponentials per seed instead of ``n_c n_t``, and the sum becomes a
    batched complex matrix product (BLAS). Other time vectors are summed directly, chunked over
    time. Both are exact to rounding.
    """
    tt = np.asarray(t, dtype=float)
    if tt.ndim != 1:
        raise EngineInputError(f"t must be a 1-D array of times in s, got shape {tt.shape}")
    if not np.all(np.isfinite(tt)):
        raise EngineInputError("t must be finite (s)")
    n_seeds, n_points, n_c = coeff.shape
    n_t = tt.size
    out = np.empty((n_seeds, n_points, n_t))
    if n_t == 0 or n_c == 0:
        out[...] = 0.0
        return out
    dt = _uniform_step(tt)
    if dt is None:
        _direct_sum(omega, coeff, tt, out, max_chunk_bytes)
    else:
        _blocked_sum(omega, coeff, float(tt[0]), dt, n_t, out, max_chunk_bytes)
    return out


def _unit_phasor(omega: FloatArray, times: NDArray[np.floating]) -> NDArray[np.complex128]:
    """``exp(i omega[..., :, None] times)`` built from cos and sin (24 bytes per element peak)."""
    arg = omega[..., :, None] * times
    out = np.empty(arg.shape, dtype=complex)
    np.cos(arg, out=out.real)
    np.sin(arg, out=out.imag)
    return out


def _direct_sum(
    omega: FloatArray,
    coeff: NDArray[np.complex128],
    t: FloatArray,
    out: FloatArray,
    max_chunk_bytes: int,
) -> None:
    # One seed at a time with a time chunk set by one seed's size: a seed's matrix products
    # (and so its rounding) are the same whatever batch it is in.
    n_seeds, n_points, n_c = coeff.shape
    chunk = max(1, int(max_chunk_bytes // (24 * n_c + 16 * n_points)))
    for s in range(n_seeds):
        for i0 in range(0, t.size, chunk):
            tc = t[i0 : i0 + chunk]
            phasor = _unit_phasor(omega[s], tc)  # (C, L)
            out[s, :, i0 : i0 + tc.size] = np.matmul(coeff[s], phasor).real


def _block_plan(
    n_seeds: int, n_points: int, n_c: int, n_t: int, max_chunk_bytes: int
) -> tuple[int, int, int, int]:
    """Block length B, blocks per chunk Q, seeds per chunk and the peak temporary bytes.

    B and Q depend on neither the number of seeds nor their order, so a seed's record is
    computed by the same arithmetic whatever batch it is in (bit-identical on one machine).
    """
    block = max(1, int(np.ceil(np.sqrt(n_t))))
    n_blocks = -(-n_t // block)
    inner = 24 * n_c * block  # per seed: shared phasors (S, C, B)
    # Per block of the outer index and seed: outer phasors (24 C), scaled coefficients
    # (16 P C) and the matrix product (16 P B).
    per_block = 24 * n_c + 16 * n_points * n_c + 16 * n_points * block
    q_chunk = max(1, min(n_blocks, int((max_chunk_bytes // 4) // per_block)))
    per_seed = inner + q_chunk * per_block
    seed_chunk = max(1, min(n_seeds, int(max_chunk_bytes // per_seed)))
    return block, q_chunk, seed_chunk, seed_chunk * per_seed


def _blocked_sum(
    omega: FloatArray,
    coeff: NDArray[np.complex128],
    t0: float,
    dt: float,
    n_t: int,
    out: FloatArray,
    max_chunk_bytes: int,
) -> None:
    n_seeds, n_points, n_c = coeff.shape
    block, q_chunk, seed_chunk, _ = _block_plan(n_seeds, n_points, n_c, n_t, max_chunk_bytes)
    n_blocks = -(-n_t // block)
    for s0 in range(0, n_seeds, seed_chunk):
        sl = slice(s0, min(s0 + seed_chunk, n_seeds))
        w = omega[sl]
        c = coeff[sl]
        n_s = c.shape[0]
        inner = _unit_phasor(w, dt * np.arange(block))  # (s, C, B)
        for q0 in range(0, n_blocks, q_chunk):
            q = np.arange(q0, min(q0 + q_chunk, n_blocks))
            outer = _unit_phasor(w, t0 + dt * block * q)  # (s, C, Q)
            scaled = c[:, :, None, :] * np.swapaxes(outer, 1, 2)[:, None, :, :]  # (s, P, Q, C)
            del outer
            prod = np.matmul(scaled.reshape(n_s, n_points * q.size, n_c), inner)
            del scaled
            vals = prod.real.reshape(n_s, n_points, q.size * block)
            m0 = q0 * block
            m1 = min(m0 + q.size * block, n_t)
            out[sl, :, m0:m1] = vals[:, :, : m1 - m0]


def peak_chunk_bytes(
    n_seeds: int, n_points: int, n_c: int, n_t: int, max_chunk_bytes: int = DEFAULT_CHUNK_BYTES
) -> int:
    """Estimated bytes of the temporaries of :func:`harmonic_sum` on an even time grid."""
    return _block_plan(n_seeds, n_points, n_c, n_t, max_chunk_bytes)[3]
