"""The sensitivity figure (figures/fig_sensitivity.py) drawn from a synthetic sensitivity
table: the legend sits beside the panels, so that no row is hidden under it, and an empty
table draws "no data" panels instead of failing."""
import runpy
import sys
from pathlib import Path
from types import SimpleNamespace

import pandas as pd
import pytest

ROOT = Path(__file__).resolve().parents[2]
SCRIPT = ROOT / "figures" / "fig_sensitivity.py"
COLUMNS = ["d_um", "kind", "factor", "value", "coordination_difference", "coordination_se",
           "porosity_difference", "porosity_se", "paper_coordination_gap", "paper_porosity_gap"]


def table(n_factors):
    rows = []
    for d_um, gap in [(2.0, -0.3), (100.0, 0.4)]:
        for i in range(n_factors):
            kind = "measurement" if i % 3 == 2 else "physics"
            rows.append([d_um, kind, f"factor {i}", "x2", 0.1 * i - 0.5, 0.02,
                         0.001 * i, 0.0005, gap, 0.005])
    return pd.DataFrame(rows, columns=COLUMNS)


def draw(tmp_path, frame, monkeypatch):
    """Run the figure script as Snakemake would; return the figure it saved."""
    import matplotlib.figure
    csv = tmp_path / "sensitivity.csv"
    frame.to_csv(csv, index=False)
    saved = []
    real_savefig = matplotlib.figure.Figure.savefig

    def keep(fig, path, *args, **kwargs):
        saved.append(fig)
        return real_savefig(fig, path, *args, **kwargs)

    monkeypatch.setattr(matplotlib.figure.Figure, "savefig", keep)
    monkeypatch.syspath_prepend(str(ROOT / "figures"))
    smk = SimpleNamespace(input=SimpleNamespace(csv=str(csv)),
                          output=[str(tmp_path / "fig.png")], log=[str(tmp_path / "fig.log")])
    stderr = sys.stderr
    try:
        runpy.run_path(str(SCRIPT), init_globals={"snakemake": smk})
    finally:
        sys.stderr.close()
        sys.stderr = stderr
    assert (tmp_path / "fig.png").stat().st_size > 0
    return saved[0]


def test_the_legend_sits_beside_the_panels_not_on_their_rows(tmp_path, monkeypatch):
    fig = draw(tmp_path, table(24), monkeypatch)
    renderer = fig.canvas.get_renderer()
    legends = [ax.get_legend() for ax in fig.axes if ax.get_legend() is not None]
    assert len(legends) == 1
    box = legends[0].get_window_extent(renderer)
    for ax in fig.axes:
        panel = ax.get_window_extent(renderer)
        overlap_x = min(box.x1, panel.x1) - max(box.x0, panel.x0)
        overlap_y = min(box.y1, panel.y1) - max(box.y0, panel.y0)
        assert overlap_x <= 0 or overlap_y <= 0, "the legend covers a panel"
    assert [t.get_text() for t in legends[0].get_texts()] == ["2 µm", "100 µm"]


def test_an_empty_table_draws_no_data_panels(tmp_path, monkeypatch):
    fig = draw(tmp_path, pd.DataFrame(columns=COLUMNS), monkeypatch)
    texts = [t.get_text() for ax in fig.axes for t in ax.texts]
    assert texts == ["no data", "no data"]
    assert all(ax.get_legend() is None for ax in fig.axes)


if __name__ == "__main__":
    sys.exit(pytest.main([__file__, "-v"]))
