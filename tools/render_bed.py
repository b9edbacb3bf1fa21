#!/usr/bin/env python3
"""Render the final sand bed of a coupled run to PNG with VTK (offscreen): the grains of the last
particle output as spheres coloured by zone (resting bed, rolling, suspended) inside a
translucent surface of the fracture, seen from the side of the primary fracture and above.
Debian's VTK renders through X: on a machine without a display run it under `xvfb-run -a`.
Usage: render_bed.py RUN_DIR [OUT.png]   (reads RUN_DIR/run.pvd and RUN_DIR/geometry.vti)"""
import os
import re
import sys

import vtk


def last_part(pvd, part):
    files = re.findall(r'part="%d" file="([^"]+)"' % part, open(pvd).read())
    return files[-1] if files else None


def main():
    if len(sys.argv) < 2:
        sys.exit(__doc__)
    run = sys.argv[1].rstrip("/")
    out = sys.argv[2] if len(sys.argv) > 2 else run + "/bed.png"
    vtp = last_part(run + "/run.pvd", 1)
    if vtp is None:
        sys.exit(run + "/run.pvd has no particle output")
    ren = vtk.vtkRenderer()
    ren.SetBackground(1, 1, 1)

    geo = run + "/geometry.vti"
    if os.path.exists(geo):
        img = vtk.vtkXMLImageDataReader()
        img.SetFileName(geo)
        img.Update()
        data = img.GetOutput()
        data.GetCellData().SetActiveScalars(data.GetCellData().GetArrayName(0))
        # Fluid voxels (label 1) as a surface: threshold the cells, take the outer surface.
        th = vtk.vtkThreshold()
        th.SetInputData(data)
        th.SetInputArrayToProcess(0, 0, 0, vtk.vtkDataObject.FIELD_ASSOCIATION_CELLS,
                                  data.GetCellData().GetArrayName(0))
        th.SetLowerThreshold(0.5)
        th.SetUpperThreshold(1.5)
        surf = vtk.vtkDataSetSurfaceFilter()
        surf.SetInputConnection(th.GetOutputPort())
        m = vtk.vtkPolyDataMapper()
        m.SetInputConnection(surf.GetOutputPort())
        m.ScalarVisibilityOff()
        a = vtk.vtkActor()
        a.SetMapper(m)
        a.GetProperty().SetColor(0.6, 0.75, 0.9)
        a.GetProperty().SetOpacity(0.18)
        ren.AddActor(a)

    r = vtk.vtkXMLPolyDataReader()
    r.SetFileName(os.path.join(run, vtp))
    r.Update()
    poly = r.GetOutput()
    n = poly.GetNumberOfPoints()
    poly.GetPointData().SetActiveScalars("radius")
    sphere = vtk.vtkSphereSource()
    sphere.SetThetaResolution(10)
    sphere.SetPhiResolution(8)
    sphere.SetRadius(1.0)
    glyph = vtk.vtkGlyph3D()
    glyph.SetInputData(poly)
    glyph.SetSourceConnection(sphere.GetOutputPort())
    glyph.SetScaleModeToScaleByScalar()
    glyph.SetScaleFactor(1.0)
    glyph.SetColorModeToColorByScalar()
    glyph.Update()
    # Colour by zone: 0 resting bed (sand), 1 rolling (orange), 2 suspended (blue).
    zone = poly.GetPointData().GetArray("zone")
    lut = vtk.vtkLookupTable()
    lut.SetNumberOfTableValues(3)
    lut.SetTableValue(0, 0.80, 0.68, 0.40, 1)
    lut.SetTableValue(1, 0.95, 0.45, 0.10, 1)
    lut.SetTableValue(2, 0.15, 0.35, 0.85, 1)
    lut.SetTableRange(0, 2)
    lut.Build()
    gm = vtk.vtkPolyDataMapper()
    gm.SetInputConnection(glyph.GetOutputPort())
    gm.SetLookupTable(lut)
    gm.SetScalarRange(0, 2)
    gm.SetScalarModeToUsePointFieldData()
    gm.SelectColorArray("zone")
    ga = vtk.vtkActor()
    ga.SetMapper(gm)
    ren.AddActor(ga)

    txt = vtk.vtkTextActor()
    txt.SetInput("%s: %d parcels (sand = resting bed, orange = rolling, blue = suspended)" % (vtp, n))
    txt.GetTextProperty().SetColor(0, 0, 0)
    txt.GetTextProperty().SetFontSize(16)
    txt.SetPosition(10, 10)
    ren.AddActor2D(txt)

    win = vtk.vtkRenderWindow()
    win.SetOffScreenRendering(1)
    win.AddRenderer(ren)
    win.SetSize(1400, 800)
    ren.ResetCamera()
    cam = ren.GetActiveCamera()
    # Looking at the primary fracture's side (from -y), from above and from the inlet side, z up.
    b = ren.ComputeVisiblePropBounds()
    c = [(b[0] + b[1]) / 2, (b[2] + b[3]) / 2, (b[4] + b[5]) / 2]
    size = max(b[1] - b[0], b[3] - b[2], b[5] - b[4])
    cam.SetFocalPoint(*c)
    cam.SetPosition(c[0] - 0.9 * size, c[1] - 1.3 * size, c[2] + 0.9 * size)
    cam.SetViewUp(0, 0, 1)
    ren.ResetCamera()
    cam.Zoom(1.6)
    ren.ResetCameraClippingRange()
    win.Render()
    w2i = vtk.vtkWindowToImageFilter()
    w2i.SetInput(win)
    w2i.Update()
    png = vtk.vtkPNGWriter()
    png.SetFileName(out)
    png.SetInputConnection(w2i.GetOutputPort())
    png.Write()
    print(out)


if __name__ == "__main__":
    main()
