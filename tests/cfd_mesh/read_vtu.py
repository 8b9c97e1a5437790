"""Reads a .vtu with VTK (a second implementation of the format) and prints what the C++ test
checks: cell count, the values of the named cell-data arrays, and the total measure (volume of a
volume grid, area of a surface grid) computed by VTK's own cell-size filter.

usage: read_vtu.py FILE.vtu ARRAY_NAME...   |   read_vtu.py --pvd FILE.pvd
"""
import sys
import xml.etree.ElementTree as ElementTree


def read_pvd(path):
    datasets = ElementTree.parse(path).getroot().find("Collection").findall("DataSet")
    print("datasets", len(datasets))
    print("times", " ".join(d.get("timestep") for d in datasets))
    print("files", " ".join(d.get("file") for d in datasets))


def array_values(array):
    components = array.GetNumberOfComponents()
    return [array.GetComponent(i, k) for i in range(array.GetNumberOfTuples()) for k in range(components)]


def read_vtu(path, array_names):
    import vtk

    reader = vtk.vtkXMLUnstructuredGridReader()
    reader.SetFileName(path)
    reader.Update()
    grid = reader.GetOutput()
    sizes = vtk.vtkCellSizeFilter()
    sizes.SetInputData(grid)
    sizes.Update()
    cell_data = sizes.GetOutput().GetCellData()
    volume = sum(array_values(cell_data.GetArray("Volume")))
    area = sum(array_values(cell_data.GetArray("Area")))
    print("cells", grid.GetNumberOfCells())
    print("volume %.17g" % volume)
    print("area %.17g" % area)
    for array_name in array_names:
        values = array_values(grid.GetCellData().GetArray(array_name))
        print("values:" + array_name, " ".join("%.17g" % v for v in values))


if __name__ == "__main__":
    if sys.argv[1] == "--pvd":
        read_pvd(sys.argv[2])
    else:
        read_vtu(sys.argv[1], sys.argv[2:])
