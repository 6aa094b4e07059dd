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


def _free_form(schema: object) -> bool:
    """Whether a JSON Schema holds a value of any kind: an empty schema, or open additional properties."""
    if isinstance(schema, dict):
        if schema == {} or schema.get("additionalProperties") is True:
            return True
        return any(_free_form(value) for key, value in schema.items() if key not in ("default", "examples"))
    if isinstance(schema, list):
        return any(_free_form(value) for value in schema)
    return False


def test_a_typed_summary_is_typed_throughout_and_refuses_a_nan():
    """The summaries dumped by pydantic's JSON mode (summary_record) have no free-form field, which a NaN
    or a numpy value could reach unvalidated; a NaN given to one is refused by name as it is built; and
    the JSON mode gives what the standard encoder's round trip gives."""
    import json
    import math

    import pytest
    from pydantic import ValidationError

    from servosizer.io.summaries import TYPED_SUMMARIES, SimulationSummary, summary_record
    from servosizer.io.summaries.sizing import BindingRecord
    from servosizer.report.summary import sizing_summary
    from servosizer.web import service

    for model in TYPED_SUMMARIES:
        assert not _free_form(model.model_json_schema(mode="serialization")), model.__name__
    assert _free_form(SimulationSummary.model_json_schema(mode="serialization"))  # its integrator's settings
    with pytest.raises(ValidationError, match="utilisation"):
        BindingRecord(check="rms_torque", task="cycle", utilisation=math.nan)
    documents = service.read_documents(None, None, None)
    sizing, machine = service.size(documents)
    summary = sizing_summary(sizing, machine, documents.sources)
    standard = json.loads(json.dumps(summary.model_dump(exclude_unset=True), allow_nan=False))
    assert summary_record(summary) == standard
