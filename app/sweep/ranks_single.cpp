// SweepRanks without MPI (the build found no MPI): always one rank.
#include "app/sweep/ranks.hpp"

namespace vg::app {

SweepRanks::SweepRanks() = default;
SweepRanks::~SweepRanks() = default;

std::vector<std::string> SweepRanks::gather(const std::string& mine) const {
    return {mine};
}

bool SweepRanks::built_with_mpi() {
    return false;
}

}  // namespace vg::app
