"""Imported first by the job forkserver (``workers.runner.job_context``), and only there.

Importing it puts the importing process in a process group of its own, as the job children put
themselves: signals meant for the worker's group (Ctrl-C in a terminal, a service manager's
SIGTERM to the group) then reach the worker alone, which stops its job child itself; the
forkserver stops when the worker is gone (it reads EOF on the pipe it shares with the worker),
and its children die with it (``PR_SET_PDEATHSIG``, see :mod:`workers.child`).
"""

from __future__ import annotations

import os

if os.getpgid(0) != os.getpid():
    os.setpgid(0, 0)
