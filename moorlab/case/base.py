"""Shared pydantic configuration for the case model."""

from __future__ import annotations

from pydantic import BaseModel, ConfigDict
from pydantic_core import PydanticCustomError

#: pydantic error type of cross-field problems; its context lists (field path, reason) pairs.
FIELD_ERRORS = "case_field_errors"


class CaseModel(BaseModel):
    """Base of every case-file model: unknown keys are errors, models are immutable, and every
    float is finite (``allow_inf_nan=False``: NaN, infinity, and strings or numbers such as
    ``"inf"`` or ``1e400`` that would read as them, are refused with the field named)."""

    model_config = ConfigDict(
        extra="forbid", frozen=True, populate_by_name=True, allow_inf_nan=False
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
