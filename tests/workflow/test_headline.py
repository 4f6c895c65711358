"""The README's headline table is the published reproduction's, generated, never typed."""
import shutil
import subprocess
import sys
from pathlib import Path

import headline

ROOT = Path(__file__).resolve().parents[2]
SCRIPT = ROOT / "workflow" / "scripts" / "headline.py"


def test_readme_headline_is_generated_from_the_published_reproduction():
    r = subprocess.run([sys.executable, str(SCRIPT), "--check"], cwd=ROOT, capture_output=True, text=True)
    assert r.returncode == 0, r.stderr


def test_check_fails_on_a_typed_number_and_regenerating_fixes_it(tmp_path):
    published = tmp_path / "pub"
    shutil.copytree(ROOT / "paper" / "published" / "sensitivity" / "tables", published / "tables")
    readme = tmp_path / "README.md"
    readme.write_text("intro\n" + headline.headline(str(published)) + "\nafter\n")
    args = [sys.executable, str(SCRIPT), "--check", str(published), str(readme)]
    assert subprocess.run(args).returncode == 0
    readme.write_text(readme.read_text().replace("4.80 ± 0.03", "4.17 ± 0.03"))
    assert subprocess.run(args).returncode == 1
    assert subprocess.run(args[:2] + args[3:]).returncode == 0  # without --check: rewrites
    assert subprocess.run(args).returncode == 0
    text = readme.read_text()
    assert text.startswith("intro\n") and text.endswith("\nafter\n") and "| N̄, paper |" in text
