"""The layout of the project: which package may import which, no import cycles, no two
modules with names a letter or two apart.

Every import of every module of ``verifier``, ``models`` and ``specs`` is read with
:mod:`ast`, those inside functions included, relative imports resolved.  The rules (also in
the docstring of ``verifier/__init__.py``):

* ``verifier.paper`` imports nothing of the project;
* ``models`` imports ``verifier.paper``;
* ``verifier.claims`` imports ``verifier.paper``;
* ``verifier.modelcheck`` imports ``verifier.paper`` and ``models``;
* ``specs`` imports ``verifier.paper``, ``verifier.claims`` and ``verifier.modelcheck``;
* ``verifier.report`` imports all of the above; ``specs`` only from ``verifier.report.catalogue``;
* ``verifier.cli`` imports everything but ``specs`` (it asks the catalogue).

The checks are functions of a source tree, so the tests at the bottom also run them on small
made-up trees that break each rule.
"""

from __future__ import annotations

import ast
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
TOP_PACKAGES = ("verifier", "models", "specs")

LAYERS = ("verifier.paper", "verifier.claims", "verifier.modelcheck", "verifier.report", "verifier.cli",
          "models", "specs", "verifier")
"""A module belongs to the first of these it is inside (``verifier`` alone: its ``__init__``)."""

MAY_IMPORT = {
    "verifier": set(),
    "verifier.paper": set(),
    "models": {"verifier.paper"},
    "verifier.claims": {"verifier.paper"},
    "verifier.modelcheck": {"verifier.paper", "models"},
    "specs": {"verifier.paper", "verifier.claims", "verifier.modelcheck"},
    "verifier.report": {"verifier.paper", "verifier.claims", "verifier.modelcheck", "models", "specs"},
    "verifier.cli": {"verifier.paper", "verifier.claims", "verifier.modelcheck", "models", "verifier.report"},
}
SPECS_LOADER = "verifier.report.catalogue"
"""The one module of ``verifier`` that may import ``specs``."""


# ---------------------------------------------------------------------------------------
# reading a tree
# ---------------------------------------------------------------------------------------
def modules(root: Path, packages=TOP_PACKAGES) -> dict[str, Path]:
    """Every module of the given top-level packages under ``root``: dotted name -> file."""
    out = {}
    for top in packages:
        for f in sorted((root / top).rglob("*.py")):
            parts = list(f.relative_to(root).with_suffix("").parts)
            if parts[-1] == "__init__":
                parts = parts[:-1]
            out[".".join(parts)] = f
    return out


def imports(root: Path, packages=TOP_PACKAGES) -> dict[str, set[str]]:
    """module -> the modules of the project it imports (anywhere in its code)."""
    mods = modules(root, packages)
    out: dict[str, set[str]] = {}
    for name, path in mods.items():
        is_pkg = path.name == "__init__.py"
        package = name if is_pkg else name.rpartition(".")[0]
        found: set[str] = set()
        for node in ast.walk(ast.parse(path.read_text(encoding="utf-8"), str(path))):
            if isinstance(node, ast.Import):
                targets = [a.name for a in node.names]
            elif isinstance(node, ast.ImportFrom):
                if node.level:
                    base = package.split(".")
                    base = base[: len(base) - (node.level - 1)]
                    target = ".".join(base + ([node.module] if node.module else []))
                else:
                    target = node.module or ""
                # `from pkg import sub` imports the module pkg.sub when there is one
                subs = [f"{target}.{a.name}" for a in node.names if f"{target}.{a.name}" in mods]
                targets = subs + ([target] if len(subs) < len(node.names) else [])
            else:
                continue
            for t in targets:
                if t.split(".")[0] not in packages:
                    continue  # the standard library or a dependency
                while t not in mods and "." in t:  # `import a.b.name` of a name inside a.b
                    t = t.rpartition(".")[0]
                if t in mods and t != name:
                    found.add(t)
        out[name] = found
    return out


def layer(module: str) -> str:
    for lay in LAYERS:
        if module == lay or module.startswith(lay + "."):
            return lay
    raise AssertionError(f"{module} belongs to no layer")


def violations(graph: dict[str, set[str]]) -> list[str]:
    """Every import that breaks the rules of the module docstring."""
    bad = []
    for mod, targets in sorted(graph.items()):
        src = layer(mod)
        for t in sorted(targets):
            dst = layer(t)
            if dst == src and src != "verifier":
                continue
            if dst == "specs" and src == "verifier.report" and mod != SPECS_LOADER:
                bad.append(f"{mod} imports {t}: only {SPECS_LOADER} loads specs")
            elif dst not in MAY_IMPORT[src]:
                bad.append(f"{mod} imports {t}: {src} may not import {dst}")
    return bad


def cycles(graph: dict[str, set[str]]) -> list[list[str]]:
    """The strongly connected components with more than one module (Tarjan)."""
    index: dict[str, int] = {}
    low: dict[str, int] = {}
    stack: list[str] = []
    on: set[str] = set()
    out: list[list[str]] = []

    def visit(v: str) -> None:
        index[v] = low[v] = len(index)
        stack.append(v)
        on.add(v)
        for w in sorted(graph.get(v, ())):
            if w not in index:
                visit(w)
                low[v] = min(low[v], low[w])
            elif w in on:
                low[v] = min(low[v], index[w])
        if low[v] == index[v]:
            comp = []
            while True:
                w = stack.pop()
                on.discard(w)
                comp.append(w)
                if w == v:
                    break
            if len(comp) > 1:
                out.append(sorted(comp))

    for v in sorted(graph):
        if v not in index:
            visit(v)
    return out


def edit_distance(a: str, b: str) -> int:
    prev = list(range(len(b) + 1))
    for i, ca in enumerate(a, 1):
        cur = [i]
        for j, cb in enumerate(b, 1):
            cur.append(min(prev[j] + 1, cur[j - 1] + 1, prev[j - 1] + (ca != cb)))
        prev = cur
    return prev[-1]


def close_names(root: Path, packages=TOP_PACKAGES) -> list[tuple[str, str]]:
    """Pairs of module file names (``__init__`` aside) one or two letters apart."""
    names = sorted({p.stem for p in modules(root, packages).values() if p.stem != "__init__"})
    return [(a, b) for i, a in enumerate(names) for b in names[i + 1:] if edit_distance(a, b) <= 2]


# ---------------------------------------------------------------------------------------
# the project
# ---------------------------------------------------------------------------------------
def test_every_module_belongs_to_a_layer_and_imports_are_read():
    graph = imports(ROOT)
    assert {layer(m) for m in graph} == set(LAYERS)
    # a few imports known to be there, one of them inside a function
    assert "verifier.paper.configuration" in graph["verifier.paper.definitions"]
    assert "models.registry" in graph["verifier.modelcheck.sweep"]  # imported inside functions
    assert "verifier.paper.enumeration" in graph["verifier.claims.dispatch"]  # `from ..paper import enumeration`
    assert {"specs.configuration_claims", "specs.claims_algorithm"} <= graph[SPECS_LOADER]


def test_no_import_breaks_the_layering():
    assert violations(imports(ROOT)) == []


def test_no_import_cycle():
    assert cycles(imports(ROOT)) == []


def test_no_two_modules_a_letter_or_two_apart():
    assert close_names(ROOT) == []


# ---------------------------------------------------------------------------------------
# the checks catch what they are meant to catch
# ---------------------------------------------------------------------------------------
def _tree(tmp_path: Path, files: dict[str, str]) -> Path:
    for rel, text in files.items():
        f = tmp_path / rel
        f.parent.mkdir(parents=True, exist_ok=True)
        f.write_text(text)
    for top in TOP_PACKAGES:
        (tmp_path / top).mkdir(exist_ok=True)
        (tmp_path / top / "__init__.py").touch()
    return tmp_path


def test_checks_catch_a_lazy_upward_import_and_a_specs_import(tmp_path):
    root = _tree(tmp_path, {
        "verifier/paper/__init__.py": "",
        "verifier/paper/grid.py": "def f():\n    from ..claims import verdict\n    return verdict\n",
        "verifier/claims/__init__.py": "",
        "verifier/claims/verdict.py": "from ..paper.grid import f\n",
        "verifier/modelcheck/__init__.py": "",
        "verifier/modelcheck/trace.py": "def g():\n    from specs.claims_algorithm import X\n",
        "verifier/report/__init__.py": "",
        "verifier/report/catalogue.py": "import specs.claims_algorithm\n",
        "verifier/report/suite.py": "from specs import claims_algorithm\n",
        "verifier/cli/__init__.py": "from . import run\n",
        "verifier/cli/run.py": "from ..report import catalogue\nimport json\n",
        "specs/claims_algorithm.py": "from verifier.modelcheck.trace import g\nX = 1\n",
        "models/base.py": "from verifier.paper import grid\n",
    })
    graph = imports(root)
    assert graph["verifier.paper.grid"] == {"verifier.claims.verdict"}
    assert graph["verifier.cli"] == {"verifier.cli.run"}
    assert violations(graph) == [
        "verifier.modelcheck.trace imports specs.claims_algorithm: verifier.modelcheck may not import specs",
        "verifier.paper.grid imports verifier.claims.verdict: verifier.paper may not import verifier.claims",
        "verifier.report.suite imports specs.claims_algorithm: only verifier.report.catalogue loads specs",
    ]
    assert sorted(cycles(graph)) == [["specs.claims_algorithm", "verifier.modelcheck.trace"],
                             ["verifier.claims.verdict", "verifier.paper.grid"]]


def test_checks_catch_a_cycle_through_a_package_and_close_names(tmp_path):
    root = _tree(tmp_path, {
        "verifier/cli/__init__.py": "from .claims import command\n",
        "verifier/cli/claims.py": "from ..cli import UserError\n",
        "verifier/modelcheck/checker.py": "",
        "verifier/claims/checkers.py": "",
    })
    graph = imports(root)
    assert cycles(graph) == [["verifier.cli", "verifier.cli.claims"]]
    assert violations(graph) == []
    assert close_names(root) == [("checker", "checkers")]
    assert edit_distance("encoding", "encoders") == 3 and edit_distance("checker", "checkers") == 1
