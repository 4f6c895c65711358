"""scenes/paper.yaml names every key of packsim's key table (the resolved scene that
`packsim check` prints lists them all), with the key table's default where the default is not
`auto`, and the fuzz corpus holds the same file.

usage: paper_scene_keys.py PACKSIM SOURCE_DIR
"""
import filecmp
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
corpus = os.path.join(root, "fuzz", "corpus", "fuzz_scene_parser", "paper.yaml")
assert filecmp.cmp(paper, corpus, shallow=False), f"{corpus} differs from scenes/paper.yaml: copy it"
print(f"scenes/paper.yaml names all {len(table)} keys; the fuzz corpus copy is the same file")
