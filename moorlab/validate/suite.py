"""The suite format: cases with expected results, validated like any case.

A suite file is YAML::

    suite: closed-forms
    description: what the suite checks
    enabled: true                # false (with a reason) reports every case as skipped
    cases:
      - name: spread4-inextensible
        case: cases/spread4_inextensible.yaml    # relative to this file, or an inline mapping
        timeout_s: 120
        expect:
          - channel: line.1.tension              # a statistics channel ...
            statistic: mean                      # mean (default), std, min, max, ...
            value: 1.29772e6                     # a reference with abs and/or rel tolerance
            rel: 1.0e-5
            source: closed form, see the note
          - summary: stiffness_at_rest.matrix.0.0   # ... or a dotted path into the summary
            range: [70000, 80000]                # or a range [lo, hi]
        baseline:                                # regression values kept in another file,
          file: baselines/fpso_static.yaml       # written by --update-baselines
          rel: 1.0e-6

A directory suite is every ``*.yaml``/``*.yml`` file directly inside it (cases and baselines live
in sub-directories). Paths inside a suite are relative to the suite file.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Literal

import yaml
from pydantic import BaseModel, ConfigDict, Field, ValidationError, model_validator

from moorlab.case import Case
from moorlab.case.io import CaseFileError, format_validation_error, read_case_file


class SuiteModel(BaseModel):
    model_config = ConfigDict(extra="forbid", frozen=True, populate_by_name=True)


class Expectation(SuiteModel):
    """One expected result: a channel statistic or a summary field, against a reference."""

    channel: str | None = Field(None, description="Statistics channel, e.g. line.1.tension")
    statistic: str = Field("mean", description="Statistic of the channel: mean, std, min, max")
    seed: int | Literal["all"] = Field("all", description="Seed row ('all': over all seeds)")
    summary: str | None = Field(
        None, description="Dotted path into the result summary, e.g. rest.x_m (lists by index)"
    )
    value: float | None = Field(None, description="Reference value, in the quantity's unit")
    abs_tol: float | None = Field(None, alias="abs", ge=0, description="Absolute tolerance")
    rel_tol: float | None = Field(
        None, alias="rel", ge=0, description="Relative tolerance (of |value|)"
    )
    range_: tuple[float, float] | None = Field(
        None, alias="range", description="Accepted interval [lo, hi] instead of a value"
    )
    unit: str | None = Field(None, description="Unit of the quantity (for the report)")
    source: str = Field("", description="Where the reference comes from")
    note: str = Field("", description="Derivation, reason for the tolerance, ...")

    @model_validator(mode="after")
    def _check(self) -> Expectation:
        if (self.channel is None) == (self.summary is None):
            raise ValueError("give exactly one of channel (a statistics channel) or summary")
        if self.summary is not None and (self.statistic != "mean" or self.seed != "all"):
            raise ValueError("statistic and seed apply to channel expectations only")
        if self.range_ is not None:
            if self.value is not None or self.abs_tol is not None or self.rel_tol is not None:
                raise ValueError("give either range [lo, hi] or value with abs/rel, not both")
            lo, hi = self.range_
            if not (math.isfinite(lo) and math.isfinite(hi)) or lo > hi:
                raise ValueError(f"range [{lo:g}, {hi:g}] must be finite with lo <= hi")
        elif self.value is None:
            raise ValueError("give a reference value (with abs and/or rel) or a range [lo, hi]")
        elif self.abs_tol is None and self.rel_tol is None:
            raise ValueError(f"value {self.value:g} needs a tolerance: abs, rel or both")
        elif not math.isfinite(self.value):
            raise ValueError("value must be finite")
        return self

    @property
    def label(self) -> str:
        """What is compared, e.g. ``line.1.tension mean`` or ``summary rest.x_m``."""
        if self.channel is not None:
            seed = "" if self.seed == "all" else f" seed {self.seed}"
            return f"{self.channel} {self.statistic}{seed}"
        return f"summary {self.summary}"


class BaselineSpec(SuiteModel):
    """Regression expectations kept in a generated file (``--update-baselines`` writes it)."""

    file: str = Field(description="Baseline file, relative to the suite file")
    rel: float = Field(1e-6, gt=0, description="Relative tolerance of every baseline value")
    channels: list[str] = Field(default_factory=lambda: ["*"], description="Channel globs")
    statistics: list[str] = Field(default_factory=lambda: ["mean"], min_length=1)
    summary: list[str] = Field(
        default_factory=list, description="Globs on dotted summary paths, e.g. rest.*"
    )


class SuiteCase(SuiteModel):
    """A case of the suite and what its result must be."""

    name: str = Field(min_length=1, max_length=120)
    case: str | dict[str, Any] = Field(description="Case file (relative path) or inline case")
    enabled: bool = True
    reason: str = Field("", description="Why the case is disabled")
    timeout_s: float | None = Field(None, gt=0, description="Give up on the job after this, s")
    expect: list[Expectation] = Field(default_factory=list)
    baseline: BaselineSpec | None = None

    @model_validator(mode="after")
    def _check(self) -> SuiteCase:
        if not self.expect and self.baseline is None:
            raise ValueError(f"case {self.name}: nothing to check (give expect or baseline)")
        if not self.enabled and not self.reason:
            raise ValueError(f"case {self.name}: a disabled case needs a reason")
        return self


class Suite(SuiteModel):
    """A suite file."""

    suite: str = Field(min_length=1, max_length=120, description="Suite name")
    description: str = ""
    source: str = ""
    enabled: bool = True
    reason: str = Field("", description="Why the suite is disabled")
    cases: list[SuiteCase] = Field(min_length=1)

    @model_validator(mode="after")
    def _check(self) -> Suite:
        if not self.enabled and not self.reason:
            raise ValueError("a disabled suite needs a reason")
        names = [c.name for c in self.cases]
        dupes = sorted({n for n in names if names.count(n) > 1})
        if dupes:
            raise ValueError(f"case names must be unique in a suite; repeated: {', '.join(dupes)}")
        return self


class BaselineFile(SuiteModel):
    """A generated baseline file."""

    generated_by: str = ""
    case: str = ""
    expect: list[Expectation] = Field(default_factory=list)


class SuiteError(Exception):
    """A suite is invalid; ``problems`` lists ``(where, reason)`` pairs, one per bad field."""

    def __init__(self, problems: list[tuple[str, str]]):
        super().__init__("; ".join(f"{w}: {r}" for w, r in problems))
        self.problems = problems


@dataclass
class LoadedCase:
    """A suite case ready to run: its validated case (None when skipped) and expectations."""

    suite: str
    spec: SuiteCase
    case_data: dict[str, Any] | None
    case: Case | None
    expectations: list[Expectation]
    skip_reason: str | None = None
    baseline_path: Path | None = None

    @property
    def name(self) -> str:
        return self.spec.name


@dataclass
class LoadedSuite:
    path: Path
    suite: Suite
    cases: list[LoadedCase] = field(default_factory=list)


def suite_files(path: Path) -> list[Path]:
    """The suite files of a path: the file itself, or the YAML files directly in a directory."""
    if path.is_dir():
        files = sorted(p for p in path.iterdir() if p.suffix.lower() in (".yaml", ".yml"))
        if not files:
            raise SuiteError([(str(path), "no suite files (*.yaml, *.yml) in this directory")])
        return files
    if not path.exists():
        raise SuiteError([(str(path), "no such file or directory")])
    return [path]


def _read_yaml(path: Path) -> Any:
    try:
        return yaml.safe_load(path.read_text(encoding="utf-8"))
    except OSError as exc:
        raise SuiteError([(str(path), f"cannot read: {exc.strerror}")]) from exc
    except (yaml.YAMLError, UnicodeDecodeError) as exc:
        raise SuiteError([(str(path), f"not valid YAML: {exc}")]) from exc


def _pydantic_problems(where: str, exc: ValidationError) -> list[tuple[str, str]]:
    return [(f"{where}: {e['field']}", e["reason"]) for e in format_validation_error(exc)]


def _load_case(
    base: Path, where: str, ref: str | dict[str, Any], problems: list[tuple[str, str]]
) -> tuple[dict[str, Any] | None, Case | None]:
    if isinstance(ref, dict):
        data: Any = ref
        where = f"{where}.case (inline)"
    else:
        path = base / ref
        where = f"{where}.case ({path})"
        try:
            data = read_case_file(path)
        except CaseFileError as exc:
            problems.append((where, str(exc)))
            return None, None
    if not isinstance(data, dict):
        problems.append((where, "a case must be a mapping (keys such as vessel, mooring, ...)"))
        return None, None
    try:
        return data, Case.model_validate(data)
    except ValidationError as exc:
        problems += _pydantic_problems(where, exc)
        return None, None


def load_baseline(path: Path) -> BaselineFile:
    data = _read_yaml(path)
    try:
        return BaselineFile.model_validate(data if data is not None else {})
    except ValidationError as exc:
        raise SuiteError(_pydantic_problems(str(path), exc)) from exc


def load_suite_file(path: Path, *, need_baselines: bool = True) -> LoadedSuite:
    """Read and validate one suite file with its cases and baselines; raises SuiteError."""
    data = _read_yaml(path)
    try:
        suite = Suite.model_validate(data)
    except ValidationError as exc:
        raise SuiteError(_pydantic_problems(str(path), exc)) from exc
    problems: list[tuple[str, str]] = []
    loaded = LoadedSuite(path=path, suite=suite)
    for i, spec in enumerate(suite.cases):
        where = f"{path}: cases.{i}"
        skip = None
        if not suite.enabled:
            skip = f"suite disabled: {suite.reason.strip()}"
        elif not spec.enabled:
            skip = f"case disabled: {spec.reason.strip()}"
        case_data, case = (None, None)
        if skip is None:
            case_data, case = _load_case(path.parent, where, spec.case, problems)
        expectations = list(spec.expect)
        baseline_path = None
        if spec.baseline is not None:
            baseline_path = path.parent / spec.baseline.file
            if baseline_path.exists():
                try:
                    expectations += load_baseline(baseline_path).expect
                except SuiteError as exc:
                    problems += exc.problems
            elif need_baselines and skip is None:
                problems.append(
                    (
                        f"{where}.baseline.file",
                        f"{baseline_path} does not exist; create it with --update-baselines",
                    )
                )
        loaded.cases.append(
            LoadedCase(
                suite=suite.suite,
                spec=spec,
                case_data=case_data,
                case=case,
                expectations=expectations,
                skip_reason=skip,
                baseline_path=baseline_path,
            )
        )
    if problems:
        raise SuiteError(problems)
    return loaded


def load_suites(path: str | Path, *, need_baselines: bool = True) -> list[LoadedSuite]:
    """Every suite of a file or directory; raises SuiteError listing the problems of all."""
    problems: list[tuple[str, str]] = []
    out = []
    for f in suite_files(Path(path)):
        try:
            out.append(load_suite_file(f, need_baselines=need_baselines))
        except SuiteError as exc:
            problems += exc.problems
    if problems:
        raise SuiteError(problems)
    return out
