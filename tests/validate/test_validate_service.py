"""``moorlab validate --url`` against a real ``moorlab serve`` (SQLite, one worker) on loopback."""

from __future__ import annotations

import json
import subprocess
import xml.etree.ElementTree as ET
from collections.abc import Iterator
from pathlib import Path

import pytest

from tests.e2e.service import moorlab_command, serving
from tests.hooks import slow_job_env
from tests.validate.conftest import PASSING, WRONG, spread4_suite, write_suite

pytestmark = pytest.mark.e2e

ROOT = Path(__file__).resolve().parents[2]


@pytest.fixture(scope="module")
def service(tmp_path_factory: pytest.TempPathFactory) -> Iterator[str]:
    tmp = tmp_path_factory.mktemp("validate-service")
    with serving(tmp, f"sqlite:///{tmp / 'db.sqlite'}") as (base, _proc):
        yield base


def validate(*argv: str) -> subprocess.CompletedProcess[str]:
    return subprocess.run(
        [*moorlab_command(), "validate", *argv], capture_output=True, text=True, timeout=120
    )


def test_one_expectation_made_to_fail_is_the_one_reported(service: str, tmp_path: Path) -> None:
    suite = write_suite(tmp_path, spread4_suite([*PASSING, WRONG]))
    junit, report = tmp_path / "report.xml", tmp_path / "report.json"
    out = validate(str(suite), "--url", service, "--junit", str(junit), "--json", str(report))
    assert out.returncode == 1, out.stdout + out.stderr
    root = ET.parse(junit).getroot()
    assert (root.get("tests"), root.get("failures"), root.get("skipped")) == ("4", "1", "0")
    failed = [t for t in root.iter("testcase") if t.find("failure") is not None]
    assert [t.get("name") for t in failed] == ["line.1.tension mean"]
    assert failed[0].find("failure").get("type") == "tolerance"
    props = {p.get("name"): p.get("value") for p in root.iter("property")}
    assert props["target"] == service and props["job_id"]
    totals = json.loads(report.read_text())["totals"]
    assert (totals["passed"], totals["failed"]) == (3, 1)
    assert "3 passed, 1 failed, 0 skipped" in out.stdout
    assert out.stdout.count("FAIL") == 2 and "reference 700000" in out.stdout


def test_the_reference_suite_passes_against_the_service(service: str, tmp_path: Path) -> None:
    junit = tmp_path / "report.xml"
    out = validate(str(ROOT / "validation"), "--url", service, "--junit", str(junit))
    assert out.returncode == 0, out.stdout + out.stderr
    root = ET.parse(junit).getroot()
    assert root.get("failures") == "0" and root.get("skipped") == "0"
    assert int(root.get("tests")) > 100
    assert "fpso-marintek-test-342/fpso-test-342-short" in out.stdout  # the time-domain job
    assert "0 failed" in out.stdout


def test_a_job_over_its_time_limit_fails_and_is_cancelled(tmp_path: Path) -> None:
    # a service whose jobs take 30 s: a warm worker runs this static job in well under the
    # client's timeout otherwise, and the test would depend on the machine's speed
    suite = write_suite(tmp_path, spread4_suite(PASSING))
    with serving(tmp_path, f"sqlite:///{tmp_path / 'db.sqlite'}", env=slow_job_env(30)) as (
        slow_service,
        _proc,
    ):
        out = validate(str(suite), "--url", slow_service, "--timeout", "0.5")
    assert out.returncode == 1
    assert out.stdout.count("did not finish within 0.5 s") == 3
    assert "cancelled" in out.stdout
