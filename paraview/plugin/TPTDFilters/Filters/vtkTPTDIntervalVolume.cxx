#include "vtkTPTDIntervalVolume.h"

#include <cstring>
#include <exception>

#include "tptd_image_input.h"
#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkCellType.h"
#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkIdTypeArray.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkUnsignedCharArray.h"
#include "vtkUnstructuredGrid.h"

vtkStandardNewMacro(vtkTPTDIntervalVolume);

vtkTPTDIntervalVolume::vtkTPTDIntervalVolume() {
  // Default: the active point scalars.
  this->SetInputArrayToProcess(0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS,
                               vtkDataSetAttributes::SCALARS);
}

int vtkTPTDIntervalVolume::FillInputPortInformation(int, vtkInformation* info) {
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkImageData");
  return 1;
}

int vtkTPTDIntervalVolume::RequestData(vtkInformation*, vtkInformationVector** inputVector,
                                       vtkInformationVector* outputVector) {
  vtkImageData* input = vtkImageData::GetData(inputVector[0]);
  vtkUnstructuredGrid* output = vtkUnstructuredGrid::GetData(outputVector);
  vtkDataArray* scalars = this->GetInputArrayToProcess(0, inputVector);
  tptd::TetMesh mesh;
  try {
    const tptd::Volume volume = tptd_paraview::VolumeFromImage(input, scalars);
    mesh = tptd::volume::interval_volume(volume, this->Alpha, this->Beta,
                                         tptd_paraview::Options(this, this->Scheme,
                                                                this->Threads));
  } catch (const std::exception& e) {
    vtkErrorMacro(<< e.what());
    return 0;
  }
  const vtkIdType n = vtkIdType(mesh.points.size()), m = vtkIdType(mesh.tets.size());
  vtkNew<vtkDoubleArray> coordinates;
  coordinates->SetNumberOfComponents(3);
  coordinates->SetNumberOfTuples(n);
  if (n) std::memcpy(coordinates->GetPointer(0), mesh.points.data(), sizeof(double) * 3 * n);
  vtkNew<vtkPoints> points;
  points->SetData(coordinates);
  vtkNew<vtkIdTypeArray> offsets, connectivity;
  offsets->SetNumberOfTuples(m + 1);
  connectivity->SetNumberOfTuples(4 * m);
  for (vtkIdType c = 0; c <= m; ++c) offsets->SetValue(c, 4 * c);
  for (vtkIdType c = 0; c < m; ++c)
    for (int k = 0; k < 4; ++k) connectivity->SetValue(4 * c + k, mesh.tets[c][k]);
  vtkNew<vtkCellArray> cells;
  cells->SetData(offsets, connectivity);
  output->SetPoints(points);
  output->SetCells(VTK_TETRA, cells);

  vtkNew<vtkDoubleArray> values;
  values->SetName(scalars->GetName() ? scalars->GetName() : "value");
  values->SetNumberOfTuples(n);
  if (n) std::memcpy(values->GetPointer(0), mesh.point_values.data(), sizeof(double) * n);
  output->GetPointData()->SetScalars(values);
  vtkNew<vtkUnsignedCharArray> cases;
  cases->SetName("case");
  cases->SetNumberOfTuples(m);
  if (m) std::memcpy(cases->GetPointer(0), mesh.tet_case.data(), m);
  output->GetCellData()->AddArray(cases);
  return 1;
}

void vtkTPTDIntervalVolume::PrintSelf(ostream& os, vtkIndent indent) {
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Scheme: " << this->Scheme << "\n"
     << indent << "Alpha: " << this->Alpha << "\n"
     << indent << "Beta: " << this->Beta << "\n"
     << indent << "Threads: " << this->Threads << "\n";
}
