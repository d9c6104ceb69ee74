#ifndef tptd_mesh_output_h
#define tptd_mesh_output_h
// What both filters share on the output side: tptd's mesh arrays as VTK arrays (copied).
#include <array>
#include <cstdint>
#include <vector>

#include "tptd/geometry.h"
#include "vtkSmartPointer.h"

class vtkCellArray;
class vtkDoubleArray;
class vtkPoints;

namespace tptd_paraview {
// points: #V x 3 -> vtkPoints of doubles.
vtkSmartPointer<vtkPoints> PointsFromMesh(const std::vector<tptd::Point3>& points);

// cells: #C x K vertex ids (K = 3 triangles, 4 tets) -> a vtkCellArray of #C cells.
vtkSmartPointer<vtkCellArray> CellsFromMesh(const std::vector<std::array<std::uint32_t, 3>>& cells);
vtkSmartPointer<vtkCellArray> CellsFromMesh(const std::vector<std::array<std::uint32_t, 4>>& cells);

// values: #V -> a vtkDoubleArray named `name` ("value" when null).
vtkSmartPointer<vtkDoubleArray> PointValues(const std::vector<double>& values, const char* name);
}  // namespace tptd_paraview

#endif
