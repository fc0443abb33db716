"""Regression baselines: expectations generated from a run, written on purpose, diffed.

``moorlab validate SUITE --update-baselines`` runs the cases that name a ``baseline`` file and
rewrites that file from the result: every selected channel statistic and numeric summary field
with the relative tolerance of the spec. Values that are zero up to round-off (a symmetric sway
offset of 1e-14 m, an equilibrium residual of 1e-10 N) would make a purely relative tolerance
fail on round-off, so each value also gets an absolute tolerance of ``rel`` times the largest
magnitude of its unit among the baseline's values (N: the largest tension; m: the longest laid
length or anchor radius; N m: at least the largest force times 1 m): the comparison is then
"equal to ``rel`` of the system's own scale".
"""

from __future__ import annotations

import fnmatch
from collections.abc import Iterator, Mapping, Sequence
from pathlib import Path
from typing import Any

import yaml

from moorlab.validate.suite import BaselineSpec, Expectation

ABS_FLOOR = 1e-9
"""Smallest absolute tolerance, in the quantity's SI unit (for groups that are all zero)."""

MOMENT_LEVER_M = 1.0
"""Lever (m) that turns the largest force of a baseline into the smallest scale of its moments:
an equilibrium residual moment of 1e-7 N m is round-off of forces of MN times levers of 100 m,
so a tolerance from the moments alone (all about zero) would fail on a new numpy build."""

UNIT_SUFFIXES = {
    "_n_m_rad": "N m/rad",
    "_n_m": "N m",
    "_n_rad": "N/rad",
    "_n": "N",
    "_kg_m": "kg/m",
    "_kg": "kg",
    "_m": "m",
    "_deg": "deg",
    "_rad": "rad",
    "_s": "s",
}
"""Key suffixes of summary fields and the units they name (``tension_n``: N)."""


def numeric_leaves(node: Any, prefix: str = "") -> Iterator[tuple[str, float]]:
    """Every (dotted path, number) in a JSON-like tree; lists by index."""
    if isinstance(node, Mapping):
        for k, v in node.items():
            yield from numeric_leaves(v, f"{prefix}.{k}" if prefix else str(k))
    elif isinstance(node, list):
        for i, v in enumerate(node):
            yield from numeric_leaves(v, f"{prefix}.{i}" if prefix else str(i))
    elif isinstance(node, (int, float)) and not isinstance(node, bool):
        yield prefix, float(node)


def summary_unit(summary: Mapping[str, Any], path: str) -> str:
    """The unit of a summary field: a parallel ``units`` matrix, else the key's suffix."""
    parts = path.split(".")
    if "matrix" in parts:
        node: Any = summary
        for p in [("units" if q == "matrix" else q) for q in parts]:
            if isinstance(node, Mapping) and p in node:
                node = node[p]
            elif isinstance(node, list) and p.isdigit() and int(p) < len(node):
                node = node[int(p)]
            else:
                node = None
                break
        if isinstance(node, str):
            return node
    last = parts[-1]
    for suffix, unit in UNIT_SUFFIXES.items():
        if last.endswith(suffix):
            return unit
    return "(" + ".".join(parts[:-1]) + ")"  # unknown unit: its own group


def _selected(name: str, patterns: Sequence[str]) -> bool:
    return any(fnmatch.fnmatchcase(name, p) for p in patterns)


def generate(
    spec: BaselineSpec, rows: Sequence[Mapping[str, Any]], summary: Mapping[str, Any]
) -> list[Expectation]:
    """Baseline expectations of one result under ``spec``."""
    entries: list[tuple[str, dict[str, Any]]] = []
    for r in rows:
        name = str(r.get("channel"))
        if str(r.get("seed")) != "all" or not _selected(name, spec.channels):
            continue
        for stat in spec.statistics:
            v = r.get(stat)
            if isinstance(v, (int, float)) and not isinstance(v, bool):
                entries.append(
                    (
                        str(r.get("unit", "")),
                        {
                            "channel": name,
                            "statistic": stat,
                            "value": float(v),
                            "unit": r.get("unit"),
                        },
                    )
                )
    for path, v in numeric_leaves(summary):
        if spec.summary and _selected(path, spec.summary):
            entries.append((summary_unit(summary, path), {"summary": path, "value": v}))
    scale: dict[str, float] = {}
    for group, e in entries:
        scale[group] = max(scale.get(group, 0.0), abs(e["value"]))
    if "N m" in scale and "N" in scale:  # a moment's round-off goes with force x lever
        scale["N m"] = max(scale["N m"], scale["N"] * MOMENT_LEVER_M)
    out = []
    for group, e in entries:
        tol = {"rel": spec.rel, "abs": max(ABS_FLOOR, spec.rel * scale[group])}
        out.append(Expectation.model_validate({**e, **tol}))
    return out


def expectation_json(e: Expectation) -> dict[str, Any]:
    d: dict[str, Any] = {}
    if e.channel is not None:
        d["channel"] = e.channel
        d["statistic"] = e.statistic
        if e.seed != "all":
            d["seed"] = e.seed
    else:
        d["summary"] = e.summary
    d["value"] = e.value
    d["rel"] = e.rel_tol
    d["abs"] = e.abs_tol
    if e.unit:
        d["unit"] = e.unit
    return d


def write_baseline(path: Path, expectations: Sequence[Expectation], *, case: str) -> None:
    header = (
        f"# Regression baseline of {case}.\n"
        "# Generated: do not edit by hand. Regenerate deliberately with\n"
        "#   moorlab validate <suite> --update-baselines\n"
        "# and review the diff it prints before committing.\n"
    )
    body = {
        "generated_by": "moorlab validate --update-baselines",
        "case": case,
        "expect": [expectation_json(e) for e in expectations],
    }
    path.parent.mkdir(parents=True, exist_ok=True)
    text = yaml.safe_dump(body, sort_keys=False, default_flow_style=None, width=200)
    path.write_text(header + text, encoding="utf-8")


def diff(old: Sequence[Expectation], new: Sequence[Expectation]) -> list[str]:
    """Lines describing changed, added and removed baseline values."""
    before = {e.label: e for e in old}
    after = {e.label: e for e in new}
    lines = []
    for label, e in after.items():
        o = before.get(label)
        if o is None:
            lines.append(f"+ {label} = {e.value!r}")
        elif o.value != e.value:
            assert o.value is not None and e.value is not None
            rel = f" ({(e.value - o.value) / o.value:+.3g} relative)" if o.value else ""
            lines.append(f"~ {label}: {o.value!r} -> {e.value!r}{rel}")
        elif (o.abs_tol, o.rel_tol) != (e.abs_tol, e.rel_tol):
            lines.append(
                f"~ {label}: tolerance abs {o.abs_tol!r} rel {o.rel_tol!r} -> "
                f"abs {e.abs_tol!r} rel {e.rel_tol!r}"
            )
    lines += [f"- {label} = {e.value!r}" for label, e in before.items() if label not in after]
    return lines
