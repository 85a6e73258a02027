"""The simulator's directories include each other in one direction only: every `#include "dir/..."`
of a file in sim/src/<dir>/ names a directory of a lower layer or its own, so no include cycle
runs between directories (core/ knows no effect; the effects build on core/), and no file
includes itself through others. Runs alone too: /usr/bin/python3 tests/test_include_layers.py."""
import os
import re
import sys

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
SRC = os.path.join(ROOT, "sim", "src")
# Lowest first: a directory may include its own files and those of the directories before it.
LAYERS = ["core", "effects", "io", "observers", "app"]
INCLUDE = re.compile(r'^\s*#\s*include\s+"([^"]+)"', re.M)


def edges():
    """{file: [included files]} for every header and source of sim/src, paths from sim/src."""
    out = {}
    for d, _, files in os.walk(SRC):
        for f in files:
            if f.endswith((".hpp", ".cpp")):
                path = os.path.join(d, f)
                with open(path) as fh:
                    incs = INCLUDE.findall(fh.read())
                out[os.path.relpath(path, SRC)] = [i for i in incs if "/" in i]
    return out


def layer_violations(graph):
    bad = []
    for f, incs in sorted(graph.items()):
        own = f.split(os.sep)[0]
        for inc in incs:
            dep = inc.split("/")[0]
            if dep not in LAYERS or own not in LAYERS:
                bad.append(f"{f} -> {inc} (a directory outside {LAYERS})")
            elif LAYERS.index(dep) > LAYERS.index(own):
                bad.append(f"{f} -> {inc} ({own}/ may not include {dep}/)")
    return bad


def file_cycle(graph):
    """One include cycle among the files, as a list of files, or None."""
    state, stack = {}, []

    def visit(f):
        state[f] = 1
        stack.append(f)
        for g in graph.get(f, []):
            if g not in graph:
                continue
            if state.get(g) == 1:
                return stack[stack.index(g) :] + [g]
            if g not in state:
                found = visit(g)
                if found:
                    return found
        stack.pop()
        state[f] = 2
        return None

    for f in sorted(graph):
        if f not in state:
            found = visit(f)
            if found:
                return found
    return None


def test_directories_include_downwards_only():
    bad = layer_violations(edges())
    assert not bad, "includes against the layers " + " < ".join(LAYERS) + ":\n" + "\n".join(bad)


def test_no_file_includes_itself():
    cycle = file_cycle(edges())
    assert cycle is None, "include cycle: " + " -> ".join(cycle)


def test_the_check_sees_a_cycle():
    graph = {"core/a.hpp": ["effects/b.hpp"], "effects/b.hpp": ["core/a.hpp"]}
    assert layer_violations(graph) == [
        "core/a.hpp -> effects/b.hpp (core/ may not include " "effects/)"
    ]
    assert file_cycle(graph) == ["core/a.hpp", "effects/b.hpp", "core/a.hpp"]


if __name__ == "__main__":
    g = edges()
    problems = layer_violations(g)
    c = file_cycle(g)
    if c:
        problems.append("include cycle: " + " -> ".join(c))
    print("\n".join(problems) or f"{len(g)} files, includes follow {' < '.join(LAYERS)}")
    sys.exit(1 if problems else 0)
