"""Result of a time-domain simulation: named channels of shape (n_batch, n_out)."""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np
from numpy.typing import NDArray

FloatArray = NDArray[np.float64]


@dataclass(frozen=True, eq=False)
class Channel:
    """One output quantity: values (n_batch, n_out), its SI unit and a description."""

    values: FloatArray
    unit: str
    description: str


@dataclass(frozen=True, eq=False)
class TimeDomainResult:
    """Outputs of :func:`engine.solver.simulate`.

    time_s : (n_out,) output times, s (absolute, from the start of the ramp; the transient is
        already dropped).
    channels : name -> Channel. Dotted names: ``vessel.x``, ``vessel.y``, ``vessel.heading``
        (total = LF + WF) with ``.lf`` / ``.wf``; ``vessel.u|v|r`` (LF body velocities);
        ``vessel.z|roll|pitch.wf``; ``line.<name>.tension`` (total, per leg) with ``.lf`` and
        ``.wf`` (total minus LF); ``point.<name>.x|y|z|offset`` with ``.lf`` / ``.wf``;
        ``force.<term>.x|y|n`` body-frame force components (see :mod:`engine.solver.forces`).
        Angles in rad.
    dt_s : the RK4 step used, s.
    natural_periods_s : (3,) undamped LF natural periods at the reference position (descending
        frequency order: shortest period first; inf for a direction without restoring).
    line_damping_matrix : (n_batch, 3, 3) body frame, N s/m ... (zeros when off).
    warnings : what the caller should show (e.g. spans beyond the loop tables).
    """

    time_s: FloatArray
    channels: dict[str, Channel]
    dt_s: float
    n_steps: int
    natural_periods_s: FloatArray
    line_damping_matrix: FloatArray
    warnings: tuple[str, ...] = field(default=())

    def __getitem__(self, name: str) -> FloatArray:
        return self.channels[name].values

    @property
    def n_batch(self) -> int:
        return int(next(iter(self.channels.values())).values.shape[0]) if self.channels else 0

    def names(self) -> list[str]:
        return list(self.channels)

    def units(self) -> dict[str, str]:
        return {k: c.unit for k, c in self.channels.items()}

    def member(self, index: int) -> dict[str, FloatArray]:
        """All channels of one batch member, name -> (n_out,)."""
        return {k: np.asarray(c.values[index]) for k, c in self.channels.items()}
