"""Fig. 3: contact network (centre-to-centre bonds within the contact separation) in the
central sample sphere of a packing, one panel a size. Coordinates are taken from the sphere's
centre, on the same axes in every panel, so that the spheres' radii (which follow each bed's
height) compare directly; each title states its radius and number of contacts."""
from pathlib import Path

import h5py
import numpy as np
import pandas as pd

from plotlib import no_data, plt, save, size_label, start
from runpaths import run_of  # workflow/scripts (on PYTHONPATH: workflow/rules/common.smk)


def sample_sphere(summary, box_d):
    """Centre (x, y, z in d) and radius (d) of packstat's central sphere (analysis/README.md:
    the `sphere` sample with the run's margins): centred in the box between the floor margin
    and the surface margin, radius the smaller of half that height and half the box."""
    lo = float(summary["floor_margin_d"])
    hi = float(summary["surface_z_d"]) - float(summary["surface_margin_d"])
    radius = max(0.0, min(0.5 * (hi - lo), 0.5 * box_d))
    return np.array([0.5 * box_d, 0.5 * box_d, 0.5 * (lo + hi)]), radius


def centred_bonds(net, centre, box_d):
    """(n, 2, 3) bond ends relative to the sphere's centre, i taken to the periodic image
    nearest the centre and j to the image nearest i (as packstat writes it)."""
    xi = net[["xi_d", "yi_d", "zi_d"]].to_numpy(float) - centre
    xj = net[["xj_d", "yj_d", "zj_d"]].to_numpy(float)
    shift = np.zeros_like(xi)
    shift[:, :2] = box_d * np.round(xi[:, :2] / box_d)
    rel_i = xi - shift
    rel_j = rel_i + (xj - net[["xi_d", "yi_d", "zi_d"]].to_numpy(float))
    return np.stack([rel_i, rel_j], axis=1)


def read_panel(analysis_dir, packing):
    """One panel's data: size, bonds about the centre, the sphere's radius."""
    d_um, _ = run_of(analysis_dir)
    summary = pd.read_csv(Path(analysis_dir) / "summary.csv").iloc[0]
    with h5py.File(packing, "r") as f:
        box_d = float(f["box"].attrs["length_x"]) / (2 * float(np.mean(f["particles/radius"][...])))
    centre, radius = sample_sphere(summary, box_d)
    net = pd.read_csv(Path(analysis_dir) / "contact_network.csv")
    return {"d_um": d_um, "bonds": centred_bonds(net, centre, box_d), "radius": radius}


def figure(panels):
    """panels: [{d_um, bonds (n, 2, 3) about the centre, radius}] in the order drawn."""
    half = max([p["radius"] for p in panels] + [0.5])
    lim = np.ceil(half)
    ticks = [-lim, 0, lim]
    fig = plt.figure(figsize=(3 * max(len(panels), 1), 3.4))
    ring = np.linspace(0, 2 * np.pi, 121)
    for k, p in enumerate(panels, 1):
        label = size_label(p["d_um"])
        title = f"{label}: sphere R = {p['radius']:.1f} d, {len(p['bonds'])} contacts"
        if len(p["bonds"]) == 0:  # no pair in the central sphere (a small bed): a plain panel
            ax = fig.add_subplot(1, len(panels), k)
            ax.set_axis_off()
            no_data(ax, label, f"{label}: the sample sphere\n(R = {p['radius']:.1f} d) "
                               "holds no contact pair")
            continue
        ax = fig.add_subplot(1, len(panels), k, projection="3d")
        for a, b in p["bonds"]:
            ax.plot(*np.column_stack([a, b]), color="k", lw=0.6)
        pts = np.unique(p["bonds"].reshape(-1, 3), axis=0)
        ax.scatter(pts[:, 0], pts[:, 1], pts[:, 2], s=2, color="C3")
        r = p["radius"]  # the sample's outline: its equator and one meridian
        ax.plot(r * np.cos(ring), r * np.sin(ring), 0 * ring, color="0.6", lw=0.5)
        ax.plot(r * np.cos(ring), 0 * ring, r * np.sin(ring), color="0.6", lw=0.5)
        for axis in (ax.set_xlim, ax.set_ylim, ax.set_zlim):
            axis(-lim, lim)
        ax.set_xticks(ticks)
        ax.set_yticks(ticks)
        ax.set_zticks(ticks)
        # A 3-D panel's labels reach past its box: see-through, so that the next panel's
        # background does not hide this one's z label, and shrunk a little to leave them room.
        ax.set_facecolor("none")
        ax.set_box_aspect((1, 1, 1), zoom=0.8)
        ax.set_title(title, fontsize=8)
        ax.set_xlabel("x / d")
        ax.set_ylabel("y / d")
        ax.set_zlabel("z / d")
    fig.suptitle("Contacts in the central sample sphere (coordinates from its centre;\n"
                 "grey: the sphere's equator and a meridian)", fontsize=8, y=0.99)
    fig.subplots_adjust(top=0.8)
    return fig


def main(smk):
    start(smk)
    panels = [read_panel(a, p) for a, p in zip(smk.input.analyses, smk.input.packings)]
    save(figure(panels), smk.output)

