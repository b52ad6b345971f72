#!/usr/bin/env python3
"""The project's include graph: no cycle among its own headers, and every folder includes only
the layers below it (docs/architecture.md). Prints each offending chain and exits 1.

    check_includes.py SOURCE_DIR
"""
import os
import re
import sys

# Which top-level folders each folder may include from (its own always).
LAYERS = {
    "engine": set(),
    "render": {"engine"},
    "scenes": {"engine", "render"},
    "app": {"engine", "render", "scenes"},
    "python": {"engine", "render", "scenes"},
    "bench": {"engine", "render", "scenes", "app"},
    "tests": {"engine", "render", "scenes", "app", "python", "bench"},
}
INCLUDE = re.compile(r'^\s*#\s*include\s+"([^"]+)"', re.M)


def headers_and_sources(root):
    for top in LAYERS:
        for folder, _, files in os.walk(os.path.join(root, top)):
            for name in files:
                if name.endswith((".hpp", ".cpp", ".h")):
                    yield os.path.relpath(os.path.join(folder, name), root)


def main(root):
    graph = {}
    for path in headers_and_sources(root):
        with open(os.path.join(root, path), encoding="utf-8") as f:
            graph[path] = [i for i in INCLUDE.findall(f.read())
                           if os.path.exists(os.path.join(root, i))]
    problems = []
    for path, includes in graph.items():
        layer = path.split("/")[0]
        for inc in includes:
            other = inc.split("/")[0]
            if other != layer and other not in LAYERS[layer]:
                problems.append(f"layer: {path} includes {inc} ({layer} may use only "
                                f"{sorted(LAYERS[layer]) or 'itself'})")
    # Cycles: depth-first search over the headers.
    state = {}

    def visit(node, chain):
        state[node] = "open"
        for nxt in graph.get(node, []):
            if state.get(nxt) == "open":
                problems.append("cycle: " + " -> ".join(chain[chain.index(nxt):] + [nxt]))
            elif nxt not in state:
                visit(nxt, chain + [nxt])
        state[node] = "done"

    for node in sorted(graph):
        if node not in state:
            visit(node, [node])
    for p in problems:
        print(p)
    print(f"{len(graph)} files, {sum(map(len, graph.values()))} includes, {len(problems)} problems")
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1]))
