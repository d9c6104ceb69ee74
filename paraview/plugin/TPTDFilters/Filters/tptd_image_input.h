#ifndef tptd_image_input_h
#define tptd_image_input_h
// What both filters share: the input image's scalars as a tptd::Volume, the scheme property.
#include "tptd/decomposition.h"
#include "tptd/volume.h"
#include "tptd/volume/volume_mesh.h"

class vtkAlgorithm;
class vtkDataArray;
class vtkImageData;

namespace tptd_paraview {
// The samples of the one-component point array `scalars` of `image` (x fastest in both), with
// the image's spacing and the position of its first point as the origin (the direction matrix
// is ignored, as tptd's .vti reader does). Throws std::invalid_argument with a message.
tptd::Volume VolumeFromImage(vtkImageData* image, vtkDataArray* scalars);

// The Scheme property: 0 tptd, 1 ctd, 2 std, 3 6fold, 4 5fold.
tptd::Scheme SchemeFromIndex(int scheme);

// The options of a run (scheme, threads: 0 = all cores) reporting progress to `algorithm`.
tptd::volume::VolumeOptions Options(vtkAlgorithm* algorithm, int scheme, int threads);
}  // namespace tptd_paraview

#endif
