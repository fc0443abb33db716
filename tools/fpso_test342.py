#!/usr/bin/env python3
"""MARINTEK model test 342 of the DICAS FPSO: run examples/fpso_dicas_test342.yaml and compare.

Prints the comparison with the model test (Brinati et al. 1997, Table 6, via
``../shared/cases/fpso_dicas.json``): mean and standard deviation of the bow offset from rest,
the heading and the nine line tensions (line totals, count x the per-leg channel; every line of
the case is one chain, count 1: a D line is one 119 mm chain with the published pretension),
with the error of each and the issue's targets; then the variants (wave drift damping and line
damping on/off) side by side (``engine.post.compare_variants``), and the wave-frequency share of
each tension's standard deviation.

    python tools/fpso_test342.py                 # the case as it is: 5 seeds x 3 h
    python tools/fpso_test342.py --variants      # plus the three variants
    python tools/fpso_test342.py --duration 600 --seeds 1 2   # a short check
    python tools/fpso_test342.py --sensitivity   # the tension-implied bow offset vs mooring data
    python tools/fpso_test342.py --json out.json

Nothing is fitted to the test: the case's inputs are chosen once (see its assumptions).
"""

from __future__ import annotations

import argparse
import json
import sys
import time
from pathlib import Path
from typing import Any

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
CASE = ROOT / "examples" / "fpso_dicas_test342.yaml"

#: Model test 342 (Brinati et al. 1997, Table 6; ../shared/cases/fpso_dicas.json, results_test_342.
#: model_test): bow offset m, yaw deg, line totals kN.
MODEL_TEST: dict[str, Any] = {
    "mean": {
        "bow_offset_m": 42.2,
        "yaw_deg": -27.8,
        "tension_kN": [4264, 3903, 1888, 3351, 1673, 2429, 725, 1464, 1730],
    },
    "std": {
        "bow_offset_m": 4.13,
        "yaw_deg": 1.04,
        "tension_kN": [946, 984, 612, 590, 312, 323, 45, 88, 116],
    },
}
#: The paper's own simulation with corrected coefficients, for context (same source).
PAPER_SIMULATION: dict[str, Any] = {
    "mean": {
        "bow_offset_m": 40.15,
        "yaw_deg": -28.5,
        "tension_kN": [4311, 3932, 1987, 3213, 1579, 2150, 717, 1539, 1711],
    },
    "std": {
        "bow_offset_m": 4.54,
        "yaw_deg": 0.83,
        "tension_kN": [312, 382, 211, 424, 188, 180, 48, 100, 180],
    },
}
VARIANTS: dict[str, dict[str, bool]] = {
    "base": {"wave_drift_damping": True, "line_damping": True},
    "no_wave_drift_damping": {"wave_drift_damping": False, "line_damping": True},
    "no_line_damping": {"wave_drift_damping": True, "line_damping": False},
    "neither": {"wave_drift_damping": False, "line_damping": False},
}


def load(duration_s: float | None, seeds: list[int] | None, **switches: bool):  # type: ignore[no-untyped-def]
    """The validated case, optionally shortened and with physics switches."""
    import yaml

    from moorlab.case import Case

    data = yaml.safe_load(CASE.read_text())
    if duration_s is not None:
        data["analysis"]["duration_s"] = duration_s
    if seeds is not None:
        data["analysis"]["seeds"] = seeds
    data["analysis"].update(switches)
    data["outputs"]["channels"] = ["point.bow.offset", "vessel.heading", "line.*.tension*"]
    return Case.model_validate(data)


def simulated(case, result) -> dict[str, Any]:  # type: ignore[no-untyped-def]
    """The compared quantities of a run, pooled over its seeds (line totals in kN)."""
    stats = {(r["channel"], r["seed"]): r for r in result.statistics}

    def get(ch: str, what: str) -> float:
        return float(stats[(ch, "all")][what])

    counts = [ln.count for ln in case.mooring.lines]
    names = [ln.name for ln in case.mooring.lines]
    out: dict[str, Any] = {}
    for what in ("mean", "std"):
        out[what] = {
            "bow_offset_m": get("point.bow.offset", what),
            "yaw_deg": get("vessel.heading", what),
            "tension_kN": [
                c * get(f"line.{n}.tension", what) / 1e3 for n, c in zip(names, counts, strict=True)
            ],
        }
    out["std_lf_kN"] = [
        c * get(f"line.{n}.tension.lf", "std") / 1e3 for n, c in zip(names, counts, strict=True)
    ]
    out["std_wf_kN"] = [
        c * get(f"line.{n}.tension.wf", "std") / 1e3 for n, c in zip(names, counts, strict=True)
    ]
    return out


def errors(sim: dict[str, Any], ref: dict[str, Any] = MODEL_TEST) -> dict[str, Any]:
    """Relative errors (sim - test)/test, the yaw mean error in degrees, and the targets."""

    def rel(a: float, b: float) -> float:
        return (a - b) / abs(b)

    e: dict[str, Any] = {}
    for what in ("mean", "std"):
        e[what] = {
            "bow_offset": rel(sim[what]["bow_offset_m"], ref[what]["bow_offset_m"]),
            "yaw": rel(sim[what]["yaw_deg"], ref[what]["yaw_deg"]),
            "tension": [
                rel(a, b)
                for a, b in zip(sim[what]["tension_kN"], ref[what]["tension_kN"], strict=True)
            ],
        }
    e["mean"]["yaw_deg_error"] = sim["mean"]["yaw_deg"] - ref["mean"]["yaw_deg"]
    mean_t = float(np.mean(np.abs(e["mean"]["tension"])))
    std_t = float(np.mean(np.abs(e["std"]["tension"])))
    e["targets"] = {
        "mean bow offset within 15 %": abs(e["mean"]["bow_offset"]) <= 0.15,
        "mean yaw within 3 deg": abs(e["mean"]["yaw_deg_error"]) <= 3.0,
        "mean tensions within 15 % on average": mean_t <= 0.15,
        "tension std within 40 % on average": std_t <= 0.40,
        "tension std within 40 % each": all(abs(x) <= 0.40 for x in e["std"]["tension"]),
    }
    e["mean_abs_tension_mean_error"] = mean_t
    e["mean_abs_tension_std_error"] = std_t
    return e


def table(sim: dict[str, Any], err: dict[str, Any]) -> str:
    """The comparison as a plain-text table."""
    rows = [("bow offset [m]", "bow_offset_m", "bow_offset", None)]
    rows.append(("yaw [deg]", "yaw_deg", "yaw", None))
    rows += [(f"line {k + 1} [kN]", "tension_kN", "tension", k) for k in range(9)]
    head = (
        f"{'quantity':<16}{'test mean':>10}{'sim mean':>10}{'err':>8}"
        f"{'test std':>10}{'sim std':>10}{'err':>8}{'paper std':>10}{'WF share':>9}"
    )
    lines = [head, "-" * len(head)]
    for label, key, ekey, k in rows:

        def pick(d: dict[str, Any], what: str, key: str = key, k: int | None = k) -> float:
            v = d[what][key]
            return float(v if k is None else v[k])

        def pick_e(what: str, ekey: str = ekey, k: int | None = k) -> float:
            v = err[what][ekey]
            return float(v if k is None else v[k])

        m_err = (
            f"{err['mean']['yaw_deg_error']:+.1f}d"
            if key == "yaw_deg"
            else f"{100 * pick_e('mean'):+.0f}%"
        )
        share = ""
        if k is not None:
            lf, wf = sim["std_lf_kN"][k], sim["std_wf_kN"][k]
            share = f"{100 * wf**2 / (lf**2 + wf**2):.0f}%" if lf + wf > 0 else ""
        lines.append(
            f"{label:<16}{pick(MODEL_TEST, 'mean'):>10.1f}{pick(sim, 'mean'):>10.1f}{m_err:>8}"
            f"{pick(MODEL_TEST, 'std'):>10.2f}{pick(sim, 'std'):>10.2f}"
            f"{100 * pick_e('std'):>+7.0f}%{pick(PAPER_SIMULATION, 'std'):>10.2f}{share:>9}"
        )
    lines.append("")
    lines.append(
        f"mean |error| of the mean tensions {100 * err['mean_abs_tension_mean_error']:.0f} %, "
        f"of the tension std {100 * err['mean_abs_tension_std_error']:.0f} %"
    )
    for name, ok in err["targets"].items():
        lines.append(f"  target {name}: {'met' if ok else 'NOT met'}")
    lines.append(
        "WF share: wave-frequency part of the tension variance, std(wf)^2/(std(lf)^2+std(wf)^2)"
    )
    return "\n".join(lines)


def variant_table(runs: dict[str, dict[str, Any]]) -> str:
    """Variants side by side with % differences from the base (engine.post.compare_variants)."""
    from engine.post.compare import compare_variants

    quantities = {}
    for name, sim in runs.items():
        q = {
            "bow offset mean [m]": sim["mean"]["bow_offset_m"],
            "bow offset std [m]": sim["std"]["bow_offset_m"],
            "yaw mean [deg]": sim["mean"]["yaw_deg"],
            "yaw std [deg]": sim["std"]["yaw_deg"],
        }
        for k in range(9):
            q[f"line {k + 1} mean [kN]"] = sim["mean"]["tension_kN"][k]
            q[f"line {k + 1} std [kN]"] = sim["std"]["tension_kN"][k]
        quantities[name] = q
    cmp = compare_variants(quantities, base="base")
    head = f"{'quantity':<22}" + "".join(f"{v:>24}" for v in cmp.variants)
    lines = [head, "-" * len(head)]
    for q in cmp.quantities:
        cells = ""
        for v in cmp.variants:
            val, pct = float(cmp.values[q][v]), float(cmp.difference_pct[q][v])
            cells += f"{val:>14.2f} ({pct:+6.1f}%)" if v != "base" else f"{val:>24.2f}"
        lines.append(f"{q:<22}{cells}")
    return "\n".join(lines)


def implied_by_test(case, sim: dict[str, Any]) -> dict[str, Any]:  # type: ignore[no-untyped-def]
    """The position that the model test's nine MEAN tensions imply through the case's own line
    model (:func:`engine.mooring.inverse.position_from_tensions`), and the bow offset there.

    If the simulation's tensions match the test's but its bow offset does not, and the offset
    at the tension-implied position is close to the simulation's, the gap is between the test's
    offset and its tensions under the case's mooring data (fairleads, chain, tracked point:
    none published), not in the environmental loads."""
    mean = sim["summary"]["simulated_mean"]
    return implied_position(case, [mean["x_m"], mean["y_m"], np.radians(mean["heading_deg"])])


def implied_position(case, start: list[float]) -> dict[str, Any]:  # type: ignore[no-untyped-def]
    """:func:`implied_by_test` from a starting position (X m, Y m, heading rad)."""
    from engine.mooring.inverse import position_from_tensions
    from moorlab.analysis.static import solve_rest
    from moorlab.analysis.translate import resolve_mooring

    resolved = resolve_mooring(case)
    counts = np.array([ln.count for ln in case.mooring.lines], dtype=float)
    per_leg = np.array(MODEL_TEST["mean"]["tension_kN"]) * 1e3 / counts
    got = position_from_tensions(resolved.system, per_leg, start)
    rest = solve_rest(resolved)
    bow = next(p for p in case.vessel.reported_points if p.name == "bow")

    def offset(q: np.ndarray) -> float:
        def at(r: np.ndarray) -> np.ndarray:
            c, s = np.cos(r[2]), np.sin(r[2])
            return np.array([r[0] + c * bow.x_m - s * bow.y_m, r[1] + s * bow.x_m + c * bow.y_m])

        return float(np.hypot(*(at(q) - at(rest))))

    q = got.position
    return {
        "x_m": float(q[0]),
        "y_m": float(q[1]),
        "heading_deg": float(np.degrees(q[2])),
        "rms_tension_error": got.rms_relative_error,
        "bow_offset_m": offset(q),
    }


#: Mooring choices the case had to make (none published), varied one at a time.
MOORING_VARIANTS: dict[str, dict[str, Any]] = {
    "as in the case": {},
    "fairleads at the keel (z -16 m)": {"fairlead_z_m": -16.0},
    "fairleads at the waterline (z 0 m)": {"fairlead_z_m": 0.0},
    "fairleads on deck (z +10.6 m)": {"fairlead_z_m": 10.6},
    "bow fairleads 15 m further aft": {"bow_dx_m": -15.0},
    "bow fairleads 10 m further forward": {"bow_dx_m": 10.0},
    "studlink instead of studless chain": {"chain": "chain_studlink"},
}


def mooring_sensitivity() -> dict[str, dict[str, Any]]:
    """The tension-implied position and bow offset for each of :data:`MOORING_VARIANTS` (the
    anchors placed again from the pretensions in each)."""
    import yaml

    from moorlab.case import Case

    out = {}
    for name, v in MOORING_VARIANTS.items():
        data = yaml.safe_load(CASE.read_text())
        for ln in data["mooring"]["lines"]:
            if "fairlead_z_m" in v:
                ln["fairlead"]["z_m"] = v["fairlead_z_m"]
            if "bow_dx_m" in v and ln["fairlead"]["x_m"] > 0:
                ln["fairlead"]["x_m"] += v["bow_dx_m"]
            if "chain" in v:
                for seg in ln["segments"]:
                    seg["material"]["kind"] = v["chain"]
        out[name] = implied_position(Case.model_validate(data), [25.0, 85.0, np.radians(-30.0)])
    return out


def run(duration_s: float | None, seeds: list[int] | None, **switches: bool) -> dict[str, Any]:
    from moorlab.analysis import run_case

    case = load(duration_s, seeds, **switches)
    t0 = time.perf_counter()
    result = run_case(case)
    wall = time.perf_counter() - t0
    sim = simulated(case, result)
    sim["wall_time_s"] = wall
    sim["n_seeds"] = len(case.analysis.seeds)
    sim["duration_s"] = case.analysis.duration_s
    sim["summary"] = {
        k: result.summary[k]
        for k in ("natural_periods_s", "static_mean", "simulated_mean", "line_damping", "dt_s")
    }
    sim["warnings"] = result.summary["warnings"]
    sim["implied_by_test"] = implied_by_test(case, sim)
    return sim


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--duration", type=float, default=None, help="s (default: the case's)")
    parser.add_argument("--seeds", type=int, nargs="+", default=None)
    parser.add_argument("--variants", action="store_true", help="also run the three variants")
    parser.add_argument(
        "--sensitivity",
        action="store_true",
        help="also the tension-implied bow offset under other mooring choices",
    )
    parser.add_argument("--json", type=Path, default=None, help="write the numbers here")
    args = parser.parse_args(argv)
    base = run(args.duration, args.seeds)
    err = errors(base)
    print(
        f"test 342: {base['n_seeds']} seed(s) x {base['duration_s']:g} s, "
        f"dt {base['summary']['dt_s']:g} s, wall {base['wall_time_s']:.1f} s"
    )
    print(table(base, err))
    imp, mean = base["implied_by_test"], base["summary"]["simulated_mean"]
    print(
        "\nposition implied by the test's mean tensions (the case's line model, least squares, "
        f"rms tension error {100 * imp['rms_tension_error']:.1f} %):\n"
        f"  X {imp['x_m']:.1f} m, Y {imp['y_m']:.1f} m, heading {imp['heading_deg']:.1f} deg; "
        f"bow offset there {imp['bow_offset_m']:.1f} m "
        f"(test {MODEL_TEST['mean']['bow_offset_m']} m)"
        f"\n  simulated mean: X {mean['x_m']:.1f} m, Y {mean['y_m']:.1f} m, heading "
        f"{mean['heading_deg']:.1f} deg; bow offset {base['mean']['bow_offset_m']:.1f} m, "
        f"{100 * (base['mean']['bow_offset_m'] / imp['bow_offset_m'] - 1):+.0f} % of the implied"
    )
    out: dict[str, Any] = {"base": base, "errors": err}
    if args.sensitivity:
        sens = mooring_sensitivity()
        print("\ntension-implied bow offset under other mooring choices (test: 42.2 m):")
        for name, r in sens.items():
            print(
                f"  {name:38s} {r['bow_offset_m']:5.1f} m  (X {r['x_m']:.1f} m, Y {r['y_m']:.1f}"
                f" m, heading {r['heading_deg']:.1f} deg; rms tension error "
                f"{100 * r['rms_tension_error']:.1f} %)"
            )
        out["sensitivity"] = sens
    if args.variants:
        runs = {"base": base}
        for name, sw in VARIANTS.items():
            if name != "base":
                runs[name] = run(args.duration, args.seeds, **sw)
        print()
        print(variant_table(runs))
        print("wall times: " + ", ".join(f"{k} {v['wall_time_s']:.1f} s" for k, v in runs.items()))
        out["variants"] = runs
    if args.json:
        args.json.write_text(json.dumps(out, indent=1, default=float))
    return 0


if __name__ == "__main__":
    sys.path.insert(0, str(ROOT))
    sys.exit(main())
