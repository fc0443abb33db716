"""Hints added to validation messages: a misspelt key's likely field, a value's likely unit.

``format_validation_error`` calls :func:`hint` for each pydantic error. The field at the error's
location is found by walking the case model's annotations along the location (through lists,
optional values and discriminated unions), so the hints come from the model itself: the field
names for "did you mean", the unit in the field name (``diameter_m``: metres) and the field's
bounds for "did you give mm?".
"""

from __future__ import annotations

import difflib
import math
import types
import typing
from collections.abc import Sequence
from typing import Any

import annotated_types
from pydantic import BaseModel
from pydantic.fields import FieldInfo

#: Unit of a field from its name's ending (longest first), and the word for it.
UNIT_SUFFIXES: tuple[tuple[str, str], ...] = (
    ("_kg_m3", "kg/m3"),
    ("_m_s2", "m/s2"),
    ("_rad_s", "rad/s"),
    ("_m_s", "m/s"),
    ("_n_m", "N m"),
    ("_m2", "m2"),
    ("_kg", "kg"),
    ("_deg", "deg"),
    ("_m", "m"),
    ("_n", "N"),
    ("_s", "s"),
)
UNIT_WORDS = {
    "m": "metres",
    "N": "newtons",
    "kg": "kilograms",
    "s": "seconds",
    "deg": "degrees",
    "N/m": "newtons per metre",
    "N m": "newton metres",
    "m/s": "metres per second",
}
#: Units a value is often given in instead: (name, its size in the field's unit).
ALTERNATIVES: dict[str, tuple[tuple[str, float], ...]] = {
    "m": (("mm", 1e-3), ("cm", 1e-2), ("km", 1e3)),
    "N": (("kN", 1e3), ("MN", 1e6)),
    "N/m": (("kN/m", 1e3),),
    "N m": (("kN m", 1e3), ("MN m", 1e6)),
    "kg": (("t", 1e3),),
    "m/s": (("knots", 1852.0 / 3600.0),),
    "deg": (("rad", 180.0 / math.pi),),
    "kg/m3": (("t/m3", 1e3),),
}
BOUND_TYPES = frozenset(("greater_than", "greater_than_equal", "less_than", "less_than_equal"))


def _unwrap(tp: Any) -> list[Any]:
    """The concrete types behind Annotated, Optional and unions."""
    origin = typing.get_origin(tp)
    if origin is typing.Annotated:
        return _unwrap(typing.get_args(tp)[0])
    if origin is typing.Union or origin is types.UnionType:
        return [t for a in typing.get_args(tp) for t in _unwrap(a)]
    return [tp]


def _is_model(tp: Any) -> bool:
    return isinstance(tp, type) and issubclass(tp, BaseModel)


def _tags(model: type[BaseModel]) -> set[str]:
    f = model.model_fields.get("kind")
    if f is None:
        return set()
    return {str(a) for a in typing.get_args(f.annotation)}


def _step(candidates: list[Any], part: str | int) -> list[Any]:
    out: list[Any] = []
    for tp in candidates:
        origin = typing.get_origin(tp)
        if isinstance(part, int):
            if origin in (list, tuple):
                out += _unwrap(typing.get_args(tp)[0])
            continue
        if _is_model(tp):
            if part in tp.model_fields:
                out += _unwrap(tp.model_fields[part].annotation)
            elif part in _tags(tp):
                out.append(tp)  # the discriminator's tag in the location
        elif origin is dict:
            out += _unwrap(typing.get_args(tp)[1])
    return out


def models_at(root: type[BaseModel], loc: Sequence[str | int]) -> list[type[BaseModel]]:
    """The models that can sit at ``loc`` under ``root`` (several for an ambiguous union)."""
    candidates: list[Any] = [root]
    for part in loc:
        candidates = _step(candidates, part)
    return [c for c in candidates if _is_model(c)]


def _field(root: type[BaseModel], loc: Sequence[str | int]) -> tuple[str, FieldInfo] | None:
    if not loc or not isinstance(loc[-1], str):
        return None
    for m in models_at(root, loc[:-1]):
        if loc[-1] in m.model_fields:
            return loc[-1], m.model_fields[loc[-1]]
    return None


def field_unit(name: str, info: FieldInfo | None = None) -> str | None:
    """The unit a field's name carries (``diameter_m``: m), or None."""
    for suffix, unit in UNIT_SUFFIXES:
        if name.endswith(suffix):
            if unit == "N m" and info is not None and "N/m" in (info.description or ""):
                return "N/m"  # submerged_weight_n_m: a weight per length
            return unit
    return None


def _within(value: float, info: FieldInfo) -> bool:
    for m in info.metadata:
        if isinstance(m, annotated_types.Gt) and not value > m.gt:  # type: ignore[operator]
            return False
        if isinstance(m, annotated_types.Ge) and not value >= m.ge:  # type: ignore[operator]
            return False
        if isinstance(m, annotated_types.Lt) and not value < m.lt:  # type: ignore[operator]
            return False
        if isinstance(m, annotated_types.Le) and not value <= m.le:  # type: ignore[operator]
            return False
    return True


def unit_hint(name: str, info: FieldInfo, value: Any) -> str | None:
    """``160 m: did you give mm? the field is in metres`` when the value out of the field's
    bounds would lie within them in another usual unit."""
    unit = field_unit(name, info)
    if unit is None or isinstance(value, bool) or not isinstance(value, (int, float)):
        return None
    for alt, size in ALTERNATIVES.get(unit, ()):
        if _within(float(value) * size, info):
            word = UNIT_WORDS.get(unit, unit)
            return f"{value:g} {unit}: did you give {alt}? the field is in {word}"
    return None


def did_you_mean(root: type[BaseModel], loc: Sequence[str | int]) -> str | None:
    """``did you mean `diameter_m`?`` for a key the model at its place does not have."""
    if not loc or not isinstance(loc[-1], str):
        return None
    names = sorted({n for m in models_at(root, loc[:-1]) for n in m.model_fields})
    if not names:
        return None
    close = difflib.get_close_matches(loc[-1], names, n=2, cutoff=0.6)
    if close:
        return "did you mean " + " or ".join(f"`{c}`" for c in close) + "?"
    return "the fields here are " + ", ".join(f"`{n}`" for n in names)


def hint(root: type[BaseModel], err: dict[str, Any]) -> str | None:
    """A hint for one pydantic error (``exc.errors()`` entry) of ``root``, or None."""
    loc = tuple(err.get("loc", ()))
    if err.get("type") == "extra_forbidden":
        return did_you_mean(root, loc)
    if err.get("type") in BOUND_TYPES:
        found = _field(root, loc)
        if found is not None:
            return unit_hint(found[0], found[1], err.get("input"))
    return None
