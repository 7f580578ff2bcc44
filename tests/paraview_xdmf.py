"""Run by pvbatch (ParaView's Python): opens a drumseg XDMF sidecar with
ParaView's own XDMF Reader, writes what it read to a JSON file (time steps,
number of points, the last frame's points and point arrays) and, given
OUT.png, renders the last frame coloured by species (needs a display: run
under xvfb-run where there is none).

    pvbatch tests/paraview_xdmf.py RUN.xdmf OUT.json [OUT.png]
"""
import json
import sys

from paraview import servermanager
from paraview.simple import (ColorBy, GetActiveViewOrCreate, GetColorTransferFunction, GetScalarBar, Render,
                             ResetCamera, SaveScreenshot, Show, XDMFReader)
from vtkmodules.numpy_interface import dataset_adapter as dsa


def main(xdmf, out_json, out_png=None):
    reader = XDMFReader(FileNames=[xdmf])
    reader.UpdatePipelineInformation()
    times = list(reader.TimestepValues)
    reader.UpdatePipeline(times[-1])
    data = dsa.WrapDataObject(servermanager.Fetch(reader))
    arrays = {name: data.PointData[name].tolist() for name in data.PointData.keys()}
    json.dump({"reader": "XDMFReader", "times": times, "points": data.GetNumberOfPoints(),
               "positions": data.Points.tolist(), "arrays": arrays}, open(out_json, "w"))
    if out_png:
        render(reader, times[-1], out_png)


def render(reader, time, out_png):

    view = GetActiveViewOrCreate("RenderView")
    view.ViewSize = [800, 800]
    view.ViewTime = time
    view.OrientationAxesVisibility = 0
    view.UseColorPaletteForBackground = 0
    view.Background = [1, 1, 1]
    display = Show(reader, view)
    display.SetRepresentationType("Point Gaussian")
    display.ScaleByArray = 1
    display.SetScaleArray = ["POINTS", "radius"]
    display.ScaleTransferFunction.Points = [0.0, 0.0, 0.5, 0.0, 1.0, 1.0, 0.5, 0.0]
    display.GaussianRadius = 1.0
    ColorBy(display, ("POINTS", "species"))
    lut = GetColorTransferFunction("species")
    lut.RGBPoints = [0.0, 0.2, 0.4, 0.9, 1.0, 0.85, 0.15, 0.1]  # light (glass) blue, heavy (steel) red
    display.SetScalarBarVisibility(view, True)
    bar = GetScalarBar(lut, view)
    bar.Title = "species (0 light, 1 heavy)"
    bar.ComponentTitle = ""
    bar.TitleColor = bar.LabelColor = [0.0, 0.0, 0.0]
    # Look along the drum axis (y): x to the right, z up.
    view.CameraPosition = [0.0, -1.0, 0.05]
    view.CameraFocalPoint = [0.0, 0.01, 0.05]
    view.CameraViewUp = [0.0, 0.0, 1.0]
    ResetCamera(view)
    Render(view)
    SaveScreenshot(out_png, view, ImageResolution=[800, 800])


if __name__ == "__main__":
    main(*sys.argv[1:])
