"""Where the shared third-party hydrodynamic data live (``../shared/data`` beside the repo).

The data are not the project's (shared/data/README.md): tests read them in place. A test that
needs them skips, saying why, only when the folder is absent, and fails then under CI
(:mod:`tests.shared_folder`).
"""

from __future__ import annotations

from pathlib import Path

from tests.shared_folder import SHARED, require

DATA = SHARED / "data"
WAMIT = DATA / "wamit"
CAPYTAINE = DATA / "capytaine"


def require_data() -> Path:
    """The shared data folder; skip the calling test if it is absent (fail under CI)."""
    return require(DATA, "shared hydrodynamic data folder")
