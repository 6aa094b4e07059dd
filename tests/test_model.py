"""Model files: the shipped reference loads; malformed models are refused, naming field and reason."""

from __future__ import annotations

import copy
import json
from pathlib import Path

import numpy as np
import pytest

from servosizer.model import ModelError, load_model, parse_model

REFERENCE = load_model()


def reference_data() -> dict:
    return json.loads(json.dumps(REFERENCE.spec.model_dump()))


def refused(data: dict) -> str:
    with pytest.raises(ModelError) as info:
        parse_model(data, "bad.toml")
    return str(info.value)


def test_reference_model_numbers() -> None:
    """The shipped model holds the reference document's machine."""
    spec = REFERENCE.spec
    assert spec.points.E_world_m == [0.0, -0.65, 0.25]
    assert spec.bodies.column.mass_kg == 55.0
    assert spec.actuators.rod.com_behind_tip_m == 0.22
    assert np.allclose(
        spec.drives.wrist.reduction,
        [[1 / 120, 0, 0], [-1 / 120, 1 / 100, 0], [1 / 240, -1 / 200, 1 / 80]],
        rtol=0,
        atol=0,
    )
    # Home strokes from the document: s1 = 0.680074, s2 = s3 = 0.705195.
    p = {k: np.array(v) for k, v in spec.points.model_dump().items()}
    assert abs(np.linalg.norm(p["L_column_m"] - p["E_world_m"]) - 0.680074) < 1e-6
    home_p = p["D_column_m"] + p["P_outrigger_m"]
    assert abs(np.linalg.norm(home_p - p["A_column_m"]) - 0.705195) < 1e-6


def test_hash_ignores_runtime_sections_and_formatting(tmp_path: Path) -> None:
    text = (Path(__file__).parents[1] / "src" / "servosizer" / "data" / "reference.toml").read_text()
    (tmp_path / "a.toml").write_text(
        "# a comment\n" + text.replace("lead_m = [0.010, 0.010, 0.010]", "lead_m = [0.02, 0.02, 0.02]")
    )
    assert load_model(tmp_path / "a.toml").hash == REFERENCE.hash
    (tmp_path / "b.toml").write_text(text.replace("mass_kg = 55.0", "mass_kg = 56.0"))
    assert load_model(tmp_path / "b.toml").hash != REFERENCE.hash


@pytest.mark.parametrize(
    ("edit", "field", "reason"),
    [
        (lambda d: d["bodies"].pop("yoke"), "bodies.yoke", "missing field"),
        (lambda d: d["bodies"]["column"].update(colour="red"), "bodies.column.colour", "unknown field"),
        (lambda d: d["points"].update(E_world_m=[0.0, 1.0]), "points.E_world_m", "at least 3"),
        (lambda d: d["bodies"]["link4"].update(mass_kg=-3.2), "bodies.link4.mass_kg", "greater than 0"),
        (
            lambda d: d["bodies"]["yoke"].update(inertia_kg_m2=[0.015, -0.015, 0.012]),
            "bodies.yoke",
            "not positive definite",
        ),
        (
            lambda d: d["bodies"]["outrigger"].update(inertia_kg_m2=[0.09, 0.1, 1.9]),
            "bodies.outrigger",
            "triangle inequality",
        ),
        (lambda d: d["actuators"]["rod"].update(inertia_axial_kg_m2=0.1), "actuators.rod", "triangle inequality"),
        (lambda d: d["ranges"].update(s2_m=[1.05, 0.5]), "ranges.s2_m", "not below upper limit"),
        (
            lambda d: d["drives"]["wrist"].update(reduction=[[1, 0, 0], [1, 0, 0], [0, 0, 1]]),
            "drives.wrist.reduction",
            "singular",
        ),
        (lambda d: d["branches"].update(wrist_theta5_sign=0), "branches.wrist_theta5_sign", "+1"),
        (lambda d: d["points"].update(E_world_m=[0.0, -0.65, float("nan")]), "points.E_world_m", "finite"),
    ],
)
def test_malformed_model_is_refused(edit, field: str, reason: str) -> None:
    data = reference_data()
    edit(data)
    message = refused(data)
    assert "bad.toml" in message
    assert field in message
    assert reason in message


@pytest.mark.parametrize(
    ("edit", "field", "reason"),
    [
        (
            lambda d: d["points"].update(P_outrigger_m=[0.40, 0.0, -0.08]),
            "points.P_outrigger_m",
            "off the carrier plane",
        ),
        (lambda d: d["points"].update(L_column_m=[-0.2, 0.0, 0.3]), "points.L_column_m", "planar"),
        (lambda d: d["points"].update(B_column_m=[0.36, 0.67, 0.30]), "points.B_column_m", "along +y"),
        (lambda d: d["ranges"].update(s1_m=[0.70, 0.84]), "ranges.s1_m", "home pose needs s1"),
    ],
)
def test_geometry_that_cannot_be_assembled_is_refused(edit, field: str, reason: str) -> None:
    data = copy.deepcopy(reference_data())
    edit(data)
    message = refused(data)
    assert field in message and reason in message


def test_unreadable_and_invalid_toml(tmp_path: Path) -> None:
    with pytest.raises(ModelError, match="cannot read model file"):
        load_model(tmp_path / "missing.toml")
    (tmp_path / "broken.toml").write_text("[points\nE = 1")
    with pytest.raises(ModelError, match="not valid TOML"):
        load_model(tmp_path / "broken.toml")
