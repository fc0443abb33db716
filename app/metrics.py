"""Request counters and the Prometheus text exposition of /metrics."""

from __future__ import annotations

import threading
from collections import Counter
from collections.abc import Mapping

from starlette.types import ASGIApp, Message, Receive, Scope, Send


class RequestCounter:
    """Requests by method, route template and status (thread-safe, per app)."""

    def __init__(self) -> None:
        self._lock = threading.Lock()
        self._counts: Counter[tuple[str, str, int]] = Counter()

    def add(self, method: str, route: str, status: int) -> None:
        with self._lock:
            self._counts[(method, route, status)] += 1

    def snapshot(self) -> dict[tuple[str, str, int], int]:
        with self._lock:
            return dict(self._counts)


#: The methods counted by name; any other method a client sends is counted as ``OTHER``, so a
#: client cannot make one series per made-up method.
KNOWN_METHODS = frozenset({"GET", "HEAD", "POST", "PUT", "PATCH", "DELETE", "OPTIONS"})


def method_label(method: str) -> str:
    return method if method in KNOWN_METHODS else "OTHER"


class CountRequests:
    """ASGI middleware counting every HTTP request by its route template (not the raw path) and
    a known method (:data:`KNOWN_METHODS`, else ``OTHER``): the labels are bounded."""

    def __init__(self, app: ASGIApp, counter: RequestCounter) -> None:
        self.app = app
        self.counter = counter

    async def __call__(self, scope: Scope, receive: Receive, send: Send) -> None:
        if scope["type"] != "http":
            await self.app(scope, receive, send)
            return
        status = 500

        async def send_wrapper(message: Message) -> None:
            nonlocal status
            if message["type"] == "http.response.start":
                status = int(message["status"])
            await send(message)

        try:
            await self.app(scope, receive, send_wrapper)
        finally:
            route = scope.get("route")
            template = getattr(route, "path", None) or "(unmatched)"
            self.counter.add(method_label(scope.get("method", "GET")), template, status)


def _label(value: str) -> str:
    return value.replace("\\", "\\\\").replace('"', '\\"').replace("\n", "\\n")


def render(job_counts: Mapping[str, int], requests: Mapping[tuple[str, str, int], int]) -> str:
    lines = [
        "# HELP moorlab_jobs Jobs per state.",
        "# TYPE moorlab_jobs gauge",
    ]
    for state, n in sorted(job_counts.items()):
        lines.append(f'moorlab_jobs{{state="{_label(state)}"}} {int(n)}')
    lines += [
        "# HELP moorlab_http_requests_total HTTP requests by method, route and status.",
        "# TYPE moorlab_http_requests_total counter",
    ]
    for (method, route, status), n in sorted(requests.items()):
        lines.append(
            f'moorlab_http_requests_total{{method="{_label(method)}",route="{_label(route)}",'
            f'status="{status}"}} {n}'
        )
    return "\n".join(lines) + "\n"
