#!/usr/bin/python3
"""Reads a kneewear .vtp with VTK's own XML PolyData reader (python3-vtk9)
and checks what tests/io/result_files_test.cc wrote: 16 triangles, 15
points, cell array damage_depth_mm = 0.01 * cell index."""
import sys

from vtkmodules.vtkIOXML import vtkXMLPolyDataReader

reader = vtkXMLPolyDataReader()
reader.SetFileName(sys.argv[1])
reader.Update()
poly = reader.GetOutput()
assert poly.GetNumberOfCells() == 16, poly.GetNumberOfCells()
assert poly.GetNumberOfPoints() == 15, poly.GetNumberOfPoints()
depth = poly.GetCellData().GetArray("damage_depth_mm")
assert depth is not None, "no damage_depth_mm array"
for i in range(16):
    assert abs(depth.GetValue(i) - 0.01 * i) < 1e-12, (i, depth.GetValue(i))
assert poly.GetCell(3).GetNumberOfPoints() == 3
print("vtp read back: 16 cells, 15 points, damage_depth_mm ok")
