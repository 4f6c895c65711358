"""Fig. 6: angular distribution P(θ) of angles between contacts of the same particle."""
import pandas as pd

from plotlib import errorbar_std, no_data, plt, save, size_colours, size_label, start

start(snakemake)
ang = pd.read_csv(snakemake.input.angles)
sizes = sorted(ang["d_um"].unique(), reverse=True)
colours = size_colours(sizes)

fig, ax = plt.subplots(figsize=(4.5, 3.2))
for d in sizes:
    part = ang[ang["d_um"] == d]
    ax.plot(part["theta_deg"], part["pdf_mean"], color=colours[d], lw=1, label=size_label(d))
    band = errorbar_std(part["pdf_std"])  # seed std (none for one seed)
    ax.fill_between(part["theta_deg"], part["pdf_mean"] - band, part["pdf_mean"] + band, color=colours[d], alpha=0.25, lw=0)
for t in (60, 120):
    ax.axvline(t, color="0.8", lw=0.6, zorder=0)
ax.set_xlim(0, 180)
ax.set_xlabel("θ (degrees)")
ax.set_ylabel("P(θ) (per degree)")
if sizes:
    ax.legend()
else:
    no_data(ax, "P(θ)")
save(fig, snakemake.output)
