"""Every dataset of a packing file carries a `unit` attribute and every numeric attribute a
sibling `<name>_unit` (docs/interfaces.md §2), and the units are the ones the interface states.

usage: packing_units.py PACKSIM SCENE WORKDIR
"""
import os
import subprocess
import sys

import h5py
import numpy as np

packsim, scene, work = sys.argv[1:4]
os.makedirs(work, exist_ok=True)
out = os.path.join(work, "packing.h5")
subprocess.run([packsim, "run", scene, "-o", out, "--quiet", "--set", "particles.count=64",
                "--set", "end.max_time_s=0.005", "--set", "output.snapshot_times_s=[0.0]"], check=True)

missing, units = [], {}


def visit(name, obj):
    if isinstance(obj, h5py.Dataset):
        if "unit" not in obj.attrs:
            missing.append(f"dataset /{name}")
        else:
            units[f"/{name}"] = obj.attrs["unit"]
    for key, value in obj.attrs.items():
        if key == "unit" or key.endswith("_unit") or not isinstance(value, (np.number, int, float)):
            continue
        if f"{key}_unit" not in obj.attrs:
            missing.append(f"attribute /{name}@{key}")
        else:
            units[f"/{name}@{key}"] = obj.attrs[f"{key}_unit"]


with h5py.File(out) as f:
    visit("", f)
    f.visititems(visit)
assert not missing, "without a unit: " + ", ".join(missing)
expected = {"/particles/position": "m", "/particles/velocity": "m/s", "/particles/angular_velocity": "rad/s",
            "/particles/radius": "m", "/particles/weight": "N", "/contacts/normal_force": "N",
            "/timeseries/time": "s", "/timeseries/kinetic_energy": "J", "/snapshots/0000@time": "s",
            "/box@length_x": "m", "/provenance@time_step_s": "s", "/provenance@steps": "1"}
wrong = {k: (units.get(k), v) for k, v in expected.items() if units.get(k) != v}
assert not wrong, f"units (found, expected): {wrong}"
print(f"every one of {len(units)} datasets and numeric attributes has its unit")
