#pragma once
// `vibrogas compare`: two or more run folders (do their measurements agree within their noise?),
// two PNG images (the same picture?) or two trajectories (the same state at frame K?).
// Exit status 0: they agree / match; 1: they differ; 2: bad input.

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace vg::app {

struct CompareOptions {
    std::vector<std::string> inputs;  // run folders, two .png files or two trajectories (.h5)
    std::string out = "out/compare";
    // runs: sigmas (default 3); images: levels per channel (default 2); trajectories: largest
    // difference of position, velocity, spin and walls (default 0: bit for bit)
    std::optional<double> tolerance;
    std::optional<double> fraction;      // images: allowed fraction of differing pixels (default 0.001)
    double error_scale = 1.0;            // runs: error-bar inflation
    bool with_chi2 = false;              // runs: the chi-square test joins the verdict
    bool plots = true;                   // runs: PNG overlays
    std::size_t rows = 6;                // runs: rows per section of the printed table
    std::optional<std::uint64_t> frame;  // trajectories: the frame compared (default: the last both hold)
};

// Runs the comparison, prints the report on stdout and writes into options.out. Returns 0 or 1;
// throws UsageError for bad input.
int run_compare(const CompareOptions& options);

}  // namespace vg::app
