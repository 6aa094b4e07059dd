"""The workbench: its JSON API against `servosizer size`, and its page in a real browser (Playwright
driving Debian's chromium): loads clean, an edit moves a check to the CLI's value, bad input is
named next to its field, two sessions stay apart."""

from __future__ import annotations

import io
import itertools
import json
import os
import socket
import statistics
import zipfile

import numpy as np
import pytest
from click.testing import CliRunner
from servosizer_bench.sizing import interpreter_pace_ms

from servosizer.cli import main
from servosizer.cli.serve import is_local
from servosizer.report.rows import selection_rows
from servosizer.report.skeleton import skeletons
from servosizer.report.summary import SAMPLE_COLUMNS
from servosizer.web.limits import MAX_BODY_BYTES

from .browser import FIGURE_GEOMETRY, differing_pixels, drawn_afresh, screenshot_pixels
from .browser import edit_field as _edit
from .browser import open_page as _open
from .conftest import ROOT

TASK_TOML = (ROOT / "src/servosizer/data/reference-task.toml").read_text()


@pytest.fixture(scope="module")
def cli_summary(tmp_path_factory):
    """What `servosizer size` writes for the shipped files."""
    out = tmp_path_factory.mktemp("size") / "report"
    result = CliRunner().invoke(main, ["size", "--out", str(out)])
    assert result.exit_code == 0, result.output
    return json.loads((out / "summary.json").read_text())


def _comparable(summary: dict) -> dict:
    """A summary without what differs between two runs of the same input (the sources' labels)."""
    return {key: value for key, value in summary.items() if key not in ("model", "catalog", "tasks")} | {
        "tasks": [{k: v for k, v in t.items() if k != "source"} for t in summary["tasks"]]
    }


# -- the JSON API ---------------------------------------------------------------------------------
def test_api_size_is_the_clis_summary(client, cli_summary):
    health = client.get("/api/health")
    assert health.status_code == 200 and health.json()["status"] == "ok"
    answer = client.post("/api/size", json={})
    assert answer.status_code == 200
    assert _comparable(answer.json()) == _comparable(cli_summary)
    # the shipped documents sent explicitly give the same answer
    defaults = client.get("/api/defaults").json()
    explicit = client.post("/api/size", json={k: defaults[k] for k in ("model", "task", "catalog")})
    assert _comparable(explicit.json()) == _comparable(cli_summary)
    assert explicit.json()["tasks"][0]["source"] == "request: task"


def test_api_names_the_invalid_field_and_keeps_serving(client, defaults):
    task = json.loads(json.dumps(defaults.task))
    task["task"][0]["move"][0]["acceleration_m_s2"] = -4.0
    answer = client.post("/api/size", json={"task": task})
    assert answer.status_code == 422
    assert (
        "task[0] ('trapezoidal').move[0] ('out').acceleration_m_s2: Input should be greater than 0"
        in answer.json()["error"]
    )
    far = json.loads(json.dumps(defaults.task))
    far["task"][0]["move"][0]["to_m"] = [0.80, 0.95, 2.9]
    answer = client.post("/api/size", json={"task": far})
    assert answer.status_code == 422 and "move[0] 'out'" in answer.json()["error"]
    assert "unreachable" in answer.json()["error"]
    for body, status, message in (
        (b"{not json", 400, "not JSON"),
        (b"[1, 2]", 400, "JSON object"),
        (json.dumps({"tasks": {}}).encode(), 400, "unknown member"),
        (json.dumps({"task": [1]}).encode(), 400, "must be a JSON object"),
    ):
        answer = client.post("/api/size", content=body, headers={"Content-Type": "application/json"})
        assert answer.status_code == status and message in answer.json()["error"], body[:40]
    # a body announced too large is refused before it is read
    host, port = client.url.split("//")[1].rstrip("/").split(":")
    with socket.create_connection((host, int(port)), timeout=30) as raw:
        raw.sendall(
            f"POST /api/size HTTP/1.1\r\nHost: {host}\r\nContent-Type: application/json\r\n"
            f"Content-Length: {MAX_BODY_BYTES + 1}\r\n\r\n".encode()
        )
        answer = b""
        while b"exceeds" not in answer and (chunk := raw.recv(65536)):
            answer += chunk
    assert answer.startswith(b"HTTP/1.1 400") and b"exceeds" in answer
    assert client.get("/api/health").status_code == 200


def test_api_pins_parts_and_downloads_the_report(client, cli_summary):
    pinned = {"M6": {"motor": "SGM7J-04A"}, "M1": {"transmission": "HIWIN R16-10K3-FSCDIN"}}
    answer = client.post("/api/size", json={"pinned": pinned})
    assert answer.status_code == 200
    axes = answer.json()["axes"]
    assert axes["M6"]["motor"] == "SGM7J-04A"
    assert axes["M1"]["drivetrain"]["screw"]["name"] == "HIWIN R16-10K3-FSCDIN"
    bad = client.post("/api/size", json={"pinned": {"M7": {"motor": "x"}}})
    assert bad.status_code == 400 and "no axis 'M7'" in bad.json()["error"]
    unknown = client.post("/api/size", json={"pinned": {"M2": {"motor": "NOPE"}}})
    assert unknown.status_code == 422 and "M2: no motor 'NOPE'" in unknown.json()["error"]
    samples = client.post("/api/samples", json={})
    assert samples.status_code == 200
    assert samples.body.decode().splitlines()[0] == ",".join(SAMPLE_COLUMNS)
    report = client.post("/api/report", json={})
    with zipfile.ZipFile(io.BytesIO(report.body)) as archive:
        names = set(archive.namelist())
        assert {"servosizer-report/report.html", "servosizer-report/summary.json"} <= names
        summary = json.loads(archive.read("servosizer-report/summary.json"))
    assert _comparable(summary) == _comparable(cli_summary)
    # the page's pieces: the diagrams' data without the frames, the frames from the task alone
    whole = client.post("/api/workbench", json={}).json()
    diagrams = client.post("/api/diagrams", json={}).json()
    assert set(diagrams) == {"summary", "plot"} and diagrams["plot"] == whole["plot"]
    assert client.post("/api/frames", json={}).json() == {"frames": whole["frames"]}


def test_the_3d_views_bodies_close_the_loops(machine):
    """The drawn rods meet at P on the outrigger, and the tool starts at the TCP of the direct kinematics."""
    q = machine.random_states(50, seed=3)
    bodies = skeletons(machine, q)
    np.testing.assert_allclose(bodies["rod2"][:, -1], bodies["rod3"][:, -1], atol=1e-12)
    np.testing.assert_allclose(bodies["rod2"][:, -1], bodies["outrigger to P"][:, -1], atol=1e-12)
    tcp = machine.direct_kinematics(q).vector("tcp_", ("x", "y", "z"))
    np.testing.assert_allclose(bodies["tool"][:, 0], tcp, atol=1e-12)
    np.testing.assert_allclose(bodies["wrist"][:, -1], tcp, atol=1e-12)


def test_serve_binds_locally_by_default_and_warns_otherwise():
    assert is_local("127.0.0.1") and is_local("localhost") and is_local("::1")
    assert not is_local("0.0.0.0") and not is_local("192.168.1.5")


# -- the page in a browser (the browser fixture and the page helpers: tests/browser.py) -----------------
def _utilisation(page, axis: str, check: str) -> float:
    cell = page.locator(f'#checks-table tr[data-axis="{axis}"] td[data-check="{check}"]')
    return float(cell.get_attribute("data-utilisation"))


@pytest.mark.slow
def test_page_loads_without_errors_and_draws_every_axis(browser, server, cli_summary, tmp_path):
    context, page, errors = _open(browser, server)
    assert page.evaluate("document.body.dataset.state") == "ready"
    # the page fits its 1400-pixel window (the wide checks table scrolls in its own box)
    assert page.evaluate("document.documentElement.scrollWidth <= document.documentElement.clientWidth")
    # the six torque-speed diagrams: the subplots of one Plotly figure, one per axis with its motor
    layout = page.evaluate("document.getElementById('torque-speed').layout")
    assert all(f"xaxis{k}" in layout for k in ("", "2", "3", "4", "5", "6"))
    titles = [a["text"] for a in layout["annotations"]]
    for axis, record in cli_summary["axes"].items():
        assert f"<b>{axis}</b>: {record['motor']}" in titles
    # the time stamps along each operating curve (one trace of marks per axis): at that task's samples' times
    marks = page.evaluate(
        "document.getElementById('torque-speed').data.filter((t) => t.name.endsWith(' marks'))"
        ".map((t) => ({text: t.text, hover: t.hovertext}))"
    )
    assert len(marks) == 6
    for k, task in enumerate(cli_summary["tasks"]):
        times = page.evaluate(f"window.workbench.last.plot.tasks[{k}].t_s")
        stamps = [
            float(text)
            for text, hover in zip(marks[0]["text"], marks[0]["hover"], strict=True)
            if text and hover.startswith(f"{task['name']}: ")
        ]
        assert stamps[0] == 0.0 and 4 <= len(stamps) <= 9 and all(b > a for a, b in itertools.pairwise(stamps))
        assert all(min(abs(t - s) for t in times) < 5e-3 for s in stamps)
    for axis, record in cli_summary["axes"].items():
        row = page.locator(f'#selection-table tr[data-axis="{axis}"]')
        assert record["motor"] in row.inner_text()
        margin = record["margins"]["rms_torque"]
        assert _utilisation(page, axis, "rms_torque") == pytest.approx(1.0 - margin, rel=1e-9)
    page.screenshot(path=str(tmp_path / "workbench.png"), full_page=True)
    assert not errors, errors
    context.close()


@pytest.mark.slow
def test_an_edit_moves_a_check_to_the_value_size_gives(browser, server, tmp_path):
    """The checks and the selection table after an edit are the command line's, and so is the summary
    downloaded at once (the download waits for the edit's whole answer)."""
    context, page, errors = _open(browser, server)
    before = int(page.evaluate("document.body.dataset.updates"))
    field = page.locator('input[data-path="task.0.move.0.acceleration_m_s2"]')
    field.fill("3.0")
    field.dispatch_event("change")
    with page.expect_download() as download:
        page.locator('[data-download="summary"]').click()
    downloaded = json.loads(download.value.path().read_text())
    page.wait_for_function(f"Number(document.body.dataset.updates) > {before}", timeout=60_000)
    edited = tmp_path / "edited.toml"
    edited.write_text(TASK_TOML.replace("acceleration_m_s2 = 4.0", "acceleration_m_s2 = 3.0", 1))
    out = tmp_path / "report"
    result = CliRunner().invoke(main, ["size", "--task", str(edited), "--out", str(out)])
    assert result.exit_code == 0, result.output
    summary = json.loads((out / "summary.json").read_text())
    for axis in ("M1", "M2"):
        worst = max(
            (checks["rms_torque"]["utilisation"] for checks in summary["axes"][axis]["checks"].values()),
        )
        assert _utilisation(page, axis, "rms_torque") == pytest.approx(worst, rel=1e-9)
    for axis, record in summary["axes"].items():
        mine = downloaded["axes"][axis]
        assert (mine["motor"], mine["runner_up"], mine["rejected_smaller"]) == (
            record["motor"],
            record["runner_up"],
            record["rejected_smaller"],
        )
        assert mine["rms_torque_nm"] == pytest.approx(record["rms_torque_nm"], rel=1e-12)
    # the selection table, drawn from the answer's first part, is the command line's selection
    for row in selection_rows(summary):
        cells = page.locator(f'#selection-table tr[data-axis="{row.axis}"] td').all_inner_texts()
        parts = [row.axis, row.motor or "none passes", row.transmission or "-"]
        parts += [name or "-" for name in row.completion.values()]
        assert cells[: len(parts)] == parts
        assert cells[len(parts)] == f"{row.binding_short} ({row.binding_task})"
        assert float(cells[len(parts) + 1].rstrip(" %")) == pytest.approx(100 * row.utilisation, abs=0.051)
    assert not errors, errors
    context.close()


@pytest.mark.slow
def test_an_edit_drawn_in_place_shows_what_a_fresh_drawing_shows(browser, server):
    """An edit that changes only the numbers updates the diagrams in place (Plotly.animate): the page
    then shows the lines, points, texts, ticks and markers the same answer drawn afresh (Plotly.react)
    shows, and its pixels but where coincident marks are stacked in another order."""
    context, page, errors = _open(browser, server)
    page.wait_for_function("window.workbench.frames && document.body.dataset.state === 'ready'", timeout=60_000)
    before = screenshot_pixels(page, "#torque-speed")
    _edit(page, "task.1.move.0.acceleration_m_s2", "2.5")
    assert page.evaluate("document.getElementById('torque-speed').dataset.drawn") == "in place"
    in_place = screenshot_pixels(page, "#torque-speed")
    shown = page.evaluate(FIGURE_GEOMETRY, "torque-speed")
    assert differing_pixels(before, in_place) > 1000  # the edit moved the curves
    script = """async () => {
        const views = await import("./js/views.js");
        await views.drawPlots(window.workbench.last.plot);
        views.showFrame();
    }"""
    drawn_afresh(page, ["torque-speed"], script)
    afresh = screenshot_pixels(page, "#torque-speed")
    # the same lines, points, texts, ticks and markers; the pixels but where coincident marks are
    # stacked in another order (the points an update adds go on top)
    assert page.evaluate(FIGURE_GEOMETRY, "torque-speed") == shown
    assert differing_pixels(in_place, afresh) <= 0.05 * differing_pixels(before, in_place)
    assert not errors, errors
    context.close()


@pytest.mark.slow
def test_two_drawings_asked_at_once_both_finish_and_the_last_is_shown(browser, server):
    """Figures.update queues a figure's drawings: two asked before the first has ended both settle,
    in order, and the figure shows the second (two overlapping Plotly.animate never settle)."""
    context, page, errors = _open(browser, server)
    page.wait_for_function("window.workbench.frames && document.body.dataset.state === 'ready'", timeout=60_000)
    settled = page.evaluate(
        """async () => {
            const first = structuredClone(window.workbench.last.plot);
            const second = structuredClone(window.workbench.last.plot);
            for (const axis of second.axes) for (const c of axis.curves) c.torque_nm = c.torque_nm.map((v) => 0.5 * v);
            const log = [];
            const both = Promise.all([
                Figures.torqueSpeedGrid("torque-speed", first).then(() => log.push("first")),
                Figures.torqueSpeedGrid("torque-speed", second).then(() => log.push("second")),
            ]);
            await Promise.race([both, new Promise((resolve) => setTimeout(resolve, 10000))]);
            const div = document.getElementById("torque-speed");
            const curve = div.data.find((trace) => trace.name === second.tasks[0].task);
            return { log, shown: curve.y, wanted: second.axes[0].curves[0].torque_nm };
        }"""
    )
    assert settled["log"] == ["first", "second"]
    assert settled["shown"] == settled["wanted"]
    assert not errors, errors
    context.close()


def test_the_pages_answer_in_parts_is_the_apis_and_a_late_error_is_shown(browser, server, client, monkeypatch):
    """The page puts the answer's parts together into what /api/diagrams answers for the body it sent;
    an error met after the diagrams (while the runner-ups are looked for) is shown as a refusal."""
    from servosizer.sizing.selection import Settled, SizingError

    context, page, errors = _open(browser, server)
    _edit(page, "task.1.move.0.acceleration_m_s2", "2.95")
    body = page.evaluate("window.workbench.lastBody")
    assert body["task"]["task"][1]["move"][0]["acceleration_m_s2"] == 2.95
    assert page.evaluate("window.workbench.last") == client.post("/api/diagrams", json=body).json()

    def refused(self):
        raise SizingError("the runner-ups cannot be found", field="options")

    monkeypatch.setattr(Settled, "completed", refused)
    _edit(page, "task.1.move.0.acceleration_m_s2", "2.96", state="error")
    assert page.locator("#request-error").inner_text() == "the runner-ups cannot be found"
    assert page.evaluate("window.workbench.lastBody") is None  # nothing sized to simulate
    assert not errors, errors
    context.close()


@pytest.mark.slow
def test_bad_input_is_named_next_to_its_field(browser, server):
    context, page, errors = _open(browser, server)
    _edit(page, "task.0.move.0.acceleration_m_s2", "-4", state="error")
    message = page.locator('[id="error-task.0.move.0.acceleration_m_s2"]').inner_text()
    assert "acceleration_m_s2: Input should be greater than 0" in message
    _edit(page, "task.0.move.0.acceleration_m_s2", "4")
    _edit(page, "task.0.move.0.to_m", "0.80, 0.95, 2.9", state="error")
    assert "unreachable" in page.locator('[id="error-task.0.move.0.to_m"]').inner_text()
    _edit(page, "task.0.move.0.to_m", "0.80, 0.95, 1.10")  # the server kept running
    assert page.locator('[id="error-task.0.move.0.to_m"]').inner_text() == ""
    assert [e for e in errors if "422" not in e] == []  # the browser logs the 422 answers, nothing else
    context.close()


@pytest.mark.slow
def test_the_profile_kind_switches_to_an_s_curve(browser, server):
    context, page, errors = _open(browser, server)
    before = int(page.evaluate("document.body.dataset.updates"))
    page.locator('select[data-profile="task.0.move.0"]').select_option("S-curve")
    page.wait_for_function(f"Number(document.body.dataset.updates) > {before}", timeout=60_000)
    assert page.evaluate("document.body.dataset.state") == "ready"
    assert page.evaluate("window.workbench.task.task[0].move[0].jerk_m_s3") == 40.0
    assert page.locator('input[data-path="task.0.move.0.jerk_m_s3"]').count() == 1
    assert not errors, errors
    context.close()


@pytest.mark.slow
def test_two_sessions_do_not_see_each_others_edits(browser, server):
    first, page_a, _ = _open(browser, server)
    second, page_b, _ = _open(browser, server)
    before = _utilisation(page_b, "M1", "rms_torque")
    _edit(page_a, "task.1.move.0.acceleration_m_s2", "2.0")  # the triangular cycle: M1's worst RMS
    assert _utilisation(page_a, "M1", "rms_torque") != pytest.approx(before, rel=1e-6)
    _edit(page_b, "task.1.payload_kg", "10")  # B asks again, with its own task
    assert _utilisation(page_b, "M1", "rms_torque") == pytest.approx(before, rel=1e-12)
    assert page_b.locator('input[data-path="task.1.move.0.acceleration_m_s2"]').input_value() == "4"
    first.close()
    second.close()


@pytest.mark.slow
def test_the_time_slider_moves_the_3d_view_and_the_diagrams_marker(browser, server):
    context, page, errors = _open(browser, server)
    assert page.evaluate("document.getElementById('motion').data.length") == 15  # 14 bodies and the TCP path
    frames = page.evaluate("window.workbench.frames[0].t_s.length")
    page.locator("#time-slider").fill(str(frames // 3))
    page.locator("#time-slider").dispatch_event("input")
    t = page.evaluate(f"window.workbench.frames[0].t_s[{frames // 3}]")
    assert f"t = {t:.3f} s" in page.locator("#time-label").inner_text()
    find = "document.getElementById('torque-speed').data.find((t) => t.name === 'M2 instant')"
    page.wait_for_function(f"{find}.x.length === 1")
    marker = page.evaluate(find)
    curve = page.evaluate("window.workbench.last.plot.axes[1].curves[0]")
    times = page.evaluate("window.workbench.last.plot.tasks[0].t_s")
    nearest = int(np.argmin(np.abs(np.array(times) - t)))
    assert (marker["x"], marker["y"]) == ([curve["speed_rad_s"][nearest]], [curve["torque_nm"][nearest]])
    assert (marker["xaxis"], marker["yaxis"]) == ("x2", "y2")
    # on screen: M2's subplot's last trace holds one point, at the curve's sample
    points = "#torque-speed .subplot.x2y2 .scatterlayer .trace:last-child path.point"
    page.wait_for_function(f"document.querySelectorAll('{points}').length === 1")
    tool = page.evaluate("document.getElementById('motion').data[13]")  # the tool, at that instant
    expected = page.evaluate(f"window.workbench.frames[0].bodies.tool[{frames // 3}]")
    assert tool["x"] == [p[0] for p in expected]
    assert not errors, errors
    context.close()


@pytest.mark.slow
def test_edits_typed_in_a_burst_end_on_the_last_ones_answer_and_frames(browser, server):
    """Edits made while one is sized are sized once it is answered (the newest only); the 3D view's
    frames are asked for once no edit waits, and are those of the last edit's task."""
    context, page, errors = _open(browser, server)
    asked: list[str] = []
    page.on("request", lambda request: asked.append(request.url.rsplit("/", 1)[-1]) if "/api/" in request.url else None)
    held: list = []  # the first edit's request, held until the burst is typed: a burst however quick the server

    def hold_first(route) -> None:
        if held:
            route.continue_()
        else:
            held.append(route)

    page.route("**/api/diagrams", hold_first)
    before = int(page.evaluate("document.body.dataset.updates"))
    first_end = page.evaluate("window.workbench.frames[0].t_s.at(-1)")
    field = page.locator('input[data-path="task.0.move.0.acceleration_m_s2"]')
    for value in ("2.0", "2.5", "3.0", "3.5"):
        field.fill(value)
        field.dispatch_event("change")
    for _ in range(6000):  # at most a minute: the page must ask for the first edit
        if held:
            break
        page.wait_for_timeout(10)
    assert held, f"the first edit was not asked for: {asked}"
    assert page.evaluate("window.workbench.pending.task.task[0].move[0].acceleration_m_s2") == 3.5
    held[0].continue_()
    page.wait_for_function(
        f"Number(document.body.dataset.updates) > {before} && !window.workbench.running "
        "&& document.body.dataset.state === 'ready'",
        timeout=60_000,
    )
    assert page.evaluate("window.workbench.task.task[0].move[0].acceleration_m_s2") == 3.5
    sized = page.evaluate("window.workbench.lastBody.task.task[0].move[0].acceleration_m_s2")
    assert sized == 3.5
    # the frames shown are the last task's: the same duration as the diagrams' samples
    for k in range(2):
        frame_end = page.evaluate(f"window.workbench.frames[{k}].t_s.at(-1)")
        plot_end = page.evaluate(f"window.workbench.last.plot.tasks[{k}].t_s.at(-1)")
        assert frame_end == pytest.approx(plot_end, abs=1e-5)  # the diagrams' times to six digits
    assert abs(page.evaluate("window.workbench.frames[0].t_s.at(-1)") - first_end) > 1e-3  # the edited task's
    # the first edit and the newest sized, the two between overtaken; frames for the newest alone
    assert asked.count("diagrams") == 2, asked
    assert asked.count("frames") == 1, asked
    assert not errors, errors
    context.close()


@pytest.mark.slow
def test_pinning_the_choice_keeps_every_figure(browser, server):
    context, page, errors = _open(browser, server)
    before = {axis: _utilisation(page, axis, "rms_torque") for axis in ("M1", "M2", "M3", "M4", "M5", "M6")}
    count = int(page.evaluate("document.body.dataset.updates"))
    page.locator("#pin-all").click()
    page.wait_for_function(f"Number(document.body.dataset.updates) > {count}", timeout=60_000)
    after = {axis: _utilisation(page, axis, "rms_torque") for axis in before}
    assert after == pytest.approx(before, rel=1e-12)
    assert page.locator('#pin-fields select[data-axis="M1"][data-kind="motor"]').input_value() != ""
    assert not errors, errors
    context.close()


def _median_edit_ms(page, edits: int = 20) -> float:
    """The median of ``edits`` edits, from the change to the page redrawn with the sizing's answer."""
    page.evaluate("window.workbench.latencies = []")
    for k in range(edits):
        _edit(page, "task.1.move.0.acceleration_m_s2", f"{3.0 + 0.05 * k:.2f}")
    return statistics.median(page.evaluate("window.workbench.latencies"))


@pytest.mark.slow
@pytest.mark.skipif(not os.environ.get("SERVOSIZER_WORKBENCH_LATENCY"), reason="a benchmark, not a test")
def test_latency_of_an_edit(browser, server):
    """SERVOSIZER_WORKBENCH_LATENCY=1: the medians of 20 edits, from the change to the page redrawn with
    the final choice (its diagrams, checks and selection table), and to the whole answer in (the
    summary, with the runner-ups and the candidates tried); with the drive trains chosen
    automatically, and with every axis pinned."""
    context, page, _ = _open(browser, server)
    automatic = _median_edit_ms(page)
    whole = statistics.median(page.evaluate("window.workbench.answerLatencies.slice(-20)"))
    count = int(page.evaluate("document.body.dataset.updates"))
    page.locator("#pin-all").click()
    page.wait_for_function(f"Number(document.body.dataset.updates) > {count}", timeout=60_000)
    pinned = _median_edit_ms(page)
    print(
        f"\nworkbench edit latency, median of 20: automatic selection {automatic:.0f} ms (the whole answer "
        f"{whole:.0f} ms); "
        f"every axis pinned {pinned:.0f} ms (pace {interpreter_pace_ms():.0f} ms after)"
    )
    context.close()
