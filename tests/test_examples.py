"""Every example case validates, and the copy shipped in the package is identical."""

from __future__ import annotations

from pathlib import Path

import pytest

from moorlab.case import Case, load_case

ROOT = Path(__file__).resolve().parents[1]
EXAMPLES = sorted(
    p for p in (ROOT / "examples").iterdir() if p.suffix in (".yaml", ".yml", ".json")
)


def test_there_are_examples() -> None:
    assert EXAMPLES


@pytest.mark.parametrize("path", EXAMPLES, ids=lambda p: p.name)
def test_example_validates(path: Path) -> None:
    case = load_case(path)
    assert isinstance(case, Case) and case.name


def test_packaged_examples_match() -> None:
    packaged = sorted((ROOT / "moorlab" / "examples").glob("*.yaml"))
    assert packaged, "run tools/sync_examples.py"
    for copy in packaged:
        original = ROOT / "examples" / copy.name
        assert original.exists(), f"moorlab/examples/{copy.name} has no examples/ original"
        assert copy.read_bytes() == original.read_bytes(), (
            f"moorlab/examples/{copy.name} differs from examples/; run tools/sync_examples.py"
        )


def test_demo_reads_the_packaged_example() -> None:
    from moorlab.cli.serve import EXAMPLE, example_text

    assert example_text() == (ROOT / "examples" / EXAMPLE).read_text(encoding="utf-8")
