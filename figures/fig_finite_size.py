"""The finite-size study's figure: porosity (top), mean coordination number N̄ (middle) and the
wall time of one run (bottom) against the number of particles N (log₂ axis), one colour a
size, one line style a route from the smallest N (width: a wider box at the same column
height, solid; height: a taller column in the same box, dashed), the smallest N shared by
both. Seed means ± 1 standard error; a point of one seed (open marker) carries the smallest
N's seed std scaled by √(N_ref/N). The shaded band about each size's smallest-N value is the
accuracy bound (|Δε| ≤ 0.01, |ΔN̄| ≤ 0.1).

Input: the finite-size table (workflow/scripts/finitesizelib.compare: one row a size and
point, its route, the means, standard errors and their source, the wall time a run). The
column names are the constants below."""
import numpy as np
import pandas as pd

from plotlib import errorbar_or_plot, no_data, plt, save, size_colours, size_label, start

SIZE = "d_um"
COUNT = "n_particles"
ROUTE = "route"                            # reference | width | height | width and height
REFERENCE = "reference"
MEASURES = (("porosity", "porosity ε", 0.01), ("coordination_mean", "mean coordination number N̄", 0.1))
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
    fig, axes = plt.subplots(3, 1, figsize=(6.4, 8.0), sharex=True,
                             gridspec_kw={"height_ratios": [3, 3, 2]})
    eax, nax, wax = axes
    for d in sizes:
        part = table[table[SIZE] == d]
        ref = part[part[ROUTE] == REFERENCE]
        lines = route_lines(part)
        if not lines:  # the reference alone
            lines = {"width": ref}
        for ax, (m, _, bound) in zip((eax, nax), MEASURES):
            if len(ref):
                ax.axhspan(ref[m].iloc[0] - bound, ref[m].iloc[0] + bound, color=colours[d],
                           alpha=0.08, lw=0, label=f"_bound {size_label(d)}")
            for route, line in lines.items():
                marker, style = STYLES[route]
                errorbar_or_plot(ax, line[COUNT], line[m], yerr=np.nan_to_num(line[f"{m}_err"]),
                                 fmt=f"{marker}{style}", ms=4, lw=1, capsize=2, color=colours[d],
                                 label=f"{size_label(d)}, {route} route")
                scaled = line[line[f"{m}_err_source"] == SCALED]
                if len(scaled):
                    ax.plot(scaled[COUNT], scaled[m], marker, ms=4, color=colours[d], mfc="white",
                            ls="none", zorder=3, label=f"_one seed {size_label(d)}, {route} route")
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
        wax.set_xscale("log", base=2)
        ns = sorted(table[COUNT].unique())
        wax.set_xticks(ns)
        wax.set_xticklabels([str(int(n)) for n in ns])
        eax.legend(fontsize=7, loc="upper left", bbox_to_anchor=(1.02, 1.0), borderaxespad=0.0,
                   title="± 1 standard error; open: one seed,\nerror scaled from the smallest N;\n"
                         "band: the accuracy bound", title_fontsize=7)
    fig.tight_layout()
    return fig


def main(smk):
    start(smk)
    save(figure(pd.read_csv(smk.input.table)), smk.output)
