#include "vtkTPTDIntervalVolume.h"

#include <cstring>
#include <exception>

#include "tptd_image_input.h"
#include "tptd_mesh_output.h"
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
                                         tptd_paraview::Options(this, this->Scheme, this->Threads));
  } catch (const std::exception& e) {
    vtkErrorMacro(<< e.what());
    return 0;
  }
  const vtkIdType m = vtkIdType(mesh.tets.size());
  output->SetPoints(tptd_paraview::PointsFromMesh(mesh.points));
  output->SetCells(VTK_TETRA, tptd_paraview::CellsFromMesh(mesh.tets));
  output->GetPointData()->SetScalars(
      tptd_paraview::PointValues(mesh.point_values, scalars->GetName()));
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
