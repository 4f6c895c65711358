"""Show a packing's ParaView file (packsim's OUT.vtp) as spheres of their own radius.

    pvpython figures/paraview_spheres.py PACKING.vtp [IMAGE.png]

With IMAGE.png it writes a picture and exits, without it it opens an interactive window.
The same settings by hand in the ParaView GUI (Properties panel, the gear shows them all):
Representation "Point Gaussian", Shader Preset "Sphere", Scale By Array on with array
"radius", Use Scale Function off, Gaussian Radius 1.

Why these: ParaView's default Point Gaussian draws blurred splats of one fixed size (dots at a
packing's scale); with Scale By Array alone the radius goes through the scale function, fitted
to the array's range, a single value in a monosized packing (an empty view). With the function
off a splat's radius is Gaussian Radius times the array: 1 x radius, in metres like the
positions. Not run here: the development machine has VTK's Python, not ParaView's.
"""
import sys

from paraview.simple import (GetActiveViewOrCreate, Interact, OpenDataFile, Render, ResetCamera,
                             SaveScreenshot, Show)

if len(sys.argv) not in (2, 3):
    sys.exit(__doc__)
packing = OpenDataFile(sys.argv[1])
view = GetActiveViewOrCreate("RenderView")
display = Show(packing, view)
display.SetRepresentationType("Point Gaussian")
display.ShaderPreset = "Sphere"
display.ScaleByArray = 1
display.SetScaleArray = ["POINTS", "radius"]
display.UseScaleFunction = 0
display.GaussianRadius = 1.0
ResetCamera(view)
Render(view)
if len(sys.argv) == 3:
    SaveScreenshot(sys.argv[2], view, ImageResolution=[1200, 900])
else:
    Interact(view)
