"""Attach one section of another published report to a published report.

    /usr/bin/python3 workflow/scripts/attach_section.py REPORT.md OTHER/report.md "HEADING PREFIX" ["AS HEADING"]

The section of OTHER/report.md whose `## ` heading starts with HEADING PREFIX (up to the next
`## ` heading) is inserted into REPORT.md before its `## Figures` section (at the end if it
has none), under a line naming its source; its relative links (figures/…) are rewritten to
point into OTHER's folder. AS HEADING, if given, replaces the section's heading (two studies'
sections of the same name stay apart). A section REPORT.md already has under the same heading
is replaced where it stands, so attaching again changes nothing. Used by `./run.sh publish table2_recommended`
to carry the sensitivity studies' sections (paper/published/sensitivity and
sensitivity_confirm) into the reproduction's report: each section is the other study's,
generated there, and says so.
"""
import os
import re
import sys
from pathlib import Path

from mdlib import write_atomically


def section(text, prefix):
    lines = text.splitlines(keepends=True)
    start = next((k for k, l in enumerate(lines) if l.startswith("## ") and l[3:].startswith(prefix)), None)
    if start is None:
        return None
    end = next((k for k in range(start + 1, len(lines)) if lines[k].startswith("## ")), len(lines))
    return "".join(lines[start:end]).rstrip() + "\n"


def main(argv):
    if len(argv) not in (3, 4):
        sys.exit(__doc__)
    report, other, prefix = Path(argv[0]), Path(argv[1]), argv[2]
    for p in (report, other):
        if not p.is_file():
            print(f"attach_section.py: {p} does not exist", file=sys.stderr)
            return 2
    part = section(other.read_text(), prefix)
    if part is None:
        print(f"attach_section.py: {other} has no section '## {prefix}…'", file=sys.stderr)
        return 2
    rel = os.path.relpath(other.parent, report.parent)
    part = re.sub(r"\]\((?!https?:|/|#)([^)]+)\)", lambda m: f"]({rel}/{m[1]})", part)
    heading, body = part.split("\n", 1)
    if len(argv) == 4:
        heading = "## " + argv[3]
    part = (f"{heading}\n\nFrom the study `{other.parent.name}`, published in [{rel}/]({rel}/report.md) "
            f"(its own runs, settings and code version).\n{body}")
    text = report.read_text()
    old = section(text, heading[3:])
    if old is not None and old.startswith(heading + "\n"):  # attached before: replaced where it is
        start = text.index(old.rstrip("\n"))
        text = text[:start] + part.rstrip("\n") + text[start + len(old.rstrip("\n")):]
    else:
        at = text.find("\n## Figures")
        text = text.rstrip() + "\n\n" + part if at < 0 else text[:at + 1] + part + "\n" + text[at + 1:]
    write_atomically(report, text)
    print(f"attach_section.py: {report}: section '{heading[3:]}' from {other}")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
