"""attach_section.py carries one section of another published report, links rewritten."""
import subprocess
import sys
from pathlib import Path

SCRIPT = Path(__file__).resolve().parents[2] / "workflow" / "scripts" / "attach_section.py"


def test_section_goes_before_figures_with_links_into_its_folder(tmp_path):
    (tmp_path / "main").mkdir()
    (tmp_path / "other").mkdir()
    main = tmp_path / "main" / "report.md"
    main.write_text("# R\n\n## Table II\n\nrows\n\n## Figures\n\n![f](figures/a.png)\n")
    other = tmp_path / "other" / "report.md"
    other.write_text("# O\n\n## Sensitivity: what moves N\n\ntable\n\n![s](figures/s.png) "
                     "[web](https://x.org/a)\n\n## Figures\n\nnot this\n")
    r = subprocess.run([sys.executable, str(SCRIPT), str(main), str(other), "Sensitivity"],
                       capture_output=True, text=True)
    assert r.returncode == 0, r.stderr
    text = main.read_text()
    assert text.index("## Sensitivity: what moves N") < text.index("## Figures")
    assert "](../other/figures/s.png)" in text and "](https://x.org/a)" in text
    assert "![f](figures/a.png)" in text and "not this" not in text
    assert "From the study `other`" in text


def test_a_missing_section_is_refused_and_nothing_written(tmp_path):
    main, other = tmp_path / "r.md", tmp_path / "o.md"
    main.write_text("# R\n")
    other.write_text("# O\n\n## Else\n")
    r = subprocess.run([sys.executable, str(SCRIPT), str(main), str(other), "Sensitivity"],
                       capture_output=True, text=True)
    assert r.returncode == 2 and "no section" in r.stderr
    assert main.read_text() == "# R\n"


def test_a_renamed_section_sits_beside_one_of_the_same_name_and_attaching_twice_changes_nothing(tmp_path):
    for name in ("main", "screen", "confirm"):
        (tmp_path / name).mkdir()
    main = tmp_path / "main" / "report.md"
    main.write_text("# R\n\n## Table II\n\nrows\n\n## Figures\n\n![f](figures/a.png)\n")
    (tmp_path / "screen" / "report.md").write_text("# S\n\n## Sensitivity: what moves N\n\nscreen rows\n")
    (tmp_path / "confirm" / "report.md").write_text("# C\n\n## Sensitivity: what moves N\n\nconfirmed rows\n")

    def attach(other, *heading):
        r = subprocess.run([sys.executable, str(SCRIPT), str(main), str(tmp_path / other / "report.md"),
                            "Sensitivity", *heading], capture_output=True, text=True)
        assert r.returncode == 0, r.stderr

    attach("screen")
    attach("confirm", "Sensitivity confirmed: three seeds")
    once = main.read_text()
    assert once.index("screen rows") < once.index("## Sensitivity confirmed: three seeds") \
        < once.index("confirmed rows") < once.index("## Figures")
    attach("screen")
    assert main.read_text() == once
    attach("confirm", "Sensitivity confirmed: three seeds")
    assert main.read_text() == once
