"""The workbench's simulation view in a real browser: it simulates the sized machine as `servosizer
simulate` does (the same figures), and a gain edit changes the tracking error it shows."""

from __future__ import annotations

import json
import os
import statistics

import pytest
from click.testing import CliRunner
from servosizer_bench.sizing import interpreter_pace_ms

from servosizer.cli import main

from .browser import FIGURE_GEOMETRY, differing_pixels, drawn_afresh, open_page, screenshot_pixels


def _cli_tracking_errors(tmp_path, *options: str) -> dict[str, float]:
    out = tmp_path / f"simulation{len(list(tmp_path.iterdir()))}"
    result = CliRunner().invoke(main, ["simulate", *options, "--out", str(out)])
    assert result.exit_code == 0, result.output
    summary = json.loads((out / "summary.json").read_text())
    return {task["task"]: task["tcp_error_peak_m"] for task in summary["tasks"]}


def _shown_tracking_errors(page) -> dict[str, float]:
    rows = page.locator("#simulation-table tr[data-task]")
    return {
        rows.nth(k).get_attribute("data-task"): float(rows.nth(k).get_attribute("data-tcp-error-peak-m"))
        for k in range(rows.count())
    }


def _wait_for_simulation(page, count: int) -> None:
    page.wait_for_function(
        f"Number(document.body.dataset.simulations || 0) >= {count} && document.body.dataset.simulation === 'ready'",
        timeout=120_000,
    )


@pytest.mark.slow
def test_the_simulation_view_is_simulate_and_follows_a_gain_edit(browser, server, tmp_path):
    context, page, errors = open_page(browser, server)
    _wait_for_simulation(page, 1)
    shown = _shown_tracking_errors(page)
    expected = _cli_tracking_errors(tmp_path)
    assert shown.keys() == expected.keys() and len(shown) == 2
    for task, value in expected.items():
        assert shown[task] == pytest.approx(value, rel=1e-9)
    # the figures: the tracking error against time with units, six torque-speed subplots with their motors
    layout = page.evaluate("document.getElementById('simulation-error').layout")
    assert layout["xaxis"]["title"]["text"] == "time t [s]" and "[mm]" in layout["yaxis"]["title"]["text"]
    torque = page.evaluate("document.getElementById('simulation-torque').layout")
    assert all(f"xaxis{k}" in torque for k in ("", "2", "3", "4", "5", "6"))
    # a gain edit: the view simulates again without a new sizing, and shows simulate's new figures
    updates = page.evaluate("document.body.dataset.updates")
    field = page.locator("#sim-bandwidth")
    field.fill("20")
    field.dispatch_event("change")
    _wait_for_simulation(page, 2)
    edited = _shown_tracking_errors(page)
    faster = _cli_tracking_errors(tmp_path, "--bandwidth-hz", "20")
    for task, value in faster.items():
        assert edited[task] == pytest.approx(value, rel=1e-9)
        assert edited[task] < 0.8 * shown[task]  # a stiffer loop tracks closer
    assert page.evaluate("document.body.dataset.updates") == updates  # no sizing was asked for
    assert not errors, errors
    context.close()


@pytest.mark.slow
def test_a_gain_edit_drawn_in_place_shows_what_a_fresh_drawing_shows(browser, server):
    """A gain edit updates the simulation's figures in place (Plotly.animate, the ranges with them):
    they then show what the same answer drawn afresh (Plotly.react) shows."""
    context, page, errors = open_page(browser, server)
    _wait_for_simulation(page, 1)
    figures = ["simulation-error", "simulation-torque"]
    before = {f: screenshot_pixels(page, f"#{f}") for f in figures}
    field = page.locator("#sim-bandwidth")
    field.fill("5")
    field.dispatch_event("change")
    _wait_for_simulation(page, 2)
    shown, in_place = {}, {}
    for figure in figures:
        assert page.evaluate(f"document.getElementById('{figure}').dataset.drawn") == "in place"
        shown[figure] = page.evaluate(FIGURE_GEOMETRY, figure)
        in_place[figure] = screenshot_pixels(page, f"#{figure}")
        assert differing_pixels(before[figure], in_place[figure]) > 1000  # a softer loop: other curves
    script = """async () => {
        const simulation = await import("./js/simulation.js");
        await simulation.drawSimulation(window.workbench.simulation);
    }"""
    drawn_afresh(page, figures, script)
    for figure in figures:
        assert page.evaluate(FIGURE_GEOMETRY, figure) == shown[figure], figure
        afresh = screenshot_pixels(page, f"#{figure}")
        assert differing_pixels(in_place[figure], afresh) <= 0.05 * differing_pixels(before[figure], in_place[figure])
    assert not errors, errors
    context.close()


@pytest.mark.slow
@pytest.mark.skipif(not os.environ.get("SERVOSIZER_WORKBENCH_LATENCY"), reason="a benchmark, not a test")
def test_latency_of_a_gain_edit(browser, server):
    """SERVOSIZER_WORKBENCH_LATENCY=1: the median of 20 gain edits, from the change to the redrawn simulation view."""
    context, page, _ = open_page(browser, server)
    _wait_for_simulation(page, 1)
    page.evaluate("window.workbench.simulationLatencies = []")
    field = page.locator("#sim-bandwidth")
    for k in range(20):
        field.fill(f"{8.0 + 0.5 * k:g}")
        field.dispatch_event("change")
        _wait_for_simulation(page, k + 2)
    latencies = page.evaluate("window.workbench.simulationLatencies")
    pace = interpreter_pace_ms()
    median = statistics.median(latencies)
    print(f"\nsimulation view, median of 20 gain edits: {median:.0f} ms (pace {pace:.0f} ms after)")
    context.close()
