"""Environment for the service's test-only hooks (``moorlab.settings``: ``test_hooks``)."""

from __future__ import annotations


def slow_job_env(seconds: float) -> dict[str, str]:
    """Every job child first sleeps ``seconds`` (reporting progress, honouring cancellation)."""
    return {"MOORLAB_TEST_HOOKS": "1", "MOORLAB_DEBUG_JOB_DELAY_S": str(seconds)}
