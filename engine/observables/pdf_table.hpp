#pragma once
// A table of probability densities sharing one x axis (one CSV file per table): the output type of
// the distribution accumulators, also what the renderer plots.

#include <limits>
#include <string>
#include <string_view>
#include <vector>

#include "engine/observables/histogram.hpp"
#include "engine/observables/profiles.hpp"

namespace vg::obs {

struct PdfTable {
    std::string name;             // file stem: "cx", "alpha1d", ...
    std::string x_name;           // "c_x", "alpha_1d", ...
    std::string description;      // one line for the file header
    std::vector<double> x;        // bin centres
    std::vector<Column> columns;  // densities (error = Poisson) and reference curves (error NaN)
    std::vector<Scalar> stats;    // moments, fits, sample counts

    const Column& at(std::string_view column) const;
    const Scalar& stat(std::string_view key) const;
};

// A table with no columns yet whose x axis is the bin centres of h.
PdfTable pdf_axis(std::string name, std::string x_name, std::string description, const Histogram& h);

// Column of densities of h (same binning as the table's x), Poisson errors.
Column density_column(const std::string& name, const Histogram& h);

// Reference curve f(x) over the table's x axis (error NaN).
template <class F>
Column curve_column(const std::string& name, const std::vector<double>& x, F f) {
    Column c{name, {}, std::vector<double>(x.size(), std::numeric_limits<double>::quiet_NaN())};
    c.value.reserve(x.size());
    for (double v : x) c.value.push_back(f(v));
    return c;
}

}  // namespace vg::obs
