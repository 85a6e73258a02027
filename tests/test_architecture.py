"""The docs name every file: each tracked source file of sim/, figures/ and rules/ appears in
docs/architecture.md, each test file in docs/testing.md, and every file name those pages give in
backquotes exists (a moved or deleted file leaves no stale entry)."""
import os
import re
import subprocess

import pytest

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
SOURCE = re.compile(r"\.(py|hpp|cpp|smk|sh)$")
DOCS = {
    "architecture": os.path.join(ROOT, "docs", "architecture.md"),
    "testing": os.path.join(ROOT, "docs", "testing.md"),
}


def tracked():
    try:
        out = subprocess.run(
            ["git", "ls-files", "sim", "figures", "rules", "tests"],
            cwd=ROOT,
            capture_output=True,
            text=True,
            check=True,
        ).stdout
    except (OSError, subprocess.CalledProcessError):
        pytest.skip("not a git checkout")
    return [f for f in out.split() if SOURCE.search(f) and os.path.exists(os.path.join(ROOT, f))]


def page(name):
    with open(DOCS[name]) as f:
        return f.read()


def test_every_source_file_is_on_the_map():
    text = {k: page(k) for k in DOCS}
    missing = []
    for f in tracked():
        b = os.path.basename(f)
        where = "testing" if b.startswith("test_") else "architecture"
        if f.startswith("sim/fuzz/") or b in ("__init__.py", "conftest.py"):
            continue
        if b not in text[where]:
            missing.append(f"{f} (docs/{where}.md)")
    assert not missing, "files the docs do not name: " + ", ".join(missing)


def test_every_named_file_exists():
    out = subprocess.run(["git", "ls-files"], cwd=ROOT, capture_output=True, text=True).stdout
    names = {os.path.basename(f) for f in out.split()}
    for k in DOCS:
        named = set(re.findall(r"`(?:[\w./-]*/)?(\w+\.(?:py|hpp|cpp|smk|sh))`", page(k)))
        stale = sorted(n for n in named if n not in names)
        assert not stale, f"docs/{k}.md names files that do not exist: {stale}"


# The Python of figures/ and rules/ is two packages of the repository root (figures, with the
# analysis package figures.analysis; rules), imported as such: the workflow runs the scripts as
# modules (`python -m figures.measure`), and tests/__init__.py makes pytest put the root on the
# path of the tests.
PATH_EDIT = re.compile(r"\bsys\.path\s*(\.\s*(insert|append|extend)\s*\(|\+=|\[)")
# The layer that reads and measures run files: it imports nothing from the workflow (rules/).
MEASURING = (
    "figures.runs",
    "figures.checks_profiles",
    "figures.checks_collisions",
    "figures.reduce",
)


def python_files(*folders, ext=(".py",)):
    out = []
    for folder in folders:
        for base, _, names in os.walk(os.path.join(ROOT, folder)):
            out += [os.path.join(base, n) for n in sorted(names) if n.endswith(ext)]
    return out


def test_nothing_edits_the_import_path():
    found = []
    for path in python_files("figures", "rules", "tests", ext=(".py", ".smk")) + [
        os.path.join(ROOT, "Snakefile")
    ]:
        with open(path) as f:
            for k, line in enumerate(f, 1):
                if PATH_EDIT.search(line):
                    found.append(f"{os.path.relpath(path, ROOT)}:{k}")
    assert not found, "the import path edited (import the packages instead): " + ", ".join(found)


def module_name(path):
    rel = os.path.relpath(path, ROOT)[:-3].split(os.sep)
    return ".".join(rel[:-1] if rel[-1] == "__init__" else rel)


def project_imports():
    """{module: the modules of figures and rules it imports}, read from the source (ast): a
    `from P import x` counts as P.x when P/x.py exists, else as P."""
    import ast

    files = {module_name(p): p for p in python_files("figures", "rules")}
    graph = {}
    for mod, path in files.items():
        with open(path) as f:
            tree = ast.parse(f.read(), path)
        package = mod if path.endswith("__init__.py") else mod.rpartition(".")[0]
        found = set()
        for node in ast.walk(tree):
            if isinstance(node, ast.Import):
                names = [a.name for a in node.names]
            elif isinstance(node, ast.ImportFrom):
                base = node.module or ""
                if node.level:
                    parts = package.split(".")[: len(package.split(".")) - node.level + 1]
                    base = ".".join(parts + ([base] if base else []))
                names = [
                    f"{base}.{a.name}" if f"{base}.{a.name}" in files else base for a in node.names
                ]
            else:
                continue
            found |= {n for n in names if n.split(".")[0] in ("figures", "rules")}
        graph[mod] = found
    return graph


def reached(graph, start):
    seen, todo = set(), list(start)
    while todo:
        m = todo.pop()
        if m not in seen:
            seen.add(m)
            todo += graph.get(m, ())
    return seen


def test_the_analysis_package_imports_nothing_of_the_workflow_or_the_figures():
    graph = project_imports()
    for mod, deps in graph.items():
        if mod.startswith("figures.analysis"):
            outside = sorted(d for d in deps if not d.startswith("figures.analysis"))
            assert not outside, f"{mod} imports {outside}"
    for mod in MEASURING:
        assert mod in graph, mod
        rules = sorted(m for m in reached(graph, [mod]) if m.startswith("rules"))
        assert not rules, f"{mod} reaches {rules}"


def test_no_import_cycle_between_rules_and_figures():
    """What rules/ imports of figures/ (the cost model, the scene) imports nothing of rules/."""
    graph = project_imports()
    used = {
        d
        for m, deps in graph.items()
        if m.startswith("rules")
        for d in deps
        if d.startswith("figures")
    }
    assert used, "rules/ is expected to use the analysis package (rules/cluster.py)"
    back = sorted(m for m in reached(graph, used) if m.startswith("rules"))
    assert not back, f"figures modules used by rules/ import {back}"
