#!/usr/bin/python3
"""Reads a .vtu with VTK's own XML reader and prints what it found, for tests/io/export_test.cpp:
   points N / cells M / cell TYPE i0 i1 i2 (one per cell) / point x y z (one per point) /
   array NAME COMPONENTS TYPE followed by one line of COMPONENTS values per point.
Numbers are printed with repr (round-trip precision). Exit status 3 when VTK is not installed."""
import sys

try:
    import vtk
except ImportError:
    sys.exit(3)

reader = vtk.vtkXMLUnstructuredGridReader()
reader.SetFileName(sys.argv[1])
reader.Update()
if reader.GetErrorCode() != 0:
    sys.exit(4)
grid = reader.GetOutput()
out = sys.stdout
out.write(f"points {grid.GetNumberOfPoints()}\ncells {grid.GetNumberOfCells()}\n")
for c in range(grid.GetNumberOfCells()):
    ids = grid.GetCell(c).GetPointIds()
    out.write(f"cell {grid.GetCellType(c)} " + " ".join(str(ids.GetId(k)) for k in range(ids.GetNumberOfIds())) + "\n")
points = grid.GetPoints()
for p in range(grid.GetNumberOfPoints()):
    out.write("point " + " ".join(repr(x) for x in points.GetPoint(p)) + "\n")
data = grid.GetPointData()
for i in range(data.GetNumberOfArrays()):
    a = data.GetArray(i)
    n = a.GetNumberOfComponents()
    out.write(f"array {a.GetName()} {n} {a.GetDataTypeAsString()}\n")
    for p in range(a.GetNumberOfTuples()):
        out.write(" ".join(repr(a.GetComponent(p, k)) for k in range(n)) + "\n")
normals = data.GetNormals()
out.write(f"normals {normals.GetName() if normals else ''}\n")
