"""The motor checks on cases computable by hand, and the catalog's validation."""

from __future__ import annotations

import math
import tomllib

import numpy as np
import pytest

from servosizer.sizing.catalog import CatalogError, load_catalog, parse_catalog
from servosizer.sizing.check_result import AxisDemand, rms
from servosizer.sizing.envelope import RPM
from servosizer.sizing.motor_checks import check_motor, regenerated_energy_j, regeneration_check, thermal_rise

from .conftest import ROOT


@pytest.fixture(scope="module")
def catalog():
    """The example catalog: its motors publish every figure, curves included."""
    return load_catalog(ROOT / "src/servosizer/data/motors-representative.toml")


@pytest.fixture(scope="module")
def motor(catalog):
    return catalog.motor("LI-0400")


def demand(t, torque, speed, *, band=None, rest=None, load=None, repeat=False, hold=None):
    n = t.size
    return AxisDemand(
        t_s=t,
        torque_nm=np.broadcast_to(np.asarray(torque, dtype=float), (n,)).copy(),
        band_nm=np.zeros(n) if band is None else band,
        speed_rad_s=np.broadcast_to(np.asarray(speed, dtype=float), (n,)).copy(),
        at_rest=np.zeros(n, bool) if rest is None else rest,
        load_inertia_kg_m2=np.zeros(n) if load is None else load,
        repeat=repeat,
        hold_t_s=np.zeros(0) if hold is None else t[:1],
        hold_torque_nm=np.zeros(0) if hold is None else np.array([hold]),
    )


# -- catalog ---------------------------------------------------------------------------
def test_shipped_catalog_spans_the_range(catalog):
    powers = [m.rated_power_w for m in catalog.motors]
    assert len(catalog.motors) >= 15
    assert min(powers) <= 50 and max(powers) >= 3000
    assert powers == sorted(powers)
    for m in catalog.motors:
        assert m.source  # every figure says where it comes from
        speeds = np.linspace(0, m.max_speed_rad_s, 200)
        assert np.all(m.peak_torque_at(speeds) >= m.continuous_torque_at(speeds))
        assert np.all(np.diff(m.peak_torque_at(speeds)) <= 1e-12)


def test_envelope_interpolates_between_points_and_is_zero_beyond_max_speed(motor):
    points = np.asarray(motor.peak_curve_rpm_nm)
    (n0, t0), (n1, t1) = points[1], points[2]
    middle = 0.5 * (n0 + n1) * RPM
    assert motor.peak_torque_at(np.array([middle]))[0] == pytest.approx(0.5 * (t0 + t1), rel=1e-12)
    assert motor.peak_torque_at(np.array([-middle]))[0] == pytest.approx(0.5 * (t0 + t1), rel=1e-12)
    assert motor.continuous_torque_at(np.array([1.01 * motor.max_speed_rad_s]))[0] == 0.0


def _catalog_data() -> dict:
    return tomllib.loads((ROOT / "src/servosizer/data/motors-representative.toml").read_text())


@pytest.mark.parametrize(
    ("change", "message"),
    [
        (lambda m: m.__setitem__("peak_curve_rpm_nm", [[0, 1.0], [3000, 1.2], [6000, 0.5]]), "must not rise"),
        (lambda m: m.__setitem__("continuous_curve_rpm_nm", [[0, 0.5], [6000, 0.4], [3000, 0.3]]), "must increase"),
        (lambda m: m.__setitem__("continuous_curve_rpm_nm", [[0, 9.0], [3000, 9.0], [6000, 9.0]]), "rated speed"),
        (lambda m: m.__setitem__("peak_torque_nm", 0.1), "below rated"),
        (lambda m: m.pop("rotor_inertia_kg_m2"), "missing field"),
        (lambda m: m.pop("peak_curve_rpm_nm"), "give both continuous_curve_rpm_nm and peak_curve_rpm_nm, or neither"),
        (lambda m: m.__setitem__("rotor_inertia_kg_m2", -1.0), "greater than 0"),
        (lambda m: m.__setitem__("max_speed_rpm", 7000), "not at max_speed_rpm"),
        (lambda m: m.__setitem__("colour", "blue"), "unknown field"),
    ],
)
def test_malformed_motor_is_refused_naming_the_motor_and_field(change, message):
    data = _catalog_data()
    change(data["motor"][3])
    with pytest.raises(CatalogError) as error:
        parse_catalog(data, "my-catalog.toml")
    text = str(error.value)
    assert "my-catalog.toml" in text
    assert "motor[3] ('LI-0400')" in text
    assert message in text


def test_peak_curve_below_continuous_is_refused():
    data = _catalog_data()
    motor = data["motor"][3]
    motor["peak_curve_rpm_nm"] = [[0, motor["peak_torque_nm"]], [3000, 1.0], [6000, 0.1]]
    with pytest.raises(CatalogError, match="falls below the continuous curve"):
        parse_catalog(data, "x.toml")


def test_duplicate_motor_and_unreadable_catalog(tmp_path):
    data = _catalog_data()
    data["motor"].append(dict(data["motor"][0]))
    with pytest.raises(CatalogError, match="appears twice"):
        parse_catalog(data, "x.toml")
    with pytest.raises(CatalogError, match="cannot read"):
        load_catalog(tmp_path / "missing.toml")
    bad = tmp_path / "bad.toml"
    bad.write_text("[[motor]\nname=")
    with pytest.raises(CatalogError, match="not valid TOML"):
        load_catalog(bad)


# -- checks on hand-computable cases ------------------------------------------------------
def test_constant_torque_at_constant_speed(motor):
    t = np.linspace(0.0, 2.0, 2001)
    speed = 100.0
    torque = 0.8
    results = check_motor(motor, demand(t, torque, speed, load=np.full(t.size, 2e-5)), inertia_ratio_max=10.0)
    peak = float(np.interp(speed / RPM, *np.asarray(motor.peak_curve_rpm_nm).T))
    s1 = float(np.interp(speed / RPM, *np.asarray(motor.continuous_curve_rpm_nm).T))
    assert results["peak_torque"].utilisation == pytest.approx(torque / peak, rel=1e-12)
    assert results["speed"].utilisation == pytest.approx(speed / (motor.max_speed_rpm * RPM), rel=1e-12)
    assert results["rms_torque"].demand == pytest.approx(torque, rel=1e-12)
    assert results["rms_torque"].utilisation == pytest.approx(torque / s1, rel=1e-12)
    assert results["inertia_ratio"].demand == pytest.approx(2e-5 / motor.rotor_inertia_kg_m2, rel=1e-12)
    assert results["inertia_ratio"].utilisation == pytest.approx(2e-5 / motor.rotor_inertia_kg_m2 / 10.0, rel=1e-12)
    tau = motor.thermal_time_constant_s
    assert results["thermal"].utilisation == pytest.approx((torque / s1) ** 2 * (1 - math.exp(-2.0 / tau)), rel=1e-12)
    assert results["thermal"].extra["time_above_s1_s"] == 0.0
    over = check_motor(motor, demand(t, 1.2 * s1, speed), inertia_ratio_max=10.0)["thermal"]
    assert over.extra["time_above_s1_s"] == pytest.approx(2.0, rel=1e-12)
    # Motoring all along: nothing goes back to the bus.
    assert regeneration_check(motor, demand(t, torque, speed), motor.amplifier_absorb_j).demand == 0.0


def test_known_rms_of_a_sine():
    t = np.linspace(0.0, 1.0, 100001)
    assert rms(t, 3.0 * np.sin(2 * np.pi * 5 * t)) == pytest.approx(3.0 / math.sqrt(2.0), rel=1e-9)


def test_thermal_model_against_its_analytic_exponential():
    tau = 40.0
    t = np.linspace(0.0, 200.0, 5001)
    rise = thermal_rise(t, np.full(t.size, 4.0), tau, periodic=False)  # twice S1: u = 2^2
    np.testing.assert_allclose(rise, 4.0 * (1.0 - np.exp(-t / tau)), rtol=1e-12, atol=1e-14)
    # it crosses the rated rise where 4 (1 - exp(-t/tau)) = 1
    crossing = t[np.argmax(rise > 1.0)]
    assert crossing == pytest.approx(-tau * math.log(0.75), abs=t[1] - t[0])


def test_thermal_periodic_steady_state_of_an_on_off_cycle():
    tau, on, off = 30.0, 2.0, 6.0
    t = np.concatenate([np.linspace(0, on, 401), np.linspace(on, on + off, 1201)])  # the switch sampled twice
    heating = np.concatenate([np.ones(401), np.zeros(1201)])
    rise = thermal_rise(t, heating, tau, periodic=True)
    peak = (1 - math.exp(-on / tau)) / (1 - math.exp(-(on + off) / tau))
    assert rise.max() == pytest.approx(peak, rel=1e-12)
    assert rise[0] == pytest.approx(rise[-1], rel=1e-12)  # a cycle ends where it starts


def test_regenerated_energy_of_constant_braking(motor):
    t = np.linspace(0.0, 1.0, 11)
    braking = demand(t, -1.0, 100.0)  # torque against the motion: 100 W back, less the copper loss
    copper = 1.5 * motor.resistance_ohm * (1.0 / motor.torque_constant_nm_per_a) ** 2
    assert regenerated_energy_j(motor, braking) == pytest.approx(100.0 - copper, rel=1e-12)


def test_holding_and_band(motor):
    t = np.linspace(0.0, 1.0, 11)
    results = check_motor(motor, demand(t, 0.0, 0.0, hold=1.2), inertia_ratio_max=10.0)
    stall = motor.continuous_curve_rpm_nm[0][1]
    assert results["holding"].utilisation == pytest.approx(1.2 / stall, rel=1e-12)
    banded = demand(t, 0.5, 0.0, band=np.full(t.size, 0.25))
    peak = check_motor(motor, banded, 10.0)["peak_torque"]
    assert peak.demand == pytest.approx(0.75, rel=1e-12)  # the worst end of the band


def test_overspeed_and_overload_fail(motor):
    t = np.linspace(0.0, 1.0, 11)
    fast = check_motor(motor, demand(t, 0.1, 1.1 * motor.max_speed_rad_s), 10.0)
    assert not fast["speed"].passed
    assert not fast["peak_torque"].passed  # no torque at all beyond the maximum speed
    heavy = check_motor(motor, demand(t, 1.5 * motor.peak_torque_nm, 10.0), 10.0)
    assert not heavy["peak_torque"].passed
    assert heavy["peak_torque"].utilisation == pytest.approx(
        1.5 * motor.peak_torque_nm / float(motor.peak_torque_at(np.array([10.0]))[0]), rel=1e-12
    )


# -- the checks batched over the motors --------------------------------------------------
def test_batched_checks_give_each_motor_what_its_own_check_gives(catalog):
    """A batch over every catalog motor: each motor's result as the hand formula and the one-motor
    check give it, for a demand whose peaks sit at different samples."""
    from servosizer.sizing.motor_batch import MotorBatch, MotorTable, holding_batch, inertia_ratio_batch, speed_batch
    from servosizer.sizing.motor_checks import holding_check, inertia_ratio_check, speed_check

    t = np.linspace(0.0, 1.0, 101)
    speed = 200.0 * np.sin(np.pi * t)  # peaks at t = 0.5 s
    load = 1e-5 * (1.0 + t * (1.0 - t) + (t > 0.7) * 3.0 * t)  # peaks at the last sample
    axis = demand(t, 0.3, speed, load=load, hold=0.25)
    motors = tuple(catalog.motors)
    batch = MotorBatch(MotorTable(motors), axis, 10.0)
    batches = {
        "speed": speed_batch(batch),
        "holding": holding_batch(batch),
        "inertia_ratio": inertia_ratio_batch(batch),
    }
    singles = {"speed": speed_check, "holding": holding_check, "inertia_ratio": inertia_ratio_check}
    for i, motor in enumerate(motors):
        stall = float(np.interp(0.0, *np.asarray(motor.continuous_curve_rpm_nm).T))
        expected = {
            "speed": 200.0 / motor.max_speed_rad_s,
            "holding": 0.25 / stall,
            "inertia_ratio": load[-1] / motor.rotor_inertia_kg_m2 / 10.0,
        }
        for name, check in batches.items():
            result = check.result(i)
            assert result.utilisation == pytest.approx(expected[name], rel=1e-12)
            assert check.utilisation[i] == result.utilisation
            assert result == singles[name](motor, axis, 10.0)
    assert batches["speed"].result(0).sample == 50
    assert batches["inertia_ratio"].result(0).sample == 100


def test_a_motors_envelopes_at_a_demands_speeds_are_kept_by_their_points(catalog, motor):
    """curve_at gives the envelope at each |speed| (what peak_torque_at gives), computed once for every
    demand sharing those speeds, and found again by a curve of the same points (the same motor parsed again)."""
    t = np.linspace(0.0, 1.0, 501)
    speed = np.linspace(-1.2, 1.2, t.size) * motor.max_speed_rad_s  # beyond the maximum at both ends
    first = demand(t, 1.0, speed)
    values = first.curve_at(motor.peak_curve)
    assert np.array_equal(values, motor.peak_torque_at(speed)) and values[0] == 0.0 and values.max() > 0
    assert np.array_equal(first.curve_at(motor.continuous_curve), motor.continuous_torque_at(speed))
    other = first.with_torque(first.torque_nm * 2.0)  # another motor's torque on the same speeds
    assert other.curve_at(motor.peak_curve) is values
    again = load_catalog(ROOT / "src/servosizer/data/motors-representative.toml").motor(motor.name)
    assert again.peak_curve is not motor.peak_curve and other.curve_at(again.peak_curve) is values
    slower = demand(t, 1.0, speed * 0.5)  # other speeds: other values
    assert not np.array_equal(slower.curve_at(motor.peak_curve), values)
