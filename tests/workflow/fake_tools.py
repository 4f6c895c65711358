#!/usr/bin/python3
"""TEST ONLY: stand-ins for packsim and packstat that write files in the layouts of
docs/interfaces.md, with synthetic (not simulated!) numbers, so that the workflow can be
exercised end to end before, or without, the real tools.

    fake_tools.py packsim run|check SCENE.yaml -o OUT.h5 [--set k=v ...] [--threads N] [--resume]
    fake_tools.py packstat PACKING.h5 -o OUTDIR [--critical-separations 1.001,1.005 ...]
    fake_tools.py install DIR      # writes DIR/packsim and DIR/packstat wrapper scripts

Synthetic porosity and coordination follow the paper's Table II (interpolated in log d) plus
seeded noise, so checks against the paper pass on them; nothing here is physics.
"""
import argparse
import math
import os
import shutil
import sys
import tempfile
import time
from pathlib import Path

import h5py
import numpy as np
import yaml

TABLE2_D = np.array([1, 2, 5, 10, 20, 50, 100, 200, 1000], dtype=float)
TABLE2_EPS = np.array([0.835, 0.783, 0.674, 0.580, 0.539, 0.457, 0.409, 0.387, 0.378])
TABLE2_CN = np.array([2.13, 2.26, 3.13, 4.18, 4.17, 5.25, 5.57, 5.78, 5.98])


def table2_like(d_um):
    x = np.log10(TABLE2_D)
    lx = math.log10(d_um)
    return float(np.interp(lx, x, TABLE2_EPS)), float(np.interp(lx, x, TABLE2_CN))


def _set_path(tree, dotted, value):
    keys = dotted.split(".")
    for k in keys[:-1]:
        tree = tree.setdefault(k, {})
    tree[keys[-1]] = value


def _get(tree, dotted, default=None):
    for k in dotted.split("."):
        if not isinstance(tree, dict) or k not in tree:
            return default
        tree = tree[k]
    return tree


def sizes(scene, n, seed):
    """Diameters over the scene's d: ones (monosized), or a lognormal of median 1 truncated at
    truncation_std, from their own stream (a monosized packing draws nothing)."""
    if _get(scene, "particles.size_distribution", "monosized") != "lognormal":
        return np.ones(n)
    s = math.log(float(_get(scene, "particles.lognormal.geometric_std", 1.0)))
    cut = float(_get(scene, "particles.lognormal.truncation_std", 2.0))
    if s == 0:
        return np.ones(n)
    z = np.random.default_rng(seed + 104729).standard_normal(4 * n)
    return np.exp(s * z[np.abs(z) <= cut][:n])


def write_packing(out, scene, threads=1, command_line="fake"):
    """A packing HDF5 file per docs/interfaces.md §2 (synthetic contents)."""
    d = float(_get(scene, "particles.diameter_m", 1e-3))
    n = int(_get(scene, "particles.count", 1024))
    seed = int(_get(scene, "run.seed", 1))
    width = float(_get(scene, "box.width_diameters", 10.0))
    rho = float(_get(scene, "material.density_kg_m3", 2500.0))
    d_um = d * 1e6
    eps, _ = table2_like(d_um)
    rng = np.random.default_rng(seed * 7919 + int(d_um * 1000))
    L = width * d
    height = n * (math.pi / 6) * d ** 3 / ((1 - eps) * L * L)
    pos = np.column_stack([rng.uniform(0, L, n), rng.uniform(0, L, n),
                           rng.uniform(d / 2, height, n)])
    radius = np.full(n, d / 2) * sizes(scene, n, seed)
    weight = (4 / 3) * math.pi * (d / 2) ** 3 * rho * 9.81 * np.ones(n)
    # van der Waals over weight at contact ~ 2e5 (d / 1 µm)^-2 (docs/model.md, "Scales"), lognormal spread.
    scale = 2.1e5 * d_um ** -2
    vdw_sum = weight * scale * rng.lognormal(0.5, 0.5, n)
    vdw_net = vdw_sum * rng.uniform(0.05, 0.9, n)
    c_sum = vdw_sum + weight * rng.lognormal(0.0, 1.0, n)
    c_net = np.abs(vdw_net + weight * rng.normal(1.0, 0.3, n))
    m = 3 * n
    ci = rng.integers(0, n - 1, m)
    cj = np.minimum(ci + 1 + rng.integers(0, 5, m), n - 1)
    ci[:20] = np.arange(20)
    cj[:20] = -1
    nf = rng.normal(0, 1, (m, 3)) * weight[0]
    tf = rng.normal(0, 0.3, (m, 3)) * weight[0]
    times = np.linspace(0, 0.3, 31)
    snaps = _get(scene, "output.snapshot_times_s", []) or []
    resolved = yaml.safe_dump(scene, sort_keys=False)
    tmp = Path(str(out) + ".tmp")
    with h5py.File(tmp, "w") as f:
        f.attrs["format"] = "finepack-packing"
        f.attrs["format_version"] = 1
        p = f.create_group("particles")
        p["position"] = pos
        p["velocity"] = np.zeros((n, 3))
        p["angular_velocity"] = np.zeros((n, 3))
        p["radius"] = radius
        p["weight"] = weight
        p["vdw_force_net"] = vdw_net
        p["vdw_force_sum"] = vdw_sum
        p["contact_force_net"] = c_net
        p["contact_force_sum"] = c_sum
        c = f.create_group("contacts")
        c["i"] = ci.astype(np.int64)
        c["j"] = cj.astype(np.int64)
        c["normal_force"] = nf
        c["tangential_force"] = tf
        b = f.create_group("box")
        b.attrs.update({"length_x": L, "length_y": L, "floor_z": 0.0,
                        "periodic_x": 1, "periodic_y": 1})
        t = f.create_group("timeseries")
        t["time"] = times
        t["kinetic_energy"] = 1e-3 * np.exp(-times / 0.05)
        t["max_speed"] = np.exp(-times / 0.05)
        t["contacts"] = np.linspace(0, 3 * n, len(times)).astype(np.int64)
        s = f.create_group("snapshots")
        top = 89 * d
        for k, ts in enumerate(snaps):
            frac = min(1.0, float(ts) / 0.3)
            z0 = rng.uniform(d / 2, top, n)
            g = s.create_group(f"{k:04d}")
            g["position"] = np.column_stack([pos[:, 0], pos[:, 1], z0 + frac * (pos[:, 2] - z0)])
            g["radius"] = radius
            g.attrs["time"] = float(ts)
        sc = f.create_group("scene")
        sc.attrs["given"] = resolved
        sc.attrs["resolved"] = resolved
        pr = f.create_group("provenance")
        pr.attrs.update({
            "version": "0.0.0-fake", "git_revision": "fake", "compiler": "none",
            "cxx_flags": "", "threads": threads, "wall_time_s": 0.01, "steps": 1000,
            "simulated_time_s": 0.3, "time_step_s": 3e-4,
            "time_step_limits": "fake: 1.0e-3\n", "integrator": "fake",
            "stop_reason": "settled", "particle_steps_per_s": 1e8,
            "command_line": command_line, "state_hash": f"{seed:016x}"})
    os.replace(tmp, out)
    Path(out).with_suffix(".vtp").write_text('<?xml version="1.0"?>\n<VTKFile type="PolyData"/>\n')


# The sections of packsim's scene (`packsim check` prints them): a --set key elsewhere is refused.
SECTIONS = {"material", "particles", "box", "initial", "forces", "van_der_waals", "time_step",
            "integrator", "neighbour", "end", "output", "run"}


def packsim(argv):
    ap = argparse.ArgumentParser(prog="packsim")
    ap.add_argument("command", choices=["run", "check"])
    ap.add_argument("scene")
    ap.add_argument("-o", required=False)  # required by run (below), not by check
    ap.add_argument("--set", action="append", default=[])
    ap.add_argument("--threads", type=int, default=1)
    ap.add_argument("--quiet", action="store_true")
    ap.add_argument("--resume", action="store_true")  # real packsim: continue from OUT.h5.ckpt
    a = ap.parse_args(argv)
    if a.resume and Path(a.o + ".ckpt").exists():
        print(f"fake packsim: resuming from {a.o}.ckpt", file=sys.stderr)
    scene = yaml.safe_load(Path(a.scene).read_text())
    for item in a.set:
        key, _, value = item.partition("=")
        if not value:
            print(f"packsim: --set {item}: expected key=value", file=sys.stderr)
            return 2
        if key.split(".")[0] not in SECTIONS:
            print(f"packsim: error: --set {key}: unknown key", file=sys.stderr)
            return 2
        _set_path(scene, key, yaml.safe_load(value))
    if a.command == "check":  # the two YAML documents of packsim check (a made-up time step)
        d = float(_get(scene, "particles.diameter_m", 1e-3))
        _set_path(scene, "time_step.value_s", d * 1e-3)
        _set_path(scene, "particles.count", int(_get(scene, "particles.count", 1024)))
        _set_path(scene, "end.max_time_s", float(_get(scene, "end.max_time_s", 5.0)))
        print(yaml.safe_dump(scene) + "---\n" + yaml.safe_dump({"earliest_rest_time_s": 0.1}))
        return 0
    fail = os.environ.get("FAKE_PACKSIM_FAIL_DIAMETER_M")  # tests: a run that fails
    if fail and math.isclose(float(fail), float(_get(scene, "particles.diameter_m", 0))):
        print("fake packsim: failing as FAKE_PACKSIM_FAIL_DIAMETER_M asks", file=sys.stderr)
        return 1
    if not a.o:
        print("packsim: error: run: -o OUT.h5 is required", file=sys.stderr)
        return 2
    if os.environ.get("FAKE_PACKSIM_CALLS"):  # tests count the simulations run
        with open(os.environ["FAKE_PACKSIM_CALLS"], "a") as fh:
            fh.write(a.o + "\n")
    time.sleep(float(os.environ.get("FAKE_PACKSIM_SLEEP_S", 0)))  # a run that takes a while
    print(f"fake packsim: writing {a.o}", file=sys.stderr)
    write_packing(a.o, scene, a.threads, " ".join(["packsim", *argv]))
    Path(a.o + ".ckpt").unlink(missing_ok=True)  # as the real one, once the output is complete
    return 0


def _hist_pdf(values, lo, hi, width):
    edges = np.arange(lo, hi + width / 2, width)
    h, e = np.histogram(values, bins=edges, density=True)
    return 0.5 * (e[1:] + e[:-1]), h


def write_analysis(outdir, packing, seps, contact_sep, margins=(2.0, 2.0)):
    """A packstat output folder per docs/interfaces.md §4 (synthetic contents)."""
    with h5py.File(packing, "r") as f:
        r = f["particles/radius"][...]
        pos = f["particles/position"][...]
        w = f["particles/weight"][...]
        ratios = {"chi_v": f["particles/vdw_force_net"][...] / w,
                  "chi_v_prime": f["particles/vdw_force_sum"][...] / w,
                  "chi_c": f["particles/contact_force_net"][...] / w,
                  "chi_c_prime": f["particles/contact_force_sum"][...] / w}
        seed = int(f["provenance"].attrs["state_hash"], 16)
        scene_distribution = yaml.safe_load(f["scene"].attrs["resolved"]).get("particles", {})
        width_d = float(f["box"].attrs["length_x"]) / (2 * float(r.mean()))
    d = 2 * float(r.mean())
    surface = float(pos[:, 2].max() / d)
    d_um = d * 1e6
    rng = np.random.default_rng(seed * 31 + int(d_um * 1000))
    eps, cn = table2_like(d_um)
    eps += rng.normal(0, 0.005)
    cn += rng.normal(0, 0.05)
    n = len(r)
    out = Path(outdir)
    tmp = Path(tempfile.mkdtemp(dir=out.parent, prefix=out.name + ".tmp"))
    summary = {"n_particles": n, "n_sample": int(0.7 * n), "sample": "slab", "porosity": eps,
               "surface_z_d": surface, "diameter_m": d,
               "coordination_mean": cn}
    for c in seps:
        summary[f"coordination_mean_c{c:g}"] = cn * (1 + 2.0 * (c - contact_sep) * (1 - eps) ** 2)
    for k, v in ratios.items():
        summary[f"{k}_mean"] = float(v.mean())
    summary["log10_chi_v_mean"] = float(np.log10(ratios["chi_v"]).mean())
    summary["log10_chi_c_mean"] = float(np.log10(ratios["chi_c"]).mean())
    summary.update(floor_margin_d=float(margins[0]), surface_margin_d=float(margins[1]),
                   contact_separation=float(contact_sep))  # as packstat: the options it ran with
    with open(tmp / "summary.csv", "w") as fh:
        fh.write(",".join(summary) + "\n")
        fh.write(",".join(f"{v:.10g}" if isinstance(v, float) else str(v) for v in summary.values()) + "\n")
    z = np.arange(0.05, 60, 0.1)
    prof = np.where(z < pos[:, 2].max() / d, 1 - eps, 0.0)
    np.savetxt(tmp / "porosity_profile.csv", np.column_stack([z, prof]), delimiter=",",
               header="z_d,solid_fraction", comments="", fmt="%.6g")
    rr = np.arange(0.01, 5.0, 0.02)
    sharp = 1.0 + 2.0 * (1 - eps)
    g = np.where(rr < 1, 0, 1 + sharp * np.exp(-(rr - 1) / 0.05) + 0.3 * np.exp(-((rr - 2) / 0.1) ** 2)
                 + 0.3 * (d_um >= 100) * np.exp(-((rr - 1.73) / 0.05) ** 2))
    g = g * (1 + rng.normal(0, 0.02, len(rr)))
    nwithin = np.cumsum(g * 4 * np.pi * rr ** 2 * 0.02 * 6 * (1 - eps) / np.pi)
    np.savetxt(tmp / "rdf.csv", np.column_stack([rr, g, nwithin]), delimiter=",",
               header="r_d,g,n_within", comments="", fmt="%.6g")
    th = np.arange(0.5, 180, 1.0)
    p = np.exp(-((th - 60) / 5) ** 2) + (d_um >= 100) * 0.4 * np.exp(-((th - 120) / 8) ** 2) \
        + 0.2 * np.sin(np.radians(th)) * (th > 55)
    p /= p.sum()
    np.savetxt(tmp / "angles.csv", np.column_stack([th, p]), delimiter=",",
               header="theta_deg,pdf", comments="", fmt="%.6g")
    with open(tmp / "coordination.csv", "w") as fh:
        fh.write("c,coordination,count,fraction\n")
        for c in seps:
            mean = summary[f"coordination_mean_c{c:g}"]
            k = rng.poisson(mean, int(0.7 * n))
            for cnum in range(0, 13):
                cnt = int((k == cnum).sum())
                fh.write(f"{c:g},{cnum},{cnt},{cnt / len(k):.6g}\n")
    write_size_tables(tmp, r, int(0.7 * n), cn, scene_distribution)
    with open(tmp / "force_ratios.csv", "w") as fh:
        fh.write("id,chi_v,chi_v_prime,chi_c,chi_c_prime\n")
        for i in range(n):
            fh.write(f"{i}," + ",".join(f"{ratios[k][i]:.6g}" for k in ratios) + "\n")
    with open(tmp / "force_ratio_pdf.csv", "w") as fh:
        fh.write("quantity,log10_chi,pdf\n")
        for k, v in ratios.items():
            x, h = _hist_pdf(np.log10(v), math.floor(np.log10(v).min()), math.ceil(np.log10(v).max()), 0.1)
            for a, b in zip(x, h):
                fh.write(f"{k},{a:.4g},{b:.6g}\n")
    with open(tmp / "contact_network.csv", "w") as fh:
        # The real sample of Fig. 3 (analysis/README.md): both centres in the central sphere
        # of the slab, radius min(half the slab height, half the box); in a small bed it holds
        # no pair and the file is its header only, as packstat writes it.
        fh.write("i,j,xi_d,yi_d,zi_d,xj_d,yj_d,zj_d\n")
        box = width_d
        lo, hi = margins[0], surface - margins[1]
        centre = np.array([box / 2, box / 2, (lo + hi) / 2])
        near = np.where(np.linalg.norm(pos / d - centre, axis=1)
                        < min((hi - lo) / 2, box / 2))[0]
        for a in near[:200]:
            b = near[(np.abs(near - a) < 4) & (near != a)][:2]
            for bb in b:
                pi, pj = pos[a] / d, pos[bb] / d
                fh.write(f"{a},{bb}," + ",".join(f"{v:.5g}" for v in (*pi, *pj)) + "\n")
    if out.exists():
        shutil.rmtree(out)
    os.replace(tmp, out)


def write_size_tables(out, r, n_sample, cn, particles):
    """size_classes.csv and size_distribution.csv as packstat writes them (analysis/README.md):
    one class per diameter up to 8, else quintiles by number; N̄ of a class made up to grow
    with its diameter; lengths in the packing's mean diameter."""
    D = 2 * r / (2 * r.mean())
    distinct = np.unique(D)
    order = np.argsort(D, kind="stable")
    cls = np.empty(len(D), int)
    if len(distinct) <= 8:
        cls = np.searchsorted(distinct, D)
    else:
        cls[order] = np.arange(len(D)) * 5 // len(D)
    sample = np.zeros(len(D), bool)
    sample[:n_sample] = True
    with open(out / "size_classes.csv", "w") as fh:
        fh.write("class,diameter_lo_d,diameter_hi_d,diameter_mean_d,n_packing,n_sample,coordination_mean\n")
        for k in range(cls.max() + 1):
            m = cls == k
            fh.write(f"{k},{D[m].min():.10g},{D[m].max():.10g},{D[m].mean():.10g},{m.sum()},"
                     f"{(m & sample).sum()},{cn * D[m].mean():.10g}\n")

    def stats(name, x):
        x = np.sort(x)
        q = [x[max(0, math.ceil(f * len(x)) - 1)] for f in (0.1, 0.5, 0.9)]
        return (f"{name},{len(x)},{x[0]:.10g},{q[0]:.10g},{q[1]:.10g},{q[2]:.10g},{x[-1]:.10g},"
                f"{x.mean():.10g},{(x ** 3).mean() / (x ** 2).mean():.10g},"
                f"{math.exp(np.log(x).std()):.10g}\n")
    with open(out / "size_distribution.csv", "w") as fh:
        fh.write("population,n,d_min_d,d10_d,d50_d,d90_d,d_max_d,number_mean_d,sauter_mean_d,geometric_std\n")
        if particles.get("size_distribution") == "lognormal":
            sg = float(particles.get("lognormal", {}).get("geometric_std", 1.0))
            t = float(particles.get("lognormal", {}).get("truncation_std", 2.0))
            median = float(particles["diameter_m"]) / (2 * r.mean())
            fh.write(f"scene,,{median * sg ** -t:.10g},,{median:.10g},,{median * sg ** t:.10g},,,{sg:.10g}\n")
        fh.write(stats("packing", D) + stats("sample", D[sample]))


def packstat(argv):
    ap = argparse.ArgumentParser(prog="packstat")
    ap.add_argument("packing")
    ap.add_argument("-o", required=True)
    ap.add_argument("--sample", default="slab")
    ap.add_argument("--floor-margin-d", type=float, default=2)
    ap.add_argument("--surface-margin-d", type=float, default=2)
    ap.add_argument("--critical-separations", default="1.005")
    ap.add_argument("--contact-separation", type=float, default=1.005)
    a = ap.parse_args(argv)
    seps = [float(c) for c in a.critical_separations.split(",")]
    write_analysis(a.o, a.packing, seps, a.contact_separation,
                   (a.floor_margin_d, a.surface_margin_d))
    return 0


# What a workflow test needs of the repository (no build, no results, no generated report).
WORKFLOW_PARTS = ("Snakefile", "workflow", "figures", "paper", "scenes", "studies")


def copy_workflow(root, dest, extra=()):
    """The workflow's files from the repository `root` into `dest` (created), plus `extra`
    top-level items (e.g. "profiles"); the copied paper/generated is removed."""
    Path(dest).mkdir(parents=True, exist_ok=True)
    for item in (*WORKFLOW_PARTS, *extra):
        src = Path(root) / item
        (shutil.copytree if src.is_dir() else shutil.copy2)(src, Path(dest) / item)
    shutil.rmtree(Path(dest) / "paper" / "generated", ignore_errors=True)
    return Path(dest)


def install(directory):
    directory = Path(directory)
    directory.mkdir(parents=True, exist_ok=True)
    me = Path(__file__).resolve()
    for tool in ("packsim", "packstat"):
        exe = directory / tool
        exe.write_text(f'#!/bin/sh\nexec /usr/bin/python3 "{me}" {tool} "$@"\n')
        exe.chmod(0o755)
    return directory / "packsim", directory / "packstat"


def main(argv):
    if not argv:
        print(__doc__, file=sys.stderr)
        return 2
    if argv[0] == "packsim":
        return packsim(argv[1:])
    if argv[0] == "packstat":
        return packstat(argv[1:])
    if argv[0] == "install":
        install(argv[1])
        return 0
    print(f"unknown tool {argv[0]}", file=sys.stderr)
    return 2


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
