#pragma once
// The process group a run belongs to: one process, or the ranks of an `mpirun` when tptd is built
// with -DTPTD_MPI=ON and started by mpirun (Open MPI's OMPI_COMM_WORLD_SIZE, or PMI_SIZE, in the
// environment). MPI is initialized on first use only then; every other run is one rank of one.
// What the volume commands need (reductions of counts and times, a barrier) and what prove and
// fuzz need (every rank's report gathered on rank 0, rank 0's exit status on every rank).
#include <cstdint>
#include <string>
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
  // Rank 0 gets every rank's string, in rank order; the other ranks get an empty vector.
  std::vector<std::string> gather(const std::string& mine) const;
  // Rank 0's value, on every rank.
  int broadcast(int value) const;

  ~ProcessGroup();
  ProcessGroup(const ProcessGroup&) = delete;
  ProcessGroup& operator=(const ProcessGroup&) = delete;

 private:
  ProcessGroup();
  int rank_ = 0, size_ = 1;
  [[maybe_unused]] bool mpi_ = false;  // MPI is in use (only read in TPTD_MPI builds)
};

// Whether this tptd was built with MPI (TPTD_MPI).
bool built_with_mpi();

}  // namespace tptd::cli
