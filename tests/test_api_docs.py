"""docs/api.md's examples run, top to bottom, in one namespace (from the repository root)."""

from __future__ import annotations

import os
import re

import pytest

from .conftest import ROOT

EXAMPLES = re.findall(r"```python\n(.*?)```", (ROOT / "docs/api.md").read_text(), re.S)


def test_the_page_has_examples():
    assert len(EXAMPLES) >= 6


@pytest.mark.slow
def test_the_api_examples_run(capsys):
    namespace: dict = {}
    cwd = os.getcwd()
    os.chdir(ROOT)
    try:
        for k, example in enumerate(EXAMPLES):
            exec(compile(example, f"docs/api.md example {k + 1}", "exec"), namespace)
    finally:
        os.chdir(cwd)
    printed = capsys.readouterr().out
    assert "total rated power" in printed and "peak TCP error" in printed and "'file':" in printed
