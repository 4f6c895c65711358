"""The report's generated parts (workflow/scripts/render_report.py, mdlib, checklib): the scene
keys that differ between runs as one column a size in numeric order, a mean with a spread keeping
its stated digits, tolerance sources joined as sentences, a verdict that does not read as if
every value failed, and every figure's caption from workflow/report/<figure>.rst."""
import importlib.util
from pathlib import Path
from types import SimpleNamespace

import pandas as pd
import yaml

import checklib
from mdlib import fmt

ROOT = Path(__file__).resolve().parents[2]


def render_report():
    spec = importlib.util.spec_from_file_location("render_report",
                                                  ROOT / "workflow/scripts/render_report.py")
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)  # without `snakemake`: its functions only
    return module


def scene(d_m, seed, dt_s, scheme="explicit"):
    return {"particles.diameter_m": d_m, "run.seed": seed, "time_step.value_s": dt_s,
            "integrator.scheme": scheme, "material.hamaker_j": 6.5e-20}


def test_varying_keys_one_column_a_size_in_numeric_order():
    scenes = {}
    for d_um in (1, 2, 10, 100, 1000):  # string order would be 1, 10, 100, 1000, 2
        for seed in (1, 2, 3):
            scenes[f"d_um~{d_um}/seed~{seed}"] = scene(d_um * 1e-6, seed, 1e-9 * d_um,
                                                       "implicit" if d_um < 100 else "explicit")
    text = render_report().varying_keys_table(scenes)
    header, rule, *rows = text.strip().split("\n")
    assert header == "| key | 1 µm | 2 µm | 10 µm | 100 µm | 1000 µm |"
    assert len(rows) == 4  # the keys that differ; hamaker_j is the same everywhere
    assert rows[0] == "| `integrator.scheme` | implicit | implicit | implicit | explicit | explicit |"
    assert rows[2] == "| `run.seed` | 1–3 | 1–3 | 1–3 | 1–3 | 1–3 |"
    assert rows[3].startswith("| `time_step.value_s` | 1e-09 | 2e-09 | 1e-08 |")


def test_varying_keys_lists_a_sizes_differing_seeds_and_says_none():
    rr = render_report()
    scenes = {"d_um~5/seed~1": scene(5e-6, 1, 1e-9), "d_um~5/seed~4": scene(5e-6, 4, 2e-9)}
    rows = rr.varying_keys_table(scenes).strip().split("\n")[2:]
    assert rows == ["| `run.seed` | 1, 4 |", "| `time_step.value_s` | 1e-09, 2e-09 |"]
    assert rr.varying_keys_table({"d_um~5/seed~1": scene(5e-6, 1, 1e-9)}) == "none\n"


def test_a_mean_with_a_spread_keeps_its_trailing_zeros():
    assert fmt(0.78, 3, 0.006) == "0.780 ± 0.006"
    assert fmt(0.5, 3, 0.01) == "0.500 ± 0.01"
    assert fmt(2.23, 3, 0.007) == "2.23 ± 0.007"
    assert fmt(0.78) == "0.78"  # a plain number states no precision: as before
    assert fmt(0.78, 3, float("nan")) == "0.78"  # one seed: no spread


def test_tolerance_sources_are_separate_sentences():
    assert checklib.sentences("floor 0.1 (the paper gives no uncertainty)",
                              "", "Reference's own scatter σ_ref = 0.2: one packing each") == \
        "floor 0.1 (the paper gives no uncertainty). Reference's own scatter σ_ref = 0.2: one packing each"
    assert checklib.sentences("Ends with a stop.", "Next") == "Ends with a stop. Next"
    by_size = pd.DataFrame({"d_um": [20.0], "coordination_mean_mean": [4.8],
                            "coordination_mean_std": [0.03], "n_seeds": [3]})
    table2 = pd.DataFrame({"d_um": [20.0], "porosity": [0.539], "coordination_mean": [4.17]})
    coarse = pd.DataFrame({"name": ["random_dense", "random_loose"], "porosity": [0.36, 0.40]})
    spec = {"abs": 0.1, "source": "3 x seed std (no uncertainty given)",
            "reference_std": {"value": 0.2, "source": "Table II about its Eq. 10"}}
    t = checklib.compare(by_size, table2, coarse, [{"quantity": "coordination_mean", "tolerance": spec}])
    assert "(no uncertainty given). Reference's own scatter σ_ref = 0.2:" in checklib.to_markdown(t)


def test_the_verdict_does_not_read_as_if_every_value_failed():
    by_size = pd.DataFrame({"d_um": [100.0, 1000.0], "n_seeds": [1, 1], "porosity_mean": [0.5, 0.38],
                            "porosity_std": [float("nan")] * 2})
    table2 = pd.DataFrame({"d_um": [100, 1000], "porosity": [0.409, 0.378],
                           "coordination_mean": [5.57, 5.98]})
    coarse = pd.DataFrame({"name": ["random_dense", "random_loose"], "porosity": [0.36, 0.40]})
    t = checklib.compare(by_size, table2, coarse,
                         [{"quantity": "porosity", "tolerance": {"abs": 0.03, "source": "test"}}])
    first = checklib.statement(t).split("\n")[0]
    assert first == ("**The reference check FAILED**: 1 of 2 checked values agree with the paper "
                     "within tolerance, 1 fails. The check table below lists every checked value.")


def test_every_figure_has_a_caption_and_the_report_uses_it(tmp_path):
    schema = yaml.safe_load((ROOT / "workflow/schemas/study.schema.yaml").read_text())
    names = schema["properties"]["figures"]["properties"]["wanted"]["items"]["enum"]
    rr = render_report()
    for name in names:
        caption = ROOT / "workflow/report" / f"{name}.rst"
        assert caption.is_file(), name
        if name[3:5].isdigit():  # the paper's figures by its numbers; the studies' own by name
            assert rr.caption_text(caption).startswith(f"Fig. {int(name[3:5])}. "), name
        else:
            assert len(rr.caption_text(caption)) > 40, name
    png = tmp_path / "fig04_porosity_vs_size.png"
    png.write_bytes(b"png")
    out = SimpleNamespace(figures=str(tmp_path / "report/figures"), report=str(tmp_path / "report/report.md"))
    inp = SimpleNamespace(figures=[str(png)],
                          captions=[str(ROOT / "workflow/report/fig04_porosity_vs_size.rst")])
    text = rr.figures_part(inp, out)
    caption = rr.caption_text(ROOT / "workflow/report/fig04_porosity_vs_size.rst")
    assert text.startswith(f"![{caption}](figures/fig04_porosity_vs_size.png)\n\n*{caption}*")
    assert (tmp_path / "report/figures/fig04_porosity_vs_size.png").read_bytes() == b"png"
