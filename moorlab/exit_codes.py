"""Exit codes of every ``moorlab`` command, one meaning each.

0 success; 1 the work ran and failed (an analysis or job failed, a validation expectation
failed); 2 bad input (an invalid case file or suite, a bad option); 3 the service could not be
reached (``submit``, ``validate --url``), so nothing was checked or run.
"""

from __future__ import annotations

OK, FAILED, BAD_INPUT, UNREACHABLE = 0, 1, 2, 3

#: One line per code, for the command's help.
HELP = (
    "exit codes: 0 success; 1 the analysis, job or a validation expectation failed; 2 invalid "
    "case file, suite or option; 3 the service cannot be reached"
)
