"""Trade-off figure: error against cost, one column of panels per size, one curve per knob.

Rows: |Δε|, |ΔN̄| and the g(r) RMS distance from the reference variant; x: wall time relative
to the reference (log). The reference sits at (1, 0); each knob's default setting is ringed.
Dashed: the study's threshold; grey band: the reference's seed std (two or more seeds).
A size without the reference gets an empty panel that says so.
"""
import numpy as np
import pandas as pd
from matplotlib.ticker import FuncFormatter

from plotlib import no_data, plt, save, size_label, start



def _log_label(v, _pos):
    """Plain labels on the log axis, only at 1, 2 and 5 times a power of ten."""
    mantissa = v / 10 ** np.floor(np.log10(v)) if v > 0 else 0
    return f"{v:g}" if np.isclose(mantissa, [1, 2, 5]).any() else ""


start(snakemake)
t = pd.read_csv(snakemake.input.tradeoff)
settings = snakemake.params.settings
thr = settings["thresholds"]
sizes = sorted(float(d) for d in settings["sizes"])
rows = [("porosity_difference", "|Δε|", thr["porosity"], "reference_porosity_std"),
        ("coordination_difference", "|ΔN̄|", thr["coordination_mean"], "reference_coordination_std"),
        ("rdf_rms", "g(r) RMS distance", None, "reference_rdf_rms_between_seeds")]
knobs = sorted({k for k in t["knob"].fillna("") if k})
markers = {k: "os^vDP<>hX*p"[i % 12] for i, k in enumerate(knobs)}  # cycled: a study may sweep more knobs
colours = {k: f"C{i % 10}" for i, k in enumerate(knobs)}

fig, axes = plt.subplots(len(rows), len(sizes), figsize=(2.6 * len(sizes) + 1.5, 6.6),
                         squeeze=False, sharex="col")
for j, d in enumerate(sizes):
    part = t[np.isclose(t["d_um"], d) & t["status"].isin(["compared", "reference"])]
    for i, (col, label, threshold, spread_col) in enumerate(rows):
        ax = axes[i, j]
        if i == 0:
            ax.set_title(size_label(d))
        if j == 0:
            ax.set_ylabel(label)
        if part.empty:
            no_data(ax, f"{size_label(d)}, {label}", "no reference run\nat this size")
            continue
        x = 1.0 / part["wall_speedup"]
        ref = part[part["status"] == "reference"]
        ax.plot(x[ref.index], np.zeros(len(ref)), "ks", ms=5, label="reference")
        for k in knobs:
            sel = part[part["knob"] == k]
            sel = sel.assign(_x=1.0 / sel["wall_speedup"]).sort_values("_x")
            if sel.empty:
                continue
            ax.plot(sel["_x"], sel[col].abs(), marker=markers[k], color=colours[k], lw=1, ms=4,
                    label=k)
            dflt = sel[sel["default"].astype(bool)]
            ax.plot(dflt["_x"], dflt[col].abs(), "o", ms=10, mfc="none", mec="k", mew=1.2,
                    label="default setting")
        if threshold is not None:
            ax.axhline(threshold, ls="--", color="0.4", lw=0.8)
        spread = ref[spread_col].to_numpy(float) if len(ref) else np.array([np.nan])
        if np.isfinite(spread).any():
            ax.axhspan(0, float(spread[0]), color="0.85", zorder=0)
        ax.set_xscale("log")
        ax.xaxis.set_major_formatter(FuncFormatter(_log_label))
        ax.xaxis.set_minor_formatter(FuncFormatter(_log_label))
        ax.set_ylim(bottom=0)
        if i == len(rows) - 1:
            ax.set_xlabel("wall time / reference's")
for ax in axes[-1]:  # under a decade wide: label every minor tick of the log axis
    lo, hi = ax.get_xlim()
    if ax.get_xscale() == "log" and hi / lo < 10:
        ax.xaxis.set_minor_formatter(FuncFormatter(lambda v, _pos: f"{v:g}"))
legend = {}
for ax in axes.flat:
    for h, lab in zip(*ax.get_legend_handles_labels()):
        legend.setdefault(lab, h)
if legend:
    fig.legend(list(legend.values()), list(legend), loc="center left", bbox_to_anchor=(1.0, 0.5),
               frameon=False)
fig.tight_layout()
save(fig, snakemake.output)
