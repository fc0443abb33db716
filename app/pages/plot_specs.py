"""Which plots a result offers, named as in ``GET /v1/jobs/{id}/plots/{name}.png``.

Built from the result metadata only, so time series (block ``time``), other series blocks
(restoring curves against offset) and spectra blocks all get a plot without analysis-specific
code: ``plan`` (when the summary has anchors), ``series.<block>`` and ``spectra.<block>``.
"""

from __future__ import annotations

import fnmatch
from collections.abc import Mapping, Sequence
from typing import Any

MAX_DEFAULT_CHANNELS = 12
TIME_BLOCK = "time"


def default_channels(block: Mapping[str, Any]) -> list[str]:
    """The channels drawn before the reader chooses: the block's first channel and the line
    tensions (the offset-force-tension picture), at most 12."""
    names = [str(c["name"]) for c in block.get("channels", [])]
    if not names:
        return []
    first = names[0]
    tensions = [n for n in names if fnmatch.fnmatchcase(n, "line.*.tension") and n != first]
    return [first, *tensions][:MAX_DEFAULT_CHANNELS]


def block_title(kind: str, block: Mapping[str, Any]) -> str:
    name = str(block["name"])
    if kind == "spectra":
        return f"Spectra ({name})"
    if name == TIME_BLOCK:
        return "Time series"
    if name.startswith("restoring.dir"):
        return f"Restoring curves along {name.removeprefix('restoring.dir')} deg"
    if name == "restoring.yaw":
        return "Restoring curves in yaw"
    axis = block.get("axis", {})
    return f"{name} against {axis.get('name', 'its abscissa')}"


def available_plots(meta: Mapping[str, Any], *, has_plan: bool) -> list[dict[str, Any]]:
    """Every plot of a result: name, kind (plan, timeseries, curves, spectra), title, block,
    axis, channels and the default channels."""
    plots: list[dict[str, Any]] = []
    if has_plan:
        plots.append({"name": "plan", "kind": "plan", "title": "Plan view of the mooring"})
    groups: Sequence[tuple[str, str]] = (("series", "series"), ("spectra", "spectra"))
    for key, prefix in groups:
        for block in meta.get(key, []) or []:
            kind = (
                "spectra"
                if key == "spectra"
                else ("timeseries" if block["name"] == TIME_BLOCK else "curves")
            )
            # a spectra block named after its series ("spectra.time") keeps its name
            name = block["name"] if block["name"].startswith(f"{prefix}.") else None
            plots.append(
                {
                    "name": name or f"{prefix}.{block['name']}",
                    "kind": kind,
                    "title": block_title(key, block),
                    "block": block["name"],
                    "axis": block.get("axis", {}),
                    "n_samples": block.get("n_samples"),
                    "n_seeds": block.get("n_seeds", 1),
                    "channels": block.get("channels", []),
                    "default_channels": default_channels(block),
                }
            )
    return plots


def find_plot(plots: Sequence[Mapping[str, Any]], name: str) -> Mapping[str, Any] | None:
    for p in plots:
        if p["name"] == name:
            return p
    return None
