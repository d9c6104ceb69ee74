#ifndef vtkTPTDIsosurface_h
#define vtkTPTDIsosurface_h
// "TPTD Isosurface": vtkImageData -> the triangle surface F = Iso of a point array by marching
// tetrahedra over the chosen decomposition, as `tptd isosurface`. Normals point towards larger F.
#include "TPTDFiltersModule.h"
#include "vtkPolyDataAlgorithm.h"

class TPTDFILTERS_EXPORT vtkTPTDIsosurface : public vtkPolyDataAlgorithm {
 public:
  static vtkTPTDIsosurface* New();
  vtkTypeMacro(vtkTPTDIsosurface, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  // 0 TPTD (default), 1 CTD, 2 STD, 3 6-fold, 4 5-fold.
  vtkSetClampMacro(Scheme, int, 0, 4);
  vtkGetMacro(Scheme, int);
  vtkSetMacro(Iso, double);
  vtkGetMacro(Iso, double);
  // Worker threads, 0 = all cores; the output does not depend on it.
  vtkSetClampMacro(Threads, int, 0, 4096);
  vtkGetMacro(Threads, int);

 protected:
  vtkTPTDIsosurface();
  ~vtkTPTDIsosurface() override = default;
  int FillInputPortInformation(int port, vtkInformation* info) override;
  int RequestData(vtkInformation* request, vtkInformationVector** inputVector,
                  vtkInformationVector* outputVector) override;

  int Scheme = 0;
  double Iso = 0;
  int Threads = 0;

 private:
  vtkTPTDIsosurface(const vtkTPTDIsosurface&) = delete;
  void operator=(const vtkTPTDIsosurface&) = delete;
};

#endif
