"""``servosizer size``: the report directory, its JSON and CSV, rendering in a real browser, refusals."""

from __future__ import annotations

import csv
import io
import json
import os
import shutil
import subprocess

import jsonschema
import numpy as np
import pytest
from click.testing import CliRunner

from servosizer.cli import main
from servosizer.io.output_directory import MARKER
from servosizer.io.tables import csv_numbers_text
from servosizer.report.summary import SAMPLE_COLUMNS
from servosizer.sizing.kinds import CHECKS

from .conftest import ROOT, assert_matches_schema

CHROMIUM_FLAGS = (
    "--headless",
    "--no-sandbox",
    "--disable-gpu",
    "--disable-quic",
    "--no-first-run",
    "--disable-background-networking",
    "--disable-component-update",
    "--disable-sync",
)


@pytest.fixture(scope="module")
def report(tmp_path_factory):
    out = tmp_path_factory.mktemp("run") / "servosizer-report"
    result = CliRunner().invoke(main, ["size", "--out", str(out)])
    assert result.exit_code == 0, result.output
    return out, result.output


def test_report_directory(report):
    out, output = report
    assert {p.name for p in out.iterdir()} == {"report.html", "summary.json", "samples.csv", MARKER}
    summary = json.loads((out / "summary.json").read_text())
    for name, record in summary["axes"].items():  # the summary goes to stdout too
        assert any(name in line and record["motor"] in line for line in output.splitlines()), name
    assert "warning" not in output  # the reference task lies inside the ranges (beta 46.2 deg of +-50)
    assert all(task["warnings"] == [] for task in summary["tasks"])


def test_summary_json_matches_its_schema(report):
    out, _ = report
    summary = assert_matches_schema(out / "summary.json", "sizing-summary.json")
    broken = json.loads(json.dumps(summary))
    broken["axes"]["M1"]["checks"]["trapezoidal"]["speed"]["utilisation"] = "high"
    with pytest.raises(jsonschema.ValidationError):  # the schema does reject what it does not describe
        jsonschema.validate(broken, json.loads((ROOT / "docs/schema/sizing-summary.json").read_text()))


def test_summary_json(report, machine):
    out, _ = report
    summary = json.loads((out / "summary.json").read_text())
    assert summary["complete"] is True
    assert summary["model"]["sha256"] == machine.model.hash
    assert [t["name"] for t in summary["tasks"]] == ["trapezoidal", "triangular"]
    with (out / "samples.csv").open() as handle:
        rows = list(csv.DictReader(handle))
    for name in ("M1", "M2", "M3", "M4", "M5", "M6"):
        record = summary["axes"][name]
        assert record["motor"]
        # the axis's figures are those of the samples written beside the summary (another path)
        k = name[1]
        torque = np.array([float(r[f"M{k}_nm"]) for r in rows])
        assert record["peak_torque_nm"] == pytest.approx(np.abs(torque).max(), rel=1e-12)
        assert record["peak_speed_rad_s"] == pytest.approx(max(abs(float(r[f"w{k}_rad_s"])) for r in rows), rel=1e-12)
        rms_by_task = []
        for task in ("trapezoidal", "triangular"):
            t = np.array([float(r["t_s"]) for r in rows if r["task"] == task])
            m = np.array([float(r[f"M{k}_nm"]) for r in rows if r["task"] == task])
            rms_by_task.append(np.sqrt(np.trapezoid(m**2, t) / (t[-1] - t[0])))
        assert record["rms_torque_nm"] == pytest.approx(max(rms_by_task), rel=1e-12)
        assert set(record["margins"]) == set(CHECKS)
        deciding = []
        for check in CHECKS:
            entries = [record["checks"][task][check] for task in ("trapezoidal", "triangular")]
            for entry in entries:
                if entry["status"] == "not checked":
                    assert entry["utilisation"] is None and entry["detail"].startswith("not checked: ")
                    assert check in record["not_checked"]
            used = [e["utilisation"] for e in entries if e["status"] != "not checked" and e["utilisation"] is not None]
            if used:  # the margin of the worst task
                assert record["margins"][check] == pytest.approx(1.0 - max(used), rel=1e-12)
                deciding += [] if CHECKS[check].advisory else [(max(used), check)]
        # the binding check is the highest utilisation among the deciding checks made
        assert (record["binding"]["utilisation"], record["binding"]["check"]) == max(deciding)
        # the bill of materials: every part with its source; the drive parameters the dynamics used
        train = record["drivetrain"]
        parts = [train[k] for k in ("motor", "screw", "gearhead", "amplifier", "resistor") if train[k]]
        assert train["motor"]["name"] == record["motor"]
        assert (train["screw"] is not None) == (name in ("M1", "M2", "M3"))
        assert (train["gearhead"] is not None) == (name in ("M4", "M5", "M6"))
        assert train["amplifier"] is not None
        for part in parts:
            assert part["source"]["title"] and part["source"]["address"].startswith("http")
        assert record["rated_power_w"] == train["motor"]["rated_power_w"]
    assert summary["total_rated_power_w"] == sum(summary["axes"][a]["rated_power_w"] for a in summary["axes"])
    drive = summary["drive"]
    assert (
        len(drive["lead_m"]) == 3 and len(drive["shaft_inertia_kg_m2"]) == 6 and len(drive["friction_torque_nm"]) == 6
    )
    assert np.array(drive["wrist_reduction"]).shape == (3, 3)
    for axis in ("M1", "M2", "M3"):
        k = int(axis[1]) - 1
        assert drive["lead_m"][k] == summary["axes"][axis]["drivetrain"]["screw"]["lead_m"]


def test_samples_csv_holds_every_sample(report):
    out, _ = report
    summary = json.loads((out / "summary.json").read_text())
    with (out / "samples.csv").open() as handle:
        rows = list(csv.DictReader(handle))
    assert tuple(rows[0]) == SAMPLE_COLUMNS
    assert len(rows) == sum(t["samples"] for t in summary["tasks"])
    torque = np.array([float(r["M2_nm"]) for r in rows])
    assert np.abs(torque).max() == pytest.approx(summary["axes"]["M2"]["peak_torque_nm"], rel=1e-15)


def test_numbers_csv_is_the_csv_modules_text_and_reads_back_bit_for_bit():
    cells = [("trapezoidal", "p1 -> p2"), ("a,b", 'say "x"'), ("line\nbreak", ""), ("trapezoidal", "p1 -> p2")]
    numbers = [
        [1.0, -0.0, 5e-324],
        [1.7976931348623157e308, float("nan"), -float("inf")],
        [0.1, 2.0 / 3.0, 1e-5],
        [3.0],
    ]
    header = ("task", "move, name", "a", "b", "c")
    rows = list(zip(cells, numbers, strict=True))
    text = csv_numbers_text(header, rows)
    buffer = io.StringIO()
    csv.writer(buffer, lineterminator="\n").writerows([header, *([*c, *map(repr, n)] for c, n in rows)])
    assert text == buffer.getvalue()
    read = list(csv.reader(io.StringIO(text)))
    assert tuple(read[0]) == header
    for (expected_cells, expected), row in zip(rows, read[1:], strict=True):
        assert tuple(row[:2]) == expected_cells
        got = np.array([float(v) for v in row[2:]])
        assert got.tobytes() == np.array(expected).tobytes()


def _chromium() -> str | None:
    return shutil.which("chromium") or shutil.which("chromium-browser")


def render_in_chromium(page, tmp_path, figures: int) -> None:
    """Open ``page`` in headless chromium: every figure decodes, no console error, a screenshot is drawn."""
    browser = _chromium()
    if browser is None:
        if os.environ.get("SERVOSIZER_REQUIRE_BROWSER"):
            pytest.fail("chromium is required (SERVOSIZER_REQUIRE_BROWSER is set) but not installed")
        pytest.skip("chromium not installed (CI installs it and sets SERVOSIZER_REQUIRE_BROWSER)")
    command = [
        browser,
        *CHROMIUM_FLAGS,
        f"--user-data-dir={tmp_path / 'profile'}",
        "--virtual-time-budget=5000",
        "--enable-logging=stderr",
        "--v=0",
        "--dump-dom",
        page.as_uri(),
    ]
    done = subprocess.run(command, capture_output=True, text=True, timeout=120, check=False)
    assert done.returncode == 0, done.stderr[-2000:]
    dom = done.stdout
    assert 'data-figures="ok"' in dom, "a figure failed to decode in the browser"
    assert f'data-figure-count="{figures}"' in dom
    assert "Uncaught" not in done.stderr and "Not allowed to load" not in done.stderr
    screenshot = tmp_path / "page.png"
    subprocess.run(
        [
            browser,
            *CHROMIUM_FLAGS,
            f"--user-data-dir={tmp_path / 'profile2'}",
            "--window-size=1280,2000",
            f"--screenshot={screenshot}",
            page.as_uri(),
        ],
        capture_output=True,
        timeout=120,
        check=True,
    )
    assert screenshot.stat().st_size > 10_000


@pytest.mark.slow
def test_report_renders_in_headless_chromium(report, tmp_path):
    """Ten interactive figures (six torque-speed diagrams, the utilisation map, two time histories, the
    3D view), drawn offline: plotly.js and the numbers are in the file, which loads nothing else."""
    out, _ = report
    html = (out / "report.html").read_text()
    assert "<img" not in html and 'src="http' not in html and "src='http" not in html
    render_in_chromium(out / "report.html", tmp_path, figures=10)


def test_png_figures_for_print(tmp_path):
    out = tmp_path / "report"
    result = CliRunner().invoke(main, ["size", "--png", "--out", str(out)])
    assert result.exit_code == 0, result.output
    figures = sorted(p.name for p in (out / "figures").iterdir())
    assert len(figures) == 1 + 6 + 2 * 2 and all(name.endswith(".png") for name in figures)


def test_bad_catalog_writes_nothing_and_keeps_the_previous_report(report, tmp_path):
    out, _ = report
    before = (out / "summary.json").read_bytes()
    bad = tmp_path / "bad.toml"
    text = (ROOT / "src/servosizer/data/motors-representative.toml").read_text()
    bad.write_text(text.replace("[0, 0.557], [4500, 0.557]", "[0, 0.557], [4500, 0.9]", 1))
    result = CliRunner().invoke(main, ["size", "--catalog", str(bad), "--out", str(out)])
    assert result.exit_code == 1
    assert "LI-0050" in result.output and "peak_curve_rpm_nm" in result.output
    assert (out / "summary.json").read_bytes() == before
    fresh = tmp_path / "never"
    result = CliRunner().invoke(main, ["size", "--catalog", str(bad), "--out", str(fresh)])
    assert result.exit_code == 1 and not fresh.exists()
    assert not [p for p in tmp_path.iterdir() if p.name.startswith(".never")]


def test_unreachable_task_is_refused_with_move_and_time(tmp_path):
    task = tmp_path / "far.toml"
    task.write_text(
        (ROOT / "tests/data/pick-and-place.toml")
        .read_text()
        .replace("to_m = [0.90, 0.45, 0.90]", "to_m = [0.90, 0.45, 2.9]")
    )
    out = tmp_path / "report"
    result = CliRunner().invoke(main, ["size", "--task", str(task), "--out", str(out)])
    assert result.exit_code == 1
    assert "move[2] 'lift' (linear), at t = " in result.output
    assert not out.exists()


def test_no_passing_motor_exits_3_with_a_report(tmp_path):
    catalog = tmp_path / "tiny.toml"
    text = (ROOT / "src/servosizer/data/motors-representative.toml").read_text()
    head, *motors = text.split("[[motor]]")
    catalog.write_text(head + "[[motor]]" + motors[0])
    out = tmp_path / "report"
    result = CliRunner().invoke(main, ["size", "--catalog", str(catalog), "--out", str(out)])
    assert result.exit_code == 3, result.output
    summary = json.loads((out / "summary.json").read_text())
    assert summary["complete"] is False
    assert summary["axes"]["M1"]["motor"] is None and summary["axes"]["M1"]["no_motor_passes"]


def test_compiled_templates_are_kept_in_the_users_cache_and_an_unwritable_one_is_passed_by(tmp_path, monkeypatch):
    from jinja2 import Environment

    from servosizer.report import html

    monkeypatch.setenv("XDG_CACHE_HOME", str(tmp_path))
    html._environment.cache_clear()
    try:
        first = html._environment().get_template("report.html.j2")
        assert len(list((tmp_path / "servosizer" / "templates").iterdir())) == 1
        html._environment.cache_clear()
        with monkeypatch.context() as patched:  # the second process's environment compiles nothing
            patched.setattr(Environment, "compile", lambda *a, **k: pytest.fail("compiled again"))
            again = html._environment().get_template("report.html.j2")
        assert again.root_render_func.__code__.co_code == first.root_render_func.__code__.co_code
        blocked = tmp_path / "blocked"
        blocked.write_text("a file where the cache directory would be")
        monkeypatch.setenv("XDG_CACHE_HOME", str(blocked))
        html._environment.cache_clear()
        unkept = html._environment().get_template("report.html.j2")
        assert unkept.root_render_func.__code__.co_code == first.root_render_func.__code__.co_code
    finally:
        html._environment.cache_clear()
