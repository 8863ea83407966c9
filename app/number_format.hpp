#pragma once
// How the program writes numbers as text: one formatter for messages, files and the console.
// (printf conversions, so "inf" and "nan" read as such; the output of every mode is pinned by
// tests/app/number_format_test.cpp.)

#include <string>

namespace vg::app {

// The shortest text that reads back as the same double ("0.9", "1e-09", "40000").
std::string shortest(double x);

// shortest(), kept a TOML float: "1" -> "1.0" (a run-file value typed as a flag).
std::string toml_float(double x);

// `digits` significant digits, trailing zeros dropped (printf "%.<digits>g": 0.906899 -> "0.907").
std::string significant(double x, int digits);

// `decimals` digits after the point (printf "%.<decimals>f": 1.25e9 / 1e9, 1 -> "1.2").
std::string fixed(double x, int decimals);

// A CSV number: "%.10g", or nan, inf, -inf (sweep.csv, the reproduced figures' CSVs).
std::string csv_number(double x);

// A CSV field: as it is, or quoted with "" for a quote when it holds a comma, quote or newline.
std::string csv_field(const std::string& s);

}  // namespace vg::app
