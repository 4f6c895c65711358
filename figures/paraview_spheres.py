"""Show a run's ParaView files as spheres of their own radius, with the box outline.

    pvpython figures/paraview_spheres.py PACKING.pvd|PACKING.vtp [IMAGE.png]
    xvfb-run -a pvpython figures/paraview_spheres.py PACKING.pvd IMAGE.png   # no display

pvpython comes with Debian's python3-paraview (apt-get install paraview python3-paraview),
which conflicts with python3-vtk9 (the VTK modules the tests use): installing one removes
the other. Without a display (ssh, CI) pvpython crashes in XSync; under `xvfb-run -a`
(package xvfb) it renders off screen.

PACKING.pvd is the time series (the snapshots and the final state, with their simulated
times; the time controls step through them); PACKING.vtp the final state alone. The box
outline PACKING_box.vtp beside it is shown as a wireframe when it exists. With IMAGE.png it
writes a picture of the last time and exits, without it it opens an interactive window.
The same settings by hand in the ParaView GUI (Properties panel, the gear shows them all):
Representation "Point Gaussian", Shader Preset "Sphere", Scale By Array on with array
"radius", Use Scale Function off, Gaussian Radius 1.

Why these: ParaView's default Point Gaussian draws blurred splats of one fixed size (dots at a
packing's scale); with Scale By Array alone the radius goes through the scale function, fitted
to the array's range, a single value in a monosized packing (an empty view). With the function
off a splat's radius is Gaussian Radius times the array: 1 x radius, in metres like the
positions. The camera looks at the column from the side (along +y, z up), so the picture
shows the bed's height and its layers, not only its top. Not run in the tests: they use VTK's
Python modules (python3-vtk9), which exclude ParaView's.
"""
import os
import sys

from paraview.simple import (GetActiveViewOrCreate, GetAnimationScene, Interact, OpenDataFile, Render,
                             ResetCamera, SaveScreenshot, Show)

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
stem = os.path.splitext(sys.argv[1])[0]
if os.path.exists(stem + "_box.vtp"):
    Show(OpenDataFile(stem + "_box.vtp"), view).SetRepresentationType("Wireframe")
scene = GetAnimationScene()
scene.UpdateAnimationUsingDataTimeSteps()
scene.AnimationTime = scene.EndTime
# From the side: ResetCamera keeps the direction of view and fits the packing into it.
view.CameraFocalPoint = [0.0, 0.0, 0.0]
view.CameraPosition = [0.0, -1.0, 0.0]
view.CameraViewUp = [0.0, 0.0, 1.0]
ResetCamera(view)
Render(view)
if len(sys.argv) == 3:
    SaveScreenshot(sys.argv[2], view, ImageResolution=[1200, 900])
else:
    Interact(view)
