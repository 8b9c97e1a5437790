#!/usr/bin/env python3
"""Renders one field snapshot of the resolved fidelity (VTU written by the fluid service or
bench_resolved) headless, as in the paper's figs. 7-9: pressure in a vertical plane through a
coaxial unit's axis, with the Q-criterion contour (vortex cores) over it.

    render_snapshot.py SNAPSHOT.vtu OUT.png [--plane-z Z_L] [--length-m L]

Lengths in the file are in units of L (the vehicle's reference length); pressure in rho c^2.
VTK slices the cells, matplotlib draws (no display needed).
"""
import argparse

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt
import matplotlib.tri as mtri
import numpy as np
import vtk
from vtk.util.numpy_support import vtk_to_numpy


def slice_at(grid, origin, normal):
    points = vtk.vtkCellDataToPointData()
    points.SetInputData(grid)
    points.Update()
    plane = vtk.vtkPlane()
    plane.SetOrigin(*origin)
    plane.SetNormal(*normal)
    cutter = vtk.vtkCutter()
    cutter.SetCutFunction(plane)
    cutter.SetInputData(points.GetOutput())
    triangles = vtk.vtkTriangleFilter()
    triangles.SetInputConnection(cutter.GetOutputPort())
    triangles.Update()
    return triangles.GetOutput()


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("vtu")
    parser.add_argument("png")
    parser.add_argument("--plane-z", type=float, default=-1.3 / 4.0, help="z of the vertical x-y plane [L]")
    parser.add_argument("--length-m", type=float, default=4.0, help="reference length L [m]")
    args = parser.parse_args()

    reader = vtk.vtkXMLUnstructuredGridReader()
    reader.SetFileName(args.vtu)
    reader.Update()
    grid = reader.GetOutput()
    if grid.GetNumberOfCells() == 0:
        raise SystemExit(f"{args.vtu}: no cells")
    cut = slice_at(grid, (0.0, 0.0, args.plane_z), (0.0, 0.0, 1.0))
    xyz = vtk_to_numpy(cut.GetPoints().GetData()) * args.length_m
    polys = vtk_to_numpy(cut.GetPolys().GetData()).reshape(-1, 4)[:, 1:]
    pressure = vtk_to_numpy(cut.GetPointData().GetArray("pressure"))
    q = vtk_to_numpy(cut.GetPointData().GetArray("q_criterion"))
    tri = mtri.Triangulation(xyz[:, 0], xyz[:, 1], polys)

    gauge = (pressure - 1.0 / 1.4) / (1.0 / 1.4)  # (p - p_inf) / p_inf
    fig, ax = plt.subplots(figsize=(10, 6), dpi=120)
    limit = np.percentile(np.abs(gauge), 99.5)
    shade = ax.tripcolor(tri, gauge, shading="gouraud", cmap="coolwarm", vmin=-limit, vmax=limit)
    fig.colorbar(shade, ax=ax, label="(p - p_inf) / p_inf")
    q_level = np.percentile(q[q > 0], 98) if np.any(q > 0) else 1.0
    ax.tricontour(tri, q, levels=[q_level], colors="k", linewidths=0.6)
    ax.set_xlim(-3.0, 3.0)
    ax.set_ylim(-2.5, 2.0)
    ax.set_aspect("equal")
    ax.set_xlabel("x [m] (forward)")
    ax.set_ylabel("y [m] (up)")
    ax.set_title(f"pressure in the plane z = {args.plane_z * args.length_m:.2f} m, black: Q = {q_level:.3g} (vortex cores)")
    fig.tight_layout()
    fig.savefig(args.png)
    print(f"render_snapshot: wrote {args.png} ({cut.GetNumberOfPoints()} slice points)")


if __name__ == "__main__":
    main()
