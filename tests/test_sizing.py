"""Drive-train selection on the reference duty cycle: the choice passes, smaller candidates fail named
checks, the chosen parts are fed back, and the figures agree with the dynamics API; and, with the
example catalog of motors alone, the model's own drives."""

from __future__ import annotations

import tomllib

import numpy as np
import pytest

from servosizer.motion.task_file import load_tasks
from servosizer.motion.task_motion import task_motions
from servosizer.runtime import DriveParameters, DynamicsOptions
from servosizer.sizing.catalog import load_catalog, parse_catalog
from servosizer.sizing.demand import transmission_inertia
from servosizer.sizing.selection import SizingOptions, select_drivetrains
from servosizer.sizing.transmission import model_transmission

from .conftest import ROOT


@pytest.fixture(scope="module")
def tasks(machine):
    return task_motions(machine, load_tasks())


EXAMPLE = ROOT / "src/servosizer/data/motors-representative.toml"


@pytest.fixture(scope="module")
def sizing(machine, tasks):
    return select_drivetrains(machine, tasks, load_catalog())


@pytest.fixture(scope="module")
def motors_only(machine, tasks):
    """The example catalog has motors alone: every axis keeps the model's own drive."""
    return select_drivetrains(machine, tasks, load_catalog(EXAMPLE))


def test_every_axis_gets_the_smallest_drive_train_that_passes(sizing):
    assert sizing.complete
    assert sizing.history[-1] == sizing.history[-2]  # settled
    for selection in sizing.selections:
        chosen = selection.chosen
        assert chosen.passed and chosen is selection.candidates[len(selection.rejected_smaller)]
        for results in chosen.checks.values():
            assert all(r.passed for r in results.values() if not r.advisory)
        # everything tried before fails something, and says what
        for smaller in selection.rejected_smaller:
            assert smaller.failures
        runner_up = selection.runner_up
        assert runner_up is not None and runner_up.passed
        assert runner_up.motor.sort_key() > chosen.motor.sort_key()
        _task, binding = chosen.binding
        assert binding.utilisation == max(
            r.utilisation for rs in chosen.checks.values() for r in rs.values() if not r.advisory and r.checked
        )


def test_reflected_inertias_equal_the_jacobians(machine, sizing):
    """The final dynamics take each axis's reflected inertia from the selection's responses: the same
    as the compiled q-acceleration Jacobian of the settled drive with the rotor left out."""
    from servosizer.sizing.demand import evaluate_task

    transmission = np.array([s.chosen.drivetrain.transmission.inertia_kg_m2 for s in sizing.selections])
    for dynamics in sizing.dynamics:
        fresh = evaluate_task(machine, dynamics.task, sizing.drive, sizing.options.friction, transmission)
        np.testing.assert_allclose(dynamics.load_inertia_kg_m2, fresh.load_inertia_kg_m2, rtol=1e-9, atol=1e-15)


def test_chosen_parts_are_fed_back(machine, sizing):
    expected = np.array(
        [s.chosen.drivetrain.transmission.inertia_kg_m2 + s.chosen.motor.rotor_inertia_kg_m2 for s in sizing.selections]
    )
    np.testing.assert_allclose(sizing.drive.shaft_inertia_kg_m2, expected, rtol=1e-15)
    model = DriveParameters.from_model(machine.model)
    assert not np.allclose(model.shaft_inertia_kg_m2, expected)  # the feedback changed something


def test_motors_alone_keep_the_models_drives(machine, motors_only):
    assert motors_only.complete
    expected = transmission_inertia(machine) + np.array(
        [s.chosen.motor.rotor_inertia_kg_m2 for s in motors_only.selections]
    )
    np.testing.assert_allclose(motors_only.drive.shaft_inertia_kg_m2, expected, rtol=1e-15)
    model = DriveParameters.from_model(machine.model)
    assert motors_only.drive.lead_m == model.lead_m and motors_only.drive.wrist_reduction == model.wrist_reduction
    for axis, selection in enumerate(motors_only.selections):
        assert selection.chosen.drivetrain.transmission == model_transmission(machine.model, axis)
        checks = selection.chosen.checks["trapezoidal"]
        assert not checks["screw_life"].checked and not checks["gearhead_torque"].checked
        assert "no amplifier" in checks["amplifier_current"].detail


def test_peak_torques_agree_with_the_dynamics_api(machine, sizing):
    from servosizer.report.summary import Sources, summary_dict

    summary = summary_dict(sizing, machine, Sources("m", "t", "c"))
    for axis, name in enumerate(("M1", "M2", "M3", "M4", "M5", "M6")):
        peaks = []
        for dynamics in sizing.dynamics:
            task = dynamics.task
            options = DynamicsOptions(drive=sizing.drive, payload_kg=task.payload_kg, motion=True)
            result = machine.inverse_dynamics(task.q, task.qd, task.qdd, options, check_ranges=False)
            peaks.append(np.abs(result[name]).max())
            np.testing.assert_allclose(dynamics.result[name], result[name], rtol=0, atol=1e-12)
        record = summary["axes"][name]
        assert record["peak_torque_nm"] == pytest.approx(max(peaks), rel=1e-14)
        assert record["motor"] == sizing.selections[axis].chosen.motor.name


def test_candidate_torque_uses_its_own_rotor(machine, motors_only):
    """A candidate's check runs the dynamics with its own rotor inertia on its axis."""
    sizing = motors_only
    selection = sizing.selections[1]
    big = selection.candidates[-1]
    task = sizing.dynamics[0].task
    rotors = np.array(sizing.drive.shaft_inertia_kg_m2)
    rotors[1] = transmission_inertia(machine)[1] + big.motor.rotor_inertia_kg_m2
    options = DynamicsOptions(drive=sizing.drive.with_(shaft_inertia_kg_m2=tuple(rotors)), payload_kg=task.payload_kg)
    torque = machine.motor_torques(task.q, task.qd, task.qdd, options, check_ranges=False)[:, 1]
    worst = np.abs(torque) + sizing.dynamics[0].result["band2"]
    assert big.checks[task.name]["peak_torque"].demand == pytest.approx(worst.max(), rel=1e-12)


def test_a_motor_that_fails_a_named_check_is_rejected(machine, tasks, motors_only):
    """Take the motor chosen for M2 and lower its maximum speed below M2's peak speed: it must be
    rejected for speed, and the next motor chosen instead."""
    sizing = motors_only
    chosen = sizing.selections[1].chosen.motor
    peak_speed = max(np.abs(d.result["w2"]).max() for d in sizing.dynamics)
    data = tomllib.loads((ROOT / "src/servosizer/data/motors-representative.toml").read_text())
    for motor in data["motor"]:
        if motor["name"] == chosen.name:
            slow_rpm = 0.9 * peak_speed * 60 / (2 * np.pi)
            factor = slow_rpm / motor["max_speed_rpm"]
            motor["max_speed_rpm"] = slow_rpm
            motor["rated_speed_rpm"] = min(motor["rated_speed_rpm"], slow_rpm)
            for curve in ("continuous_curve_rpm_nm", "peak_curve_rpm_nm"):
                motor[curve] = [[n * factor, t] for n, t in motor[curve]]
            motor["rated_torque_nm"] = float(
                np.interp(motor["rated_speed_rpm"], *np.array(motor["continuous_curve_rpm_nm"]).T)
            )
    catalog = parse_catalog(data, "slow.toml")
    resized = select_drivetrains(machine, tasks, catalog)
    selection = resized.selections[1]
    assert selection.chosen.motor.name != chosen.name
    slow = next(c for c in selection.candidates if c.motor.name == chosen.name)
    assert "speed" in {r.check for _, r in slow.failures}


def test_nothing_passes_is_reported(machine, tasks):
    data = tomllib.loads((ROOT / "src/servosizer/data/motors-representative.toml").read_text())
    data["motor"] = data["motor"][:2]  # 50 and 100 W only
    sizing = select_drivetrains(machine, tasks, parse_catalog(data, "tiny.toml"))
    assert not sizing.complete
    assert sizing.selections[0].chosen is None
    assert sizing.selections[0].candidates[-1].failures


def test_options_are_checked():
    with pytest.raises(ValueError, match="inertia_ratio_max"):
        SizingOptions(inertia_ratio_max=0.0)


#: What the README states of the reference sizing, per axis (tests/data/readme-selection.toml).
README_SELECTION = tomllib.loads((ROOT / "tests" / "data" / "readme-selection.toml").read_text())


def test_the_selection_and_figures_the_readme_states(machine, sizing):
    from servosizer.report.summary import Sources, summary_dict

    summary = summary_dict(sizing, machine, Sources("m", "t", "c"))
    for axis, stated in README_SELECTION.items():
        record = summary["axes"][axis]
        train = record["drivetrain"]
        kinds = {"transmission": "screw" if axis < "M4" else "gearhead", "motor": "motor"}
        kinds |= {"amplifier": "amplifier", "resistor": "resistor"}
        got_parts = {key: (train[kind] or {}).get("name") for key, kind in kinds.items()}
        assert got_parts == {key: stated.get(key) for key in kinds}, axis
        assert record["runner_up"] == stated["runner_up"], axis
        assert {k: record["binding"][k] for k in ("check", "task")} == stated["binding"], axis
        figures = ("peak_torque_nm", "rms_torque_nm", "peak_speed_rad_s")
        got = [record[k] for k in figures]
        np.testing.assert_allclose(got, [stated[k] for k in figures], rtol=1e-9, atol=1e-12, err_msg=axis)
    assert summary["total_rated_power_w"] == 750 + 2500 + 600 + 100 + 100 + 50
    # M1's screw turns at 79 % of its permissible (0.8 x critical) speed in the triangular cycle
    critical = summary["axes"]["M1"]["checks"]["triangular"]["screw_critical_speed"]
    assert critical["utilisation"] == pytest.approx(0.787, abs=5e-4)
    # the Mitsubishi motors have no amplifier in the catalog: incomplete drive trains, never chosen
    for axis, record in summary["axes"].items():
        assert not record["runner_up"].startswith(("HG-", "HC")), axis
    # the screw axes brake more than their amplifiers are known to absorb: each gets a resistor
    assert {a for a, r in summary["axes"].items() if r["drivetrain"]["resistor"]} == {"M1", "M2", "M3"}


def test_pinned_parts_are_kept_and_a_whole_pin_settles_at_once(machine, tasks, sizing):
    from servosizer.sizing.selection import Pin, SizingError

    chosen = {k: s.chosen.drivetrain for k, s in enumerate(sizing.selections)}
    whole = {k: Pin(t.motor.name, t.transmission.name) for k, t in chosen.items()}
    pinned = select_drivetrains(machine, tasks, load_catalog(), pinned=whole)
    assert len(pinned.history) == 1  # fitted from the start: one evaluation confirms it
    assert [s.chosen.drivetrain.names() for s in pinned.selections] == [t.names() for t in chosen.values()]
    assert pinned.drive == sizing.drive
    for a, b in zip(pinned.selections, sizing.selections, strict=True):
        assert a.chosen.binding[1].utilisation == pytest.approx(b.chosen.binding[1].utilisation, rel=1e-12)
    # a bigger motor pinned on M6 alone: kept, the rest chosen around it
    bigger = select_drivetrains(machine, tasks, load_catalog(), pinned={5: Pin(motor="SGM7J-04A")})
    assert bigger.selections[5].chosen.motor.name == "SGM7J-04A"
    with pytest.raises(SizingError, match="M2: no motor 'NOPE'"):
        select_drivetrains(machine, tasks, load_catalog(), pinned={1: Pin(motor="NOPE")})
    with pytest.raises(SizingError, match="M4: 'HIWIN R15-05K4-FSCDIN' is not a transmission"):
        select_drivetrains(machine, tasks, load_catalog(), pinned={3: Pin(transmission="HIWIN R15-05K4-FSCDIN")})


@pytest.mark.parametrize("case", ["reference", "efficiency losses", "M6 pinned", "motors alone"])
def test_a_selection_that_only_decides_completes_to_the_same_sizing(machine, tasks, case):
    """The page's way (every pass only decides; the candidates tried are found with the runner-ups,
    while the diagrams are drawn) gives select_drivetrains' sizing: the same summary, number for number,
    every candidate tried and every runner-up included."""
    from servosizer.report.summary import Sources, summary_dict
    from servosizer.sizing.response_cache import ResponseCache
    from servosizer.sizing.selection import Pin, settle_drivetrains

    catalog = load_catalog(EXAMPLE) if case == "motors alone" else load_catalog()
    options = SizingOptions(losses="efficiency") if case == "efficiency losses" else SizingOptions()
    pinned = {5: Pin(motor="SGM7J-04A")} if case == "M6 pinned" else None
    whole = select_drivetrains(machine, tasks, catalog, options, pinned=pinned)
    settled = settle_drivetrains(
        machine, tasks, catalog, options, pinned=pinned, cache=ResponseCache(), keep_tried=False
    )
    assert all(s.runner_up is None and s.candidates == (s.chosen,) for s in settled.sizing.selections if s.chosen)
    completed = settled.completed()
    sources = Sources("model", "tasks", "catalog")
    assert summary_dict(completed, machine, sources) == summary_dict(whole, machine, sources)
    assert [len(s.candidates) for s in completed.selections] == [len(s.candidates) for s in whole.selections]
