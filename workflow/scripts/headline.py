"""The README's headline table, generated from a published study's Table II.

    /usr/bin/python3 workflow/scripts/headline.py [--check] [PUBLISHED] [README]

PUBLISHED defaults to paper/published/table2_recommended, README to README.md. The table
(porosity and mean coordination number, ours as mean ± seed std, the paper's below) replaces
the lines between the markers `<!-- headline: ... -->` and `<!-- /headline -->`; `--check`
changes nothing and exits 1 if the README's table is not the one the published study gives
(tests/workflow/test_headline.py runs it), so the README never carries typed numbers.
`./run.sh publish table2_recommended` runs it.
"""
import math
import sys
from pathlib import Path

import pandas as pd

from mdlib import write_atomically

BEGIN, END = "<!-- headline:", "<!-- /headline -->"


def _fmt(value, digits):
    return "—" if value is None or (isinstance(value, float) and math.isnan(value)) else f"{value:.{digits}f}"


def _ours(mean, std, digits):
    if isinstance(mean, float) and math.isnan(mean):
        return "—"
    return _fmt(mean, digits) if isinstance(std, float) and math.isnan(std) else f"{_fmt(mean, digits)} ± {_fmt(std, digits)}"


def headline(published):
    """The marked block (markers included) for a published study folder."""
    t = pd.read_csv(Path(published) / "tables" / "table2.csv")
    sizes = [f"{d:g}" for d in t["d_um"]]
    rows = [("porosity, ours", [_ours(m, s, 4) for m, s in zip(t["porosity"], t["porosity_std"])]),
            ("porosity, paper", [_fmt(v, 3) for v in t["porosity_paper"]]),
            ("N̄, ours", [_ours(m, s, 2) for m, s in zip(t["coordination_mean"], t["coordination_mean_std"])]),
            ("N̄, paper", [_fmt(v, 2) for v in t["coordination_mean_paper"]])]
    seeds = sorted({int(n) for n in t["n_seeds"].dropna()})
    lines = [f"{BEGIN} generated from {published}/tables/table2.csv by workflow/scripts/headline.py -->",
             f"Seeds per size: {', '.join(map(str, seeds)) or '—'}. Ours: mean ± seed std.",
             "",
             "| d (µm) | " + " | ".join(sizes) + " |",
             "|---|" + "---|" * len(sizes)]
    lines += [f"| {name} | " + " | ".join(cells) + " |" for name, cells in rows]
    return "\n".join(lines + [END])


def replaced(readme_text, block):
    start, end = readme_text.find(BEGIN), readme_text.find(END)
    if start < 0 or end < start:
        raise ValueError(f"the README has no {BEGIN} ... {END} block")
    return readme_text[:start] + block + readme_text[end + len(END):]


def main(argv):
    check = "--check" in argv
    args = [a for a in argv if a != "--check"]
    published = args[0] if args else "paper/published/table2_recommended"
    readme = Path(args[1] if len(args) > 1 else "README.md")
    if not (Path(published) / "tables" / "table2.csv").is_file():
        print(f"headline.py: {published}/tables/table2.csv does not exist: publish the study first", file=sys.stderr)
        return 2
    text = readme.read_text()
    try:
        new = replaced(text, headline(published))
    except ValueError as err:
        print(f"headline.py: {readme}: {err}", file=sys.stderr)
        return 2
    if check:
        if new != text:
            print(f"headline.py: {readme}'s headline table is not {published}'s: run "
                  f"/usr/bin/python3 workflow/scripts/headline.py", file=sys.stderr)
            return 1
        return 0
    write_atomically(readme, new)
    print(f"headline.py: {readme}: headline table from {published}")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
