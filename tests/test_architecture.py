"""The docs name every file: each tracked source file of sim/, figures/ and rules/ appears in
docs/architecture.md, each test file in docs/testing.md, and every file name those pages give in
backquotes exists (a moved or deleted file leaves no stale entry)."""
import os
import re
import subprocess

import pytest

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
SOURCE = re.compile(r"\.(py|hpp|cpp|smk|sh)$")
DOCS = {"architecture": os.path.join(ROOT, "docs", "architecture.md"),
        "testing": os.path.join(ROOT, "docs", "testing.md")}


def tracked():
    try:
        out = subprocess.run(["git", "ls-files", "sim", "figures", "rules", "tests"], cwd=ROOT,
                             capture_output=True, text=True, check=True).stdout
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
