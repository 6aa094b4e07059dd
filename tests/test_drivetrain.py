"""The drive-train checks by hand on the vendors' own worked examples, the joint selection against
an exhaustive search, weak parts rejected for the named check, and the efficiency loss model."""

from __future__ import annotations

import math
import tomllib

import numpy as np
import pytest

from servosizer.motion.task_file import load_tasks
from servosizer.motion.task_motion import task_motions
from servosizer.runtime import DriveParameters, DynamicsOptions
from servosizer.sizing import kinds
from servosizer.sizing.catalog import load_catalog, parse_catalog
from servosizer.sizing.drivetrain import ScreenedChecks
from servosizer.sizing.electrical_checks import amplifier_current_check, braking_check, regeneration_events_j
from servosizer.sizing.envelope import RPM
from servosizer.sizing.evaluator import Evaluator
from servosizer.sizing.parts import Amplifier, Gearhead, Motor, Resistor, Screw
from servosizer.sizing.parts.gearhead import gearhead_checks
from servosizer.sizing.parts.screw import (
    buckling_load_n,
    critical_speed_rpm,
    cubic_mean_load_n,
    rated_life_h,
    screw_checks,
)
from servosizer.sizing.response import through_torque_nm
from servosizer.sizing.selection import SizingOptions, exhaustive_selection, select_drivetrains

from .conftest import ROOT

SOURCE = {"title": "test case, not a vendor's data"}


#: The worked examples' parts (tests/data/test-parts.toml), a family each.
PARTS = tomllib.loads((ROOT / "tests/data/test-parts.toml").read_text())


def screw(**changes) -> Screw:
    return Screw(**(PARTS["screw"] | changes))


# -- ball screw formulas against the vendors' printed coefficients and worked examples -----------------
@pytest.mark.parametrize(
    ("fixity", "lambda2"),
    [("fixed-free", 3.4), ("supported-supported", 9.7), ("fixed-supported", 15.1), ("fixed-fixed", 21.9)],
)
def test_critical_speed_reproduces_thk_lambda2(fixity, lambda2):
    """THK eq. 7: N1 = 0.8 (60 l1^2 / 2 pi lb^2) sqrt(E I / g A) = l2 d1 / lb^2 10^7 (mm, min^-1); THK prints
    lambda2 to two or three digits (3.4 for 3.44), hence 1.5 %."""
    d1_mm, lb_mm = 12.5, 820.0
    expected = lambda2 * d1_mm / lb_mm**2 * 1e7
    assert critical_speed_rpm(d1_mm / 1e3, lb_mm / 1e3, fixity) == pytest.approx(expected, rel=1.5e-2)
    # fixed-supported by hand: 0.8 * 60 * 3.927^2 / (2 pi 0.82^2) * (0.0125 / 4) * sqrt(2.06e11 / 7850)
    if fixity == "fixed-supported":
        by_hand = 0.8 * 60 * 3.927**2 / (2 * math.pi * 0.82**2) * 0.0125 / 4 * math.sqrt(2.06e11 / 7850)
        assert critical_speed_rpm(0.0125, 0.82, fixity) == pytest.approx(by_hand, rel=1e-12)
        assert by_hand == pytest.approx(2805.0, abs=1.0)


def test_buckling_reproduces_misumis_worked_example():
    """MISUMI P.1676: diameter 15, lead 5, fixed-support, l = 820 mm, d1 = 12.5 mm:
    P = 10 x 12.5^4 / 820^2 x 10^4 = 3630 N."""
    assert buckling_load_n(0.0125, 0.820, "fixed-supported") == pytest.approx(3630.0, rel=3e-3)
    # THK eta2: fixed-free 1.3 (1.247 unrounded), fixed-fixed 20 (x 10^4 d^4 / l^2 in mm)
    assert buckling_load_n(0.0125, 0.820, "fixed-free") == pytest.approx(1.3 * 12.5**4 / 820**2 * 1e4, rel=5e-2)
    assert buckling_load_n(0.0125, 0.820, "fixed-fixed") == pytest.approx(20 * 12.5**4 / 820**2 * 1e4, rel=1e-2)


def test_life_reproduces_misumis_worked_example():
    """MISUMI P.1678: C = 4400 N, Pm = 250 N, Nm = 2118 rpm, fw = 1.2: Lh = 24 824 h as printed (24 826 exactly)."""
    life = rated_life_h(4400.0, 250.0, 2118.0, 1.2)
    assert life == pytest.approx((4400.0 / (1.2 * 250.0)) ** 3 * 1e6 / (60 * 2118.0), rel=1e-12)
    assert life == pytest.approx(24824.0, rel=2e-4)
    assert rated_life_h(4400.0, 0.0, 2118.0, 1.2) == math.inf


def test_cubic_mean_load_of_two_phases():
    """1000 N at 1000 rpm for 1 s, then 500 N at 2000 rpm for 1 s: Fm = ((1000^3 1000 + 500^3 2000) / 3000)^(1/3)."""
    t = np.array([0.0, 1.0, 1.0, 2.0])  # the switch sampled twice: no interval mixes the phases
    force = np.array([1000.0, 1000.0, -500.0, -500.0])  # the sign does not matter
    speed = np.array([1000.0, 1000.0, 2000.0, 2000.0]) * RPM
    expected = ((1000.0**3 * 1000.0 + 500.0**3 * 2000.0) / 3000.0) ** (1.0 / 3.0)
    assert cubic_mean_load_n(t, force, speed) == pytest.approx(expected, rel=1e-12)
    assert expected == pytest.approx(746.9, abs=0.05)


def test_screw_checks_by_hand():
    t = np.array([0.0, 1.0, 1.0, 2.0])
    speed = np.array([1000.0, 1000.0, 2000.0, 2000.0]) * RPM
    force = np.array([1000.0, 1000.0, -500.0, -500.0])
    part = screw(max_speed_rpm=2500.0)
    checks = screw_checks(
        part,
        t,
        speed,
        force,
        free_length_m=0.82,
        fixity="fixed-supported",
        load_factor=1.2,
        static_safety_factor=2.0,
        required_life_h=20000.0,
        repeat=True,
    )
    critical = critical_speed_rpm(0.0125, 0.82, "fixed-supported")  # about 2807 rpm
    assert checks["screw_critical_speed"].utilisation == pytest.approx(2000.0 / min(critical, 2500.0), rel=1e-12)
    assert checks["screw_buckling"].demand == 1000.0  # the compressive peak; the tension phase does not buckle
    assert checks["screw_buckling"].utilisation == pytest.approx(1000.0 / 3630.0, rel=3e-3)
    mean_rpm = 1500.0
    fm = ((1000.0**3 * 1000.0 + 500.0**3 * 2000.0) / 3000.0) ** (1.0 / 3.0)
    life = (4400.0 / (1.2 * fm)) ** 3 * 1e6 / (60.0 * mean_rpm)
    assert checks["screw_life"].capacity == pytest.approx(life, rel=1e-12)
    assert checks["screw_life"].utilisation == pytest.approx(20000.0 / life, rel=1e-12)
    assert checks["screw_static"].utilisation == pytest.approx(2.0 * 1000.0 / 10000.0, rel=1e-12)
    unpublished = screw_checks(
        screw(static_load_n=None),
        t,
        speed,
        force,
        free_length_m=None,
        fixity="fixed-supported",
        load_factor=1.2,
        static_safety_factor=2.0,
        required_life_h=20000.0,
        repeat=True,
    )
    assert not unpublished["screw_static"].checked and "not published" in unpublished["screw_static"].detail
    assert not unpublished["screw_buckling"].checked and "free_length_m" in unpublished["screw_buckling"].detail
    assert unpublished["screw_static"].passed  # a check that cannot be made does not decide


# -- gearhead, amplifier, braking -----------------------------------------------------------------------
def gearhead(**changes) -> Gearhead:
    return Gearhead(**(PARTS["gearhead"] | changes))


def test_gearhead_checks_by_hand():
    t = np.linspace(0.0, 2.0, 2001)
    torque = np.where(t < 1.0, 30.0, 10.0)  # RMS sqrt((900 + 100) / 2) = 22.36 N·m
    speed_rpm = np.where(t < 1.0, 6000.0, 0.0)
    checks = gearhead_checks(gearhead(), t, speed_rpm * RPM, torque)
    rms = math.sqrt(np.trapezoid(torque**2, t) / 2.0)
    assert rms == pytest.approx(math.sqrt(500.0), rel=2e-3)
    torque_check = checks["gearhead_torque"]
    assert torque_check.extra["peak_utilisation"] == pytest.approx(30.0 / 40.0, rel=1e-12)
    assert torque_check.extra["rms_utilisation"] == pytest.approx(rms / 21.0, rel=1e-12)
    assert torque_check.utilisation == pytest.approx(rms / 21.0, rel=1e-12)  # the RMS decides here
    speed_check = checks["gearhead_speed"]
    mean_rpm = np.trapezoid(speed_rpm, t) / 2.0
    assert speed_check.utilisation == pytest.approx(max(6000.0 / 8000.0, mean_rpm / 3700.0), rel=1e-12)


def amplifier(**changes) -> Amplifier:
    return Amplifier(**(PARTS["amplifier"] | changes))


def test_amplifier_current_by_hand():
    t = np.linspace(0.0, 1.0, 1001)
    torque = np.where(t < 0.5, 4.0, 0.5)
    check = amplifier_current_check(amplifier(), 0.5, t, torque)
    current_rms = math.sqrt(np.trapezoid((torque / 0.5) ** 2, t))
    assert check.utilisation == pytest.approx(max(8.0 / 9.3, current_rms / 2.8), rel=1e-12)
    assert not amplifier_current_check(amplifier(), None, t, torque).checked  # k_t not published
    silent = amplifier(continuous_current_a=None, peak_current_a=None)
    assert "not published" in amplifier_current_check(silent, 0.5, t, torque).detail


def test_braking_by_hand():
    """Two braking events of 10 J and 30 J in a 2 s cycle: the bus takes 24.2 J, so a resistor takes 20 W."""
    t = np.array([0.0, 0.2, 0.4, 0.6, 1.0, 1.2, 1.4, 1.6, 2.0])
    power = np.array([0.0, 50.0, 0.0, 0.0, 0.0, 150.0, 0.0, 0.0, 0.0])
    np.testing.assert_allclose(regeneration_events_j(t, power), [10.0, 30.0], rtol=1e-12)
    small_bus = amplifier(absorbable_energy_j=24.2)
    without = braking_check(small_bus, None, t, power, repeat=True)
    assert not without.passed and "resistor is needed" in without.detail
    resistor = Resistor(name="R", source=SOURCE, resistance_ohm=50.0, rated_power_w=80.0, average_absorb_w=20.0)
    with_resistor = braking_check(small_bus, resistor, t, power, repeat=True)
    assert with_resistor.utilisation == pytest.approx(1.0, rel=1e-12)  # (10 + 30) J / 2 s = 20 W of 20 W
    big_bus = braking_check(amplifier(absorbable_energy_j=31.7), None, t, power, repeat=True)
    assert big_bus.passed and big_bus.utilisation == pytest.approx(30.0 / 31.7, rel=1e-12)
    # an absorbable energy that is not published is taken as none
    unknown = braking_check(amplifier(), resistor, t, power, repeat=True)
    assert "not published, taken as 0 J" in unknown.detail
    too_low = braking_check(amplifier(min_resistance_ohm=60.0), resistor, t, power, repeat=True)
    assert not too_low.passed and "smallest resistance" in too_low.detail


def test_envelopes_from_ratings_follow_the_documented_rule():
    motor = Motor(**PARTS["motor"])
    assert not motor.curves_published
    speeds = np.array([0.0, 3000.0, 4500.0, 6000.0, 6001.0]) * RPM
    np.testing.assert_allclose(motor.continuous_torque_at(speeds), [1.27, 1.27, 0.9525, 0.635, 0.0], rtol=1e-12)
    np.testing.assert_allclose(motor.peak_torque_at(speeds), [4.46, 4.46, 3.345, 2.23, 0.0], rtol=1e-12)


# -- the selection on the shipped catalog ----------------------------------------------------------------
@pytest.fixture(scope="module")
def tasks(machine):
    return task_motions(machine, load_tasks())


@pytest.fixture(scope="module")
def catalog():
    return load_catalog()


@pytest.fixture(scope="module")
def sizing(machine, tasks, catalog):
    return select_drivetrains(machine, tasks, catalog)


def test_the_shipped_catalog_is_real_and_sourced(catalog):
    powers = [m.rated_power_w for m in catalog.motors]
    assert min(powers) <= 50 and max(powers) >= 3000
    assert len({m.series for m in catalog.motors}) >= 3 and len({m.vendor for m in catalog.motors}) >= 2
    for family in (catalog.motors, catalog.amplifiers, catalog.screws, catalog.gearheads, catalog.resistors):
        assert family
        for part in family:
            assert not part.representative and part.source.title and part.source.address


def test_the_selection_equals_the_exhaustive_search(machine, tasks, catalog, sizing):
    assert sizing.complete
    for axis, selection in enumerate(sizing.selections):
        best = exhaustive_selection(machine, tasks, catalog, sizing.drive, sizing.options, axis)
        assert best is not None
        assert best.drivetrain.names() == selection.chosen.drivetrain.names(), selection.axis


@pytest.mark.parametrize("drive", ["model", "settled"])
@pytest.mark.parametrize("losses", ["preload", "efficiency"])
def test_a_decision_is_the_candidate_when_it_passes_and_none_otherwise(machine, tasks, catalog, sizing, drive, losses):
    """Evaluator.decision (the first pass and the runner-up search) makes the checks in its own order and
    stops at the first failing one: on every combination of every axis it must decide as the candidate's
    own checks do, and give the same candidate, result for result, where it passes."""
    start = DriveParameters.from_model(machine.model) if drive == "model" else sizing.drive
    options = SizingOptions(losses=losses)
    evaluator = Evaluator(machine, tasks, catalog, options, start)
    decided = passing = 0
    for axis in range(6):
        for motor, transmission in evaluator.combinations(axis):
            candidate = evaluator.candidate(motor, transmission)
            decision = evaluator.decision(motor, transmission)
            decided += 1
            if not candidate.passed:
                assert decision is None, (motor.name, transmission.name)
                continue
            passing += 1
            assert decision is not None, (motor.name, transmission.name)
            assert decision.drivetrain == candidate.drivetrain
            # the same results in the same order (repr: floats exactly, and a not-checked NaN equal to itself)
            assert repr(decision.checks) == repr(candidate.checks), (motor.name, transmission.name)
    assert passing >= 6 and decided - passing > 1000  # both outcomes met many times


def test_a_motor_free_check_gives_every_motor_the_same_result(machine, tasks, catalog, sizing):
    """The selection decides a motor-free check once per transmission, on the first motor's context: the
    check must give every catalog motor on that transmission the same result, figure for figure (a check
    declared motor-free that reads the motor fails here)."""
    free = [check for check in kinds.CHECKS.values() if check.motor_free]
    assert [check.name for check in free] == ["screw_critical_speed"]
    evaluator = Evaluator(machine, tasks, catalog, SizingOptions(), sizing.drive)
    compared = 0
    for axis in range(6):
        for transmission in evaluator.transmissions(axis):
            first = [evaluator.contexts(catalog.motors[0], transmission)]
            for motor in catalog.motors[1:]:
                for context, reference in zip(evaluator.contexts(motor, transmission), first[0], strict=True):
                    for check in free:
                        assert repr(check.run(context)) == repr(check.run(reference)), (motor.name, transmission.name)
                        compared += 1
    assert compared > 100


def test_a_candidate_the_batched_checks_reject_is_the_one_checked_one_by_one(machine, tasks, catalog, sizing):
    """A candidate that fails a batched check is screened from the batches of every motor at once, its
    results read from them when asked: on every combination of every axis they must be those the
    mechanical checks give one by one (stopping at the first failing group), and so must its failures."""
    evaluator = Evaluator(machine, tasks, catalog, SizingOptions(), sizing.drive)
    from_batches = 0
    for axis in range(6):
        for motor, transmission in evaluator.combinations(axis):
            candidate = evaluator.candidate(motor, transmission)
            if not isinstance(candidate.checks, ScreenedChecks):
                continue
            from_batches += 1
            one_by_one, complete = evaluator.mechanical_checks(motor, transmission, screen=True)
            assert candidate.screened and not complete and not candidate.passed
            assert repr(candidate.checks) == repr(one_by_one), (motor.name, transmission.name)
            failing = sorted({r.check for results in one_by_one.values() for r in results.values() if not r.passed})
            assert candidate.failed_checks == failing
    assert from_batches > 500


def test_the_chosen_parts_are_the_drive_parameters(machine, sizing):
    for axis, selection in enumerate(sizing.selections):
        train = selection.chosen.drivetrain
        expected = train.transmission.inertia_kg_m2 + train.motor.rotor_inertia_kg_m2
        assert sizing.drive.shaft_inertia_kg_m2[axis] == pytest.approx(expected, rel=1e-15)
        if axis < 3:
            assert sizing.drive.lead_m[axis] == train.transmission.part.lead_m
        else:
            model = machine.model.spec.drives.wrist
            column = np.array(model.reduction)[:, axis - 3] * model.first_stage_ratio[axis - 3]
            got = np.array(sizing.drive.wrist_reduction)[:, axis - 3]
            np.testing.assert_allclose(got, column / train.transmission.part.ratio, rtol=1e-15)


def test_candidate_figures_equal_a_direct_evaluation(machine, sizing):
    """The affine-in-inertia shortcut against the compiled dynamics run with the candidate's own parts."""
    for axis in (1, 4):
        selection = sizing.selections[axis]
        for candidate in (selection.candidates[0], selection.chosen, selection.candidates[-1]):
            train = candidate.drivetrain
            drive = train.transmission.apply(sizing.drive, train.motor.rotor_inertia_kg_m2)
            for dynamics in sizing.dynamics:
                task = dynamics.task
                options = DynamicsOptions(drive=drive, payload_kg=task.payload_kg, motion=True)
                result = machine.inverse_dynamics(task.q, task.qd, task.qdd, options, check_ranges=False)
                worst = np.abs(result[f"M{axis + 1}"]) + result[f"band{axis + 1}"]
                checks = candidate.checks[task.name]
                if "peak_torque" in checks:  # a screened candidate stops at its first failing check
                    capacity = train.motor.peak_torque_at(result[f"w{axis + 1}"])
                    assert checks["peak_torque"].utilisation == pytest.approx((worst / capacity).max(), rel=1e-9)
                if candidate.screened:
                    continue
                if axis < 3:
                    force = np.maximum(result[f"Q{axis + 1}"], 0.0).max()
                    assert candidate.checks[task.name]["screw_buckling"].demand == pytest.approx(force, rel=1e-9)
                else:
                    output = train.transmission.part.ratio * through_torque_nm(result, drive, axis)
                    torque = candidate.checks[task.name]["gearhead_torque"].extra["peak_utilisation"]
                    assert torque == pytest.approx(np.abs(output).max() / train.transmission.part.max_output_torque_nm)


def _with(catalog_data: dict, family: str, entries: list[dict]) -> dict:
    data = dict(catalog_data)
    data[family] = entries
    return data


@pytest.fixture(scope="module")
def catalog_data() -> dict:
    return tomllib.loads((ROOT / "src/servosizer/data/catalog.toml").read_text())


def test_a_screw_too_thin_for_buckling_is_rejected(machine, tasks, catalog_data):
    thin = PARTS["thin_screw"]
    # a 20 mm lead keeps the thin shaft below its critical speed; the inertia limit is lifted so that
    # the motors reach the screw's checks at all
    options = SizingOptions(inertia_ratio_max=1000.0)
    catalog = parse_catalog(_with(catalog_data, "screw", [thin]), "thin.toml")
    sizing = select_drivetrains(machine, tasks, catalog, options)
    for selection in sizing.selections[:3]:
        assert selection.chosen is None
        # every motor whose own checks pass is rejected for the screw's buckling, and for nothing else
        reached = [c for c in selection.candidates if "screw_buckling" in c.checks["trapezoidal"]]
        assert reached
        for candidate in reached:
            assert {r.check for _, r in candidate.failures} == {"screw_buckling"}


def test_a_gearhead_too_small_is_rejected(machine, tasks, catalog_data):
    small = PARTS["small_gearhead"]
    sizing = select_drivetrains(machine, tasks, parse_catalog(_with(catalog_data, "gearhead", [small]), "small.toml"))
    for selection in sizing.selections[3:5]:  # theta4 and theta5 carry the wrist's moments
        assert selection.chosen is None
        reached = [c for c in selection.candidates if "gearhead_torque" in c.checks["trapezoidal"]]
        assert reached and all("gearhead_torque" in {r.check for _, r in c.failures} for c in reached)
    # theta6 carries none on this task (motor 6 turns only to keep theta6 still): even this gearhead passes
    m6 = sizing.selections[5].chosen
    assert max(c["gearhead_torque"].utilisation for c in m6.checks.values()) < 1e-9


def test_an_amplifier_too_small_is_rejected(machine, tasks, catalog_data, sizing):
    """Give M6's chosen motor one amplifier of 0.1 A peak: it is rejected for the current, and the next motor chosen."""
    chosen = sizing.selections[5].chosen.drivetrain
    weak = dict(name="WEAK-AMP", source=SOURCE, motors=[chosen.motor.name], peak_current_a=0.1, absorbable_energy_j=50)
    others = [a for a in catalog_data["amplifier"] if chosen.motor.name not in a["motors"]]
    weakened = parse_catalog(_with(catalog_data, "amplifier", [*others, weak]), "a.toml")
    resized = select_drivetrains(machine, tasks, weakened)
    selection = resized.selections[5]
    assert selection.chosen.motor.name != chosen.motor.name
    rejected = [c for c in selection.candidates if c.motor.name == chosen.motor.name and not c.screened]
    assert rejected and all({r.check for _, r in c.failures} == {"amplifier_current"} for c in rejected)
    assert all(c.drivetrain.amplifier.name == "WEAK-AMP" for c in rejected)


def test_efficiency_losses_only_take_power(machine, tasks, catalog):
    """With --losses efficiency, the motor torque differs from the lossless one by the power the part loses:
    (M_eff - M) w >= 0 at every sample, and M_eff = M + through (1/eta - 1) where the motor drives."""
    lossless = select_drivetrains(machine, tasks, catalog)
    lossy = select_drivetrains(machine, tasks, catalog, SizingOptions(losses="efficiency"))
    axis = 4  # a wrist axis: its gearhead publishes eta = 0.97
    train = lossy.selections[axis].chosen.drivetrain
    eta = train.transmission.part.efficiency
    assert eta == 0.97
    for d in lossy.dynamics:
        task = d.task
        options = DynamicsOptions(drive=lossy.drive, payload_kg=task.payload_kg, motion=True)
        ideal = machine.inverse_dynamics(task.q, task.qd, task.qdd, options, check_ranges=False)
        speed = ideal[f"w{axis + 1}"]
        through = through_torque_nm(ideal, lossy.drive, axis)
        lost_w = (d.result[f"M{axis + 1}"] - ideal[f"M{axis + 1}"]) * speed
        assert np.all(lost_w >= -1e-12)
        driving = through * speed >= 0
        expected = ideal[f"M{axis + 1}"] + through * np.where(driving, 1 / eta - 1, eta - 1)
        np.testing.assert_allclose(d.result[f"M{axis + 1}"], expected, rtol=1e-9, atol=1e-12)
    # the losses raise the demand: the binding utilisation of the wrist axes does not fall
    for a in (3, 4, 5):
        same = lossless.selections[a].chosen.drivetrain.names() == lossy.selections[a].chosen.drivetrain.names()
        if same:
            assert (
                lossy.selections[a].chosen.binding[1].utilisation
                >= lossless.selections[a].chosen.binding[1].utilisation - 1e-12
            )
