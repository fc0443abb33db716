"""The folder ``../shared`` beside the repository (case data and third-party hydrodynamic data).

A test that needs it skips, saying why, only where the folder is absent; under CI (the ``CI``
environment variable set, as ``.ci/run`` is run) it FAILS instead, so that CI never passes
with those tests silently skipped: run CI in a checkout that has ``../shared`` beside it.
"""

from __future__ import annotations

import os
from pathlib import Path

import pytest

SHARED = Path(__file__).resolve().parents[1].parent / "shared"


def require(path: Path, what: str) -> Path:
    """``path`` (inside ../shared); skip the calling test when it is absent, fail under CI."""
    if not path.exists():
        msg = f"{what} {path} is absent"
        if os.environ.get("CI"):
            pytest.fail(f"{msg}: under CI the shared folder must sit beside the repository")
        pytest.skip(msg)
    return path
