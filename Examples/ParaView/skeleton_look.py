"""The skeleton pipeline in ParaView, with the project's look: tubes as thick as the local Radius
(a fraction of it) colored by branch, inside the translucent segmented mesh colored by segment
with a categorical map (the same colors as mesh-skeleton --png), feature points as spheres.
Paste it into the GUI's Python shell, or run it in pvpython / pvbatch to save a screenshot.

usage: PYTHONPATH=build/lib/python3.11/dist-packages pvbatch skeleton_look.py PLUGIN MESH [OUT.png]
"""
import os
import sys

from paraview.simple import (ColorBy, CreateView, GetColorTransferFunction, GetDisplayProperties,
                             LoadPlugin, OpenDataFile, OutputPort, Render, ResetCamera,
                             SaveScreenshot, Show)

from meshskeleton import vtkSkeletonTubes  # the palette of the project's pictures

if len(sys.argv) not in (3, 4):
    sys.exit(__doc__)
if len(sys.argv) == 4 and sys.platform.startswith("linux") and not os.environ.get("DISPLAY"):
    # Debian's ParaView renders through GLX only: without a display it would abort in Render.
    print("SKIPPED: the screenshot needs an X display with this ParaView (run under xvfb-run)")
    sys.exit(125)
LoadPlugin(sys.argv[1], remote=False, ns=globals())

mesh = OpenDataFile(sys.argv[2])
skeleton = MeshSkeleton(Input=mesh)  # noqa: F821 (defined by LoadPlugin)
tubes = SkeletonTubes(Input=OutputPort(skeleton, 0), RadiusScale=0.25)  # noqa: F821
skeleton.UpdatePipeline()


def categorical(array_name, count):
    """One color per id 0..count-1 of `array_name`, as vtkSkeletonTubes.GetSegmentColor gives."""
    lut = GetColorTransferFunction(array_name)
    lut.InterpretValuesAsCategories = 1
    lut.Annotations = sum(([str(i), "core" if i == 0 else f"branch {i}"] for i in range(count)), [])
    colors = []
    for i in range(count):
        rgb = [0.0, 0.0, 0.0]
        vtkSkeletonTubes.GetSegmentColor(i, rgb)
        colors += rgb
    lut.IndexedColors = colors
    return lut


view = CreateView("RenderView")
view.ViewSize = [800, 640]
view.UseColorPaletteForBackground = 0
view.Background = [1, 1, 1]
view.OrientationAxesVisibility = 0
view.EnableRenderOnInteraction = 0
segments = int(skeleton.GetDataInformation().DataInformation.GetFieldDataInformation()
               .GetArrayInformation("NumberOfBranches").GetComponentRange(0)[1]) + 1

segmented = Show(OutputPort(skeleton, 1), view)
ColorBy(segmented, ("POINTS", "SegmentId"))
segmented.LookupTable = categorical("SegmentId", segments)
segmented.Opacity = 0.22

tube_display = Show(tubes, view)
ColorBy(tube_display, ("CELLS", "BranchId"))
tube_display.LookupTable = categorical("BranchId", segments)

features = Show(OutputPort(skeleton, 2), view)  # Point Gaussian spheres, by the plugin's hint
features.ColorArrayName = [None, ""]
bounds = mesh.GetDataInformation().GetBounds()
features.GaussianRadius = 0.012 * sum((bounds[2 * k + 1] - bounds[2 * k]) ** 2 for k in range(3)) ** 0.5
features.AmbientColor = features.DiffuseColor = [0.12, 0.12, 0.12]

view.CameraPosition = [0.3, -1.0, 0.35]  # the front, slightly above, as mesh-skeleton --png
view.CameraFocalPoint = [0, 0, 0]
view.CameraViewUp = [0, 0, 1]
ResetCamera(view)
view.GetActiveCamera().Zoom(1.4)
view.EnableRenderOnInteraction = 1
Render(view)
if len(sys.argv) == 4:
    SaveScreenshot(sys.argv[3], view, ImageResolution=[800, 640])
    print(f"wrote {sys.argv[3]}: {segments - 1} branches")
