"""``moorlab validate SUITE``: run a validation suite and report.

Exit 0 all pass, 1 any fail, 2 invalid suite, 3 service unreachable (:mod:`moorlab.exit_codes`).

The ``moorlab`` command adds the sub-command with :func:`add_arguments` and calls :func:`main`.
"""

from __future__ import annotations

import argparse
import os
import sys
import time
from pathlib import Path
from typing import TextIO

from moorlab import exit_codes
from moorlab.validate.backends import (
    Backend,
    InProcessBackend,
    ServiceBackend,
    ServiceUnreachable,
)
from moorlab.validate.baselines import diff, generate, write_baseline
from moorlab.validate.compare import compare
from moorlab.validate.junit import write_junit
from moorlab.validate.report import report_json, report_table, write_json
from moorlab.validate.runner import CaseOutcome, print_progress, run_suites
from moorlab.validate.suite import LoadedCase, SuiteError, load_baseline, load_suites

EXIT_PASSED, EXIT_FAILED, EXIT_INVALID = exit_codes.OK, exit_codes.FAILED, exit_codes.BAD_INPUT
EXIT_UNREACHABLE = exit_codes.UNREACHABLE


def add_arguments(p: argparse.ArgumentParser) -> None:
    p.add_argument("suite", type=Path, help="suite file (.yaml) or directory of suite files")
    p.add_argument(
        "--url", default=None, help="run as jobs of the service at URL (default: in-process)"
    )
    p.add_argument(
        "--token",
        default=os.environ.get("MOORLAB_TOKEN"),
        help="API token sent as a bearer token (default: MOORLAB_TOKEN)",
    )
    p.add_argument("--junit", type=Path, default=None, metavar="FILE", help="JUnit XML report")
    p.add_argument("--json", type=Path, default=None, metavar="FILE", help="JSON report")
    p.add_argument("--jobs", type=int, default=4, metavar="N", help="cases run at once (4)")
    p.add_argument(
        "--timeout",
        type=float,
        default=None,
        metavar="S",
        help="time limit per case in s, counted from submission (caps a case's own "
        "timeout_s; default 600)",
    )
    p.add_argument(
        "--update-baselines",
        action="store_true",
        help="rewrite the regression baseline files from this run and print the diff",
    )


def update_baselines(
    cases: list[LoadedCase], outcomes: list[CaseOutcome], out: TextIO
) -> list[CaseOutcome]:
    """Rewrite each baseline file from its case's result, print the diff, re-compare."""
    for lc, o in zip(cases, outcomes, strict=True):
        spec = lc.spec.baseline
        if spec is None or o.status != "ran" or lc.baseline_path is None:
            continue
        path = lc.baseline_path
        old = load_baseline(path).expect if path.exists() else []
        new = generate(spec, o.statistics, o.summary)
        changes = diff(old, new)
        write_baseline(path, new, case=lc.case.name if lc.case else lc.name)
        out.write(f"baseline {path} ({len(new)} values): ")
        out.write("unchanged\n" if not changes else f"{len(changes)} changes\n")
        for line in changes:
            out.write(f"  {line}\n")
        o.results = compare([*lc.spec.expect, *new], o.statistics, o.summary)
    return outcomes


def main(args: argparse.Namespace, out: TextIO = sys.stdout, err: TextIO = sys.stderr) -> int:
    if args.jobs < 1:
        err.write("error: --jobs must be 1 or more\n")
        return EXIT_INVALID
    try:
        suites = load_suites(args.suite, need_baselines=not args.update_baselines)
    except SuiteError as exc:
        n = len(exc.problems)
        err.write(f"error: the suite {args.suite} is invalid ({n} problem{'s' * (n != 1)}):\n")
        for where, reason in exc.problems:
            err.write(f"  {where}: {reason}\n")
        return EXIT_INVALID
    backend: Backend
    if args.url:
        service = ServiceBackend(args.url, token=args.token)
        try:
            service.check_reachable()
        except ServiceUnreachable as exc:
            err.write(f"error: {exc}\n")
            return EXIT_UNREACHABLE
        backend = service
    else:
        backend = InProcessBackend()
    cases = [lc for s in suites for lc in s.cases]
    err.write(f"validating {len(cases)} cases of {args.suite} ({backend.description})\n")
    t0 = time.monotonic()
    outcomes = run_suites(
        suites,
        backend,
        jobs=args.jobs,
        timeout_s=args.timeout,
        on_done=lambda o: print_progress(o, err),
    )
    if args.update_baselines:
        outcomes = update_baselines(cases, outcomes, out)
    duration = time.monotonic() - t0
    out.write(report_table(outcomes) + "\n")
    name = f"moorlab validate {args.suite}"
    if args.junit is not None:
        write_junit(args.junit, outcomes, name=name, target=backend.description)
    if args.json is not None:
        report = report_json(
            outcomes, suite_path=str(args.suite), target=backend.description, duration_s=duration
        )
        write_json(args.json, report)
    failed = any(r.status == "failed" for o in outcomes for r in o.results)
    return EXIT_FAILED if failed else EXIT_PASSED
