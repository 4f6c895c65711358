"""The ParaView files packsim writes beside its packing open in VTK (what ParaView uses): the
final .vtp and each snapshot's as particles with `id` and `radius` point arrays (docs/model.md, "Lessons from other DEM codes":
hand-written particle files often don't), bit-equal to the packing file; the .pvd as the
time series of them at the snapshot times; the box outline as 12 lines around the periodic cell.

usage: vtp_opens.py PACKSIM SCENE WORKDIR
"""
import os
import subprocess
import sys
import xml.etree.ElementTree as ET

import h5py
import numpy as np

# VTK's Python modules come from Debian's python3-vtk9 or, as the same `vtkmodules` package,
# from python3-paraview; the two conflict, so run.sh installs python3-vtk9 only when
# ParaView's is absent. With neither, skip (ctest SKIP_RETURN_CODE 77) rather than fail.
try:
    from vtkmodules.vtkCommonCore import vtkVersion
    from vtkmodules.vtkIOXML import vtkXMLPolyDataReader
    from vtkmodules.util.numpy_support import vtk_to_numpy
except ImportError as err:
    print(f"SKIPPED: VTK's Python modules are not installed ({err}); install python3-vtk9 "
          "or python3-paraview to run this test")
    sys.exit(77)

packsim, scene, work = sys.argv[1:4]
os.makedirs(work, exist_ok=True)
out = os.path.join(work, "packing.h5")
subprocess.run([packsim, "run", scene, "-o", out, "--quiet", "--set", "particles.count=64",
                "--set", "end.max_time_s=0.01", "--set", "output.snapshot_times_s=[0.0, 0.004]"],
               check=True)


def read(path):
    reader = vtkXMLPolyDataReader()
    reader.SetFileName(path)
    reader.Update()
    assert reader.GetErrorCode() == 0, f"{path}: VTK error {reader.GetErrorCode()}"
    return reader.GetOutput()


def check_particles(poly, position, radius, what):
    assert poly.GetNumberOfPoints() == len(radius) == 64, (what, poly.GetNumberOfPoints())
    assert poly.GetNumberOfVerts() == 64, f"{what}: every particle a vertex cell (Point Gaussian needs points)"
    # Raw appended binary: doubles round-trip exactly.
    assert np.array_equal(vtk_to_numpy(poly.GetPointData().GetArray("radius")), radius), f"{what}: radius"
    assert np.array_equal(vtk_to_numpy(poly.GetPoints().GetData()), position), f"{what}: positions"
    assert np.array_equal(vtk_to_numpy(poly.GetPointData().GetArray("id")), np.arange(64)), f"{what}: id"


with h5py.File(out) as f:
    radius = f["/particles/radius"][()]
    position = f["/particles/position"][()]
    length = float(f["/box"].attrs["length_x"])
    snapshots = [(float(g.attrs["time"]), g["position"][()], g["radius"][()])
                 for _, g in sorted(f["/snapshots"].items())]
    final_time = float(f["/provenance"].attrs["simulated_time_s"])

final = read(out[:-3] + ".vtp")
check_particles(final, position, radius, "packing.vtp")
assert final.GetPointData().GetArray("velocity").GetNumberOfComponents() == 3
assert b'format="appended"' in open(out[:-3] + ".vtp", "rb").read(), "binary appended, not ASCII"

# The .pvd: each snapshot's file at its time, then the final state.
collection = ET.parse(out[:-3] + ".pvd").getroot().find("Collection")
particles = [(float(d.get("timestep")), d.get("file")) for d in collection]
assert [t for t, _ in particles] == [t for t, _, _ in snapshots] + [particles[-1][0]], particles
assert particles[-1] == (particles[-1][0], "packing.vtp")
assert abs(particles[-1][0] - final_time) <= 1e-9 * final_time, (particles[-1][0], final_time)
for (t, name), (ts, x, r) in zip(particles, snapshots):
    check_particles(read(os.path.join(work, name)), x, r, name)
box = read(os.path.join(work, "packing_box.vtp"))
assert box.GetNumberOfPoints() == 8 and box.GetNumberOfLines() == 12, "the cell's 12 edges"
x0, x1, y0, y1, z0, z1 = box.GetBounds()
top = max(float((x[:, 2] + r).max()) for _, x, r in snapshots)
assert (x0, x1, y0, y1, z0) == (0.0, length, 0.0, length, 0.0) and z1 >= top, box.GetBounds()
print("ParaView files open in VTK", vtkVersion.GetVTKVersion(), f"({len(particles)} time steps, 64 particles"
      " with id and radius, the box outline)")
