"""ASGI guards run before routing: NUL characters in the path or the query string.

No database stores a NUL character (PostgreSQL refuses it in text), so a path or query
parameter holding one is answered 422 here, on every database, before any route reads it.
"""

from __future__ import annotations

import json

from starlette.types import ASGIApp, Receive, Scope, Send

from app.problems import PROBLEM_MEDIA_TYPE, TITLES, TYPE_BASE


class RefuseNul:
    """Answer 422 when the decoded path or the query string holds a NUL character."""

    def __init__(self, app: ASGIApp) -> None:
        self.app = app

    async def __call__(self, scope: Scope, receive: Receive, send: Send) -> None:
        if scope["type"] == "http" and _has_nul(scope):
            body = json.dumps(
                {
                    "type": TYPE_BASE + "invalid-text",
                    "title": TITLES[422],
                    "status": 422,
                    "detail": "the path or the query string holds a NUL character (%00), "
                    "which no parameter accepts",
                    "instance": scope.get("path", "").replace("\x00", "%00"),
                }
            ).encode()
            await send(
                {
                    "type": "http.response.start",
                    "status": 422,
                    "headers": [
                        (b"content-type", PROBLEM_MEDIA_TYPE.encode()),
                        (b"content-length", str(len(body)).encode()),
                    ],
                }
            )
            await send({"type": "http.response.body", "body": body})
            return
        await self.app(scope, receive, send)


def _has_nul(scope: Scope) -> bool:
    query = bytes(scope.get("query_string", b"")).lower()
    return "\x00" in scope.get("path", "") or b"%00" in query or b"\x00" in query
