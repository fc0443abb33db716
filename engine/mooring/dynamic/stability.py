"""Largest stable explicit step of the lumped-mass lines, per scheme.

Each line is reduced to the scalar oscillators that bound the step, ``x'' + gamma x' +
omega**2 x = 0``:

* the highest axial mode of each segment (alternating nodes), ``omega**2 = 2 (EA/l0)
  (1/M_k + 1/M_{k+1})`` and ``gamma = 2 (BA/l0) (1/M_k + 1/M_{k+1})`` with the nodes'
  tangential masses ``M`` (for a uniform line ``omega = 2 (N/L) sqrt(EA/m)``, the MoorDyn
  estimate);
* the seabed contact of each node, ``omega**2 = k_b A / M_n``, ``gamma = c_b A / M_n``;
* the regularised seabed friction, a pure damping ``gamma = mu W / (v_r M)``.

For each, the step map of the scheme applied to the oscillator (Verlet with the half-step velocity
in the damping, 3 states; RK2 midpoint, 2 states) is formed and the largest step whose spectral
radius stays <= 1 (RK2: <= 1 + 1e-7, as it never is exactly stable without damping) is found on
a grid of 1/400 of the undamped limit.

References
----------
.. [1] Hairer, E., Norsett, S. P., Wanner, G. (1993). Solving Ordinary Differential Equations I,
   2nd ed., Springer, section IV.2 (stability functions of explicit Runge-Kutta methods).
"""

from __future__ import annotations

import numpy as np
from numpy.typing import NDArray

FloatArray = NDArray[np.float64]
_GRID = 400


def _radius(omega2: FloatArray, gamma: FloatArray, h: FloatArray, scheme: str) -> FloatArray:
    """Spectral radius of the one-step map, broadcast over omega2, gamma, h."""
    w2, g, h = np.broadcast_arrays(omega2, gamma, h)
    shape = w2.shape
    if scheme == "verlet":
        # state (x, v, a): vh = v + h a/2; x1 = x + h vh; a1 = -w2 x1 - g vh; v1 = vh + h a1/2
        m = np.zeros((*shape, 3, 3))
        vh = np.stack([np.zeros(shape), np.ones(shape), 0.5 * h], axis=-1)
        x1 = np.stack([np.ones(shape), h, 0.5 * h * h], axis=-1)
        a1 = -w2[..., None] * x1 - g[..., None] * vh
        m[..., 0, :] = x1
        m[..., 1, :] = vh + 0.5 * h[..., None] * a1
        m[..., 2, :] = a1
    else:
        j = np.zeros((*shape, 2, 2))
        j[..., 0, 1] = 1.0
        j[..., 1, 0] = -w2
        j[..., 1, 1] = -g
        hj = h[..., None, None] * j
        m = np.eye(2) + hj + 0.5 * hj @ hj
    return np.abs(np.linalg.eigvals(m)).max(axis=-1)


def stable_step(omega2: FloatArray, gamma: FloatArray, scheme: str) -> float:
    """Largest stable step (s) over the oscillators ``(omega2, gamma)`` (1/s2, 1/s)."""
    raw = np.stack([np.ravel(omega2), np.ravel(gamma)], -1).astype(np.float64)
    pairs: FloatArray = np.unique(np.round(raw, 6), axis=0)
    pairs = pairs[(pairs[:, 0] > 0) | (pairs[:, 1] > 0)]
    if pairs.size == 0:
        return np.inf
    # Undamped limit 2/omega, pure-damping limit 2/gamma: scan up to the larger bound.
    top = 2.0 / np.maximum(np.sqrt(pairs[:, 0]), 0.5 * pairs[:, 1]) * 1.6
    frac = np.arange(1, _GRID + 1) / _GRID
    h = top[:, None] * frac[None, :]
    rad = _radius(pairs[:, :1], pairs[:, 1:], h, scheme)
    tol = 1e-12 if scheme == "verlet" else 1e-7
    bad = rad > 1.0 + tol
    first = np.where(bad.any(axis=1), bad.argmax(axis=1), _GRID)
    h_ok = np.where(first > 0, top * first / _GRID, 0.0)
    return float(h_ok.min())
