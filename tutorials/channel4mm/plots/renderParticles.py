# SPDX-License-Identifier: GPL-3.0-or-later
# Render the last particle snapshot coloured by speed over the fluid
# velocity, to a PNG. Headless: xvfb-run -a pvbatch renderParticles.py [png]
import sys
from paraview.simple import *

png = sys.argv[1] if len(sys.argv) > 1 else "particles.png"
fluid = OpenDataFile("VTK/channel4mm.vtm.series")
sand = OpenDataFile("VTK/particles/particles.vtp.series")
scene = GetAnimationScene()
scene.UpdateAnimationUsingDataTimeSteps()
scene.AnimationTime = sand.TimestepValues[-1]

view = CreateView("RenderView")
view.ViewSize = [1600, 400]
view.OrientationAxesVisibility = 0
view.UseColorPaletteForBackground = 0
view.Background = [1, 1, 1]

# the fluid on its back plane, behind the grains on the mid-plane
back = Slice(Input=fluid)
back.SliceType.Origin = [0, 0, 1e-6]
back.SliceType.Normal = [0, 0, 1]
fluidShow = Show(back, view)
ColorBy(fluidShow, ("CELLS", "U", "Magnitude"))
fluidShow.LookupTable = GetColorTransferFunction("U")
fluidShow.LookupTable.ApplyPreset("Blues", True)

glyphs = Glyph(Input=sand, GlyphType="Sphere")
glyphs.ScaleArray = ["POINTS", "radius"]
glyphs.ScaleFactor = 2.0
glyphs.GlyphMode = "All Points"
sandShow = Show(glyphs, view)
ColorBy(sandShow, ("POINTS", "velocity", "Magnitude"))
sandShow.LookupTable = GetColorTransferFunction("velocity")
sandShow.LookupTable.ApplyPreset("Inferno (matplotlib)", True)
sandShow.SetScalarBarVisibility(view, True)

Render(view)
# the first 2 cm of the channel, where the grains can be told apart
view.CameraPosition = [0.011, 0.002, 0.05]
view.CameraFocalPoint = [0.011, 0.002, 0.0003]
view.CameraViewUp = [0, 1, 0]
view.CameraParallelProjection = 1
view.CameraParallelScale = 0.0028
Render(view)
SaveScreenshot(png, view, ImageResolution=[1600, 400])
print("wrote", png)
