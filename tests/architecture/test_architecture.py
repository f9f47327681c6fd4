"""The structure of the code: import contracts, no circles, no private names across modules, module size.

The layers are import-linter contracts in pyproject.toml (docs/architecture.md draws them); an
upward import, a new circle between modules, a ``from x import _private`` across modules or a module
over 800 lines fails here.
"""
from __future__ import annotations

import shutil
import subprocess
import sys
from pathlib import Path

import pytest

from layers import MAX_MODULE_LINES, ROOT, graph, module_cycles, module_lines, private_imports

#: modules over the limit whose split is under way; an entry here must name the module and go soon
SPLIT_PENDING: set[str] = set()


@pytest.fixture(scope="module")
def import_graph():
    return graph()


def test_import_linter_contracts_pass():
    exe = shutil.which("lint-imports", path=str(Path(sys.executable).parent)) or shutil.which("lint-imports")
    if exe is None:
        pytest.fail("lint-imports not found: install the test extra (pip install -e '.[test]')")
    r = subprocess.run([exe, "--no-cache"], cwd=ROOT, capture_output=True, text=True, timeout=300)
    assert r.returncode == 0, r.stdout[-4000:] + r.stderr[-2000:]
    assert "0 broken" in r.stdout


def test_no_import_circle_between_modules(import_graph):
    assert module_cycles(import_graph) == []


def test_cycle_finder_sees_a_circle():
    import grimp

    g = grimp.ImportGraph()
    for m in ("p", "p.a", "p.b", "p.c"):
        g.add_module(m)
    g.add_import(importer="p.a", imported="p.b")
    g.add_import(importer="p.b", imported="p.c")
    g.add_import(importer="p.c", imported="p.a")
    assert module_cycles(g) == [["p.a", "p.b", "p.c"]]


def test_no_private_name_imported_across_modules():
    assert private_imports() == []


def test_no_module_over_the_line_limit():
    over = {p: n for p, n in module_lines().items() if n > MAX_MODULE_LINES and p not in SPLIT_PENDING}
    assert over == {}


def test_hil_has_no_loose_modules():
    loose = sorted(p.name for p in (ROOT / "hil").glob("*.py") if p.name not in ("__init__.py", "__main__.py"))
    assert loose == []


def test_tests_mirror_the_layout():
    """Every test file sits in a folder named after the package or hil layer it covers."""
    rooms = {"vessel_model", "allocation", "guidance", "lookout", "hmi", "supervisor", "loop", "fallback", "fmi",
             "views", "studies", "cli", "packaging", "architecture"}
    stray = sorted(str(p.relative_to(ROOT)) for p in (ROOT / "tests").rglob("test_*.py")
                   if p.parent.name not in rooms)
    assert stray == []
