#!/usr/bin/env python3
"""The include graph between the top-level folders (issue 30): every #include of a
"ccnbd/<part>/..." header or of a relative path into another folder is an edge from the including
folder to the included one. Fails (exit 1) on a cycle, on an include of cli/ from outside cli/,
or on an edge the layering forbids: core -> meshes -> {dem, fem, compare} -> pipeline -> cli,
with dem free of fem (no deal.II in the DEM engine). bench/ and tests/ may include any library.
Usage: scripts/check-layers.py [ROOT] | --self-test (a planted cycle and cli include must fail)"""
import os, re, sys

libs = ["core", "meshes", "dem", "fem", "compare", "pipeline", "cli"]
allowed = {
    "core": set(),
    "meshes": {"core"},
    "dem": {"core", "meshes"},
    "fem": {"core", "meshes"},
    "compare": {"core", "meshes"},
    "pipeline": {"core", "meshes", "dem", "fem", "compare"},
    "cli": {"core", "meshes", "dem", "fem", "compare", "pipeline"},
    "bench": {"core", "meshes", "dem", "fem", "compare", "pipeline"},
    "tests": {"core", "meshes", "dem", "fem", "compare", "pipeline"},
}
def check(root):
    inc = re.compile(r'^\s*#\s*include\s+"([^"]+)"')
    edges, bad = {}, []
    for top in allowed:
        base = os.path.join(root, top)
        for dirpath, _, files in os.walk(base):
            for f in files:
                if not f.endswith((".cpp", ".hpp", ".h")):
                    continue
                path = os.path.join(dirpath, f)
                for n, line in enumerate(open(path, encoding="utf-8", errors="replace"), 1):
                    m = inc.match(line)
                    if not m:
                        continue
                    target = m.group(1)
                    part = None
                    if target.startswith("ccnbd/"):
                        part = target.split("/")[1]
                    else:  # a relative include: where does it land?
                        full = os.path.normpath(os.path.join(dirpath, target))
                        rel = os.path.relpath(full, root).split(os.sep)
                        if rel[0] in libs and rel[0] != top:
                            part = rel[0]
                    if part is None or part == top or part not in libs:
                        continue
                    edges.setdefault(top, set()).add(part)
                    if part not in allowed[top]:
                        bad.append(f"{os.path.relpath(path, root)}:{n}: {top}/ includes {part}/ ({target})")
    # cycle check over the library folders
    state = {}
    def visit(u, stack):
        state[u] = 1
        for v in edges.get(u, ()):
            if state.get(v) == 1:
                bad.append("cycle: " + " -> ".join(stack + [u, v]))
            elif not state.get(v):
                visit(v, stack + [u])
        state[u] = 2
    for u in libs:
        if not state.get(u):
            visit(u, [])
    return edges, bad

if len(sys.argv) > 1 and sys.argv[1] == "--self-test":
    import tempfile
    with tempfile.TemporaryDirectory() as t:
        for d, f, text in [("core", "a.hpp", '#include "ccnbd/meshes/b.hpp"\n'),
                           ("meshes", "b.hpp", '#include "ccnbd/core/a.hpp"\n'),
                           ("fem", "c.cpp", '#include "../cli/commands.hpp"\n')]:
            os.makedirs(os.path.join(t, d), exist_ok=True)
            open(os.path.join(t, d, f), "w").write(text)
        _, found = check(t)
        text = "\n".join(found)
        assert "core/ includes meshes/" in text and "cycle:" in text, text
        assert "fem/ includes cli/" in text, text
    print("self-test: the planted cycle and the include of cli/ are found")
    sys.exit(0)
root = sys.argv[1] if len(sys.argv) > 1 else os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
edges, bad = check(root)
for top in sorted(edges):
    print(f"{top:9s} -> {', '.join(sorted(edges[top]))}")
if bad:
    print("\n".join(bad), file=sys.stderr)
    sys.exit(1)
print("include graph: acyclic, layered, no include of cli/ outside cli/")
