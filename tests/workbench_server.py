"""The workbench's server for the tests: started in a thread on a free port, spoken to in plain HTTP
(what a script does). Its fixtures are in conftest.py, one server per test module."""

from __future__ import annotations

import contextlib
import json as _json
import socket
import threading
import time
import urllib.error
import urllib.request
from collections.abc import Iterator

from servosizer.web.app import create_app, settle_collector
from servosizer.web.service import Documents


class Answer:
    def __init__(self, status_code: int, body: bytes) -> None:
        self.status_code, self.body = status_code, body

    def json(self):
        return _json.loads(self.body)


class Client:
    """Plain HTTP against the running server (what a script would do)."""

    def __init__(self, url: str) -> None:
        self.url = url

    def _send(self, method: str, path: str, data: bytes | None, headers: dict) -> Answer:
        request = urllib.request.Request(self.url + path.lstrip("/"), data=data, method=method, headers=headers)
        try:
            with urllib.request.urlopen(request, timeout=120) as response:
                return Answer(response.status, response.read())
        except urllib.error.HTTPError as error:
            return Answer(error.code, error.read())

    def get(self, path: str) -> Answer:
        return self._send("GET", path, None, {})

    def post(self, path: str, json: object = None, content: bytes | None = None, headers: dict | None = None) -> Answer:
        data = content if content is not None else _json.dumps(json).encode()
        return self._send("POST", path, data, headers or {"Content-Type": "application/json"})


@contextlib.contextmanager
def running_server(defaults: Documents) -> Iterator[str]:
    """The workbench on 127.0.0.1 at a free port, its address while the block runs."""
    import uvicorn

    with socket.socket() as probe:
        probe.bind(("127.0.0.1", 0))
        port = probe.getsockname()[1]
    config = uvicorn.Config(create_app(defaults), host="127.0.0.1", port=port, log_level="warning")
    settle_collector()  # as servosizer serve does
    instance = uvicorn.Server(config)
    thread = threading.Thread(target=instance.run, daemon=True)
    thread.start()
    deadline = time.monotonic() + 30
    while not instance.started and time.monotonic() < deadline:
        time.sleep(0.05)
    assert instance.started
    try:
        yield f"http://127.0.0.1:{port}/"
    finally:
        instance.should_exit = True
        thread.join(timeout=10)
