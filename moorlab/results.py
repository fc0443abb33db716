"""What an analysis produces: channel metadata, series blocks, statistics and a summary.

One model shared by the analyses (which fill it), the workers (which store it), the API (which
serves it) and the CLI (which writes it to files). Arrays are numpy; everything else is JSON-able.
"""

from __future__ import annotations

import fnmatch
from dataclasses import dataclass, field
from typing import Any

import numpy as np

STAT_FIELDS: tuple[str, ...] = ("mean", "std", "min", "max")


@dataclass(frozen=True)
class ChannelInfo:
    """Name (dotted path such as ``line.3.tension``), unit and a one-line description."""

    name: str
    unit: str
    description: str

    def to_json(self) -> dict[str, str]:
        return {"name": self.name, "unit": self.unit, "description": self.description}


@dataclass
class SeriesBlock:
    """Channels sampled on one shared abscissa.

    ``values`` has shape (n_seeds, n_channels, n_samples). The block named ``time`` holds time
    series (axis: time in s); other blocks hold curves against another abscissa, for example
    ``restoring.surge`` against offset in m.
    """

    name: str
    axis: ChannelInfo
    axis_values: np.ndarray
    channels: list[ChannelInfo]
    values: np.ndarray

    def __post_init__(self) -> None:
        self.axis_values = np.asarray(self.axis_values, dtype=float)
        self.values = np.asarray(self.values, dtype=float)
        n = self.axis_values.shape[0]
        if self.values.ndim != 3 or self.values.shape[1:] != (len(self.channels), n):
            raise ValueError(
                f"series block {self.name}: values shape {self.values.shape} does not match "
                f"(n_seeds, {len(self.channels)} channels, {n} samples)"
            )

    @property
    def n_seeds(self) -> int:
        return int(self.values.shape[0])

    def channel_index(self, name: str) -> int:
        for i, ch in enumerate(self.channels):
            if ch.name == name:
                return i
        raise KeyError(name)

    def meta(self) -> dict[str, Any]:
        return {
            "name": self.name,
            "axis": self.axis.to_json(),
            "n_samples": int(self.axis_values.shape[0]),
            "n_seeds": self.n_seeds,
            "channels": [c.to_json() for c in self.channels],
        }


@dataclass
class AnalysisResult:
    """Everything one job produces.

    ``statistics`` rows are dicts with keys ``channel``, ``unit``, ``seed`` (an int, or ``"all"``
    for the aggregate over seeds) and the statistics (at least ``mean``, ``std``, ``min``,
    ``max``). ``summary`` is a JSON-able mapping specific to the analysis kind.
    """

    analysis: str
    channels: list[ChannelInfo]
    statistics: list[dict[str, Any]]
    summary: dict[str, Any] = field(default_factory=dict)
    series: list[SeriesBlock] = field(default_factory=list)
    spectra: list[SeriesBlock] = field(default_factory=list)
    attachments: dict[str, bytes] = field(default_factory=dict)
    """Binary files by name (e.g. ``hydro_database.npz``), carried into the downloads."""

    def block(self, name: str) -> SeriesBlock | None:
        for b in self.series:
            if b.name == name:
                return b
        return None

    def meta(self) -> dict[str, Any]:
        return {
            "analysis": self.analysis,
            "channels": [c.to_json() for c in self.channels],
            "series": [b.meta() for b in self.series],
            "spectra": [b.meta() for b in self.spectra],
        }


def select_channels(names: list[str], patterns: list[str] | None) -> list[str]:
    """Channel names matching any of the glob ``patterns`` (all when patterns is None or empty)."""
    if not patterns:
        return list(names)
    return [n for n in names if any(fnmatch.fnmatchcase(n, p) for p in patterns)]
