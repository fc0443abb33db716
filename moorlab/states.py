"""The job vocabulary, defined once: job states and the kinds of job failure, with their advice.

The API models, the pages, the store and the workers import these names; a test ties every
failure a worker can report to a kind here, and every kind to its advice text.
"""

from __future__ import annotations

from typing import Literal, get_args

JobState = Literal["queued", "running", "succeeded", "failed", "cancelled"]
"""``queued -> running -> succeeded | failed | cancelled`` (a lost worker's job goes back to
``queued`` until its attempts are used up)."""
JOB_STATES: tuple[JobState, ...] = get_args(JobState)
FINISHED_STATES: frozenset[JobState] = frozenset({"succeeded", "failed", "cancelled"})

ErrorKind = Literal["input", "convergence", "timeout", "memory", "lost", "cancelled", "internal"]
"""Why a job did not succeed:

- ``input``: the case cannot be run as given (validation at run time, an engine input error);
- ``convergence``: the analysis found no solution (an equilibrium that does not converge);
- ``timeout``: the job ran past its time limit;
- ``memory``: the job needed more than the per-job memory limit;
- ``lost``: its worker died on every attempt (the retry limit was reached);
- ``cancelled``: cancelled on request;
- ``internal``: a fault in moorlab, not in the case.
"""
ERROR_KINDS: tuple[ErrorKind, ...] = get_args(ErrorKind)

ERROR_ADVICE: dict[str, str] = {
    "input": "The case could not be run as given. Correct the case file and submit it again.",
    "convergence": "The analysis did not reach a solution for this case (for example an "
    "equilibrium that does not converge). Check the loads, line lengths and anchor positions.",
    "timeout": "The job ran longer than the time limit and was stopped. Shorten the analysis or "
    "ask for a longer limit.",
    "memory": "The job needed more memory than a job may use. Make the analysis smaller (fewer "
    "seeds, a shorter duration or fewer output channels).",
    "lost": "The worker running this job stopped (it crashed or its host went down) on every "
    "attempt. Submit it again; if it is lost again, report it with the job id.",
    "cancelled": "The job was cancelled before it finished. Submit it again to run it.",
    "internal": "The job stopped because of a fault in moorlab, not in your case. Submitting it "
    "again may work; if it fails again, report it with the job id.",
}
