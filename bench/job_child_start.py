"""Benchmark: starting a job child, 'spawn' (today's before issue 20) vs the warm forkserver.

Run ``python bench/job_child_start.py [--repeat 10]`` from the repository root. For each start
method it starts a child that does what ``workers.child.child_main`` does before a job (its own
process group, the parent watch, the preload, the memory limit) and answers on a pipe, and prints
the medians of the wall time from ``Process.start()`` to the answer and of the child's own CPU
time until then. A spare child pre-started with 'spawn' answers a job at once but costs the same
CPU as a spawned one (paid while the previous job runs, on the same cores); the forkserver's
children cost a fork. Timing only, not a test; figures depend on the machine's load.
"""

from __future__ import annotations

import argparse
import os
import statistics
import sys
import time
from typing import Any

for _var in ("OMP_NUM_THREADS", "OPENBLAS_NUM_THREADS", "MKL_NUM_THREADS"):
    os.environ.setdefault(_var, "1")


def _ready(conn: Any, worker_pid: int) -> None:
    from workers.child import _die_with_parent, _limit_memory, _preload

    os.setpgid(0, 0)
    _die_with_parent(worker_pid)
    _preload()
    _limit_memory(8192)
    t = os.times()
    conn.send(t.user + t.system)
    conn.close()


def measure(ctx: Any, repeat: int) -> tuple[float, float]:
    walls, cpus = [], []
    for _ in range(repeat):
        parent, child = ctx.Pipe()
        t0 = time.perf_counter()
        proc = ctx.Process(target=_ready, args=(child, os.getpid()))
        proc.start()
        child.close()
        cpu = parent.recv()
        walls.append(time.perf_counter() - t0)
        cpus.append(cpu)
        proc.join(10)
    return statistics.median(walls), statistics.median(cpus)


def main(argv: list[str] | None = None) -> int:
    import multiprocessing

    from workers.runner import job_context, start_forkserver

    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--repeat", type=int, default=10)
    args = parser.parse_args(argv)
    t0 = time.perf_counter()
    start_forkserver()
    measure(job_context(), 1)  # waits for the server's preload
    print(
        f"forkserver up, its preload imported, in {time.perf_counter() - t0:.1f} s (once a worker)"
    )
    for name, ctx in (
        ("spawn", multiprocessing.get_context("spawn")),
        ("forkserver", job_context()),
    ):
        wall, cpu = measure(ctx, args.repeat)
        print(
            f"{name:10s} start -> ready: median {1e3 * wall:8.1f} ms wall, "
            f"{1e3 * cpu:6.0f} ms child CPU (10 ms resolution; {args.repeat} starts)",
            flush=True,
        )
    return 0


if __name__ == "__main__":
    sys.exit(main())
