"""Fig. 7: number of particle centres N(r) within r of a reference particle (mean over seeds,
band ± 1 seed std)."""
import pandas as pd

from plotlib import errorbar_std, no_data, plt, save, seed_spread_note, size_colours, size_label, start


def figure(rdf, r_max):
    """rdf: rdf_by_size (d_um, r_d, n_seeds, n_within_mean, n_within_std), drawn up to r_max (d)."""
    sizes = sorted(rdf["d_um"].unique(), reverse=True)
    colours = size_colours(sizes)
    fig, ax = plt.subplots(figsize=(4.5, 3.2))
    for d in sizes:
        part = rdf[(rdf["d_um"] == d) & (rdf["r_d"] <= r_max)]
        ax.plot(part["r_d"], part["n_within_mean"], color=colours[d], lw=1, label=size_label(d))
        band = errorbar_std(part["n_within_std"])  # seed std (none for one seed)
        ax.fill_between(part["r_d"], part["n_within_mean"] - band, part["n_within_mean"] + band,
                        color=colours[d], alpha=0.25, lw=0)
    ax.set_xlim(0.9, r_max)
    ax.set_xlabel("r / d")
    ax.set_ylabel("N(r)")
    if sizes:
        ax.legend(title=seed_spread_note(rdf["n_seeds"], "bands"), title_fontsize=7)
    else:
        no_data(ax, "N(r)")
    return fig


def main(smk):
    start(smk)
    save(figure(pd.read_csv(smk.input.rdf), smk.params.settings["r_max"]), smk.output)

