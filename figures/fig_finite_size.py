"""The finite-size study's figure: porosity (top) and mean coordination number N̄ (middle) as
differences from the smallest N at the same size, and the wall time of one run (bottom),
against the number of particles N (log₂ axis); one colour a size, one line style a route from
the smallest N (width: a wider box at the same column height, solid; height: a taller column
in the same box, dashed), the smallest N shared by both. Differences, because the sizes' ε
span 0.4 to 0.8 while the question is about 0.01: the grey band is the accuracy bound
(|Δε| ≤ 0.01, |ΔN̄| ≤ 0.1), and the legend gives each size's values at the smallest N. Each
point ± its own standard error; a point of one seed (open marker) carries the smallest N's
seed std scaled by √(N_ref/N).

Input: the finite-size table (workflow/scripts/finitesizelib.compare: one row a size and
point, its route, the means, standard errors and their source, the wall time a run). The
column names are the constants below."""
import numpy as np
import pandas as pd
from matplotlib.lines import Line2D
from matplotlib.ticker import LogFormatter

from plotlib import errorbar_or_plot, no_data, plt, save, size_colours, size_label, start

SIZE = "d_um"
COUNT = "n_particles"
ROUTE = "route"                            # reference | width | height | width and height
REFERENCE = "reference"
MEASURES = (("porosity", "ε − ε at the smallest N", 0.01),
            ("coordination_mean", "N̄ − N̄ at the smallest N", 0.1))
WALL = "wall_time_s"
SCALED = "scaled"                          # <measure>_err_source of a one-seed point
STYLES = {"width": ("o", "-"), "height": ("s", "--"), "width and height": ("^", ":")}


def route_lines(part):
    """{route: its rows with the reference first, by N} for one size."""
    ref = part[part[ROUTE] == REFERENCE]
    return {route: pd.concat([ref, part[part[ROUTE] == route]]).sort_values(COUNT)
            for route in STYLES if (part[ROUTE] == route).any()}


def figure(table):
    """table: finitesizelib.compare's (SIZE, COUNT, ROUTE, <m>, <m>_err, <m>_err_source,
    WALL)."""
    sizes = sorted(table[SIZE].unique(), reverse=True)
    colours = size_colours(sizes)
    fig, axes = plt.subplots(3, 1, figsize=(7.6, 8.0), sharex=True,
                             gridspec_kw={"height_ratios": [3, 3, 2]})
    eax, nax, wax = axes
    for ax, (_, _, bound) in zip((eax, nax), MEASURES):
        if sizes:
            ax.axhspan(-bound, bound, color="0.85", lw=0, zorder=0, label="_bound")
            ax.axhline(0.0, color="0.5", lw=0.6, zorder=0.5)
    keys = []  # the legend: one entry a size (its colour), one a route (its line style)
    for d in sizes:
        part = table[table[SIZE] == d]
        ref = part[part[ROUTE] == REFERENCE].iloc[0]
        lines = route_lines(part) or {"width": part[part[ROUTE] == REFERENCE]}
        values = ", ".join(f"{symbol} {ref[m]:.3f}" for (m, _, _), symbol in zip(MEASURES, ("ε", "N̄")))
        keys.append(Line2D([], [], color=colours[d], lw=4,
                           label=f"{size_label(d)}: {values} at N = {int(ref[COUNT])}"))
        for ax, (m, _, _) in zip((eax, nax), MEASURES):
            for route, line in lines.items():
                marker, style = STYLES[route]
                errorbar_or_plot(ax, line[COUNT], line[m] - ref[m],
                                 yerr=np.nan_to_num(line[f"{m}_err"]), fmt=f"{marker}{style}", ms=4,
                                 lw=1, capsize=2, color=colours[d], label=f"{size_label(d)}, {route} route")
                scaled = line[line[f"{m}_err_source"] == SCALED]
                if len(scaled):
                    ax.plot(scaled[COUNT], scaled[m] - ref[m], marker, ms=4, color=colours[d],
                            mfc="white", ls="none", zorder=3,
                            label=f"_one seed {size_label(d)}, {route} route")
        for route, line in lines.items():
            marker, style = STYLES[route]
            wax.plot(line[COUNT], line[WALL], f"{marker}{style}", ms=4, lw=1, color=colours[d],
                     label=f"{size_label(d)}, {route} route")
    if not sizes:
        for ax, what in zip(axes, ("porosity", "N̄", "wall time")):
            no_data(ax, what)
    for ax, (_, label, _) in zip((eax, nax), MEASURES):
        ax.set_ylabel(label)
    wax.set_ylabel("wall time a run (s)")
    wax.set_xlabel("number of particles N")
    if sizes:
        wax.set_yscale("log")
        # Plain numbers (25, 100, 700 s), not 4 × 10⁰: read off without arithmetic.
        wax.yaxis.set_major_formatter(LogFormatter())
        wax.yaxis.set_minor_formatter(LogFormatter(labelOnlyBase=False, minor_thresholds=(2, 0.5)))
        wax.set_xscale("log", base=2)
        ns = sorted(table[COUNT].unique())
        wax.set_xticks(ns)
        wax.set_xticklabels([str(int(n)) for n in ns])
        routes = [r for r in STYLES if (table[ROUTE] == r).any()] or ["width"]
        keys += [Line2D([], [], color="0.2", marker=STYLES[r][0], ls=STYLES[r][1], ms=4, lw=1,
                        label=f"{r} route") for r in routes]
        eax.legend(handles=keys, fontsize=7, loc="upper left", bbox_to_anchor=(1.02, 1.0),
                   borderaxespad=0.0,
                   title="± 1 standard error; open: one seed,\nerror scaled from the smallest N;\n"
                         "grey: the accuracy bound", title_fontsize=7)
    fig.tight_layout()
    return fig


def main(smk):
    start(smk)
    save(figure(pd.read_csv(smk.input.table)), smk.output)
