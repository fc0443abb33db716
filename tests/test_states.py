"""The job vocabulary is defined once and every failure a worker reports is a true kind."""

from __future__ import annotations

import re
from pathlib import Path

from moorlab.states import ERROR_ADVICE, ERROR_KINDS, FINISHED_STATES, JOB_STATES
from workers.runner import _error_kind

ROOT = Path(__file__).resolve().parents[1]


def test_every_error_kind_has_advice_and_no_advice_is_orphaned() -> None:
    assert set(ERROR_ADVICE) == set(ERROR_KINDS)
    assert all(len(text) > 20 for text in ERROR_ADVICE.values())


def test_finished_states_are_job_states() -> None:
    assert FINISHED_STATES <= set(JOB_STATES) and "queued" not in FINISHED_STATES


def _kinds_in_source(*paths: str) -> set[str]:
    """Every error kind literal the worker and queue code writes."""
    patterns = (
        r'error_kind="([a-z_]+)"',  # store writes
        r'\("error", "([a-z_]+)"',  # child -> worker messages
        r'self\._fail\([^)]*?"([a-z_]+)",\s*"[a-z_]+",?\s*\)',  # runner failures
    )
    found: set[str] = set()
    for rel in paths:
        text = (ROOT / rel).read_text()
        for pat in patterns:
            found.update(re.findall(pat, text, flags=re.S))
    return found


def test_every_kind_written_by_workers_and_store_is_in_the_vocabulary() -> None:
    kinds = _kinds_in_source(
        "workers/child.py", "workers/runner.py", "store/queue.py", "store/jobs.py"
    )
    # the scan sees the kinds of the memory limit, time limit, input, convergence, internal,
    # lost and cancelled failures
    assert {"memory", "timeout", "input", "convergence", "internal", "lost", "cancelled"} <= kinds
    assert kinds <= set(ERROR_KINDS), kinds - set(ERROR_KINDS)


def test_an_unknown_kind_from_the_child_is_internal() -> None:
    assert _error_kind("memory") == "memory"
    assert _error_kind("engine") == "internal"
