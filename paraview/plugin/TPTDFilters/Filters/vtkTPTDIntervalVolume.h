#ifndef vtkTPTDIntervalVolume_h
#define vtkTPTDIntervalVolume_h
// "TPTD Interval Volume": vtkImageData -> the tetrahedral mesh of {Alpha <= F <= Beta} of the
// trilinear field of a point array, as `tptd intervol` (the same points and tets, in the same
// order). Point data: the field (named as the input array); cell data "case".
#include "TPTDFiltersModule.h"
#include "vtkUnstructuredGridAlgorithm.h"

class TPTDFILTERS_EXPORT vtkTPTDIntervalVolume : public vtkUnstructuredGridAlgorithm {
 public:
  static vtkTPTDIntervalVolume* New();
  vtkTypeMacro(vtkTPTDIntervalVolume, vtkUnstructuredGridAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  // 0 TPTD (default), 1 CTD, 2 STD, 3 6-fold, 4 5-fold.
  vtkSetClampMacro(Scheme, int, 0, 4);
  vtkGetMacro(Scheme, int);
  vtkSetMacro(Alpha, double);
  vtkGetMacro(Alpha, double);
  vtkSetMacro(Beta, double);
  vtkGetMacro(Beta, double);
  // Worker threads, 0 = all cores; the output does not depend on it.
  vtkSetClampMacro(Threads, int, 0, 4096);
  vtkGetMacro(Threads, int);

 protected:
  vtkTPTDIntervalVolume();
  ~vtkTPTDIntervalVolume() override = default;
  int FillInputPortInformation(int port, vtkInformation* info) override;
  int RequestData(vtkInformation* request, vtkInformationVector** inputVector,
                  vtkInformationVector* outputVector) override;

  int Scheme = 0;
  double Alpha = 0;
  double Beta = 1;
  int Threads = 0;

 private:
  vtkTPTDIntervalVolume(const vtkTPTDIntervalVolume&) = delete;
  void operator=(const vtkTPTDIntervalVolume&) = delete;
};

#endif
