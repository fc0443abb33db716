"""Reading case files (JSON or YAML) into validated :class:`~moorlab.case.Case` objects."""

from __future__ import annotations

import json
from pathlib import Path
from typing import Any

import yaml
from pydantic import ValidationError

from moorlab.case.base import FIELD_ERRORS
from moorlab.case.case import Case
from moorlab.case.hints import hint


class CaseFileError(ValueError):
    """A case file could not be parsed (bad JSON/YAML syntax, or not a mapping)."""


def parse_case_text(text: str, *, fmt: str | None = None) -> dict[str, Any]:
    """Parse JSON or YAML text into a mapping (YAML is a superset of JSON; ``fmt`` is a hint)."""
    try:
        data = json.loads(text) if fmt == "json" else yaml.safe_load(text)
    except (json.JSONDecodeError, yaml.YAMLError) as exc:
        raise CaseFileError(f"the case file is not valid {fmt or 'YAML/JSON'}: {exc}") from exc
    if not isinstance(data, dict):
        raise CaseFileError("a case file must hold a mapping (keys such as vessel, mooring, ...)")
    return data


def load_case(path: str | Path) -> Case:
    """Read and validate a case file; raises CaseFileError or pydantic.ValidationError."""
    p = Path(path)
    fmt = "json" if p.suffix.lower() == ".json" else "yaml"
    try:
        text = p.read_text(encoding="utf-8")
    except OSError as exc:
        raise CaseFileError(f"cannot read case file {p}: {exc.strerror}") from exc
    return Case.model_validate(parse_case_text(text, fmt=fmt))


def case_json_schema() -> dict[str, Any]:
    """The JSON Schema of a case file."""
    return Case.model_json_schema()


def format_validation_error(exc: ValidationError) -> list[dict[str, str]]:
    """Flatten a pydantic error into ``{"field": "mooring.lines.2.segments", "reason": ...}``.

    Errors of a :class:`Case` get the hints of :mod:`moorlab.case.hints` appended (a misspelt
    key's likely field, a value's likely unit).
    """
    root = Case if exc.title == Case.__name__ else None
    out = []
    for err in exc.errors(include_url=False):
        loc = ".".join(str(p) for p in err["loc"])
        if err["type"] == FIELD_ERRORS:
            for field, reason in err["ctx"]["problems"]:
                out.append({"field": f"{loc}.{field}" if loc else field, "reason": reason})
            continue
        loc = loc or "(case)"
        msg = err["msg"]
        if msg.startswith("Value error, "):
            msg = msg[len("Value error, ") :]
        extra = hint(root, dict(err)) if root is not None else None
        if extra:
            msg = f"{msg}: {extra}"
        out.append({"field": loc, "reason": msg})
    return out
