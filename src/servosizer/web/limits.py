"""The request body's byte limit, enforced as the body arrives (before any of it is parsed)."""

from __future__ import annotations

import json
from typing import Any

#: The largest request body accepted (a task file, a model and a catalog as JSON fit many times).
MAX_BODY_BYTES = 2_000_000


class _BodyTooLargeError(Exception):
    pass


def _refusal(what: str) -> tuple[dict[str, Any], bytes]:
    body = json.dumps({"error": f"the {what} exceeds {MAX_BODY_BYTES} bytes", "location": {"file": "request"}})
    start = {
        "type": "http.response.start",
        "status": 400,
        "headers": [(b"content-type", b"application/json"), (b"content-length", str(len(body)).encode())],
    }
    return start, body.encode()


class BodyLimit:
    """ASGI middleware: a body announced or sent beyond :data:`MAX_BODY_BYTES` is answered 400, unread."""

    def __init__(self, app: Any) -> None:
        self.app = app

    async def __call__(self, scope: dict[str, Any], receive: Any, send: Any) -> None:
        if scope["type"] != "http":
            await self.app(scope, receive, send)
            return
        what = "upload" if scope.get("path") == "/api/toml" else "request body"
        length = dict(scope.get("headers") or []).get(b"content-length")
        if length is not None and length.isdigit() and int(length) > MAX_BODY_BYTES:
            await self._refuse(send, what)
            return
        received = 0
        started = False

        async def counted() -> dict[str, Any]:
            nonlocal received
            message = await receive()
            if message["type"] == "http.request":
                received += len(message.get("body", b""))
                if received > MAX_BODY_BYTES:
                    raise _BodyTooLargeError
            return message

        async def tracked(message: dict[str, Any]) -> None:
            nonlocal started
            started = started or message["type"] == "http.response.start"
            await send(message)

        try:
            await self.app(scope, counted, tracked)
        except _BodyTooLargeError:
            if not started:
                await self._refuse(send, what)

    @staticmethod
    async def _refuse(send: Any, what: str) -> None:
        start, body = _refusal(what)
        await send(start)
        await send({"type": "http.response.body", "body": body})


__all__ = ["MAX_BODY_BYTES", "BodyLimit"]
