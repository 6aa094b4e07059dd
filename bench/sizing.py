"""The sizing's latencies, as a user meets them: ``servosizer size`` from the shell, and a warm
server's ``POST /api/size`` and ``POST /api/diagrams`` (what the page redraws: as one answer, and in
the parts the page reads), repeated and edited.

Everything runs in its own process (the command, the server) and is spoken to as a script would;
the machine's load average is recorded beside the figures, and its pace: the time a fixed loop of
pure Python takes, before and after (a shared virtual machine's speed can change by twice between
runs at the same load average; the pace says which state the figures were measured in).
"""

from __future__ import annotations

import copy
import json
import os
import socket
import statistics
import subprocess
import sys
import tempfile
import time
import urllib.request
from pathlib import Path
from typing import Any

from rich.console import Console
from rich.table import Table

from servosizer.web.service import read_documents


def sizing_benchmark(console: Console, requests: int = 20, commands: int = 3) -> dict[str, Any]:
    """Medians (ms) of ``commands`` runs of ``servosizer size`` and of ``requests`` requests to a warm server."""
    load_before = os.getloadavg()
    pace_before = interpreter_pace_ms()
    console.print(f"servosizer size, {commands} runs …")
    command_s = [_size_command_s() for _ in range(commands)]
    figures: dict[str, Any] = {"size_command_s": statistics.median(command_s), "size_command_runs_s": command_s}
    with _Server() as url:
        documents = read_documents(None, None, None)
        base = {"task": documents.task}
        _post(url, "api/size", base)  # warm: the first request opens the library and fills the cache
        console.print(f"the server, {requests} requests of each kind …")
        for name, path, first_factor in (
            ("api_size_repeated", "api/size", None),
            ("api_size_edited", "api/size", 0.80),
            ("api_diagrams_edited", "api/diagrams", 1.05),
        ):
            times = []
            for k in range(requests):
                body = base if first_factor is None else _edited(base, first_factor + 0.005 * k)
                start = time.perf_counter()
                _post(url, path, body)
                times.append(1e3 * (time.perf_counter() - start))
            figures[f"{name}_ms"] = statistics.median(times)
            figures[f"{name}_runs_ms"] = times
        # the page's way: /api/diagrams in parts, the first (its diagrams) drawn while the rest is computed
        firsts, wholes = [], []
        for k in range(requests):
            first_ms, whole_ms = _post_parts(url, _edited(base, 1.15 + 0.005 * k))
            firsts.append(first_ms)
            wholes.append(whole_ms)
        figures["api_diagram_parts_first_ms"] = statistics.median(firsts)
        figures["api_diagram_parts_first_runs_ms"] = firsts
        figures["api_diagram_parts_ms"] = statistics.median(wholes)
        figures["api_diagram_parts_runs_ms"] = wholes
    figures["load_average_before"] = list(load_before)
    figures["load_average_after"] = list(os.getloadavg())
    figures["interpreter_pace_ms_before"] = pace_before
    figures["interpreter_pace_ms_after"] = interpreter_pace_ms()
    console.print(sizing_table(figures, requests, commands))
    return figures


def sizing_table(figures: dict[str, Any], requests: int, commands: int) -> Table:
    pace = f"{figures['interpreter_pace_ms_before']:.0f}/{figures['interpreter_pace_ms_after']:.0f} ms"
    table = Table(
        title=f"sizing latency (medians; load average {figures['load_average_before'][0]:.2f} before; "
        f"pace {pace} before/after)"
    )
    table.add_column("what")
    table.add_column("median", justify="right")
    table.add_row(f"servosizer size, wall from the shell ({commands} runs)", f"{figures['size_command_s']:.2f} s")
    rows = (
        ("api_size_repeated", "POST /api/size, the same request"),
        ("api_size_edited", "POST /api/size, one move's acceleration edited"),
        ("api_diagrams_edited", "POST /api/diagrams (the page's redraw), edited"),
    )
    for key, label in rows:
        table.add_row(f"{label} ({requests})", f"{figures[f'{key}_ms']:.0f} ms")
    table.add_row(
        f"POST /api/diagrams in parts (the page's), edited: the diagrams / the whole ({requests})",
        f"{figures['api_diagram_parts_first_ms']:.0f} / {figures['api_diagram_parts_ms']:.0f} ms",
    )
    return table


def interpreter_pace_ms(repeats: int = 7) -> float:
    """The median time (ms) of a fixed pure-Python loop (2 000 000 additions): the machine's pace."""
    times = []
    for _ in range(repeats):
        start = time.perf_counter()
        total = 0
        for value in range(2_000_000):
            total += value
        times.append(1e3 * (time.perf_counter() - start))
    return statistics.median(times)


def _edited(base: dict[str, Any], factor: float) -> dict[str, Any]:
    """The reference duty cycle with the first move's acceleration times ``factor`` (a value not asked before)."""
    body = copy.deepcopy(base)
    move = body["task"]["task"][0]["move"][0]
    move["acceleration_m_s2"] = round(move["acceleration_m_s2"] * factor, 6)
    return body


def _size_command_s() -> float:
    with tempfile.TemporaryDirectory() as scratch:
        start = time.perf_counter()
        subprocess.run(
            [sys.executable, "-m", "servosizer", "size", "--out", str(Path(scratch) / "report")],
            check=True,
            stdout=subprocess.DEVNULL,
            stderr=subprocess.DEVNULL,
        )
        return time.perf_counter() - start


class _Server:
    """``servosizer serve`` on a free local port, in its own process."""

    def __enter__(self) -> str:
        with socket.socket() as probe:
            probe.bind(("127.0.0.1", 0))
            port = probe.getsockname()[1]
        command = [sys.executable, "-m", "servosizer", "serve", "--port", str(port)]
        self.process = subprocess.Popen(command, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
        url = f"http://127.0.0.1:{port}/"
        deadline = time.monotonic() + 60
        while time.monotonic() < deadline:
            try:
                urllib.request.urlopen(url + "api/health", timeout=1).read()
                return url
            except OSError:
                time.sleep(0.1)
        self.process.kill()
        raise RuntimeError("the workbench server did not start within 60 s")

    def __exit__(self, *exc: object) -> None:
        self.process.terminate()
        self.process.wait(timeout=10)


def _post(url: str, path: str, body: dict[str, Any]) -> dict[str, Any]:
    request = urllib.request.Request(
        url + path, data=json.dumps(body).encode(), method="POST", headers={"Content-Type": "application/json"}
    )
    with urllib.request.urlopen(request, timeout=120) as response:
        return json.loads(response.read())


def _post_parts(url: str, body: dict[str, Any]) -> tuple[float, float]:
    """/api/diagrams in parts (as the page asks for it): ms to the first part read, and to the last."""
    headers = {"Content-Type": "application/json", "Accept": "application/x-ndjson"}
    data = json.dumps(body).encode()
    request = urllib.request.Request(url + "api/diagrams", data=data, method="POST", headers=headers)
    start = time.perf_counter()
    with urllib.request.urlopen(request, timeout=120) as response:
        json.loads(response.readline())
        first = time.perf_counter()
        json.loads(response.readline())
        return 1e3 * (first - start), 1e3 * (time.perf_counter() - start)
