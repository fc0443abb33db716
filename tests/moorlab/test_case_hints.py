"""Validation messages a user can act on: did-you-mean for misspelt keys, unit hints, and a
line too short for its anchor caught in validation with the case's own line name."""

from __future__ import annotations

import math
from pathlib import Path
from typing import Any

import pytest
import yaml
from pydantic import ValidationError

from moorlab.case import Case
from moorlab.case.hints import field_unit, models_at
from moorlab.case.io import format_validation_error
from moorlab.case.mooring import CatalogueMaterial, CustomMaterial, Line

ROOT = Path(__file__).resolve().parents[2]
STATIC = ROOT / "examples" / "fpso_dicas_static.yaml"
TEST342 = ROOT / "examples" / "fpso_dicas_test342.yaml"


def errors(data: dict[str, Any]) -> dict[str, str]:
    with pytest.raises(ValidationError) as info:
        Case.model_validate(data)
    return {e["field"]: e["reason"] for e in format_validation_error(info.value)}


def static() -> dict[str, Any]:
    return yaml.safe_load(STATIC.read_text())  # type: ignore[no-any-return]


def test_misspelt_keys_get_the_nearest_field_names() -> None:
    d = static()
    d["vessel"]["lenght_m"] = d["vessel"].pop("length_m")
    d["mooring"]["lines"][2]["segments"][0]["material"]["diamter_m"] = 0.1
    d["analysis"]["kindd"] = "static"
    got = errors(d)
    assert got["vessel.lenght_m"] == "Extra inputs are not permitted: did you mean `length_m`?"
    assert got["mooring.lines.2.segments.0.material.chain_studless.diamter_m"].endswith(
        "did you mean `diameter_m`?"
    )
    assert got["analysis.static.kindd"].endswith("did you mean `kind`?")


def test_a_key_like_no_field_lists_the_fields_there() -> None:
    d = static()
    d["environment"]["zzz"] = 1
    got = errors(d)["environment.zzz"]
    assert "the fields here are" in got and "`water_depth_m`" in got


def test_models_at_follows_lists_unions_and_tags() -> None:
    loc = ("mooring", "lines", 0, "segments", 0, "material")
    assert set(models_at(Case, loc)) == {CatalogueMaterial, CustomMaterial}
    assert models_at(Case, (*loc, "custom")) == [CustomMaterial]
    assert models_at(Case, ("mooring", "lines", 3)) == [Line]


def test_a_diameter_in_mm_gets_a_unit_hint() -> None:
    d = static()
    d["mooring"]["lines"][0]["segments"][0]["material"]["diameter_m"] = 160
    got = errors(d)["mooring.lines.0.segments.0.material.chain_studless.diameter_m"]
    assert got == (
        "Input should be less than or equal to 0.3: 160 m: did you give mm? the field is in metres"
    )


@pytest.mark.parametrize(
    ("path", "value", "hint"),
    [
        (("environment", "water_depth_m"), 300_000, "300000 m: did you give mm?"),
        (("vessel", "breadth_m"), 44_500, "44500 m: did you give mm?"),
        (("analysis", "duration_s"), 100_000.0, None),  # seconds: no usual other unit
    ],
)
def test_unit_hints_follow_the_name_and_the_bounds(
    path: tuple[str, str], value: float, hint: str | None
) -> None:
    d = yaml.safe_load(TEST342.read_text())
    d[path[0]][path[1]] = value
    got = errors(d)
    (reason,) = [r for f, r in got.items() if f.endswith(path[1])]
    assert (hint in reason) if hint else ("did you give" not in reason)


def test_field_units_from_names() -> None:
    assert field_unit("diameter_m") == "m" and field_unit("pretension_n") == "N"
    assert field_unit("speed_m_s") == "m/s" and field_unit("water_density_kg_m3") == "kg/m3"
    assert field_unit("mz_n_m") == "N m" and field_unit("count") is None
    info = CustomMaterial.model_fields["submerged_weight_n_m"]
    assert field_unit("submerged_weight_n_m", info) == "N/m"


def _short_line_case(length: float) -> tuple[dict[str, Any], float, float]:
    d = static()
    ln = d["mooring"]["lines"][1]
    az = math.radians(ln["anchor"]["azimuth_deg"])
    fx, fy = ln["fairlead"]["x_m"], ln["fairlead"]["y_m"]
    ln["anchor"] = {
        "kind": "position",
        "x_m": fx + 1800 * math.cos(az),
        "y_m": fy + 1800 * math.sin(az),
    }
    ln["segments"][0]["length_m"] = length
    chord = math.hypot(1800.0, 300.0 + ln["fairlead"]["z_m"])
    return d, 1800.0, chord


def test_a_line_too_short_for_its_anchor_is_caught_in_validation() -> None:
    d, span, chord = _short_line_case(1500.0)
    got = errors(d)
    assert list(got) == ["mooring.lines.1.segments"]
    reason = got["mooring.lines.1.segments"]
    name = d["mooring"]["lines"][1]["name"]
    assert reason.startswith(f"line {name}: the line is 1500 m long")
    assert f"{span:.1f} m from the fairlead horizontally" in reason
    assert f"{chord:.1f} m in a straight line" in reason and "more than its MBL" in reason


def test_a_taut_line_that_reaches_within_its_strength_is_accepted() -> None:
    # 119 mm R3 chain: MBL / EA about 1e-2, so a chord 0.1 % longer than the line is a
    # stretch the chain carries below its MBL (a taut line), not an error
    _, _, chord = _short_line_case(1500.0)
    d, _, _ = _short_line_case(chord / 1.001)
    Case.model_validate(d)
