"""Task files: the shipped reference task, a user cycle with every kind of move, and refusals."""

from __future__ import annotations

import tomllib

import numpy as np
import pytest

from servosizer.motion.task_file import TaskError, load_tasks, parse_tasks
from servosizer.motion.task_motion import task_motions

from .conftest import ROOT
from .inputs import reference_line

CYCLE = ROOT / "tests/data/pick-and-place.toml"


def test_shipped_task_file_is_the_reference_task(machine):
    """A duty cycle of the reference line: out with each profile, a dwell, back along the same line, a dwell."""
    motions = {m.name: m for m in task_motions(machine, load_tasks())}
    for name in ("trapezoidal", "triangular"):
        move = reference_line(name)
        expected = move.actuator_motion(machine, 1000.0, check_ranges=False)
        got = motions[name]
        assert got.repeat and got.required_life_h == 20000.0
        assert [s.kind for s in got.segments] == ["linear", "dwell", "linear", "dwell"]
        out, dwell, back, rest = got.segments
        k = slice(out.first, out.stop)
        np.testing.assert_allclose(got.t[k], expected.t, rtol=0, atol=1e-12)
        np.testing.assert_allclose(got.q[k], expected.q, rtol=0, atol=1e-12)
        np.testing.assert_allclose(got.qd[k], expected.qd, rtol=0, atol=1e-9)
        np.testing.assert_allclose(got.qdd[k], expected.qdd, rtol=0, atol=1e-9)
        # the way back is the way out reversed in time (a symmetric profile)
        b = slice(back.first, back.stop)
        np.testing.assert_allclose(got.q[b], expected.q[::-1], rtol=0, atol=1e-9)
        np.testing.assert_allclose(got.qd[b], -expected.qd[::-1], rtol=0, atol=1e-6)
        for pause in (dwell, rest):
            assert pause.end_s - pause.start_s == pytest.approx(0.5)
            assert np.all(got.qd[pause.first : pause.stop] == 0.0)
        np.testing.assert_allclose(got.q[-1], got.q[0], atol=1e-9)  # a cycle ends where it starts
        assert np.all(got.payload_kg == 10.0)
        # The reference line reaches beta = 46.2 deg, inside the +-50 deg range: no warning.
        assert got.warnings == []


def test_user_cycle_with_every_kind_of_move(machine):
    (motion,) = task_motions(machine, load_tasks(CYCLE))
    kinds = [s.kind for s in motion.segments]
    assert kinds == ["linear", "dwell", "linear", "joint", "dwell", "actuator", "joint"]
    assert np.all(np.diff(motion.t) >= 0)
    # each move starts where the last one ended, at rest
    for previous, segment in zip(motion.segments, motion.segments[1:], strict=False):
        np.testing.assert_allclose(motion.q[segment.first], motion.q[previous.stop - 1], atol=1e-9)
        assert segment.start_s == pytest.approx(previous.end_s)
        assert np.all(motion.qd[segment.first] == 0.0)
    # payload per move: picked up after the grip, put down before the return
    by_name = {s.label.split("'")[1]: s for s in motion.segments}
    assert np.all(motion.payload_kg[by_name["lift"].first : by_name["lift"].stop] == 10.0)
    assert np.all(motion.payload_kg[by_name["approach"].first : by_name["approach"].stop] == 0.0)
    assert np.all(motion.payload_kg[by_name["return"].first : by_name["return"].stop] == 0.0)
    # a dwell is rest: exactly zero rates
    grip = by_name["grip"]
    assert np.all(motion.qd[grip.first : grip.stop] == 0.0) and np.all(motion.qdd[grip.first : grip.stop] == 0.0)
    # the linear approach is a straight vertical line of the TCP
    tcp = machine.direct_kinematics(motion.q[: by_name["approach"].stop]).vector("tcp_", ("x", "y", "z"))
    np.testing.assert_allclose(tcp[:, :2], np.broadcast_to(tcp[:1, :2], tcp[:, :2].shape), atol=1e-9)
    assert tcp[-1, 2] == pytest.approx(0.75, abs=1e-9)
    # a cycle returns to its start
    np.testing.assert_allclose(motion.q[-1], motion.q[0], atol=1e-9)
    assert motion.repeat


def _cycle_data() -> dict:
    return tomllib.loads(CYCLE.read_text())


def _build(machine, data, source="my-task.toml"):
    return task_motions(machine, parse_tasks(data, source))


def test_unreachable_move_names_the_move_and_the_time(machine):
    data = _cycle_data()
    data["task"][0]["move"][2]["to_m"] = [0.90, 0.45, 2.5]  # lift far out of reach
    with pytest.raises(TaskError) as error:
        _build(machine, data)
    text = str(error.value)
    assert "my-task.toml" in text and "'pick-and-place'" in text
    assert "move[2] 'lift' (linear)" in text
    time = float(text.split("at t = ")[1].split(" s")[0])
    assert 0.747 < time < 0.747 + 1.75 / 0.8 + 0.8 / 3.0  # during the lift (1.75 m at 0.8 m/s, 3 m/s²)


def test_range_violation_is_refused_unless_allowed(machine):
    data = _cycle_data()
    data["task"][0]["move"][3]["to_deg"][1] = 55.0  # beta beyond its +-50 deg
    with pytest.raises(TaskError, match=r"move\[3\] 'carry' \(joint\).*beta"):
        _build(machine, data)
    data["task"][0]["allow_range_violations"] = True
    data["task"][0]["repeat"] = True
    (motion,) = _build(machine, data)
    assert any("beta" in w and "move[3]" in w for w in motion.warnings)


def test_a_cycle_must_return_to_its_start(machine):
    data = _cycle_data()
    data["task"][0]["move"].pop()  # no final settle: the strokes end 1e-7 m off
    data["task"][0]["move"][-1]["strokes_m"] = [0.70, 0.705195, 0.705195]
    with pytest.raises(TaskError, match="cycle must return"):
        _build(machine, data)


@pytest.mark.parametrize(
    ("change", "message"),
    [
        (lambda t: t["move"][1].__setitem__("type", "jump"), "move[1] ('grip')"),
        (lambda t: t["move"][0].pop("to_m"), "move[0] ('approach').to_m: missing field"),
        (lambda t: t["move"][0].__setitem__("acceleration_m_s2", -1.0), "greater than 0"),
        (lambda t: t.__setitem__("start", {}), "give exactly one of"),
        (lambda t: t["move"][3]["speed_deg_s"].pop(), "move[3] ('carry').speed_deg_s"),
    ],
)
def test_malformed_task_file_names_task_move_and_field(machine, change, message):
    data = _cycle_data()
    change(data["task"][0])
    with pytest.raises(TaskError) as error:
        _build(machine, data)
    assert "my-task.toml" in str(error.value)
    assert message in str(error.value)


def test_unreadable_task_file(tmp_path):
    with pytest.raises(TaskError, match="cannot read"):
        load_tasks(tmp_path / "none.toml")


def _sampled_task(tmp_path, rows: np.ndarray, file: str = "m.csv", start: np.ndarray | None = None):
    from servosizer.studies.optimize.motions import MOTION_COLUMNS

    header = ",".join(MOTION_COLUMNS[:19])
    (tmp_path / "m.csv").write_text(header + "\n" + "\n".join(",".join(f"{v:.17g}" for v in r) for r in rows) + "\n")
    q0 = rows[0, 1:7] if start is None else start
    wrist = ", ".join(f"{v:.17g}" for v in np.degrees(q0[3:]))
    text = (
        f'[[task]]\nname = "s"\nstart = {{ strokes_m = [{", ".join(f"{v:.17g}" for v in q0[:3])}], '
        f'wrist_deg = [{wrist}] }}\n[[task.move]]\ntype = "sampled"\nfile = "{file}"\n'
    )
    (tmp_path / "s.toml").write_text(text)
    return tmp_path / "s.toml"


def test_a_sampled_move_is_taken_as_given_and_its_bad_rows_are_named(machine, tmp_path):
    line = reference_line("trapezoidal").actuator_motion(machine, 500.0, check_ranges=False)
    rows = np.column_stack([line.t + 3.0, line.q, line.qd, line.qdd])
    motion = task_motions(machine, load_tasks(_sampled_task(tmp_path, rows)))[0]
    np.testing.assert_allclose(motion.t, line.t, rtol=0, atol=1e-12)  # its own times, from 0
    np.testing.assert_array_equal(motion.q, line.q)
    assert [s.kind for s in motion.segments] == ["sampled"]
    bad = rows.copy()
    bad[5, 9] = np.nan
    with pytest.raises(TaskError, match=r"move\[0\]: m.csv, row 6: qd_s3 is not finite"):
        load_tasks(_sampled_task(tmp_path, bad))
    bad = rows.copy()
    bad[7, 0] = bad[6, 0]
    with pytest.raises(TaskError, match=r"row 8: t_s must increase"):
        load_tasks(_sampled_task(tmp_path, bad))
    with pytest.raises(TaskError, match=r"m.csv starts 0.01 away from where the last move ended in s1"):
        task_motions(machine, load_tasks(_sampled_task(tmp_path, rows, start=rows[0, 1:7] + [0.01, 0, 0, 0, 0, 0])))
    with pytest.raises(TaskError, match=r"must be a file name relative to the task file"):
        load_tasks(_sampled_task(tmp_path, rows, file="../m.csv"))
    with pytest.raises(TaskError, match=r"m.csv: row 1 \(line 2\) has 10 cells, the header 19"):
        load_tasks(_sampled_task(tmp_path, rows[:, :10]))
    # without a directory (the workbench): refused, nothing read
    data = tomllib.loads(_sampled_task(tmp_path, rows).read_text())
    with pytest.raises(TaskError, match=r"reads 'm.csv' beside its task file.*the workbench reads no files"):
        parse_tasks(data, "request")
