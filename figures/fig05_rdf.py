"""Fig. 5: radial distribution function g(r) per size (mean over seeds, band ± 1 seed std),
offset vertically."""
import pandas as pd

from plotlib import errorbar_std, no_data, plt, save, seed_spread_note, size_colours, size_label, start


def figure(rdf, offset, g_max):
    """rdf: rdf_by_size (d_um, r_d, n_seeds, g_mean, g_std); offset: the shift between sizes;
    g_max: the top of the finest size's scale (the contact peak is clipped)."""
    sizes = sorted(rdf["d_um"].unique(), reverse=True)  # coarse first: drawn at the top
    colours = size_colours(sizes)
    fig, ax = plt.subplots(figsize=(4.5, max(3.0, 1.2 + 0.7 * len(sizes))))
    for k, d in enumerate(sizes):
        part = rdf[rdf["d_um"] == d]
        shift = offset * (len(sizes) - 1 - k)
        ax.plot(part["r_d"], part["g_mean"] + shift, color=colours[d], lw=1, label=size_label(d))
        band = errorbar_std(part["g_std"])  # seed std (none for one seed)
        ax.fill_between(part["r_d"], part["g_mean"] + shift - band, part["g_mean"] + shift + band,
                        color=colours[d], alpha=0.25, lw=0)
        # In the right margin, at the curve's far-field level g = 1: clear of every curve.
        ax.annotate(size_label(d), xy=(1.0, 1 + shift), xycoords=("axes fraction", "data"),
                    xytext=(4, 0), textcoords="offset points", ha="left", va="center",
                    color=colours[d], fontsize=8)
    if not sizes:
        no_data(ax, "g(r)")
    for r in (1.73, 2.0):
        ax.axvline(r, color="0.8", lw=0.6, zorder=0)
    ax.set_xlim(0.5, rdf["r_d"].max() if len(rdf) else 5)
    # The contact peak is off the scale (it is a near-delta at r = d); show the structure beyond it.
    ax.set_ylim(-0.2, offset * max(len(sizes) - 1, 0) + g_max)
    ax.set_xlabel("r / d")
    ax.set_ylabel(f"g(r) + {offset:g} k\n(k: rank of the size, finest = 0)")
    ax.set_title("g(r) per size, shifted; first peak clipped; grey lines at r = 1.73 d and 2 d;\n"
                 + seed_spread_note(rdf["n_seeds"] if len(rdf) else [], "bands"), fontsize=8)
    return fig


def main(smk):
    start(smk)
    save(figure(pd.read_csv(smk.input.rdf), smk.params.settings["offset"],
                smk.params.settings["g_max"]), smk.output)

