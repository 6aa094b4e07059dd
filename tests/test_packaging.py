"""The wheel holds every subpackage of the source tree (a fresh install once missed one)."""

from __future__ import annotations

import tomllib

from .conftest import ROOT


def test_every_subpackage_is_listed_in_pyproject() -> None:
    listed = set(tomllib.loads((ROOT / "pyproject.toml").read_text())["tool"]["setuptools"]["packages"])
    source = ROOT / "src" / "servosizer"
    found = {"servosizer"} | {
        "servosizer." + ".".join(p.parent.relative_to(source).parts)
        for p in source.rglob("__init__.py")
        if p.parent != source
    }
    assert found <= listed, f"missing from [tool.setuptools] packages: {sorted(found - listed)}"
    assert "servosizer_codegen" in listed
