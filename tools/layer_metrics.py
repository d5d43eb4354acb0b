#!/usr/bin/env python3
"""Per-layer size figures and the include graph of a Starling checkout (issue 22's evidence).

    tools/layer_metrics.py [TREE]        (default: this checkout)

Prints Markdown: for each layer of src/ its files, lines, and its three longest functions
(brace-counted: a body opened at namespace, struct or class level, counted from its first to its
last line); then every #include "x/y.hpp" edge between files of src/, with the edges against the
layer order (a layer including a layer it does not link, src/CMakeLists.txt) and the edges from a
file to a facade above it in its own layer (learn: trainer.hpp, included by learn files).
"""
import os
import re
import sys
from collections import defaultdict

# What each layer may include besides itself: its link closure (src/CMakeLists.txt).
LINKS = {
    "core": [],
    "geom": ["core"],
    "sim": ["geom"],
    "scenario": ["sim"],
    "env": ["scenario", "geom"],
    "drivers": ["env"],
    "attack": ["core"],
    "seam": ["env", "attack"],
    "gui": ["core", "sim"],
    "store": ["core"],
    "sweep": ["core"],
    "report": ["store"],
    "learn": ["seam", "store"],
    "cli": ["drivers", "seam", "store", "sweep", "gui", "report", "learn"],
}


def closure(layer):
    seen, todo = set(), [layer]
    while todo:
        x = todo.pop()
        for y in LINKS.get(x, []):
            if y not in seen:
                seen.add(y)
                todo.append(y)
    return seen


CONTAINER = re.compile(r"^\s*(namespace\b|(template\s*<.*>\s*)?(struct|class|union)\b(?!.*\)\s*(const)?\s*\{))|^\s*extern\s+\"C\"")


def functions(path):
    """(name line, length) of every function body in a C++ file, by brace counting."""
    out = []
    stack = []  # entries: ("container"|"function"|"other", start line, header)
    header = []
    with open(path, encoding="utf-8", errors="replace") as f:
        lines = f.read().split("\n")
    in_block_comment = False
    for no, raw in enumerate(lines, 1):
        line = raw
        if in_block_comment:
            if "*/" not in line:
                continue
            line = line.split("*/", 1)[1]
            in_block_comment = False
        line = re.sub(r'"(\\.|[^"\\])*"', '""', line)
        line = re.sub(r"'(\\.|[^'\\])*'", "''", line)
        line = line.split("//", 1)[0]
        if "/*" in line:
            before, _, after = line.partition("/*")
            if "*/" in after:
                line = before + after.split("*/", 1)[1]
            else:
                line = before
                in_block_comment = True
        if line.strip().startswith("#"):
            continue
        for ch in line:
            if ch == "{":
                text = " ".join(header + [line])
                at_top = all(kind == "container" for kind, _, _ in stack)
                if CONTAINER.search(text.split("{")[0].split(";")[-1] if ";" in text else text):
                    kind = "container"
                elif at_top and re.search(r"\)\s*(const|noexcept|override|final|->[^{]*|:[^{]*)?\s*$",
                                          text[: text.rfind("{")].rstrip()):
                    kind = "function"
                elif at_top and re.search(r"\)\s*(const)?\s*:", text):
                    kind = "function"  # a constructor with an initialiser list
                else:
                    kind = "other"
                head = text.strip()
                stack.append((kind, no, head))
                header = []
            elif ch == "}":
                if stack:
                    kind, start, head = stack.pop()
                    if kind == "function":
                        m = re.search(r"([A-Za-z_~][\w:~]*(operator\S*)?)\s*\(", head)
                        out.append((m.group(1) if m else head[:40], start, no - start + 1))
        stripped = line.strip()
        if stripped.endswith(";") or stripped.endswith("}") or not stripped:
            header = []
        elif "{" not in line:
            header.append(stripped)
            header = header[-6:]
    return out


def main():
    tree = sys.argv[1] if len(sys.argv) > 1 else os.path.join(os.path.dirname(__file__), "..")
    src = os.path.join(tree, "src")
    layers = sorted(d for d in os.listdir(src) if os.path.isdir(os.path.join(src, d)))
    print("| layer | files | lines | longest functions (lines) |")
    print("|---|---|---|---|")
    total_files = total_lines = 0
    edges = []
    for layer in layers:
        files = sorted(f for f in os.listdir(os.path.join(src, layer)) if f.endswith((".cpp", ".hpp")))
        lines = 0
        funcs = []
        for f in files:
            p = os.path.join(src, layer, f)
            with open(p, encoding="utf-8", errors="replace") as h:
                text = h.read()
            lines += text.count("\n")
            for m in re.finditer(r'^\s*#include\s+"([a-z_]+)/([\w.]+)"', text, re.M):
                edges.append((f"{layer}/{f}", f"{m.group(1)}/{m.group(2)}"))
            if f.endswith(".cpp") or f.endswith(".hpp"):
                funcs += [(n, f"{f}:{s}", k) for n, s, k in functions(p)]
        funcs.sort(key=lambda x: -x[2])
        top = ", ".join(f"`{n}` {loc} ({k})" for n, loc, k in funcs[:3])
        print(f"| {layer} | {len(files)} | {lines} | {top} |")
        total_files += len(files)
        total_lines += lines
    print(f"| all | {total_files} | {total_lines} | |")
    print()
    cross = defaultdict(int)
    against = []
    upward = []
    for a, b in edges:
        la, lb = a.split("/")[0], b.split("/")[0]
        if la != lb:
            cross[(la, lb)] += 1
            if lb not in closure(la):
                against.append((a, b))
        elif la == "learn" and b == "learn/trainer.hpp" and a not in ("learn/trainer.cpp",):
            upward.append((a, b))
    print(f"Include edges between files of src/: {len(edges)} ({sum(cross.values())} across layers).")
    print()
    print("| from layer | to layer | includes |")
    print("|---|---|---|")
    for (la, lb), n in sorted(cross.items()):
        print(f"| {la} | {lb} | {n} |")
    print()
    print("Against the layer order (a layer including one it does not link): " +
          (", ".join(f"`{a}` -> `{b}`" for a, b in against) if against else "none") + ".")
    print()
    print("Inside learn, a file including the training loop's facade (learn/trainer.hpp): " +
          (", ".join(f"`{a}` -> `{b}`" for a, b in upward) if upward else "none") + ".")


if __name__ == "__main__":
    main()
