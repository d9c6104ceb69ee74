"""The picture of docs/paraview.md, rendered offscreen by ParaView with the TPTDFilters plugin:

    xvfb-run -a pvpython paraview/make_screenshot.py [PLUGIN.so] [OUT.png]

(defaults: the plugin in build/ and docs/paraview/tptd_filters.png). Left: "TPTD Interval
Volume" 120 <= RTData <= 160 of ParaView's Wavelet source, its front half cut away whole tets
at a time (Clip, crinkle) to show the tetrahedra; right: "TPTD Isosurface" RTData = 150.
"""
import os
import sys

from paraview import simple as pv

HERE = os.path.dirname(os.path.abspath(__file__))
PLUGIN = os.path.join(HERE, "..", "build", "paraview", "plugin", "lib", "paraview-5.11",
                      "plugins", "TPTDFilters", "TPTDFilters.so")
OUT = os.path.join(HERE, "..", "docs", "paraview", "tptd_filters.png")


def main():
    plugin = sys.argv[1] if len(sys.argv) > 1 else PLUGIN
    out = sys.argv[2] if len(sys.argv) > 2 else OUT
    pv.LoadPlugin(plugin, remote=False, ns=globals())
    wavelet = pv.Wavelet()
    volume = TPTDIntervalVolume(Input=wavelet, Scalars=["POINTS", "RTData"])  # noqa: F821
    volume.Alpha, volume.Beta = 120.0, 160.0
    half = pv.Clip(Input=volume, ClipType="Plane", Crinkleclip=1)
    half.ClipType.Origin, half.ClipType.Normal = [0, 0, 0], [0, -1, 0]
    surface = TPTDIsosurface(Input=wavelet, Scalars=["POINTS", "RTData"])  # noqa: F821
    surface.Isovalue = 150.0
    beside = pv.Transform(Input=surface)
    beside.Transform.Translate = [26, 0, 0]

    view = pv.CreateView("RenderView")
    view.ViewSize = [1200, 560]
    view.OrientationAxesVisibility = 0
    view.UseColorPaletteForBackground = 0
    view.Background = [1, 1, 1]
    lut = pv.GetColorTransferFunction("RTData")
    lut.ApplyPreset("Viridis (matplotlib)", True)
    lut.RescaleTransferFunction(120.0, 160.0)
    shown = pv.Show(half, view)
    shown.SetRepresentationType("Surface With Edges")
    shown.EdgeColor = [0.15, 0.15, 0.15]
    pv.ColorBy(shown, ("POINTS", "RTData"))
    iso = pv.Show(beside, view)
    iso.SetRepresentationType("Surface With Edges")
    iso.EdgeColor = [0.3, 0.3, 0.3]
    iso.AmbientColor = iso.DiffuseColor = [0.85, 0.55, 0.35]
    pv.ColorBy(iso, None)
    bar = pv.GetScalarBar(lut, view)
    bar.Title, bar.ComponentTitle = "RTData", ""
    bar.TitleColor = bar.LabelColor = [0, 0, 0]
    shown.SetScalarBarVisibility(view, True)
    pv.Render(view)  # the first render resets the camera; place it after
    view.CameraPosition = [13, -100, 30]
    view.CameraFocalPoint = [13, 0, 0]
    view.CameraViewUp = [0, 0, 1]
    view.CameraParallelProjection = 1
    view.CameraParallelScale = 15.5
    pv.Render(view)
    pv.SaveScreenshot(out, view, ImageResolution=[1200, 560])
    print("wrote", out)


if __name__ == "__main__":
    main()
