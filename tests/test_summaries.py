"""The published JSON Schemas of summary.json: generated from the typed models, never stale."""

from __future__ import annotations

from click.testing import CliRunner

from servosizer.cli import main
from servosizer.io.summaries import SCHEMAS, schema_text

from .conftest import ROOT


def test_the_committed_schemas_are_those_of_the_models():
    for name, model in SCHEMAS.items():
        assert (ROOT / "docs/schema" / name).read_text() == schema_text(model), f"docs/schema/{name} is stale"


def test_schema_check_fails_on_a_stale_file(tmp_path):
    out = tmp_path / "schema"
    assert CliRunner().invoke(main, ["schema", "--out", str(out)]).exit_code == 0
    assert CliRunner().invoke(main, ["schema", "--check", "--out", str(out)]).exit_code == 0
    (out / "sizing-summary.json").write_text("{}\n")
    result = CliRunner().invoke(main, ["schema", "--check", "--out", str(out)])
    assert result.exit_code == 1 and "sizing-summary.json" in result.output
