"""The force-ratio study's figure: porosity against the van der Waals / weight ratio on the
paper's Fig. 12 axes (Eq. 11 left, Eq. 12 right), reached by several routes: the size at the
scene's own material (the Table II runs), and, at a fixed size, a swept Hamaker constant or
density. One colour a route, one marker a size; seed means ± 1 seed std; the paper's Eq. 13.
If the routes fall on one curve, porosity is a function of the force ratio alone (the paper's
claim); where a route leaves the others, size matters beyond it.

Input: the study's aggregate table, one row a size and point of the sweep (aggregatelib.by_size
with grid.sweep: one column per swept scene key, named by its dotted key), and the scene the
study starts from with the study's overrides (settings["overrides"]): its material is the size
route's. The column names are the constants below."""
import numpy as np
import pandas as pd
import yaml

from force_ratio_axes import RATIOS, chi_range, draw_paper_eq13, label_axes
from plotlib import errorbar_or_plot, errorbar_std, no_data, plt, save, seed_spread_note, size_label, start

SIZE = "d_um"
SEEDS = "n_seeds"
POROSITY = "porosity"                 # <POROSITY>_mean, <POROSITY>_std
RATIO = "{quantity}_{statistic}"      # packstat's per-packing ratio, e.g. chi_v_mean
# The swept keys a route varies at a fixed size, and their names in the legend; a row whose
# keys are all at the scene's values lies on the size route.
ROUTE_KEYS = {"material.hamaker_j": "Hamaker constant", "material.density_kg_m3": "density"}
SIZE_ROUTE = "size"
MARKERS = "osD^v<>phX*"


def scene_value(scene, dotted):
    for k in dotted.split("."):
        scene = scene[k]
    return float(scene)


def routes(table, baseline):
    """The route of each row: the names of the swept keys it holds away from the scene's
    values ("Hamaker constant", "density", both), or the size route."""
    names = []
    for _, row in table.iterrows():
        moved = [label for key, label in ROUTE_KEYS.items()
                 if key in table and not np.isclose(float(row[key]), baseline[key], rtol=1e-9, atol=0.0)]
        names.append(" and ".join(moved) if moved else SIZE_ROUTE)
    return pd.Series(names, index=table.index)


def figure(table, paper, statistic, baseline):
    """table: the aggregate (columns SIZE, SEEDS, the route keys, <POROSITY>_mean/_std,
    <ratio>_mean/_std); paper: paper/reference/eq13.csv; baseline: {route key: the scene's
    value}. A route at a fixed size is drawn with the size route's point at that size, so
    that each route starts from the Table II run it varies."""
    table = table.assign(_route=routes(table, baseline))
    names = [SIZE_ROUTE] + sorted(set(table["_route"]) - {SIZE_ROUTE})
    colours = {name: f"C{k}" for k, name in enumerate(names)}
    sizes = sorted(table[SIZE].unique(), reverse=True)
    markers = {d: MARKERS[k % len(MARKERS)] for k, d in enumerate(sizes)}
    fig, axes = plt.subplots(1, 2, figsize=(10.5, 3.8), sharey=True)
    for ax, (q, label) in zip(axes, RATIOS):
        col = RATIO.format(quantity=q, statistic=statistic)
        if f"{col}_mean" not in table or not (table[f"{col}_mean"] > 0).any():
            no_data(ax, q, f"no {label.split()[0]} in the table")
            draw_paper_eq13(ax, paper, q, *chi_range([]))
            continue
        for name in names:
            if name == SIZE_ROUTE:
                groups = [(None, table[table["_route"] == SIZE_ROUTE])]
            else:
                moved = table[table["_route"] == name]
                groups = [(d, pd.concat([table[(table["_route"] == SIZE_ROUTE) & (table[SIZE] == d)],
                                         moved[moved[SIZE] == d]]))
                          for d in sorted(moved[SIZE].unique(), reverse=True)]
            for d, part in groups:
                part = part.sort_values(f"{col}_mean")
                text = name if d is None else f"{name}, {size_label(d)}"
                errorbar_or_plot(ax, part[f"{col}_mean"], part[f"{POROSITY}_mean"],
                                 xerr=errorbar_std(part[f"{col}_std"]),
                                 yerr=errorbar_std(part[f"{POROSITY}_std"]),
                                 fmt=f"{'o' if d is None else markers[d]}-", ms=4, lw=1, capsize=2,
                                 color=colours[name], label=text)
        draw_paper_eq13(ax, paper, q, *chi_range(table[f"{col}_mean"]))
    label_axes(axes, statistic)
    entries = {}  # both panels' entries once (each panel has its own paper curves), routes first
    for ax in axes:
        for handle, text in zip(*ax.get_legend_handles_labels()):
            entries.setdefault(text, handle)
    order = sorted(entries, key=lambda text: text.startswith("paper's"))
    axes[1].legend([entries[k] for k in order], order, fontsize=7,
                   loc="upper left", bbox_to_anchor=(1.02, 1.0), borderaxespad=0.0,
                   title=f"route ({seed_spread_note(table[SEEDS])})", title_fontsize=7)
    fig.suptitle("Porosity against the force ratio by three routes: size, Hamaker constant, "
                 "density", fontsize=9)
    fig.tight_layout()
    return fig


def main(smk):
    start(smk)
    scene = yaml.safe_load(open(smk.input.scene))
    overrides = smk.params.settings.get("overrides", {})  # the study's, by dotted key
    baseline = {key: float(overrides[key]) if key in overrides else scene_value(scene, key)
                for key in ROUTE_KEYS}
    save(figure(pd.read_csv(smk.input.table), pd.read_csv(smk.input.paper),
                smk.params.settings["statistic"], baseline), smk.output)
