#include "vtkTPTDIsosurface.h"

#include <cstring>
#include <exception>

#include "tptd_image_input.h"
#include "tptd_mesh_output.h"
#include "vtkCellArray.h"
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
#include "vtkPolyData.h"

vtkStandardNewMacro(vtkTPTDIsosurface);

vtkTPTDIsosurface::vtkTPTDIsosurface() {
  this->SetInputArrayToProcess(0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS,
                               vtkDataSetAttributes::SCALARS);
}

int vtkTPTDIsosurface::FillInputPortInformation(int, vtkInformation* info) {
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkImageData");
  return 1;
}

int vtkTPTDIsosurface::RequestData(vtkInformation*, vtkInformationVector** inputVector,
                                   vtkInformationVector* outputVector) {
  vtkImageData* input = vtkImageData::GetData(inputVector[0]);
  vtkPolyData* output = vtkPolyData::GetData(outputVector);
  vtkDataArray* scalars = this->GetInputArrayToProcess(0, inputVector);
  tptd::TriMesh mesh;
  try {
    const tptd::Volume volume = tptd_paraview::VolumeFromImage(input, scalars);
    mesh = tptd::volume::isosurface(volume, this->Iso,
                                    tptd_paraview::Options(this, this->Scheme, this->Threads));
  } catch (const std::exception& e) {
    vtkErrorMacro(<< e.what());
    return 0;
  }
  output->SetPoints(tptd_paraview::PointsFromMesh(mesh.points));
  output->SetPolys(tptd_paraview::CellsFromMesh(mesh.triangles));
  output->GetPointData()->SetScalars(
      tptd_paraview::PointValues(mesh.point_values, scalars->GetName()));
  return 1;
}

void vtkTPTDIsosurface::PrintSelf(ostream& os, vtkIndent indent) {
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Scheme: " << this->Scheme << "\n"
     << indent << "Iso: " << this->Iso << "\n"
     << indent << "Threads: " << this->Threads << "\n";
}
