#include "tptd_mesh_output.h"

#include <cstring>

#include "vtkCellArray.h"
#include "vtkDoubleArray.h"
#include "vtkIdTypeArray.h"
#include "vtkNew.h"
#include "vtkPoints.h"

namespace tptd_paraview {
namespace {

template <std::size_t K>
vtkSmartPointer<vtkCellArray> Cells(const std::vector<std::array<std::uint32_t, K>>& cells) {
  const vtkIdType m = vtkIdType(cells.size());
  vtkNew<vtkIdTypeArray> offsets, connectivity;
  offsets->SetNumberOfTuples(m + 1);
  connectivity->SetNumberOfTuples(vtkIdType(K) * m);
  for (vtkIdType c = 0; c <= m; ++c) offsets->SetValue(c, vtkIdType(K) * c);
  for (vtkIdType c = 0; c < m; ++c)
    for (std::size_t k = 0; k < K; ++k) connectivity->SetValue(vtkIdType(K) * c + k, cells[c][k]);
  auto out = vtkSmartPointer<vtkCellArray>::New();
  out->SetData(offsets, connectivity);
  return out;
}

}  // namespace

vtkSmartPointer<vtkPoints> PointsFromMesh(const std::vector<tptd::Point3>& points) {
  const vtkIdType n = vtkIdType(points.size());
  vtkNew<vtkDoubleArray> coordinates;
  coordinates->SetNumberOfComponents(3);
  coordinates->SetNumberOfTuples(n);
  if (n) std::memcpy(coordinates->GetPointer(0), points.data(), sizeof(double) * 3 * n);
  auto out = vtkSmartPointer<vtkPoints>::New();
  out->SetData(coordinates);
  return out;
}

vtkSmartPointer<vtkCellArray> CellsFromMesh(
    const std::vector<std::array<std::uint32_t, 3>>& cells) {
  return Cells(cells);
}

vtkSmartPointer<vtkCellArray> CellsFromMesh(
    const std::vector<std::array<std::uint32_t, 4>>& cells) {
  return Cells(cells);
}

vtkSmartPointer<vtkDoubleArray> PointValues(const std::vector<double>& values, const char* name) {
  const vtkIdType n = vtkIdType(values.size());
  auto out = vtkSmartPointer<vtkDoubleArray>::New();
  out->SetName(name ? name : "value");
  out->SetNumberOfTuples(n);
  if (n) std::memcpy(out->GetPointer(0), values.data(), sizeof(double) * n);
  return out;
}

}  // namespace tptd_paraview
