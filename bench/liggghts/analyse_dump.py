#!/usr/bin/env python3
"""Summarise the LIGGGHTS coarse-scene run from its dumps (standard library only).

Usage: analyse_dump.py INITIAL.dump FINAL.dump [--box-width-d 10] [--diameter 1e-3]
Prints key=value lines: the initial minimum gap (minimum image in x and y), the initial
column porosity, and for the final state the maximum speed, kinetic energy per particle in
units of m g d, the bed top, and the porosity of the central slab.

Central slab (the project's default sample, docs/model.md "Central sample"): from 2 d above the floor to 2 d below
the bed top, the bed top being the highest sphere's top (z + R); solid volume by exact
sphere-slab intersection (spherical caps), so spheres cut by the slab faces count in part.
"""
import argparse
import math


def read_dump(path):
    with open(path) as f:
        lines = f.read().splitlines()
    # The last snapshot in the file (the initial dump also holds the empty step 0).
    i = max(k for k, l in enumerate(lines) if l.startswith("ITEM: ATOMS"))
    cols = lines[i].split()[2:]
    rows = [dict(zip(cols, map(float, l.split()))) for l in lines[i + 1:] if l.strip()]
    return rows


def slab_volume(z, r, a, b):
    """Volume of the sphere (centre height z, radius r) between the planes z=a and z=b."""
    lo, hi = max(a, z - r) - z, min(b, z + r) - z
    if hi <= lo:
        return 0.0
    f = lambda u: math.pi * (r * r * u - u ** 3 / 3.0)
    return f(hi) - f(lo)


def min_gap(rows, width):
    best = math.inf
    for i in range(len(rows)):
        a = rows[i]
        for j in range(i + 1, len(rows)):
            b = rows[j]
            dx = a["x"] - b["x"]; dx -= width * round(dx / width)
            dy = a["y"] - b["y"]; dy -= width * round(dy / width)
            dz = a["z"] - b["z"]
            best = min(best, math.sqrt(dx * dx + dy * dy + dz * dz) - a["radius"] - b["radius"])
    return best


def main():
    p = argparse.ArgumentParser()
    p.add_argument("initial")
    p.add_argument("final")
    p.add_argument("--box-width-d", type=float, default=10.0)
    p.add_argument("--diameter", type=float, default=1e-3)
    p.add_argument("--density", type=float, default=2500.0)
    args = p.parse_args()
    d = args.diameter
    width = args.box_width_d * d
    area = width * width

    init = read_dump(args.initial)
    fin = read_dump(args.final)
    vol = lambda r: 4.0 / 3.0 * math.pi * r ** 3
    solid = sum(vol(s["radius"]) for s in init)
    top0 = max(s["z"] + s["radius"] for s in init)
    print(f"initial_particles={len(init)}")
    print(f"initial_min_gap_d={min_gap(init, width) / d:.4f}")
    print(f"initial_column_height_d={top0 / d:.2f}")
    print(f"initial_column_porosity={1.0 - solid / (area * top0):.4f}")

    r = fin[0]["radius"]
    m = vol(r) * args.density
    g = 9.81
    speeds = [math.sqrt(s["vx"] ** 2 + s["vy"] ** 2 + s["vz"] ** 2) for s in fin]
    ke = sum(0.5 * m * v * v for v in speeds) / len(fin)
    top = max(s["z"] + s["radius"] for s in fin)
    a, b = 2.0 * d, top - 2.0 * d
    solid_slab = sum(slab_volume(s["z"], s["radius"], a, b) for s in fin)
    print(f"final_particles={len(fin)}")
    print(f"final_max_speed_over_sqrt_gd={max(speeds) / math.sqrt(g * d):.3e}")
    print(f"final_ke_per_particle_mgd={ke / (m * g * d):.3e}")
    print(f"final_bed_top_d={top / d:.3f}")
    print(f"final_min_z_d={min(s['z'] for s in fin) / d:.4f}")
    print(f"final_porosity_bulk={1.0 - sum(vol(s['radius']) for s in fin) / (area * top):.4f}")
    print(f"final_porosity_central={1.0 - solid_slab / (area * (b - a)):.4f}")


if __name__ == "__main__":
    main()
