"""Fig. 2: snapshots of the settling bed, side view (x-z), at the stored times and at rest."""
import h5py
import numpy as np
from matplotlib.collections import EllipseCollection

from plotlib import no_data, plt, save, start

start(snakemake)
frames = []
with h5py.File(snakemake.input.packing, "r") as f:
    length = float(f["box"].attrs["length_x"])
    for key in sorted(f.get("snapshots", {})):
        g = f["snapshots"][key]
        frames.append((f"t = {float(g.attrs['time']):.3g} s", g["position"][...], g["radius"][...]))
    frames.append(("at rest", f["particles/position"][...], f["particles/radius"][...]))
d = 2 * float(np.mean(frames[-1][2]))
ztop = max(float(np.max(p[:, 2] + r)) for _, p, r in frames) / d

fig, axes = plt.subplots(1, len(frames), figsize=(1.3 * len(frames) + 0.6, 4.5), sharey=True, squeeze=False)
for ax, (title, pos, rad) in zip(axes[0], frames):
    if len(pos) == 0:
        no_data(ax, title)
        continue
    order = np.argsort(pos[:, 1])  # far particles first, near ones drawn on top
    size = 2 * rad[order] / d      # circles of the particles' diameters, in data units
    circles = EllipseCollection(size, size, np.zeros_like(size), units="xy",
                                offsets=np.column_stack([pos[order, 0] / d, pos[order, 2] / d]),
                                offset_transform=ax.transData, cmap="Greys", edgecolors="k",
                                linewidths=0.1)
    circles.set_array(pos[order, 1] / length * 0.8 + 0.1)  # shade by depth y
    circles.set_clim(0, 1.2)
    ax.add_collection(circles)
    ax.set_xlim(0, length / d)
    ax.set_xticks([0, round(length / d)])
    ax.set_ylim(0, ztop)
    ax.set_aspect("equal")
    ax.set_title(title, fontsize=8)
    ax.set_xlabel("x / d")
axes[0][0].set_ylabel("z / d")
save(fig, snakemake.output)
