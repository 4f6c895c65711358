"""scenes/paper.yaml names every key of packsim's key table (the resolved scene that
`packsim check` prints lists them all), with the key table's default (`packsim keys`) where the
default is not `auto`, and the fuzz corpus holds the same file.

usage: paper_scene_keys.py PACKSIM SOURCE_DIR
"""
import filecmp
import math
import os
import subprocess
import sys

import yaml

packsim, root = sys.argv[1:3]
paper = os.path.join(root, "scenes", "paper.yaml")


def flat(node, prefix=""):
    out = {}
    for key, value in node.items():
        path = f"{prefix}{key}"
        out.update(flat(value, path + ".") if isinstance(value, dict) else {path: value})
    return out


given = flat(yaml.safe_load(open(paper)))
printed = subprocess.run([packsim, "check", paper], check=True, capture_output=True, text=True).stdout
table = flat(next(yaml.safe_load_all(printed)))
missing, extra = sorted(set(table) - set(given)), sorted(set(given) - set(table))
assert not missing and not extra, f"scenes/paper.yaml lacks {missing}, has unknown {extra}"


def value(text):
    """A default as `packsim keys` prints it: a number, or YAML (true, allow, [])."""
    try:
        return float(text)
    except ValueError:
        return yaml.safe_load(text)


def same(a, b):
    # PyYAML reads 1.0e7 (no exponent sign) as text, yaml-cpp and packsim as a number.
    a, b = (value(v) if isinstance(v, str) else v for v in (a, b))
    if isinstance(a, bool) or isinstance(b, bool) or not all(isinstance(v, (int, float)) for v in (a, b)):
        return a == b
    return math.isclose(float(a), float(b), rel_tol=1e-12)


keys = subprocess.run([packsim, "keys"], check=True, capture_output=True, text=True).stdout
defaults = {}
for line in keys.splitlines():
    cells = [c.strip() for c in line.strip().strip("|").split("|")]
    if len(cells) >= 3 and cells[0].startswith("`") and cells[0].endswith("`"):
        defaults[cells[0].strip("`")] = cells[2]
assert set(defaults) == set(table), f"packsim keys and packsim check differ: {sorted(set(defaults) ^ set(table))}"
fixed = {k: d for k, d in defaults.items() if d != "auto"}
differ = [f"{k}: {given[k]!r} (default {d})" for k, d in sorted(fixed.items()) if not same(given[k], value(d))]
assert not differ, "scenes/paper.yaml differs from the key table's defaults: " + "; ".join(differ)
corpus = os.path.join(root, "fuzz", "corpus", "fuzz_scene_parser", "paper.yaml")
assert filecmp.cmp(paper, corpus, shallow=False), f"{corpus} differs from scenes/paper.yaml: copy it"
print(f"scenes/paper.yaml names all {len(table)} keys, {len(fixed)} with the key table's default "
      f"(the others are auto); the fuzz corpus copy is the same file")
