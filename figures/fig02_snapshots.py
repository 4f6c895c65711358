"""Fig. 2: snapshots of the settling bed, side view (x-z), at the stored times and at rest,
shaded by depth; the title names the run (size, seed, particles)."""
import h5py
import numpy as np
from matplotlib.collections import EllipseCollection
from matplotlib.colors import LinearSegmentedColormap

from plotlib import no_data, plt, save, size_label, start
from runpaths import run_of  # workflow/scripts (on PYTHONPATH: workflow/rules/common.smk)

# Light grey at the back (y = 0) to dark grey at the front (y = box width), where the viewer is.
DEPTH = LinearSegmentedColormap.from_list("depth", [plt.get_cmap("Greys")(0.08),
                                                    plt.get_cmap("Greys")(0.75)])


def read_frames(path):
    """[(title, positions, radii)] of the snapshots and the final state, and the box length
    (m). The final panel's time is the simulated time the run stopped at."""
    frames = []
    with h5py.File(path, "r") as f:
        length = float(f["box"].attrs["length_x"])
        for key in sorted(f.get("snapshots", {})):
            g = f["snapshots"][key]
            frames.append((f"t = {float(g.attrs['time']):.3g} s", g["position"][...], g["radius"][...]))
        t_end = f["provenance"].attrs.get("simulated_time_s") if "provenance" in f else None
        title = "at rest" + (f", t = {float(t_end):.3g} s" if t_end is not None else "")
        frames.append((title, f["particles/position"][...], f["particles/radius"][...]))
    return frames, length


def figure(frames, length, d_um, seed):
    """One panel a frame, lengths in diameters, each sphere a circle of its diameter, shaded
    by its depth y (the key beside the panels)."""
    d = 2 * float(np.mean(frames[-1][2])) if len(frames[-1][2]) else 1.0
    ztop = max([float(np.max(p[:, 2] + r)) for _, p, r in frames if len(p)] or [d]) / d
    fig, axes = plt.subplots(1, len(frames), figsize=(1.3 * len(frames) + 1.2, 4.8),
                             sharey=True, squeeze=False)
    circles = None
    for ax, (title, pos, rad) in zip(axes[0], frames):
        ax.set_title(title, fontsize=8)
        ax.set_xlabel("x / d")
        if len(pos) == 0:
            no_data(ax, title)
            continue
        order = np.argsort(pos[:, 1])  # far particles first, near ones drawn on top
        size = 2 * rad[order] / d      # circles of the particles' diameters, in data units
        circles = EllipseCollection(size, size, np.zeros_like(size), units="xy",
                                    offsets=np.column_stack([pos[order, 0] / d, pos[order, 2] / d]),
                                    offset_transform=ax.transData, cmap=DEPTH, edgecolors="k",
                                    linewidths=0.1)
        circles.set_array(pos[order, 1] / length)
        circles.set_clim(0, 1)
        ax.add_collection(circles)
        ax.set_xlim(0, length / d)
        ax.set_xticks([0, round(length / d)])
        ax.set_ylim(0, ztop)
        ax.set_aspect("equal")
    axes[0][0].set_ylabel("z / d")
    if circles is not None:
        bar = fig.colorbar(circles, ax=list(axes[0]), fraction=0.04, pad=0.03, ticks=[0, 1])
        bar.set_label("depth y / box width\n(1: nearest the viewer)", fontsize=8)
    n = len(frames[-1][1])
    fig.suptitle(f"Settling of {size_label(d_um)} spheres, seed {seed}, N = {n}: side view",
                 fontsize=9)
    return fig


def main(smk):
    start(smk)
    frames, length = read_frames(smk.input.packing)
    d_um, seed = run_of(smk.input.packing)
    save(figure(frames, length, d_um, seed), smk.output)

