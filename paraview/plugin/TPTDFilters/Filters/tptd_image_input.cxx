#include "tptd_image_input.h"

#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "vtkAlgorithm.h"
#include "vtkDataArray.h"
#include "vtkImageData.h"

namespace tptd_paraview {

tptd::Volume VolumeFromImage(vtkImageData* image, vtkDataArray* scalars) {
  if (!image || !scalars) throw std::invalid_argument("no image data with point scalars");
  if (scalars->GetNumberOfComponents() != 1) {
    const char* name = scalars->GetName() ? scalars->GetName() : "";
    throw std::invalid_argument(std::string("array '") + name + "' has " +
                                std::to_string(scalars->GetNumberOfComponents()) +
                                " components, expected 1");
  }
  int extent[6];
  double spacing[3], origin[3];
  image->GetExtent(extent);
  image->GetSpacing(spacing);
  image->GetOrigin(origin);
  tptd::Volume v;
  for (int a = 0; a < 3; ++a) {
    const int n = extent[2 * a + 1] - extent[2 * a] + 1;
    v.dims[a] = n > 0 ? std::size_t(n) : 0;
    v.spacing[a] = spacing[a];
    v.origin[a] = origin[a] + extent[2 * a] * spacing[a];  // the first point's position
  }
  const vtkIdType count = scalars->GetNumberOfTuples();
  if (std::size_t(count) != v.dims[0] * v.dims[1] * v.dims[2])
    throw std::invalid_argument("the scalars are not point data of the whole image");
  // VTK's point order is x fastest, as tptd's.
  std::vector<double> values(static_cast<std::size_t>(count));
  for (vtkIdType i = 0; i < count; ++i) values[std::size_t(i)] = scalars->GetComponent(i, 0);
  v.values = std::move(values);
  tptd::volume::check_volume(v);
  return v;
}

tptd::Scheme SchemeFromIndex(int scheme) {
  switch (scheme) {
    case 1:
      return tptd::Scheme::ctd;
    case 2:
      return tptd::Scheme::std_single;
    case 3:
      return tptd::Scheme::six_fold;
    case 4:
      return tptd::Scheme::five_fold;
    default:
      return tptd::Scheme::tptd;
  }
}

tptd::volume::VolumeOptions Options(vtkAlgorithm* algorithm, int scheme, int threads) {
  tptd::volume::VolumeOptions o;
  o.scheme = SchemeFromIndex(scheme);
  o.threads = unsigned(threads < 0 ? 0 : threads);
  o.progress = [algorithm](double fraction) { algorithm->UpdateProgress(fraction); };
  return o;
}

}  // namespace tptd_paraview
