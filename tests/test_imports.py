"""No import circle among the project's modules (the layers themselves are import-linter's contracts)."""

from __future__ import annotations

import grimp


def _cycles(adjacency: dict[str, list[str]]) -> list[list[str]]:
    """The strongly connected components of more than one module (Tarjan)."""
    index: dict[str, int] = {}
    low: dict[str, int] = {}
    stack: list[str] = []
    on_stack: set[str] = set()
    found: list[list[str]] = []

    def visit(module: str) -> None:
        index[module] = low[module] = len(index)
        stack.append(module)
        on_stack.add(module)
        for other in adjacency[module]:
            if other not in index:
                visit(other)
                low[module] = min(low[module], low[other])
            elif other in on_stack:
                low[module] = min(low[module], index[other])
        if low[module] == index[module]:
            component = []
            while True:
                top = stack.pop()
                on_stack.discard(top)
                component.append(top)
                if top == module:
                    break
            if len(component) > 1:
                found.append(sorted(component))

    for module in adjacency:
        if module not in index:
            visit(module)
    return found


def test_the_cycle_finder_finds_a_cycle():
    assert _cycles({"a": ["b"], "b": ["c"], "c": ["a"], "d": ["a"]}) == [["a", "b", "c"]]


def test_no_module_imports_itself_back():
    graph = grimp.build_graph(
        "servosizer", "servosizer_codegen", "servosizer_bench", exclude_type_checking_imports=True
    )
    ours = sorted(m for m in graph.modules if m.startswith("servosizer"))
    adjacency = {
        m: sorted(x for x in graph.find_modules_directly_imported_by(m) if x.startswith("servosizer")) for m in ours
    }
    assert _cycles(adjacency) == []
