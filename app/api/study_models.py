"""Request and response models of studies (Create in, Public out), as in app.api.models."""

from __future__ import annotations

from datetime import datetime
from typing import Any

from pydantic import BaseModel, ConfigDict, Field, model_validator

from app.api.models import JobPublic, exactly_one_case, one_of_case_schema
from moorlab.case import Case
from moorlab.states import JobState


class StudyCreate(BaseModel):
    """A study submission: a case with a ``study`` section inline, or the id of a stored one."""

    model_config = ConfigDict(extra="forbid", json_schema_extra=one_of_case_schema)

    case: Case | None = Field(
        None, description="The case with its study section (stored as a new case)"
    )
    case_id: str | None = Field(
        None,
        min_length=1,
        max_length=64,
        pattern=r"^[A-Za-z0-9_-]+$",
        description="A stored case with a study section",
    )

    @model_validator(mode="before")
    @classmethod
    def _exactly_one(cls, data: Any) -> Any:
        return exactly_one_case(data)


class StudyVariantPublic(BaseModel):
    """One variant of a study and its job."""

    name: str
    base: bool = Field(description="True for the base variant (the case without overrides)")
    overrides: dict[str, Any] = Field(description="Dotted path into the case -> value")
    case_id: str = Field(description="The variant's expanded case (what its job runs)")
    job: JobPublic


class StudyPublic(BaseModel):
    """A study: its variants' jobs, an overall state and progress, and where to read more."""

    id: str
    name: str
    case_id: str = Field(description="The case as submitted, with its study section")
    base: str = Field(description="Name of the base variant")
    state: JobState = Field(
        description="succeeded when every job succeeded; failed when any failed; cancelled "
        "when any was cancelled and none is running; else running once a job has started, or "
        "queued"
    )
    progress: float = Field(ge=0, le=1, description="Mean of the jobs' progress, 0..1")
    created_at: datetime
    variants: list[StudyVariantPublic] = Field(description="In order, the base first")
    links: dict[str, str] = Field(description="self, case, cancel and comparison")


class StudyList(BaseModel):
    """A page of studies, newest first."""

    items: list[StudyPublic]
    total: int = Field(description="Studies of the caller")
    limit: int
    offset: int
    next: str | None = Field(description="URL of the next page, or null on the last")


class ComparisonRowPublic(BaseModel):
    """One channel: each variant's value and each non-base variant's % difference."""

    channel: str
    unit: str
    values: dict[str, float | None] = Field(description="Variant -> value (null: missing)")
    difference_pct: dict[str, float | None] = Field(
        description="Variant -> 100 (value - base) / |base| (null when the base is 0)"
    )


class StudyComparison(BaseModel):
    """A statistic (aggregated over seeds) per channel, the variants side by side."""

    study_id: str
    statistic: str
    base: str
    variants: list[str] = Field(description="Column order, the base first")
    rows: list[ComparisonRowPublic]
    links: dict[str, str]
