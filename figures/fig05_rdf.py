"""Fig. 5: radial distribution function g(r) per size (mean over seeds), offset vertically."""
import pandas as pd

from plotlib import errorbar_std, no_data, plt, save, size_colours, size_label, start

start(snakemake)
rdf = pd.read_csv(snakemake.input.rdf)
offset = snakemake.params.offset
sizes = sorted(rdf["d_um"].unique(), reverse=True)  # coarse first: drawn at the top
colours = size_colours(sizes)

fig, ax = plt.subplots(figsize=(4.5, max(3.0, 1.2 + 0.7 * len(sizes))))
for k, d in enumerate(sizes):
    part = rdf[rdf["d_um"] == d]
    shift = offset * (len(sizes) - 1 - k)
    ax.plot(part["r_d"], part["g_mean"] + shift, color=colours[d], lw=1)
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
ax.set_ylim(-0.2, offset * max(len(sizes) - 1, 0) + snakemake.params.g_max)
ax.set_xlabel("r / d")
ax.set_ylabel(f"g(r) + {offset:g} k\n(k: rank of the size, finest = 0)")
ax.set_title("g(r) per size, shifted; first peak clipped; grey lines at r = 1.73 d and 2 d",
             fontsize=8)
save(fig, snakemake.output)
