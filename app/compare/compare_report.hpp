#pragma once
// What `vibrogas compare` says about runs: a short table on stdout (differing parameters first,
// then the largest deviations) and compare.json with every comparison.

#include <iosfwd>

#include <nlohmann/json.hpp>

#include "app/compare/run_comparison.hpp"

namespace vg::app::compare {

// The table: differing parameters, then for profiles, distributions and summary scalars the `rows`
// most significant comparisons each, then the rule and the verdict.
void print_report(const RunComparison& c, std::ostream& out, std::size_t rows = 6);

// compare.json (README "vibrogas compare" lists the fields).
nlohmann::json report_json(const RunComparison& c);

}  // namespace vg::app::compare
