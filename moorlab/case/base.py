"""Shared pydantic configuration for the case model."""

from __future__ import annotations

from typing import Any, Literal, get_args, get_origin

from pydantic import BaseModel, ConfigDict
from pydantic_core import PydanticCustomError

#: pydantic error type of cross-field problems; its context lists (field path, reason) pairs.
FIELD_ERRORS = "case_field_errors"


#: Fields that name the member of a discriminated union (``kind``, ``model``).
TAG_FIELDS = ("kind", "model")


def _tags_required(schema: dict[str, Any], cls: type[BaseModel]) -> None:
    """List a union member's tag (``kind: Literal["chain_studless"] = ...``) as required in the
    JSON Schema: the model has a default for it, but a union of such members cannot tell them
    apart without it, so a document that leaves it out is refused; the schema says so."""
    for name in TAG_FIELDS:
        field = cls.model_fields.get(name)
        if field is None or get_origin(field.annotation) is not Literal:
            continue
        if len(get_args(field.annotation)) == 1:
            required = schema.setdefault("required", [])
            if (field.alias or name) not in required:
                required.append(field.alias or name)


class CaseModel(BaseModel):
    """Base of every case-file model: unknown keys are errors, models are immutable, and every
    float is finite (``allow_inf_nan=False``: NaN, infinity, and strings or numbers such as
    ``"inf"`` or ``1e400`` that would read as them, are refused with the field named)."""

    model_config = ConfigDict(
        extra="forbid",
        frozen=True,
        populate_by_name=True,
        allow_inf_nan=False,
        json_schema_extra=_tags_required,
    )


def field_errors(problems: list[tuple[str, str]]) -> PydanticCustomError:
    """A validation error for cross-field problems, each naming the field it is about.

    ``problems`` holds (dotted field path relative to the validated model, reason) pairs; the
    error message joins the reasons, and :func:`moorlab.case.io.format_validation_error` expands
    it into one entry per field.
    """
    return PydanticCustomError(
        FIELD_ERRORS,
        "{summary}",
        {"summary": "; ".join(reason for _, reason in problems), "problems": problems},
    )
