"""Every figure of a small study of one's own draws through the one figure rule
(studies/smoke_small.yaml: sizes outside Table II, N = 128 in a 5 d box, one seed), with a
"no data" panel where a sample is empty, and Snakemake's HTML report holds them with their
captions. What each figure shows is tested in test_figure_content.py.

The runs come from tests/workflow/fake_tools.py (synthetic numbers in packstat's layouts; its
contact network uses packstat's central-sphere sample, empty in the coarse run's thin bed),
drawn by the real rules and figure scripts."""
import json
import re
import subprocess
import sys
from html import unescape
from pathlib import Path

import pandas as pd
import pytest
import yaml

import fake_tools

SNAKEMAKE = "/usr/bin/snakemake"
STUDY = "studies/smoke_small.yaml"


def figure_names(root):
    schema = yaml.safe_load((root / "workflow/schemas/study.schema.yaml").read_text())
    return schema["properties"]["figures"]["properties"]["wanted"]["default"]


@pytest.fixture(scope="module")
def small(tmp_path_factory, request):
    root = Path(__file__).resolve().parents[2]
    dest = tmp_path_factory.mktemp("repo")
    fake_tools.copy_workflow(root, dest)
    packsim, packstat = fake_tools.install(dest / "fake-tools")
    name = yaml.safe_load((root / STUDY).read_text())["name"]
    results = dest / "results" / name
    targets = [str(Path("results", name, "figures", f"{fig}.{ext}"))
               for fig in figure_names(root) for ext in ("png", "pdf")]
    targets.append(f"paper/generated/{name}/report.md")

    config = [f"packsim={packsim}", f"packstat={packstat}", f"study={STUDY}"]

    def run(*extra):
        # The figures and the report only: whether this study's check passes is not the point.
        return subprocess.run([SNAKEMAKE, "--cores", "1", *targets, *extra, "--config", *config],
                              cwd=dest, capture_output=True, text=True)

    run.config, run.targets = config, targets

    r = run()
    assert r.returncode == 0, r.stdout + r.stderr
    return root, dest, results, run


def test_every_figure_draws(small):
    root, dest, results, _ = small
    for fig in figure_names(root):
        png = results / "figures" / f"{fig}.png"
        assert png.stat().st_size > 5000, fig
        assert (results / "figures" / f"{fig}.pdf").stat().st_size > 1000, fig
        log = (results / "logs" / "figures" / f"{fig}.log").read_text()
        assert "Traceback" not in log and "Warning" not in log, (fig, log)


def test_one_rule_draws_every_figure_of_the_schema(small):
    root, *_ = small
    rules = (root / "workflow/rules/figures.smk").read_text()
    assert re.findall(r"^rule (\w+):", rules, re.M) == ["plot_figure"]
    for fig in figure_names(root):
        assert f'"{fig}":' in rules, fig  # a row of the figure table
        assert (root / "figures" / f"{fig}.py").is_file() and \
            (root / "workflow/report" / f"{fig}.rst").is_file(), fig


# Snakemake 7.21 downloads, while writing the HTML report, the JavaScript and CSS it inlines
# and their licence texts (snakemake/report/data/packages.py); offline it stops with a
# ConnectionError (README). The test answers those downloads with a stand-in text, so that it
# checks what the workflow gives the report: every figure, with its caption.
OFFLINE_REPORT = """
import sys, requests
class Stand_in:
    status_code = requests.codes.ok
    text = "/* stand-in for a download */"
requests.get = lambda url, *args, **kwargs: Stand_in()
from snakemake import main
sys.argv = ["snakemake"] + sys.argv[1:]
sys.exit(main())
"""


def test_snakemake_html_report_holds_every_figure_with_its_caption(small):
    root, dest, results, run = small
    r = subprocess.run([sys.executable, "-c", OFFLINE_REPORT, "--cores", "1", *run.targets,
                        "--report", "report.html", "--config", *run.config],
                       cwd=dest, capture_output=True, text=True)
    assert r.returncode == 0, r.stdout + r.stderr
    html = (dest / "report.html").read_text()
    # The results' captions: JSON strings of HTML in the page's data.
    shown = {" ".join(re.sub(r"<[^>]+>", "", unescape(json.loads(c))).split())
             for c in re.findall(r'"caption": ("(?:[^"\\]|\\.)*")', html)}
    for fig in figure_names(root):
        assert f"{fig}.png" in html, fig
        caption = " ".join((root / "workflow/report" / f"{fig}.rst").read_text().split())
        assert caption in shown, fig
    assert "report.md" in html


def test_empty_contact_network_is_a_no_data_panel(small):
    _, _, results, _ = small
    empty = [d for d in sorted((results / "runs").glob("d_um~*"))
             if pd.read_csv(d / "seed~1/analysis/contact_network.csv").empty]
    assert empty, "the coarse run's central sphere should hold no contact pair"
    log = (results / "logs/figures/fig03_contact_network.log").read_text()
    for d in empty:
        size = d.name.split("~")[1]
        assert f"{size} µm: no data" in log, log


def test_figures_without_force_ratios_draw_no_data_panels(small):
    # A packing without forces has no force-ratio tables (analysis/README.md): Figs. 10-12
    # must still draw, saying so.
    _, dest, results, run = small
    for adir in results.glob("runs/*/seed~*/analysis"):
        for table in adir.glob("force_ratio*.csv"):
            table.unlink()
        summary = pd.read_csv(adir / "summary.csv")
        summary[[c for c in summary if "chi_" in c]] = float("nan")  # empty fields
        summary.to_csv(adir / "summary.csv", index=False)
    r = run("--forcerun", "aggregate_study")
    assert r.returncode == 0, r.stdout + r.stderr
    for fig in ("fig10_vdw_ratio_pdf", "fig11_contact_ratio_pdf", "fig12_porosity_vs_force_ratio"):
        log = (results / "logs" / "figures" / f"{fig}.log").read_text()
        assert "no data" in log and "Traceback" not in log, (fig, log)


def test_one_seed_draws_markers_without_error_bars():
    import sys
    sys.path.insert(0, str(Path(__file__).resolve().parents[2] / "figures"))
    import plotlib
    from matplotlib.container import ErrorbarContainer
    fig, ax = plotlib.plt.subplots()
    one = plotlib.errorbar_or_plot(ax, [1, 2], [3, 4], yerr=plotlib.errorbar_std([float("nan")] * 2),
                                   fmt="o-", capsize=2, label="one seed")
    three = plotlib.errorbar_or_plot(ax, [1, 2], [3, 4], yerr=plotlib.errorbar_std([0.1, 0.2]),
                                     fmt="o-", capsize=2, label="three seeds")
    assert not isinstance(one, ErrorbarContainer) and isinstance(three, ErrorbarContainer)
    handles, labels = ax.get_legend_handles_labels()
    assert labels == ["one seed", "three seeds"]
    assert not isinstance(handles[0], ErrorbarContainer)
    plotlib.plt.close(fig)
    assert plotlib.fit_failure("not fitted: the optimiser ended on a flat line (it explains "
                               "0.0 % of the porosity's variance)") == "the optimiser ended on a flat line"
