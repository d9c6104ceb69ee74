#pragma once
// The process group a run belongs to: one process, or the ranks of an `mpirun` when tptd is built
// with -DTPTD_MPI=ON and started by mpirun (Open MPI's OMPI_COMM_WORLD_SIZE, or PMI_SIZE, in the
// environment). MPI is initialized on first use only then; every other run is one rank of one.
// Only what the volume commands need: reductions of counts and times and a barrier.
#include <cstdint>
#include <vector>

namespace tptd::cli {

class ProcessGroup {
 public:
  static ProcessGroup& world();  // initializes MPI when started by mpirun (TPTD_MPI builds)

  int rank() const { return rank_; }
  int size() const { return size_; }
  bool distributed() const { return size_ > 1; }

  // In place over all ranks: elementwise sums, maxima; true on every rank when all said true.
  void sum(std::vector<std::uint64_t>& values) const;
  void max(std::vector<double>& values) const;
  bool all(bool ok) const;
  void barrier() const;

  ~ProcessGroup();
  ProcessGroup(const ProcessGroup&) = delete;
  ProcessGroup& operator=(const ProcessGroup&) = delete;

 private:
  ProcessGroup();
  int rank_ = 0, size_ = 1;
  bool mpi_ = false;
};

// Whether this tptd was built with MPI (TPTD_MPI).
bool built_with_mpi();

}  // namespace tptd::cli
