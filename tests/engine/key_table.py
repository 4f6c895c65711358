"""engine/README.md's key table is `packsim keys`' output: the table the parser reads with
(engine/scene/scene.cpp, fields()) is the one source of every key's unit, default, values and
meaning. Fails with a diff when they differ; --write puts the output into the README.

usage: key_table.py PACKSIM README [--write]
"""
import difflib
import os
import subprocess
import sys

BEGIN = "<!-- key table: the output of `packsim keys`; tests/engine/key_table.py --write regenerates it -->"
END = "<!-- end of the key table -->"

packsim, readme = sys.argv[1:3]
table = subprocess.run([packsim, "keys"], check=True, capture_output=True, text=True).stdout
text = open(readme, encoding="utf-8").read()
if text.count(BEGIN) != 1 or text.count(END) != 1:
    sys.exit(f"{readme}: expected one '{BEGIN}' and one '{END}' around the key table")
head, rest = text.split(BEGIN)
old, tail = rest.split(END)
new = "\n" + table
if old == new:
    print(f"{readme}: the key table is packsim keys' output ({table.count(chr(10)) - 2} keys)")
    sys.exit(0)
if "--write" in sys.argv[3:]:
    tmp = readme + ".tmp"
    with open(tmp, "w", encoding="utf-8") as out:
        out.write(head + BEGIN + new + END + tail)
    os.replace(tmp, readme)
    print(f"{readme}: key table rewritten")
    sys.exit(0)
sys.stdout.writelines(difflib.unified_diff(old.splitlines(True), new.splitlines(True), "README", "packsim keys"))
sys.exit(f"{readme}: the key table differs from `packsim keys` (above); "
         f"python3 tests/engine/key_table.py {packsim} {readme} --write regenerates it")
