"""Cross-field checks of a case that concern its environment and its analysis.

Each check returns ``(field path, reason)`` pairs; :class:`moorlab.case.Case` raises them all
at once. Kept apart from the model so that ``case.py`` stays about geometry.
"""

from __future__ import annotations

import fnmatch
from typing import TYPE_CHECKING

from engine.channels import time_domain_channel_names as engine_channel_names
from moorlab.case.analysis import MAX_STORED_VALUES, TimeDomainAnalysis
from moorlab.hydro_data import database_info

if TYPE_CHECKING:  # pragma: no cover
    from moorlab.case.case import Case

Problems = list[tuple[str, str]]
#: Relative mismatch allowed between a database's site constants and the environment's.
SITE_RTOL = {"rho": 5e-3, "g": 5e-3, "depth": 1e-2}


def time_domain_channel_names(case: Case) -> list[str]:
    """Every channel a time-domain run of ``case`` can produce (an upper bound of its outputs),
    from the engine's registry (:mod:`engine.solver.channels`); used for the size limit."""
    return engine_channel_names(
        [p.name for p in case.vessel.reported_points],
        [ln.name for ln in case.mooring.lines],
        waves=case.environment.waves is not None,
    )


def environment_models(case: Case) -> Problems:
    """Wind needs a wind-load model, current a current-load model, waves a database."""
    env, v = case.environment, case.vessel
    problems: Problems = []
    kind = case.analysis.kind
    if kind == "restoring":
        return problems
    if env.wind is not None and v.wind_loads is None and kind != "decay":
        problems.append(
            (
                "vessel.wind_loads",
                "environment.wind is given but vessel.wind_loads is not: give an Isherwood or "
                "table wind-load model of the hull",
            )
        )
    if env.current is not None and v.current_loads is None:
        problems.append(
            (
                "vessel.current_loads",
                "environment.current is given but vessel.current_loads is not: give a Leite or "
                "table current-load model of the hull",
            )
        )
    if env.waves is not None and v.hydrodynamics is None and kind in ("static", "time_domain"):
        problems.append(
            (
                "vessel.hydrodynamics",
                "environment.waves needs vessel.hydrodynamics (a bundled database with drift "
                "coefficients and RAOs) for the wave loads",
            )
        )
    if v.hydrodynamics is not None:
        problems += _site_matches(case)
    return problems


def _site_matches(case: Case) -> Problems:
    env = case.environment
    assert case.vessel.hydrodynamics is not None
    info = database_info(case.vessel.hydrodynamics.database)
    out: Problems = []
    for key, mine, theirs, field, unit in (
        ("rho", env.water_density_kg_m3, info.rho_kg_m3, "water_density_kg_m3", "kg/m3"),
        ("g", env.gravity_m_s2, info.g_m_s2, "gravity_m_s2", "m/s2"),
        ("depth", env.water_depth_m, info.depth_m, "water_depth_m", "m"),
    ):
        if abs(mine - theirs) > SITE_RTOL[key] * abs(theirs):
            out.append(
                (
                    f"environment.{field}",
                    f"environment.{field} {mine:g} {unit} does not match the {theirs:g} {unit} "
                    f"the hydrodynamic database {info.name} was computed for",
                )
            )
    return out


def analysis_needs(case: Case) -> Problems:
    """What the decay and time-domain analyses need from the rest of the case."""
    a, env = case.analysis, case.environment
    problems: Problems = []
    if a.kind in ("decay", "time_domain") and case.outputs.sample_interval_s is not None:
        problems.append(
            (
                "outputs.sample_interval_s",
                f"a {a.kind} analysis sets its output spacing in analysis.output_interval_s; "
                "remove outputs.sample_interval_s",
            )
        )
    if a.kind == "decay":
        if a.include_current and env.current is None:
            problems.append(
                ("analysis.include_current", "include_current is set but there is no current")
            )
        if a.include_wind and env.wind is None:
            problems.append(("analysis.include_wind", "include_wind is set but there is no wind"))
        if a.include_wind and case.vessel.wind_loads is None:
            problems.append(("vessel.wind_loads", "include_wind needs vessel.wind_loads"))
        return problems
    if not isinstance(a, TimeDomainAnalysis):
        return problems
    if env.waves is None and env.wind is None and env.current is None:
        problems.append(
            (
                "environment",
                "a time-domain analysis needs waves, wind or current: the environment has none "
                "(use a decay analysis for a release in still water)",
            )
        )
    if env.waves is None and a.slow_drift == "newman":
        problems.append(
            (
                "analysis.slow_drift",
                "slow_drift newman needs waves: environment.waves is not given",
            )
        )
    patterns = case.outputs.channels
    n_ch = sum(
        1
        for n in time_domain_channel_names(case)
        if any(fnmatch.fnmatchcase(n, p) for p in patterns)
    )
    if n_ch == 0:
        problems.append(("outputs.channels", f"no time-domain channel matches {patterns}"))
    n_values = len(a.seeds) * a.n_samples * n_ch
    if n_values > MAX_STORED_VALUES:
        problems.append(
            (
                "analysis",
                f"{len(a.seeds)} seeds x {a.n_samples:,} samples x {n_ch} channels = "
                f"{n_values:,} values exceeds the {MAX_STORED_VALUES:,} limit: fewer seeds or "
                "channels (outputs.channels), a shorter duration or a longer output_interval_s",
            )
        )
    return problems
