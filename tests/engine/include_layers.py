#!/usr/bin/env python3
"""engine/'s folders are layers: a file includes only from its own folder or a lower one.

The order, lowest first, is the architecture engine/README.md's source map describes. A new
folder, an include that points up, or a file directly in engine/ other than main.cpp fails
with the offending file and include named.
"""
import re
import sys
from pathlib import Path

LAYERS = ["forces", "core", "scene", "neighbour", "kernels", "integrate", "run", "io"]
TOP = "main.cpp"  # the command line, above every layer
INCLUDE = re.compile(r'^\s*#include "([^"]+)"', re.M)


def main(engine: Path) -> int:
    rank = {name: i for i, name in enumerate(LAYERS)}
    errors = []
    for path in sorted(engine.rglob("*.[ch]pp")):
        rel = path.relative_to(engine)
        if len(rel.parts) == 1:
            if rel.name != TOP:
                errors.append(f"{rel}: a source directly in engine/ (only {TOP} lives there)")
            own = len(LAYERS)
        elif rel.parts[0] not in rank:
            errors.append(f"{rel}: folder {rel.parts[0]}/ is not a layer of {LAYERS}")
            continue
        else:
            own = rank[rel.parts[0]]
        for target in INCLUDE.findall(path.read_text()):
            folder = target.split("/")[0] if "/" in target else None
            if folder is None:
                if target != "build_info.hpp":  # generated at build time
                    errors.append(f"{rel}: #include \"{target}\" has no folder (includes are rooted at engine/)")
            elif folder in rank and rank[folder] > own:
                errors.append(f"{rel}: #include \"{target}\" points up ({rel.parts[0]} is below {folder})")
    for e in errors:
        print("include_layers:", e)
    print(f"include_layers: {'FAILED' if errors else 'ok'} ({' < '.join(LAYERS)} < {TOP})")
    return 1 if errors else 0


if __name__ == "__main__":
    sys.exit(main(Path(sys.argv[1] if len(sys.argv) > 1 else "engine")))
