"""The page in a real browser (Playwright driving Debian's chromium): the browser, a page opened on
the server, a field edited. The ``browser`` fixture is in conftest.py."""

from __future__ import annotations

import os
import shutil
from collections.abc import Iterator

import pytest


def chromium_executable() -> str | None:
    return shutil.which("chromium") or shutil.which("chromium-browser")


def launched_browser() -> Iterator:
    """chromium for the module's tests; skipped without it unless SERVOSIZER_REQUIRE_BROWSER is set."""
    executable = chromium_executable()
    if executable is None:
        if os.environ.get("SERVOSIZER_REQUIRE_BROWSER"):
            pytest.fail("chromium is required (SERVOSIZER_REQUIRE_BROWSER is set) but not installed")
        pytest.skip("chromium not installed (CI installs it and sets SERVOSIZER_REQUIRE_BROWSER)")
    from playwright.sync_api import sync_playwright

    with sync_playwright() as playwright:
        instance = playwright.chromium.launch(executable_path=executable, args=["--no-sandbox"])
        yield instance
        instance.close()


def open_page(browser, url: str):
    """A fresh page on ``url`` once its first answer is drawn, and the list its console errors go to."""
    context = browser.new_context(viewport={"width": 1400, "height": 1000})
    page = context.new_page()
    errors: list[str] = []
    page.on("console", lambda message: errors.append(message.text) if message.type == "error" else None)
    page.on("pageerror", lambda error: errors.append(str(error)))
    page.goto(url)
    page.wait_for_function("document.body.dataset.updates === '1'", timeout=60_000)
    return context, page, errors


def edit_field(page, path: str, value: str, *, state: str = "ready") -> None:
    """Type ``value`` into the task field ``path`` and wait for the page's answer."""
    before = int(page.evaluate("document.body.dataset.updates"))
    field = page.locator(f'input[data-path="{path}"]')
    field.fill(value)
    field.dispatch_event("change")
    page.wait_for_function(f"Number(document.body.dataset.updates) > {before}", timeout=60_000)
    assert page.evaluate("document.body.dataset.state") == state


def screenshot_pixels(page, selector: str):
    """The element's screenshot as an (h, w, 3) array of integers."""
    import io

    import numpy as np
    from PIL import Image

    return np.asarray(Image.open(io.BytesIO(page.locator(selector).screenshot())).convert("RGB")).astype(int)


def drawn_afresh(page, ids: list[str], redraw: str) -> None:
    """Purge the figures ``ids`` and draw them afresh by ``redraw`` (a page script: an async arrow
    function), as a first drawing does, then wait for the paint."""
    page.evaluate(
        """async ([ids, redraw]) => {
            for (const id of ids) { Plotly.purge(id); delete document.getElementById(id).dataset.outline; }
            await (eval(redraw))();
            for (const id of ids) {
                if (document.getElementById(id).dataset.drawn !== "afresh") throw new Error(id + " not afresh");
            }
            await new Promise((r) => requestAnimationFrame(() => setTimeout(r, 0)));
        }""",
        [ids, redraw],
    )


#: What a Plotly figure shows, read from its SVG: every trace's line, its points and their texts with
#: their positions (sorted: the order they are stacked in is left out), the axes' tick labels.
FIGURE_GEOMETRY = """(id) => {
    const root = document.getElementById(id);
    const attr = (node, name) => node.getAttribute(name) || "";
    const point = (p) => attr(p, "transform") + attr(p, "d") + attr(p, "style");
    const text = (t) => `${t.textContent}@${attr(t, "transform")}${attr(t, "x")},${attr(t, "y")}${attr(t, "style")}`;
    const traces = [...root.querySelectorAll(".scatterlayer .trace")].map((trace) => ({
        lines: [...trace.querySelectorAll("path.js-line")].map((p) => attr(p, "d")),
        points: [...trace.querySelectorAll("path.point")].map(point).sort(),
        texts: [...trace.querySelectorAll("g.textpoint text")].map(text).sort(),
    }));
    const ticks = [...root.querySelectorAll(".xtick text, .ytick text")].map(text);
    const shapes = [...root.querySelectorAll(".shapelayer path")].map((p) => attr(p, "d"));
    return { traces, ticks, shapes };
}"""


def differing_pixels(a, b) -> int:
    """How many pixels two equal-sized screenshots differ in (all of them where the sizes differ)."""
    if a.shape != b.shape:
        return max(a.size, b.size) // 3
    return int((abs(a - b).sum(axis=2) > 0).sum())
