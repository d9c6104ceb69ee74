#include "mpi_context.h"

#include <cstdlib>

#ifdef TPTD_HAVE_MPI
#include <mpi.h>
#endif

namespace tptd::cli {
namespace {

bool started_by_mpirun() {
  return std::getenv("OMPI_COMM_WORLD_SIZE") || std::getenv("PMI_SIZE") || std::getenv("PMIX_RANK");
}

}  // namespace

bool built_with_mpi() {
#ifdef TPTD_HAVE_MPI
  return true;
#else
  return false;
#endif
}

ProcessGroup& ProcessGroup::world() {
  static ProcessGroup group;
  return group;
}

ProcessGroup::ProcessGroup() {
#ifdef TPTD_HAVE_MPI
  if (!started_by_mpirun()) return;
  int initialized = 0;
  MPI_Initialized(&initialized);
  if (!initialized) MPI_Init(nullptr, nullptr);
  mpi_ = true;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank_);
  MPI_Comm_size(MPI_COMM_WORLD, &size_);
#else
  (void)started_by_mpirun;
#endif
}

ProcessGroup::~ProcessGroup() {
#ifdef TPTD_HAVE_MPI
  if (mpi_) MPI_Finalize();
#endif
}

void ProcessGroup::sum(std::vector<std::uint64_t>& values) const {
#ifdef TPTD_HAVE_MPI
  if (mpi_ && !values.empty())
    MPI_Allreduce(MPI_IN_PLACE, values.data(), int(values.size()), MPI_UINT64_T, MPI_SUM,
                  MPI_COMM_WORLD);
#else
  (void)values;
#endif
}

void ProcessGroup::max(std::vector<double>& values) const {
#ifdef TPTD_HAVE_MPI
  if (mpi_ && !values.empty())
    MPI_Allreduce(MPI_IN_PLACE, values.data(), int(values.size()), MPI_DOUBLE, MPI_MAX,
                  MPI_COMM_WORLD);
#else
  (void)values;
#endif
}

bool ProcessGroup::all(bool ok) const {
#ifdef TPTD_HAVE_MPI
  if (mpi_) {
    int mine = ok ? 1 : 0, every = 0;
    MPI_Allreduce(&mine, &every, 1, MPI_INT, MPI_LAND, MPI_COMM_WORLD);
    return every != 0;
  }
#endif
  return ok;
}

void ProcessGroup::barrier() const {
#ifdef TPTD_HAVE_MPI
  if (mpi_) MPI_Barrier(MPI_COMM_WORLD);
#endif
}

std::vector<std::string> ProcessGroup::gather(const std::string& mine) const {
#ifdef TPTD_HAVE_MPI
  if (mpi_) {
    const int length = int(mine.size());
    std::vector<int> lengths(rank_ == 0 ? size_t(size_) : 0), offsets(lengths.size());
    MPI_Gather(&length, 1, MPI_INT, lengths.data(), 1, MPI_INT, 0, MPI_COMM_WORLD);
    std::vector<char> all;
    if (rank_ == 0) {
      long total = 0;
      for (size_t r = 0; r < lengths.size(); ++r) {
        offsets[r] = int(total);
        total += lengths[r];
      }
      all.resize(size_t(total));
    }
    MPI_Gatherv(mine.data(), length, MPI_CHAR, all.data(), lengths.data(), offsets.data(), MPI_CHAR,
                0, MPI_COMM_WORLD);
    std::vector<std::string> out;
    for (size_t r = 0; r < lengths.size(); ++r)
      out.emplace_back(all.data() + offsets[r], size_t(lengths[r]));
    return out;
  }
#endif
  return {mine};
}

int ProcessGroup::broadcast(int value) const {
#ifdef TPTD_HAVE_MPI
  if (mpi_) MPI_Bcast(&value, 1, MPI_INT, 0, MPI_COMM_WORLD);
#endif
  return value;
}

}  // namespace tptd::cli
