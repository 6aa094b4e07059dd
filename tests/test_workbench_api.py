"""The workbench's JSON API: described in /openapi.json, strict, hostile bodies refused by name
(never a 500), the work of a request bounded, and a large request starving no other."""

from __future__ import annotations

import copy
import json
import re
import threading
import time
import tomllib
import urllib.request

import pytest

from .conftest import ROOT

TASK_TOML = (ROOT / "src/servosizer/data/reference-task.toml").read_text()
PARTS = "application/x-ndjson"  # the page's answer in parts (Accept header of /api/diagrams)


def _edited(defaults, acceleration_m_s2: float) -> dict:
    task = copy.deepcopy(defaults.task)
    task["task"][1]["move"][0]["acceleration_m_s2"] = acceleration_m_s2
    return {"task": task}


def _parts(client, body: dict) -> list[dict]:
    answer = client.post("/api/diagrams", json=body, headers={"Content-Type": "application/json", "Accept": PARTS})
    assert answer.status_code == 200
    return [json.loads(line) for line in answer.body.decode().splitlines()]


def test_the_diagrams_in_parts_put_together_are_the_diagrams(client, defaults):
    """The page's answer in parts: the diagrams, checks and the choice's rows first, then the summary and
    the selection table; put together, the JSON answer of /api/diagrams, whether the sizing was kept or
    not; the choice's rows are the selection table's, without the runner-up and the rejected."""
    for body, parts_first in (({}, False), (_edited(defaults, 2.91), True), (_edited(defaults, 2.92), False)):
        if parts_first:
            parts = _parts(client, body)
            whole = client.post("/api/diagrams", json=body).json()
        else:
            whole = client.post("/api/diagrams", json=body).json()
            parts = _parts(client, body)
        assert [set(part) for part in parts] == [{"plot", "choice"}, {"summary", "selection"}]
        first, rest = parts
        assert {"summary": rest["summary"], "plot": {**first["plot"], "selection": rest["selection"]}} == whole
        shown = [{key: row[key] for key in first["choice"][0]} for row in rest["selection"]]
        assert first["choice"] == shown and set(rest["selection"][0]) - set(shown[0]) == {"runner_up", "rejected"}
        assert [row["motor"] for row in first["choice"]] == [a["motor"] for a in whole["summary"]["axes"].values()]
    assert whole["summary"]["axes"]["M1"]["runner_up"] is not None  # the rest holds the runner-ups


def test_the_first_part_is_sent_before_the_runner_ups_are_looked_for(server, defaults, monkeypatch):
    """The diagrams come while the server looks for the runner-ups: the search waits here until the
    first part has been read by the client (it would wait in vain if the parts were sent together)."""
    from servosizer.sizing.selection import Settled

    first_read = threading.Event()
    waited: list[bool] = []
    completed = Settled.completed

    def after_the_first_part(self):
        waited.append(first_read.wait(timeout=30))
        return completed(self)

    monkeypatch.setattr(Settled, "completed", after_the_first_part)
    body = json.dumps(_edited(defaults, 2.93)).encode()
    headers = {"Content-Type": "application/json", "Accept": PARTS}
    request = urllib.request.Request(server + "api/diagrams", data=body, method="POST", headers=headers)
    with urllib.request.urlopen(request, timeout=120) as response:
        first = json.loads(response.readline())
        first_read.set()
        rest = json.loads(response.readline())
    assert set(first) == {"plot", "choice"} and set(rest) == {"summary", "selection"}
    assert waited == [True]


def test_an_error_after_the_first_part_is_the_answers_last_line(client, defaults, monkeypatch):
    """An input error met while the runner-ups are looked for ends the answer, named as every refusal is."""
    from servosizer.sizing.selection import Settled, SizingError

    def refused(self):
        raise SizingError("the runner-ups cannot be found", field="options")

    monkeypatch.setattr(Settled, "completed", refused)
    first, last = _parts(client, _edited(defaults, 2.94))
    assert set(first) == {"plot", "choice"}
    assert last == {"error": "the runner-ups cannot be found", "location": {"field": "options"}}


def test_the_api_is_described_and_coerces_nothing(client):
    """/openapi.json describes the body every computing endpoint takes and what /api/size answers; a
    boolean is no number and an unknown axis is named."""
    document = client.get("/openapi.json").json()
    size = document["paths"]["/api/size"]["post"]
    body = json.dumps(size["requestBody"]["content"]["application/json"]["schema"])
    assert "#/components/schemas/SizingRequest" in body
    schemas = document["components"]["schemas"]
    assert {"SizingRequest", "SizingSummary", "ErrorAnswer", "PinRequest"} <= set(schemas)
    assert set(schemas["SizingRequest"]["properties"]) == {
        "model",
        "task",
        "catalog",
        "options",
        "pinned",
        "simulation",
    }
    assert "/api/simulate" in document["paths"] and "SimulationRequest" in schemas
    assert set(document["paths"]["/api/diagrams"]["post"]["responses"]["200"]["content"]) == {"application/json", PARTS}
    refused = client.post("/api/size", json={"options": {"inertia_ratio_max": True}})
    assert refused.status_code == 400 and refused.json()["location"]["field"] == "options.inertia_ratio_max"
    unknown = client.post("/api/size", json={"pinned": {"M7": {}}})
    assert unknown.status_code == 400 and "no axis 'M7'" in unknown.json()["error"]


@pytest.mark.parametrize(
    "body, status, field, message",
    [
        ('{"options": {"inertia_ratio_max": null}}', 400, "options.inertia_ratio_max", "valid number"),
        ('{"options": {"inertia_ratio_max": [10]}}', 400, "options.inertia_ratio_max", "valid number"),
        ('{"options": {"inertia_ratio_max": Infinity}}', 400, "options.inertia_ratio_max", "finite number"),
        ('{"options": {"inertia_ratio_max": 1e999}}', 400, "options.inertia_ratio_max", "finite number"),
        ('{"options": {"inertia_ratio_max": "ten"}}', 400, "options.inertia_ratio_max", "valid number"),
        ('{"options": {"inertia_ratio_max": ' + "9" * 5001 + "}}", 400, None, "5001 digits"),
        ('{"model": ' + "[" * 100_000 + "]" * 100_000 + "}", 400, None, "nested too deeply"),
        ('{"task": {"task": [{"name": "x", "payload_kg": 1e300}]}}', 422, "task.0.payload_kg", r"beyond ±1e\+15"),
    ],
    ids=["null", "list", "Infinity", "1e999", "ten", "5001 digits", "nested", "payload 1e300"],
)
def test_hostile_bodies_are_refused_by_name_never_500(client, body, status, field, message):
    for path, accept in (("/api/size", "*/*"), ("/api/diagrams", "*/*"), ("/api/diagrams", PARTS)):
        headers = {"Content-Type": "application/json", "Accept": accept}
        answer = client.post(path, content=body.encode(), headers=headers)
        assert answer.status_code == status, answer.body[:300]
        assert answer.json()["location"].get("field") == field
        assert re.search(message, answer.json()["error"]), answer.json()["error"]


@pytest.mark.parametrize(
    "simulation, field, message",
    [
        ({"bandwidth_hz": True}, "simulation.bandwidth_hz", "valid number"),
        ({"bandwidth_hz": -1}, "simulation.bandwidth_hz", "greater than 0"),
        ({"controller": "pid"}, "simulation.controller", "computed-torque"),
        ({"delay_samples": 2}, "simulation.delay_samples", "less than or equal to 1"),
        ({"gain": 3}, "simulation.gain", "Extra inputs"),
    ],
    ids=["bool", "negative", "controller", "delay", "unknown"],
)
def test_bad_simulation_settings_are_refused_by_name(client, simulation, field, message):
    answer = client.post("/api/simulate", json={"simulation": simulation})
    assert answer.status_code == 400 and answer.json()["location"]["field"] == field, answer.body[:300]
    assert message in answer.json()["error"]


def test_the_simulation_answers_simulates_summary(client):
    """/api/simulate: the summary of `servosizer simulate` (its schema's keys) and the series the page draws."""
    answer = client.post("/api/simulate", json={"simulation": {"bandwidth_hz": 15.0, "controller": "pd-ff"}})
    assert answer.status_code == 200, answer.body[:300]
    data = answer.json()
    assert (
        [t["task"] for t in data["summary"]["tasks"]]
        == [p["task"] for p in data["plot"]]
        == ["trapezoidal", "triangular"]
    )
    assert (
        data["summary"]["controller"]["bandwidth_hz"] == 15.0 and data["summary"]["controller"]["controller"] == "pd-ff"
    )
    for task, series in zip(data["summary"]["tasks"], data["plot"], strict=True):
        assert len(series["torque_nm"]) == 6 and len(series["t_s"]) == len(series["tcp_error_mm"]) <= 801
        assert max(series["tcp_error_mm"]) <= 1e3 * task["tcp_error_peak_m"] * (1 + 1e-6)  # drawn points are samples


def test_an_upload_without_a_json_form_is_refused_by_name(client):
    for edit, field in (("rate_hz = nan", "task.0.rate_hz"), ("rate_hz = 1979-05-27", "task.0.rate_hz")):
        upload = TASK_TOML.replace("rate_hz = 1000", edit, 1).encode()
        answer = client.post("/api/toml", content=upload, headers={"Content-Type": "text/plain"})
        assert answer.status_code == 400 and answer.json()["location"]["field"] == field, answer.body


def test_a_request_beyond_the_limits_of_tasks_or_moves_is_refused(client):
    start = {"joints_deg": [0.0, 10.0, 5.0, 0.0, 30.0, 0.0]}
    dwell = {"type": "dwell", "duration_s": 0.01}
    many_tasks = {"task": [{"name": f"t{k}", "start": start, "move": [dwell]} for k in range(17)]}
    answer = client.post("/api/size", json={"task": many_tasks})
    assert answer.status_code == 422 and "17 tasks, more than the 16 one request may hold" in answer.json()["error"]
    fine = tomllib.loads(TASK_TOML)
    fine["task"][0]["rate_hz"] = 20_000.0  # 71 000 samples
    answer = client.post("/api/size", json={"task": fine})
    assert answer.status_code == 422 and "more than the limit of 60,000 samples" in answer.json()["error"]
    one = {"name": "t", "start": start, "move": [dwell] * 257}
    answer = client.post("/api/size", json={"task": {"task": [one]}})
    assert answer.status_code == 422 and "257 moves, more than the 256" in answer.json()["error"]


@pytest.mark.slow
def test_a_request_at_the_limits_starves_no_other(client):
    """While a sizing of about 58 000 samples runs (near the limit of 60 000), the health check answers
    within 100 ms and a small sizing (one short line) within 2 s: they are computed beside it, not
    behind it."""
    large = tomllib.loads(TASK_TOML)
    for task in large["task"]:
        task["rate_hz"] = 8000.0
    small = tomllib.loads((ROOT / "tests/data/short-line.toml").read_text())
    client.post("/api/size", json={"task": small})  # warm
    answers = {}
    worker = threading.Thread(
        target=lambda: answers.setdefault("large", client.post("/api/size", json={"task": large}))
    )
    worker.start()
    time.sleep(0.5)  # the large one is sampling and selecting (about 1.7 s in all)
    started = time.perf_counter()
    assert client.get("/api/health").status_code == 200
    health_s = time.perf_counter() - started
    started = time.perf_counter()
    assert client.post("/api/size", json={"task": small}).status_code == 200
    small_s = time.perf_counter() - started
    still_running = worker.is_alive()
    worker.join()
    assert answers["large"].status_code == 200
    assert still_running, "the large request ended before the small one: no contention was measured"
    assert health_s < 0.1 and small_s < 2.0, (health_s, small_s)


def test_a_default_document_is_parsed_once_and_a_requests_own_each_time(defaults, monkeypatch):
    """The server's default model and catalog (one object each, read at start) are parsed for the first
    request only; a request's own document, a new object each time, is parsed each time, even if equal."""
    from servosizer.web import service

    parsed: list[str] = []
    parse_catalog = service.parse_catalog
    monkeypatch.setattr(
        service, "parse_catalog", lambda data, source: parsed.append(source) or parse_catalog(data, source)
    )
    first = service.catalog_for(defaults.catalog, "default")
    assert service.catalog_for(defaults.catalog, "default") is first
    own = service.catalog_for(copy.deepcopy(defaults.catalog), "request: catalog")
    assert own is not first and own.motors == first.motors
    service.catalog_for(copy.deepcopy(defaults.catalog), "request: catalog")
    assert service.catalog_for(defaults.catalog, "other label") is not first  # the source is part of it
    assert parsed == ["default", "request: catalog", "request: catalog", "other label"]
