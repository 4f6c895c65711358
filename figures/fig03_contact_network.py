"""Fig. 3: contact network (centre-to-centre bonds within c = 1.005) of a central sphere, per size."""
import numpy as np
import pandas as pd

from plotlib import no_data, plt, save, size_label, start
from runpaths import run_of  # workflow/scripts (on PYTHONPATH: workflow/rules/common.smk)

start(snakemake)
dirs = list(snakemake.input.analyses)
fig = plt.figure(figsize=(3 * len(dirs), 3.2))
for k, adir in enumerate(dirs, 1):
    d_um, _ = run_of(adir)
    net = pd.read_csv(f"{adir}/contact_network.csv")
    if net.empty:  # no pair in the central sphere (a small bed): a plain 2-D panel
        ax = fig.add_subplot(1, len(dirs), k)
        ax.set_axis_off()
        ax.set_title(size_label(d_um), fontsize=9)
        no_data(ax, size_label(d_um), "no contact pair in the central sphere")
        continue
    ax = fig.add_subplot(1, len(dirs), k, projection="3d")
    for _, b in net.iterrows():
        ax.plot([b["xi_d"], b["xj_d"]], [b["yi_d"], b["yj_d"]], [b["zi_d"], b["zj_d"]],
                color="k", lw=0.6)
    pts = np.unique(np.vstack([net[["xi_d", "yi_d", "zi_d"]].to_numpy(),
                               net[["xj_d", "yj_d", "zj_d"]].to_numpy()]), axis=0)
    ax.scatter(pts[:, 0], pts[:, 1], pts[:, 2], s=2, color="C3")
    # A 3-D panel's labels reach past its box: see-through, so that the next panel's
    # background does not hide this one's z label, and shrunk a little to leave them room.
    ax.set_facecolor("none")
    ax.set_box_aspect(None, zoom=0.85)
    ax.set_title(size_label(d_um), fontsize=9)
    ax.set_xlabel("x / d")
    ax.set_ylabel("y / d")
    ax.set_zlabel("z / d")
save(fig, snakemake.output)
