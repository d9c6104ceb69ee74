#include "vtkTPTDIsosurface.h"

#include <cstring>
#include <exception>

#include "tptd_image_input.h"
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
  const vtkIdType n = vtkIdType(mesh.points.size()), m = vtkIdType(mesh.triangles.size());
  vtkNew<vtkDoubleArray> coordinates;
  coordinates->SetNumberOfComponents(3);
  coordinates->SetNumberOfTuples(n);
  if (n) std::memcpy(coordinates->GetPointer(0), mesh.points.data(), sizeof(double) * 3 * n);
  vtkNew<vtkPoints> points;
  points->SetData(coordinates);
  vtkNew<vtkIdTypeArray> offsets, connectivity;
  offsets->SetNumberOfTuples(m + 1);
  connectivity->SetNumberOfTuples(3 * m);
  for (vtkIdType c = 0; c <= m; ++c) offsets->SetValue(c, 3 * c);
  for (vtkIdType c = 0; c < m; ++c)
    for (int k = 0; k < 3; ++k) connectivity->SetValue(3 * c + k, mesh.triangles[c][k]);
  vtkNew<vtkCellArray> triangles;
  triangles->SetData(offsets, connectivity);
  output->SetPoints(points);
  output->SetPolys(triangles);

  vtkNew<vtkDoubleArray> values;
  values->SetName(scalars->GetName() ? scalars->GetName() : "value");
  values->SetNumberOfTuples(n);
  if (n) std::memcpy(values->GetPointer(0), mesh.point_values.data(), sizeof(double) * n);
  output->GetPointData()->SetScalars(values);
  return 1;
}

void vtkTPTDIsosurface::PrintSelf(ostream& os, vtkIndent indent) {
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Scheme: " << this->Scheme << "\n"
     << indent << "Iso: " << this->Iso << "\n"
     << indent << "Threads: " << this->Threads << "\n";
}
