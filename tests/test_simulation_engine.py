"""The compiled simulation engine against the scipy engine, against energy conservation, and batches
against single runs; ``servosizer simulate --batch``."""

from __future__ import annotations

import numpy as np
import pyarrow.parquet as pq
import pytest
from click.testing import CliRunner

from servosizer.cli import main
from servosizer.motion.task_file import load_tasks
from servosizer.motion.task_motion import task_motions
from servosizer.runtime import DynamicsOptions, Friction, Machine
from servosizer.runtime.closed_loop import CONTROLLER_CODES, Cases, Grid, run_engine
from servosizer.studies.simulation.compiled import Case, Nominal, run_cases, simulate_compiled
from servosizer.studies.simulation.controllers import Gains
from servosizer.studies.simulation.simulate import ControlSettings, IntegratorSettings, SimulationError, simulate

from .conftest import ROOT, assert_matches_schema
from .energy import energy_and_rate
from .test_simulation import CHOSEN, motors_and_drive

CONTROLLERS = ("computed-torque", "pd-ff", "pd")
TIGHT = IntegratorSettings(rtol=1e-10, atol_m=1e-12, atol_rate=1e-10, max_step_s=0.002)


@pytest.fixture(scope="module")
def short(machine):
    return task_motions(machine, load_tasks(ROOT / "tests/data/short-line.toml"))[0]


@pytest.fixture(scope="module")
def trapezoid(machine):
    return task_motions(machine, load_tasks(ROOT / "tests/data/reference-line.toml"))[0]


@pytest.fixture(scope="module")
def chosen(machine):
    return motors_and_drive(machine, CHOSEN)


@pytest.mark.parametrize("controller", CONTROLLERS)
def test_continuous_control_matches_scipy(machine, trapezoid, chosen, controller):
    """TCP error histories within 1e-7 m at a step matched to scipy's tolerance (8 RK4 substeps per
    ms), within the documented 1e-6 m at the default step."""
    motors, drive = chosen
    control = ControlSettings(discrete=False)
    fine = simulate(machine, trapezoid, motors, controller=controller, drive=drive, control=control, substeps=8)
    reference = simulate(
        machine, trapezoid, motors, controller=controller, drive=drive, engine="scipy", control=control,
        integrator=TIGHT, sample_times=fine.t,
    )  # fmt: skip
    np.testing.assert_allclose(reference.t, fine.t, rtol=0, atol=1e-12)
    assert np.abs(fine.tcp_error_m - reference.tcp_error_m).max() < 1e-7
    assert np.abs(fine.q - reference.q).max() < 1e-7
    default = simulate(machine, trapezoid, motors, controller=controller, drive=drive, control=control)
    assert default.integrator["substeps"] >= 2
    assert np.abs(default.tcp_error_m - reference.tcp_error_m).max() < 1e-6


@pytest.mark.parametrize("controller", CONTROLLERS)
def test_discrete_control_matches_scipy_period_by_period(machine, short, chosen, controller):
    """The sampled loop (1 kHz, one sample of delay, zero-order hold, a 300 Hz current loop): scipy
    integrates each period separately; the compiled RK4 agrees to 1e-8 m at its default step (the
    torques to 1e-4 N·m of some 3 N·m: the speeds differ most where the friction is stiffest, leaving
    rest), and its error falls at fourth order."""
    motors, drive = chosen
    control = ControlSettings(current_loop_hz=300.0)
    reference = simulate(
        machine, short, motors, controller=controller, drive=drive, engine="scipy", control=control, integrator=TIGHT
    )
    errors, torque_errors = [], []
    for substeps in (None, 4, 8):
        run = simulate(machine, short, motors, controller=controller, drive=drive, control=control, substeps=substeps)
        np.testing.assert_allclose(run.t, reference.t, rtol=0, atol=1e-12)
        errors.append(np.abs(run.q - reference.q).max())
        torque_errors.append(np.abs(run.torque_command_nm - reference.torque_command_nm).max())
        if substeps is None:
            assert np.abs(run.tcp_error_m - reference.tcp_error_m).max() < 1e-8
            np.testing.assert_allclose(run.torque_command_nm, reference.torque_command_nm, rtol=0, atol=1e-4)
            np.testing.assert_allclose(run.torque_nm, reference.torque_nm, rtol=0, atol=1e-4)
    assert errors[2] < errors[1] / 8  # fourth order: 16x per halving, less near scipy's own error
    assert torque_errors[2] < torque_errors[0] / 10  # the torques' 1e-4 is the step's: (8 / 3)^4 = 50


def test_the_engine_clips_to_each_motors_peak_curve_at_its_speed(machine, trapezoid):
    """The limits the C computes are the catalog curves at the motor speeds (numpy's interpolation),
    and a too small M1 is clipped to them."""
    motors, drive = motors_and_drive(machine, ("LI-0050", *CHOSEN[1:]))
    run = simulate(machine, trapezoid, motors, controller="pd-ff", drive=drive)
    for k, motor in enumerate(motors):
        expected = motor.peak_torque_at(run.motor_speed_rad_s[:, k])
        np.testing.assert_allclose(run.torque_limit_nm[:, k], expected, rtol=1e-12, atol=1e-12)
    assert run.saturated[:, 0].any() and not run.saturated[:, 1:].any()
    np.testing.assert_array_less(np.abs(run.torque_nm), run.torque_limit_nm * (1 + 1e-12) + 1e-15)
    clipped = run.saturated[:, 0]
    np.testing.assert_allclose(np.abs(run.torque_nm[clipped, 0]), run.torque_limit_nm[clipped, 0], rtol=1e-12)


def test_the_parametric_code_simulates_as_the_baked_code(machine, trapezoid, chosen):
    """The engine passes the parametric code's model blocks to every kernel: on the reference
    geometry it runs the baked code's simulation."""
    motors, drive = chosen
    parametric = Machine.load(parametric=True)
    for controller in CONTROLLERS:
        baked = simulate(machine, trapezoid, motors, controller=controller, drive=drive)
        ours = simulate(parametric, trapezoid, motors, controller=controller, drive=drive)
        np.testing.assert_allclose(ours.q, baked.q, rtol=0, atol=1e-12)
        np.testing.assert_allclose(ours.torque_nm, baked.torque_nm, rtol=0, atol=1e-10)


def test_delay_and_zero_order_hold_cost_tracking(machine, trapezoid, chosen):
    """Computed torque tracks to 1e-9 m in continuous time; sampled at 1 kHz with a delay it lags by
    tens of micrometres, and without the delay by less."""
    motors, drive = chosen
    peaks = {}
    for name, control in (
        ("continuous", ControlSettings(discrete=False)),
        ("no delay", ControlSettings(delay_samples=0)),
        ("delay", ControlSettings()),
        ("delay, 4 kHz", ControlSettings(sample_rate_hz=4000.0)),
    ):
        run = simulate(machine, trapezoid, motors, controller="computed-torque", drive=drive, control=control)
        peaks[name] = run.tcp_error_m.max()
    assert peaks["continuous"] < 1e-6
    assert 1e-6 < peaks["no delay"] < peaks["delay"] < 1e-3
    assert peaks["delay, 4 kHz"] < peaks["delay"] / 2


def _free_fall_cases(machine, q0, qd0, drive) -> Cases:
    n = 1
    return Cases(
        controller=np.array([CONTROLLER_CODES["unpowered"]], dtype=np.int32),
        kp=np.zeros((n, 6)),
        kd=np.zeros((n, 6)),
        motor_from_actuator=np.linalg.inv(drive.actuator_from_motor())[None],
        plant_drive=drive.vector()[None],
        plant_payload_kg=np.full(n, drive.payload_kg),
        plant_friction=np.zeros((n, 2)),
        model_drive=drive.vector()[None],
        model_friction=np.zeros((n, 2)),
        current_lag_s=np.zeros(n),
        curve_speed_rad_s=np.array([[[0.0, 1e6]] * 6]),
        curve_torque_nm=np.zeros((n, 6, 2)),
        saturate=np.zeros(n, dtype=np.int32),
        q0=q0[None],
        qd0=qd0[None],
    )


def test_unpowered_motion_conserves_energy_at_fourth_order(machine, chosen):
    """No torque, no friction, gravity on: kinetic + potential energy (from the body motion, no formula
    of the engine's) stays constant to the integrator's error, which falls 16x per halved step."""
    _, drive = chosen
    q0 = machine.random_states(1, seed=3)[0]
    qd0 = np.array([0.2, -0.15, 0.1, 1.5, -1.0, 2.0])
    drifts = []
    for substeps in (1, 2):  # steps of 10 and 5 ms: large enough for the error to stand above round-off
        ticks = np.linspace(0.0, 0.2, 21)
        stage = np.zeros((2 * 20 * substeps + 1, 6))
        grid = Grid(ticks, substeps, stage, stage, stage, np.full(stage.shape[0], drive.payload_kg), np.zeros((21, 3)))
        run = run_engine(machine.library, grid, _free_fall_cases(machine, q0, qd0, drive), discrete=False, history=True)
        assert (run.failed_tick < 0).all()
        q, qd = run.history["q"][:, 0], run.history["qd"][:, 0]
        energy, _ = energy_and_rate(machine, q, qd, np.zeros_like(q), drive.payload_kg, drive)
        assert np.ptp(q[:, 0]) > 1e-3  # it moved
        drifts.append(np.abs(energy - energy[0]).max() / np.abs(energy).max())
    assert 1e-12 < drifts[0] < 1e-5
    assert 10 < drifts[0] / drifts[1] < 40  # RK4: 16


def test_a_batch_equals_its_cases_run_alone(machine, trapezoid, chosen):
    """Lockstep lanes with their own gains, payload, friction and motor give each case's own result."""
    motors, drive = chosen
    nominal = Nominal("pd-ff", Gains(), motors, drive, Friction.smooth(0.5))
    catalog = {m.name: m for m in motors}
    cases = [
        Case(),
        Case(controller="pd", bandwidth_hz=15.0, damping=0.7),
        Case(controller="computed-torque", payload_kg=12.0),
        Case(friction_speed_scale_rad_s=1.0),
        Case(motors=("MI-0500", "MI-0500", "MI-0500", "LI-0100", "LI-0100", "LI-0100")),
        Case(payload_kg=10.0),  # the task's own payload, given
    ]
    control = ControlSettings()
    batch = run_cases(machine, trapezoid, nominal, cases, control, catalog=catalog).result
    for i, case in enumerate(cases):
        alone = run_cases(machine, trapezoid, nominal, [case], control, catalog=catalog).result
        np.testing.assert_allclose(batch.tcp_error_peak_m[i], alone.tcp_error_peak_m[0], rtol=1e-9)
        np.testing.assert_allclose(batch.torque_peak_nm[i], alone.torque_peak_nm[0], rtol=1e-9)
    assert batch.tcp_error_peak_m[5] == pytest.approx(batch.tcp_error_peak_m[0], rel=1e-12)
    assert len(set(np.round(batch.tcp_error_peak_m[:5], 12))) == 5  # every change shows
    # a heavier payload than the controller assumes costs computed torque its exactness
    exact = run_cases(machine, trapezoid, nominal, [Case(controller="computed-torque")], control).result
    assert batch.tcp_error_peak_m[2] > 1.5 * exact.tcp_error_peak_m[0]


def test_a_case_that_leaves_the_workspace_is_flagged_and_the_others_go_on(machine, trapezoid, chosen):
    """Unpowered, the arm falls until its loops cannot close: that lane is held and flagged with its
    period; its neighbour in the lockstep runs as it does alone."""
    motors, drive = chosen
    nominal = Nominal("pd-ff", Gains(), motors, drive, Friction.smooth(0.5))
    control = ControlSettings()
    both = run_cases(machine, trapezoid, nominal, [Case(controller="unpowered"), Case()], control)
    alone = run_cases(machine, trapezoid, nominal, [Case()], control)
    assert both.result.failed_tick[0] > 0 and both.result.failed_tick[1] == -1
    assert both.ticks[both.result.failed_tick[0]] < trapezoid.t[-1]
    assert both.result.tcp_error_peak_m[1] == pytest.approx(alone.result.tcp_error_peak_m[0], rel=1e-9)
    with pytest.raises(SimulationError, match="leaves the workspace"):
        simulate_compiled(
            machine, trapezoid, Nominal("unpowered", Gains(), motors, drive, Friction.smooth(0.5)), control
        )


def test_the_plant_payload_is_what_the_motors_carry(machine, trapezoid, chosen):
    """Computed torque with the task's payload gives the inverse dynamics of the motion as its peak
    torques; a heavier payload than its model assumes loads the arm's motors more."""
    motors, drive = chosen
    control = ControlSettings(discrete=False)
    nominal = Nominal("computed-torque", Gains(), motors, drive, Friction.smooth(0.5))
    light, heavy = run_cases(
        machine, trapezoid, nominal, [Case(), Case(payload_kg=15.0)], control
    ).result.torque_peak_nm
    needed = machine.motor_torques(
        trapezoid.q, trapezoid.qd, trapezoid.qdd, DynamicsOptions(drive=drive, friction=Friction.smooth(0.5)),
        check=False,
    )  # fmt: skip
    np.testing.assert_allclose(light, np.abs(needed).max(axis=0), rtol=2e-3)
    assert (heavy[1:3] > light[1:3]).all()


def test_simulate_batch_writes_a_row_per_case_in_order(tmp_path):
    cases = tmp_path / "cases.csv"
    cases.write_text(
        "controller,bandwidth_hz,damping,payload_kg,friction_speed_scale_rad_s\n"
        "pd,5,1,,\ncomputed-torque,10,0.7,12,\npd-ff,,,,0\npd,20,1,,0.2\n"
    )
    out = tmp_path / "batch"
    result = CliRunner().invoke(main, ["simulate", "--batch", str(cases), "--out", str(out)])
    assert result.exit_code == 0, result.output
    table = pq.read_table(out / "batch.parquet").to_pylist()
    assert [r["case"] for r in table] == [0, 1, 2, 3]
    assert [r["controller"] for r in table] == ["pd", "computed-torque", "pd-ff", "pd"]
    assert [r["bandwidth_hz"] for r in table] == [5.0, 10.0, 10.0, 20.0]
    assert table[1]["payload_kg"] == 12.0 and np.isnan(table[0]["payload_kg"])
    for row in table:
        assert 0 < row["tcp_error_rms_m"] <= row["tcp_error_peak_m"] < 1.0
        assert not row["failed"]
        assert all(row[f"M{k}_peak_torque_nm"] > 0 for k in range(1, 7))
        assert all(row[f"M{k}_saturation_s"] >= 0 for k in range(1, 7))
    assert table[0]["tcp_error_peak_m"] > 4 * table[3]["tcp_error_peak_m"]  # PD: the error falls as 1/w^2
    summary = assert_matches_schema(out / "summary.json", "simulation-batch-summary.json")
    assert summary["cases"] == 4 and summary["failed_cases"] == []
    assert (out / "figures/batch.png").stat().st_size > 10_000


@pytest.mark.parametrize(
    ("text", "message"),
    [
        ("controller,gain\npd,1\n", "unknown column 'gain'"),
        ("bandwidth_hz\n10\n-3\n", "line 3, bandwidth_hz: must be > 0"),
        ("damping\nabc\n", "line 2, damping: 'abc' is not a number"),
        ("controller\nlqr\n", "line 2, controller: 'lqr' is not one of"),
        ("motors\nA B C\n", "line 2, motors: six names"),
        ("controller\n", "no cases"),
    ],
)
def test_bad_cases_files_are_refused_naming_line_and_column(tmp_path, text, message):
    """Each bad file is refused (exit 1) naming where, before any simulation, and nothing is written."""
    cases = tmp_path / "cases.csv"
    cases.write_text(text)
    out = tmp_path / "batch"
    result = CliRunner().invoke(main, ["simulate", "--batch", str(cases), "--out", str(out)])
    assert result.exit_code == 1, result.output
    assert message in result.output
    assert not out.exists()


def test_batch_options_that_do_not_belong_together_are_refused(tmp_path):
    out = tmp_path / "batch"
    missing = CliRunner().invoke(main, ["simulate", "--batch", str(tmp_path / "none.csv"), "--out", str(out)])
    assert missing.exit_code == 1 and "none.csv: cannot be read" in missing.output
    cases = tmp_path / "cases.csv"
    cases.write_text("bandwidth_hz\n10\n")
    scipy = CliRunner().invoke(main, ["simulate", "--batch", str(cases), "--engine", "scipy", "--out", str(out)])
    assert scipy.exit_code == 2 and "--batch runs on the compiled engine" in scipy.output
    lag = CliRunner().invoke(
        main, ["simulate", "--control", "continuous", "--current-loop-hz", "300", "--out", str(out)]
    )
    assert lag.exit_code == 2 and "belong to the discrete control" in lag.output
    assert not out.exists()
