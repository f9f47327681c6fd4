"""The project's import picture, read from the code by grimp: layers, cycles, private names, module sizes.

One place for the structure checks: ``tests/architecture/test_architecture.py``
asserts on these functions, and ``docs/architecture.md``'s picture is this
script's output::

    .venv/bin/python tests/architecture/layers.py          # the Markdown section of docs/architecture.md

The layers are the import-linter contracts of ``pyproject.toml`` (``lint-imports``
checks them); this script only reads them back to draw them.
"""
from __future__ import annotations

import ast
import sys
from collections import Counter
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]
PACKAGES = ("hil", "lookout", "guidance", "allocation", "vessel_model")
#: hil's layers, top to bottom (as in pyproject.toml's contract); a tuple is a row of independent siblings
HIL_LAYERS = ("cli", "studies", ("fmi", "views"), "fallback", "loop", "supervisor", "hmi", "examples")
#: the packages below hil, top to bottom
PACKAGE_LAYERS = ("hil", ("lookout", "guidance", "allocation"), "vessel_model")
MAX_MODULE_LINES = 800


def graph():
    """The grimp import graph of the project's five packages (every import, inside functions too)."""
    import grimp

    if str(ROOT) not in sys.path:
        sys.path.insert(0, str(ROOT))
    return grimp.build_graph(*PACKAGES, cache_dir=None)


def module_cycles(g) -> list[list[str]]:
    """Strongly connected components of more than one module (each an import circle), Tarjan's algorithm."""
    index, low, stack, on, out = {}, {}, [], set(), []
    counter = [0]

    def visit(v):
        work = [(v, iter(sorted(g.find_modules_directly_imported_by(v))))]
        index[v] = low[v] = counter[0]
        counter[0] += 1
        stack.append(v)
        on.add(v)
        while work:
            node, it = work[-1]
            advanced = False
            for w in it:
                if w not in index:
                    index[w] = low[w] = counter[0]
                    counter[0] += 1
                    stack.append(w)
                    on.add(w)
                    work.append((w, iter(sorted(g.find_modules_directly_imported_by(w)))))
                    advanced = True
                    break
                if w in on:
                    low[node] = min(low[node], index[w])
            if advanced:
                continue
            work.pop()
            if work:
                low[work[-1][0]] = min(low[work[-1][0]], low[node])
            if low[node] == index[node]:
                comp = []
                while True:
                    w = stack.pop()
                    on.discard(w)
                    comp.append(w)
                    if w == node:
                        break
                if len(comp) > 1:
                    out.append(sorted(comp))

    for m in sorted(g.modules):
        if m not in index:
            visit(m)
    return out


def _sources():
    for pkg in PACKAGES:
        for path in sorted((ROOT / pkg).rglob("*.py")):
            if "example_files" in path.parts or "__pycache__" in path.parts:
                continue
            yield path


def _module_name(path: Path) -> str:
    parts = list(path.relative_to(ROOT).with_suffix("").parts)
    if parts[-1] == "__init__":
        parts = parts[:-1]
    return ".".join(parts)


def private_imports() -> list[str]:
    """``from x import _name`` where x is another module of the project: ``file:line: from x import _name``."""
    bad = []
    for path in _sources():
        tree = ast.parse(path.read_text(encoding="utf-8"))
        for node in ast.walk(tree):
            if not isinstance(node, ast.ImportFrom):
                continue
            if not node.level and (node.module or "").split(".")[0] not in PACKAGES:
                continue
            names = [a.name for a in node.names if a.name.startswith("_") and not a.name.startswith("__")]
            if names:
                bad.append(f"{path.relative_to(ROOT)}:{node.lineno}: from {'.' * node.level}{node.module or ''} "
                           f"import {', '.join(names)}")
    return bad


def module_lines() -> dict[str, int]:
    """Lines of every module of the project, ``{relative path: lines}``."""
    return {str(p.relative_to(ROOT)): len(p.read_text(encoding="utf-8").splitlines()) for p in _sources()}


def _layer_of(module: str) -> str | None:
    parts = module.split(".")
    if parts[0] != "hil":
        return parts[0]
    if len(parts) == 1:
        return "hil"
    return f"hil.{parts[1]}" if parts[1] != "__main__" else "hil.cli"


def layer_edges(g) -> Counter:
    """Imports between layers: ``{(importer layer, imported layer): number of module imports}``."""
    edges = Counter()
    for m in g.modules:
        a = _layer_of(m)
        for b_mod in g.find_modules_directly_imported_by(m):
            b = _layer_of(b_mod)
            if a != b and a is not None and b is not None and not (a == "hil" or b == "hil"):
                edges[(a, b)] += 1
    return edges


def _flat(layers):
    for row in layers:
        yield from (row if isinstance(row, tuple) else (row,))


def markdown(g) -> str:
    """The picture for docs/architecture.md: a Mermaid graph of the layers with their import counts, a table."""
    lines_by_layer = Counter()
    modules_by_layer = Counter()
    for path, n in module_lines().items():
        layer = _layer_of(_module_name(ROOT / path))
        lines_by_layer[layer] += n
        modules_by_layer[layer] += 1
    nodes = [f"hil.{x}" for x in _flat(HIL_LAYERS)] + [p for p in _flat(PACKAGE_LAYERS) if p != "hil"]
    out = ["```mermaid", "flowchart TD"]
    for n in nodes:
        out.append(f'    {n.replace(".", "_")}["{n}<br/>{modules_by_layer[n]} modules, {lines_by_layer[n]} lines"]')
    edges = layer_edges(g)
    # the picture: imports inside hil between its layers, and between the packages (hil's layers summed)
    drawn = Counter()
    for (a, b), k in edges.items():
        if a.startswith("hil.") and not b.startswith("hil."):
            continue
        drawn[(a, b)] += k
    pkg = Counter()
    for (a, b), k in edges.items():
        if a.startswith("hil.") and not b.startswith("hil."):
            pkg[("hil", b)] += k
    out.insert(2, '    hil(["hil (its layers below)"])')
    for (a, b), k in sorted(drawn.items()) + sorted(pkg.items()):
        out.append(f"    {a.replace('.', '_')} -->|{k}| {b.replace('.', '_')}")
    out.append("```")
    out.append("")
    out.append("| layer | modules | lines | imports from |")
    out.append("|---|---|---|---|")
    for n in nodes:
        below = ", ".join(f"{b} ({k})" for (a, b), k in sorted(edges.items()) if a == n) or "-"
        out.append(f"| `{n}` | {modules_by_layer[n]} | {lines_by_layer[n]} | {below} |")
    cycles = module_cycles(g)
    biggest = max(module_lines().items(), key=lambda kv: kv[1])
    out.append("")
    out.append(f"Import circles between modules: {len(cycles)}. Largest module: `{biggest[0]}` ({biggest[1]} lines; "
               f"the limit is {MAX_MODULE_LINES}).")
    return "\n".join(out)


if __name__ == "__main__":
    print(markdown(graph()))
