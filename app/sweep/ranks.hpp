#pragma once
// The processes of a sweep: one (threads only), or the ranks of an MPI job (`mpirun -n K vibrogas
// sweep ...`, when the program is built with MPI: the CMake feature VIBROGAS_MPI, on when
// find_package(MPI) finds it). Rank r runs the runs whose index i has i % K == r (static and
// deterministic; the seeds do not depend on it), each writing its own folders on the shared
// filesystem; rank 0 gathers the outcomes and writes the merged replicas and sweep.csv. MPI is
// started only when the process was launched by mpirun (its environment says so), so a plain
// `vibrogas sweep` never touches MPI. Only the sweep's main thread calls MPI (MPI_THREAD_FUNNELED).

#include <string>
#include <vector>

namespace vg::app {

class SweepRanks {
  public:
    SweepRanks();   // MPI_Init_thread under mpirun (built with MPI), else one rank
    ~SweepRanks();  // MPI_Finalize
    SweepRanks(const SweepRanks&) = delete;
    SweepRanks& operator=(const SweepRanks&) = delete;

    int rank() const { return rank_; }
    int size() const { return size_; }
    bool mpi() const { return mpi_; }

    // On rank 0: every rank's text, by rank (its own included); elsewhere empty. Collective.
    std::vector<std::string> gather(const std::string& mine) const;

    static bool built_with_mpi();

  private:
    int rank_ = 0, size_ = 1;
    bool mpi_ = false;
};

}  // namespace vg::app
