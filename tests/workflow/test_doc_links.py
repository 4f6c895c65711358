"""Every relative link in the project's Markdown files points at a file that exists, and a
link with a #fragment into a Markdown file names one of its headings.

Links are the inline form [text](target); targets with a scheme (https:, mailto:) are not
checked. Fragments follow GitHub's rule for heading anchors: lower case, everything but
letters, digits, '_', '-' and spaces dropped, spaces to '-', a repeat gets -1, -2, ...
Generated and build folders are skipped.
"""
import re
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]
SKIP = {".git", ".snakemake", "results", "generated", "__pycache__"}
LINK = re.compile(r"(?<!!)\[[^\]]*\]\(([^)\s]+)(?:\s+\"[^\"]*\")?\)")
FENCE = re.compile(r"^\s*(```|~~~)")
HEADING = re.compile(r"^#{1,6}\s+(.*?)\s*#*\s*$")


def markdown_files():
    for path in sorted(ROOT.rglob("*.md")):
        rel = path.relative_to(ROOT)
        if any(part in SKIP or part.startswith("build") for part in rel.parts[:-1]):
            continue
        yield path


def prose_lines(path):
    """The lines outside fenced code blocks."""
    fenced = False
    for line in path.read_text(encoding="utf-8").splitlines():
        if FENCE.match(line):
            fenced = not fenced
            continue
        if not fenced:
            yield line


def anchors(path):
    seen, out = {}, set()
    for line in prose_lines(path):
        m = HEADING.match(line)
        if not m:
            continue
        text = re.sub(r"`([^`]*)`", r"\1", m.group(1))
        text = re.sub(r"\[([^\]]*)\]\([^)]*\)", r"\1", text)
        slug = re.sub(r"[^\w\- ]", "", text.strip().lower()).replace(" ", "-")
        n = seen.get(slug, 0)
        seen[slug] = n + 1
        out.add(slug if n == 0 else f"{slug}-{n}")
    return out


def broken_links():
    bad = []
    for md in markdown_files():
        for line in prose_lines(md):
            for target in LINK.findall(line):
                if re.match(r"^[a-zA-Z][a-zA-Z0-9+.-]*:", target):
                    continue  # https:, mailto:, ...
                file_part, _, fragment = target.partition("#")
                dest = md if not file_part else (md.parent / file_part).resolve()
                where = f"{md.relative_to(ROOT)}: ({target})"
                if not dest.exists():
                    bad.append(f"{where}: no such file")
                elif fragment and dest.suffix == ".md" and fragment not in anchors(dest):
                    bad.append(f"{where}: no heading with anchor #{fragment}")
    return bad


def test_relative_links_resolve():
    bad = broken_links()
    assert not bad, "broken links:\n  " + "\n  ".join(bad)


def test_the_scan_sees_links():
    # Guards the scan itself: the docs link each other, so a scan finding nothing is broken.
    n = sum(len(LINK.findall(line)) for md in markdown_files() for line in prose_lines(md))
    assert n > 0
