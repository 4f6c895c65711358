"""The .vtp that packsim writes beside its packing opens in VTK (what ParaView uses) as
particles with a `radius` point array (SPEC §7: hand-written particle files often don't).

usage: vtp_opens.py PACKSIM SCENE WORKDIR
"""
import os
import subprocess
import sys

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
                "--set", "end.max_time_s=0.01"], check=True)
reader = vtkXMLPolyDataReader()
reader.SetFileName(out[:-3] + ".vtp")
reader.Update()
poly = reader.GetOutput()
with h5py.File(out) as f:
    radius = f["/particles/radius"][()]
    position = f["/particles/position"][()]
assert poly.GetNumberOfPoints() == len(radius) == 64, poly.GetNumberOfPoints()
assert poly.GetNumberOfVerts() == 64, "every particle a vertex cell (Point Gaussian needs points)"
vtk_radius = vtk_to_numpy(poly.GetPointData().GetArray("radius"))
# The .vtp is ASCII with 17 significant digits: doubles round-trip exactly.
assert np.array_equal(vtk_radius, radius), "radius array"
points = vtk_to_numpy(poly.GetPoints().GetData())
assert np.array_equal(points, position), "positions"
print("vtp opens in VTK", vtkVersion.GetVTKVersion(), "with", len(radius), "particles and a radius array")
