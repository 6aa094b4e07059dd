"""The body limit counts what arrives: a body sent beyond it without announcing its length is refused
before the application sees the rest, and answered 400 naming the upload or the request body."""

from __future__ import annotations

import asyncio
import json

from servosizer.web.limits import MAX_BODY_BYTES, BodyLimit


def _run(path: str, chunks: list[bytes]) -> tuple[list[dict], list[int]]:
    """The messages the middleware sends for a body in ``chunks`` (no content-length), and how many
    bytes the application read."""
    read: list[int] = []

    async def app(scope, receive, send):
        total = 0
        while True:
            message = await receive()
            total += len(message.get("body", b""))
            read.append(total)
            if not message.get("more_body"):
                break
        await send({"type": "http.response.start", "status": 200, "headers": []})
        await send({"type": "http.response.body", "body": b"{}"})

    pending = [{"type": "http.request", "body": c, "more_body": k < len(chunks) - 1} for k, c in enumerate(chunks)]
    sent: list[dict] = []

    async def receive():
        return pending.pop(0)

    async def send(message):
        sent.append(message)

    scope = {"type": "http", "path": path, "headers": []}
    asyncio.run(BodyLimit(app)(scope, receive, send))
    return sent, read


def test_a_body_beyond_the_limit_is_refused_as_it_arrives():
    chunk = b"x" * (MAX_BODY_BYTES // 2)
    sent, read = _run("/api/toml", [chunk, chunk, b"xx", b"never read"])
    assert sent[0]["status"] == 400
    assert "upload exceeds" in json.loads(sent[1]["body"])["error"]
    assert read[-1] <= MAX_BODY_BYTES  # the application never saw the byte beyond the limit
    sent, _ = _run("/api/size", [chunk, chunk, b"xx"])
    assert "request body exceeds" in json.loads(sent[1]["body"])["error"]


def test_a_body_within_the_limit_passes_whole():
    sent, read = _run("/api/size", [b"{", b"}"])
    assert sent[0]["status"] == 200 and read[-1] == 2
