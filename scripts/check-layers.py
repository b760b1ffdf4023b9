#!/usr/bin/env python3
"""Checks that ppcbed's layers form a line: no file under src/ includes a header of a layer
above its own, every include of the project is written from the include root (src/), and
every header it names exists. Prints each violation as file:line and exits 1 if any.

    scripts/check-layers.py [SRC_DIR]

The order is docs/architecture.md's, ground floor first."""
import os
import re
import sys

LAYERS = ["base", "math", "config", "plant", "trace", "loop", "controllers", "run", "render",
          "study", "report", "cli"]
INCLUDE = re.compile(r'^\s*#\s*include\s*"([^"]+)"')


def layer_of(path):
    top = path.split("/", 1)[0]
    return LAYERS.index(top) if top in LAYERS else None


def check(src):
    problems = []
    for dirpath, _, files in os.walk(src):
        for name in sorted(files):
            if not name.endswith((".h", ".cc")):
                continue
            full = os.path.join(dirpath, name)
            rel = os.path.relpath(full, src)
            own = layer_of(rel)
            if own is None:
                problems.append(f"{rel}: lies in no layer (one of {', '.join(LAYERS)})")
                continue
            with open(full, encoding="utf-8") as f:
                for number, line in enumerate(f, 1):
                    m = INCLUDE.match(line)
                    if not m:
                        continue
                    target = m.group(1)
                    where = f"{rel}:{number}"
                    if not os.path.isfile(os.path.join(src, target)):
                        problems.append(f'{where}: "{target}" is not a path from the include root {src}')
                        continue
                    theirs = layer_of(target)
                    if theirs is not None and theirs > own:
                        problems.append(f'{where}: {LAYERS[own]} includes "{target}" of {LAYERS[theirs]}, a layer above it')
    return problems


def main():
    src = sys.argv[1] if len(sys.argv) > 1 else os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "src")
    src = os.path.normpath(src)
    problems = check(src)
    for p in problems:
        print(p)
    if problems:
        print(f"{len(problems)} layer violation(s); the order is {' → '.join(LAYERS)}")
        return 1
    print(f"layers in a line: {' → '.join(LAYERS)}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
