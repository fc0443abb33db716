"""Start a real ``moorlab serve`` on a free loopback port for end-to-end tests, and stop it."""

from __future__ import annotations

import os
import signal
import subprocess
import sys
from collections.abc import Iterator
from contextlib import contextmanager
from pathlib import Path

from moorlab.cli.serve import free_port, wait_ready


def moorlab_command() -> list[str]:
    """The ``moorlab`` console script of this interpreter (or ``python -m moorlab.cli``)."""
    script = Path(sys.executable).parent / "moorlab"
    return [str(script)] if script.exists() else [sys.executable, "-m", "moorlab.cli"]


@contextmanager
def serving(
    tmp: Path, database_url: str, *, workers: int = 1, env: dict[str, str] | None = None
) -> Iterator[tuple[str, subprocess.Popen[bytes]]]:
    """``moorlab serve`` with ``workers`` worker processes on ``database_url``.

    Yields the base URL and the process once ``/readyz`` answers; the log goes to
    ``tmp/serve.log``. On exit the service gets SIGTERM (which stops its workers), then SIGKILL
    if it has not stopped within 20 s.
    """
    port = free_port()
    log = open(tmp / "serve.log", "wb")  # noqa: SIM115 - closed below
    proc = subprocess.Popen(
        [
            *moorlab_command(),
            "serve",
            "--port",
            str(port),
            "--workers",
            str(workers),
            "--database",
            database_url,
        ],
        stdout=log,
        stderr=subprocess.STDOUT,
        cwd=tmp,
        env={**os.environ, **(env or {})},
    )
    base = f"http://127.0.0.1:{port}"
    try:
        wait_ready(base, proc, timeout_s=60)
        yield base, proc
    finally:
        if proc.poll() is None:
            proc.send_signal(signal.SIGTERM)
            try:
                proc.wait(timeout=20)
            except subprocess.TimeoutExpired:
                proc.kill()
                proc.wait()
        log.close()
