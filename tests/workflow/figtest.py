"""TEST ONLY: helpers for the figure tests: a figure script loaded as a module (its figure()
builds the matplotlib Figure; main() is not run), and what a Figure's artists show."""
import importlib.util
import sys
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[2]
FIGURES = ROOT / "figures"
if str(FIGURES) not in sys.path:
    sys.path.insert(0, str(FIGURES))
if str(ROOT / "workflow" / "scripts") not in sys.path:
    sys.path.insert(0, str(ROOT / "workflow" / "scripts"))


def load(name):
    """figures/<name>.py as a module (without `snakemake`, it defines its functions only)."""
    spec = importlib.util.spec_from_file_location(name, FIGURES / f"{name}.py")
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


def panels(fig):
    """The visible data axes (not a colour bar)."""
    return [ax for ax in fig.axes if ax.get_visible() and ax.get_label() != "<colorbar>"]


def lines(ax, with_data=True):
    """The Line2D artists of a panel that draw something (not the legend's empty stand-ins)."""
    return [ln for ln in ax.get_lines() if not with_data or len(ln.get_xdata())]


def line_labelled(ax, label):
    found = [ln for ln in ax.get_lines() if ln.get_label() == label]
    assert len(found) == 1, (label, [ln.get_label() for ln in ax.get_lines()])
    return found[0]


def xy(line):
    return np.asarray(line.get_xdata(), float), np.asarray(line.get_ydata(), float)


def legend_texts(ax_or_fig):
    legend = ax_or_fig.get_legend() if hasattr(ax_or_fig, "get_legend") else None
    assert legend is not None, "no legend"
    return [t.get_text() for t in legend.get_texts()]


def texts(ax):
    return [t.get_text() for t in ax.texts]


def legend_handles_have_samples(legend):
    """Every legend entry shows a line, a marker or a patch: none is words alone."""
    handles = getattr(legend, "legend_handles", None) or legend.legendHandles  # matplotlib < 3.7
    for handle, text in zip(handles, legend.get_texts()):
        if hasattr(handle, "get_linestyle") and hasattr(handle, "get_marker"):
            no_line = handle.get_linestyle() in ("None", "none", " ", "")
            no_marker = handle.get_marker() in ("None", "none", " ", "", None)
            assert not (no_line and no_marker), f"legend entry without a sample: {text.get_text()}"
