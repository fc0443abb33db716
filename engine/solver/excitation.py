"""First-order wave excitation at the instantaneous relative heading, synthesised in blocks.

``F(t, psi) = r(t) Re sum_c a_c X(omega_c, beta_c - psi) exp(i(omega_c t + eps_c'))`` (body
axes, N and N m), X the database's excitation per unit amplitude (:func:`engine.hydro.
excitation_at`, zero outside the database band), ``eps_c'`` the component phase at the
reference position (the quasi-static phase convention of :mod:`engine.solver.wave_frequency`),
r(t) the load ramp. As for the WF motion of the LF+RAO mode, the force is synthesised exactly at
headings ``psi_k = k x spacing`` (bins) and interpolated linearly between the two bins around each
member's instantaneous heading psi, which equals using X interpolated linearly in heading over
one bin. The series of a bin is synthesised on demand in blocks of the half-step grid
(:func:`engine.environment.harmonics.harmonic_sum`), so memory stays bounded for long runs and
only the bins the heading visits are computed.
"""

from __future__ import annotations

import numpy as np
from numpy.typing import NDArray

from engine.environment.harmonics import harmonic_sum
from engine.environment.realisation import WaveComponents
from engine.hydro.database import HydroDatabase
from engine.hydro.interpolation import excitation_at

FloatArray = NDArray[np.float64]


class ExcitationSeries:
    """Excitation (6, B) at half-step j for headings psi (B,), see the module docstring.

    Parameters
    ----------
    db : HydroDatabase with ``excitation``.
    components : WaveComponents (B, n).
    phase : (B, n) component phases at the reference position, rad.
    t_half : (n_h,) the half-step grid, s; ramp : (n_h,) the load ramp on it.
    spacing_rad : bin spacing; block : half steps per synthesised block.
    """

    def __init__(
        self,
        db: HydroDatabase,
        components: WaveComponents,
        phase: FloatArray,
        t_half: FloatArray,
        ramp: FloatArray,
        spacing_rad: float,
        block: int = 4096,
    ) -> None:
        self.db = db
        self.comp = components
        self.z = components.amplitude * np.exp(1j * phase)
        self.t_half = t_half
        self.ramp = ramp
        self.spacing = float(spacing_rad)
        self.block = int(block)
        self._coeff: dict[int, NDArray[np.complex128]] = {}
        self._cache: dict[tuple[int, int], FloatArray] = {}
        self._current_block = -1

    def _bin_coeff(self, k: int) -> NDArray[np.complex128]:
        if k not in self._coeff:
            c = self.comp
            x = excitation_at(self.db, c.omega, c.direction - self.spacing * k, outside="zero")
            self._coeff[k] = np.transpose(x, (0, 2, 1)) * self.z[:, None, :]
        return self._coeff[k]

    def _series(self, k: int, b: int) -> FloatArray:
        """(n_block, 6, B) series of bin k over block b (ramp applied)."""
        if b != self._current_block:
            self._cache.clear()
            self._current_block = b
        key = (k, b)
        if key not in self._cache:
            sl = slice(b * self.block, (b + 1) * self.block)
            x = harmonic_sum(self.comp.omega, self._bin_coeff(k), self.t_half[sl])  # (B, 6, n)
            self._cache[key] = np.ascontiguousarray(
                np.transpose(x, (2, 1, 0)) * self.ramp[sl, None, None]
            )
        return self._cache[key]

    def at(self, j: int, psi: FloatArray) -> FloatArray:
        """(6, B) force at half step j for the members' headings psi (B,), rad."""
        b, i = divmod(int(j), self.block)
        q = psi / self.spacing
        kq = np.floor(q)
        w = q - kq
        ks = kq.astype(np.intp)
        k0 = int(ks[0])
        if np.all(ks == k0):  # the usual case: the whole batch in one bin
            lo = self._series(k0, b)[i]
            hi = self._series(k0 + 1, b)[i]
            return lo + w * (hi - lo)
        out = np.empty((6, psi.size))
        for k in np.unique(ks):
            m = ks == k
            lo = self._series(int(k), b)[i][:, m]
            hi = self._series(int(k) + 1, b)[i][:, m]
            out[:, m] = lo + w[m] * (hi - lo)
        return out
