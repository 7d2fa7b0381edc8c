# The O-grid near the sphere: the cells cut by the plane z = 0, with their edges (pvbatch).
#   xvfb-run -a pvbatch plotMesh.py [RUN=run] [OUT=mesh.png]
import os
import sys

from paraview.simple import (CreateView, Delete, OpenFOAMReader, Render, SaveScreenshot,
                             Show, Slice)

run = sys.argv[1] if len(sys.argv) > 1 else "run"
out = sys.argv[2] if len(sys.argv) > 2 else "mesh.png"
foam = os.path.join(run, "mesh", "case.foam")
open(foam, "a").close()
reader = OpenFOAMReader(FileName=foam)
reader.MeshRegions = ["internalMesh"]
cut = Slice(Input=reader)
cut.SliceType.Origin = [0, 0, 0]
cut.SliceType.Normal = [0, 0, 1]
cut.Crinkleslice = 1
view = CreateView("RenderView")
view.ViewSize = [1200, 700]
view.UseColorPaletteForBackground = 0
view.Background = [1, 1, 1]
view.OrientationAxesVisibility = 0
shown = Show(cut, view)
shown.SetRepresentationType("Surface With Edges")
shown.ColorArrayName = ["POINTS", ""]
shown.AmbientColor = shown.DiffuseColor = [0.85, 0.88, 0.95]
shown.EdgeColor = [0.1, 0.1, 0.3]
Render(view)   # the first render places the camera on the whole slice: then move it
view.CameraPosition = [0.9, 0, 12]
view.CameraFocalPoint = [0.9, 0, 0]
view.CameraViewUp = [0, 1, 0]
view.CameraParallelProjection = 1
view.CameraParallelScale = 1.4
Render(view)
SaveScreenshot(out, view, ImageResolution=[1200, 700])
Delete(cut)
os.remove(foam)
print("plotMesh: " + out)
