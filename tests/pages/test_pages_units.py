"""The pieces behind the pages: plan geometry, statistics tables, case-file errors, formats,
and the vendored charting library."""

from __future__ import annotations

import importlib.util
import json
import math
from pathlib import Path
from typing import Any

import pytest

from app.pages import view
from app.pages.plan import hull_outline, plan_geometry, to_earth
from app.pages.stats_table import (
    column_unit,
    display_scale,
    rows_to_show,
    seed_choices,
    statistics_tables,
)
from app.pages.upload import CaseFileError, field_tree, parse_case_file, validate_case
from tests.pages.pages_data import single_seed_time_result, small_restoring_case

ROOT = Path(__file__).resolve().parents[2]


def test_to_earth_turns_the_body_frame_by_the_heading() -> None:
    # heading 90 deg: body x (forward) points along earth Y, body y (port) along earth -X
    pose = {"x_m": 10.0, "y_m": 5.0, "heading_deg": 90.0}
    x, y = to_earth(pose, 100.0, 20.0)
    assert math.isclose(x, 10.0 - 20.0, abs_tol=1e-9) and math.isclose(y, 5.0 + 100.0)


def test_hull_outline_spans_the_length_and_breadth() -> None:
    pts = hull_outline(260.0, 44.5)
    xs, ys = [p[0] for p in pts], [p[1] for p in pts]
    assert pts[0] == pts[-1]
    assert min(xs) == -130.0 and math.isclose(max(xs), 130.0, rel_tol=1e-3)
    assert min(ys) == -22.25 and max(ys) == 22.25


def test_plan_geometry_places_fairleads_at_the_equilibrium_pose() -> None:
    case = small_restoring_case()
    summary = {
        "rest": {"x_m": 20.0, "y_m": 0.0, "heading_deg": 0.0},
        "equilibrium": {"x_m": 25.0, "y_m": -3.0, "heading_deg": 2.0},
        "lines": [
            {
                "name": ln["name"],
                "count": ln.get("count", 1),
                "anchor": {"x_m": 1.0 * i, "y_m": 2.0, "z_m": -300},
            }
            for i, ln in enumerate(case["mooring"]["lines"])
        ],
    }
    geo = plan_geometry(case, summary)
    assert geo is not None
    assert [p["label"] for p in geo["poses"]] == ["rest", "equilibrium"]
    first = case["mooring"]["lines"][0]["fairlead"]
    expected = to_earth(summary["equilibrium"], first["x_m"], first["y_m"])
    assert geo["lines"][0]["fairlead"] == list(expected)
    assert geo["lines"][3]["anchor"] == [3.0, 2.0]
    assert geo["poses"][1]["points"]["bow"] == list(to_earth(summary["equilibrium"], 130.0, 0.0))
    assert plan_geometry(case, {"rest": summary["rest"]}) is None


ROWS = [
    {
        "channel": "line.1.tension",
        "unit": "N",
        "seed": 0,
        "mean": 1.0,
        "std": 0.1,
        "min": 0.5,
        "max": 2.0,
        "mpm": 2.1,
        "utilisation": 0.2,
    },
    {
        "channel": "vessel.x",
        "unit": "m",
        "seed": 0,
        "mean": 3.0,
        "std": 0.0,
        "min": 3.0,
        "max": 3.0,
        "mpm": 3.3,
    },
    {
        "channel": "line.1.tension",
        "unit": "N",
        "seed": "all",
        "mean": 1.0,
        "std": 0.1,
        "min": 0.5,
        "max": 2.0,
        "mpm": 2.1,
        "utilisation": 0.2,
    },
]


def test_statistics_tables_group_by_unit_with_units_on_every_column() -> None:
    tables = statistics_tables(ROWS, {"vessel.x": "X of the reference point"})
    assert [t["unit"] for t in tables] == ["N", "m"]
    forces, lengths = tables
    assert [(c["key"], c["unit"]) for c in forces["columns"]] == [
        ("mean", "N"),
        ("std", "N"),
        ("min", "N"),
        ("max", "N"),
        ("mpm", "N"),
        ("utilisation", "-"),
    ]
    assert [c["key"] for c in lengths["columns"]] == ["mean", "std", "min", "max", "mpm"]
    # one seed: the tension shows its aggregate row only; vessel.x, without one, its seed row
    assert not forces["show_seed"] and [r["seed"] for r in forces["rows"]] == ["all"]
    assert [r["seed"] for r in lengths["rows"]] == [0]
    assert lengths["rows"][0]["description"] == "X of the reference point"
    assert lengths["rows"][0]["cells"][0] == {"key": "mean", "value": 3.0, "text": "3"}


def test_column_units_of_further_statistics() -> None:
    assert column_unit("mpm", "N") == "N"
    assert column_unit("utilisation", "N") == "-"
    assert column_unit("tz_s", "N") == "s"


def test_column_units_of_the_time_domain_columns() -> None:
    for key in ("safety_factor", "utilisation_dnv_uls_cc1", "n_cycles", "kurtosis"):
        assert column_unit(key, "N") == "-", key
    assert column_unit("mbl", "N") == "N" and column_unit("mean_of_maxima", "deg") == "deg"


def test_engineering_prefixes_keep_forces_and_moments_below_ten_thousand() -> None:
    assert display_scale("N", 999.0) == (1.0, "N")
    assert display_scale("N", 2.74e6) == (1e-3, "kN")
    assert display_scale("N", 9.99e6) == (1e-3, "kN")
    assert display_scale("N", 1.2e7) == (1e-6, "MN")
    assert display_scale("N m", 5e6) == (1e-3, "kN m")
    assert display_scale("N m", 3e8) == (1e-6, "MN m")
    for unit in ("m", "deg", "s", "-"):
        assert display_scale(unit, 5e6) == (1.0, unit)


def test_four_significant_figures() -> None:
    assert view.fmt_sig(2742.9887) == "2743"
    assert view.fmt_sig(146.65167) == "146.7"
    assert view.fmt_sig(0.49252778) == "0.4925"
    assert view.fmt_sig(-0.0273747) == "-0.02737"
    assert view.fmt_sig(20.0) == "20"
    assert view.fmt_sig(10888.0) == "10\u202f888"  # integers from 10^4 on, grouped
    assert view.fmt_sig(9999.6) == "10\u202f000"
    assert view.fmt_sig(7.19e-5) == "7.19e-05"
    assert view.fmt_sig(0.0) == "0" and view.fmt_sig(None) == "–"
    assert view.fmt_sig(float("inf")) == "–"


def test_a_single_seed_time_domain_table_in_engineering_units() -> None:
    """The time-domain analysis' own rows (statistics, MPM, design check), one seed."""
    rows = single_seed_time_result({"mooring": {"lines": []}}).statistics
    assert {r["seed"] for r in rows} == {0, "all"}
    shown = rows_to_show(rows)
    assert [r["seed"] for r in shown] == ["all"] * 4  # each channel once: its aggregate row
    assert seed_choices(rows) == []
    tables = {t["unit"]: t for t in statistics_tables(rows)}
    assert set(tables) == {"m", "deg", "N"}
    forces = tables["N"]
    assert forces["unit_shown"] == "kN" and not forces["show_seed"]
    units = {c["key"]: c["unit"] for c in forces["columns"]}
    assert units["mean"] == units["mpm"] == units["mbl"] == "kN"  # the MBL follows the channel
    assert units["tz_s"] == "s" and units["safety_factor"] == "-" and units["n_cycles"] == "-"
    assert units["mpm_method"] is None and units["design_factors_verified"] is None
    line1 = next(r for r in forces["rows"] if r["channel"] == "line.1.tension")
    cells = {c["key"]: c for c in line1["cells"]}
    exact = next(r for r in rows if r["channel"] == "line.1.tension" and r["seed"] == "all")
    for key in ("mean", "std", "max", "mpm"):
        assert cells[key]["value"] == exact[key]  # the SI value, for sorting and the API
        text = cells[key]["text"]
        assert float(text) == float(f"{exact[key] / 1e3:.4g}"), (key, text)
        assert len(text.replace("-", "").replace(".", "").lstrip("0")) <= 4, text
    assert cells["mbl"]["text"] == "10\u202f888"
    assert cells["n_cycles"]["text"] == str(int(exact["n_cycles"]))
    assert cells["design_factors_verified"]["text"] == "no"
    assert cells["mpm_method"]["text"] == "rayleigh"
    yaw = tables["deg"]["rows"][0]["cells"][0]
    assert yaw["text"] == f"{exact_of(rows, 'vessel.yaw', 'mean'):.4g}"


def exact_of(rows: list[dict[str, Any]], channel: str, key: str) -> float:
    return float(next(r[key] for r in rows if r["channel"] == channel and r["seed"] == "all"))


def test_several_seeds_keep_every_row_and_the_filter() -> None:
    rows = [
        {"channel": "a", "unit": "N", "seed": s, "mean": 1.5e6, "std": 0.0, "min": 1.0, "max": 2.0}
        for s in (0, 1, "all")
    ]
    assert rows_to_show(rows) == rows
    assert seed_choices(rows) == ["0", "1", "all"]
    (table,) = statistics_tables(rows)
    assert table["show_seed"] and len(table["rows"]) == 3
    assert table["rows"][0]["cells"][0]["text"] == "1500"  # kN
    intervals = statistics_tables([{**rows[2], "mpm": 2.2e6, "mpm_ci90": [2.0e6, 2.5e6]}])
    ci = next(c for c in intervals[0]["rows"][0]["cells"] if c["key"] == "mpm_ci90")
    assert ci["text"] == "2000 – 2500"


def test_field_tree_hangs_each_error_on_its_field_or_nearest_parent() -> None:
    data = {"vessel": {"length_m": -5}, "mooring": {"lines": [{"name": "a", "segments": []}]}}
    errors = [
        {"field": "vessel.length_m", "reason": "must be positive"},
        {"field": "environment", "reason": "Field required"},
        {"field": "mooring.lines.0.segments", "reason": "at least one segment"},
        {"field": "vessel.breadth_m", "reason": "Field required"},
    ]
    root = field_tree(data, errors)
    assert root.count_errors() == 4
    by_path = {n.path: n for n in _walk(root)}
    assert [e["reason"] for e in by_path["vessel.length_m"].errors] == ["must be positive"]
    assert [e["field"] for e in by_path["vessel"].errors] == ["vessel.breadth_m"]
    assert [e["field"] for e in root.errors] == ["environment"]
    assert by_path["mooring.lines.0"].key == "[0] a"
    assert by_path["mooring.lines.0.segments"].has_errors and not by_path["mooring"].errors


def _walk(node):  # type: ignore[no-untyped-def]
    yield node
    for c in node.children:
        yield from _walk(c)


def test_case_files_are_parsed_safely() -> None:
    assert parse_case_file('{"a": 1}', "x.json") == {"a": 1}
    assert parse_case_file("a: 1\n", "x.yaml") == {"a": 1}
    for text, name, match in (
        ("", "x.yaml", "empty"),
        ("- 1\n", "x.yaml", "mapping"),
        ("a: &x [1]\nb: *x\n", "x.yaml", "aliases"),
        ("{", "x.json", "not valid JSON"),
    ):
        with pytest.raises(CaseFileError, match=match):
            parse_case_file(text, name)


def test_validate_case_reports_errors_as_the_api_does() -> None:
    case = small_restoring_case()
    case["mooring"]["lines"][2]["segments"][0]["length_m"] = 250.0
    valid, errors = validate_case(case)
    assert valid is None
    assert errors[0]["field"] == "mooring.lines.2.segments" and "shorter" in errors[0]["reason"]
    ok, none = validate_case(small_restoring_case())
    assert ok is not None and none == []


def test_number_and_duration_formats() -> None:
    assert view.fmt_number(2427158.6) == "2\u202f427\u202f159"
    assert view.fmt_number(21.065398) == "21.0654"
    assert view.fmt_number(None) == "–" and view.fmt_number(float("nan")) == "–"
    assert view.fmt_number(0.0) == "0"
    assert view.quantity(7.19e-14, "m", 2) == "0.00\u00a0m"
    assert view.quantity(-1e-15, "deg", 3) == "0.000\u00a0deg"
    assert view.fmt_duration(0.44) == "0.4 s" and view.fmt_duration(245) == "4 min 05 s"
    assert view.fmt_duration(7380) == "2 h 03 min"
    assert "Correct the case" in view.explain_error("input", "bad")["advice"]


def test_vendored_uplot_matches_the_pin() -> None:
    spec = importlib.util.spec_from_file_location("vendor_js", ROOT / "tools" / "vendor_js.py")
    assert spec is not None and spec.loader is not None
    tool = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(tool)
    assert tool.check() == []
    pin = json.loads((ROOT / "package.json").read_text())["dependencies"]["uplot"]
    banner = (ROOT / "app/static/vendor/uplot/uPlot.iife.min.js").read_text()[:80]
    assert f"(v{pin})" in banner
