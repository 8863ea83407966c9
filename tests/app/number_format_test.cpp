// The program's one number formatter (app/number_format.hpp): each mode is the conversion the
// messages and files were written with before it (so their texts stay as they were).
#include "app/number_format.hpp"

#include <gtest/gtest.h>

#include <charconv>
#include <cmath>
#include <sstream>
#include <string>

using vg::app::fixed;
using vg::app::shortest;
using vg::app::significant;
using vg::app::toml_float;

TEST(NumberFormat, ShortestReadsBackAsTheSameDouble) {
    EXPECT_EQ(shortest(0.9), "0.9");
    EXPECT_EQ(shortest(1e-9), "1e-09");
    EXPECT_EQ(shortest(40000.0), "40000");
    for (double x : {0.1 + 0.2, 1.0 / 3.0, 6.02214076e23, -2.5e-300}) {
        const std::string t = shortest(x);
        double back = 0.0;
        std::from_chars(t.data(), t.data() + t.size(), back);
        EXPECT_EQ(back, x) << t;
    }
}

TEST(NumberFormat, TomlFloatStaysAFloat) {
    EXPECT_EQ(toml_float(1.0), "1.0");  // "1" would be a TOML integer
    EXPECT_EQ(toml_float(0.8), "0.8");
    EXPECT_EQ(toml_float(1e20), "1e+20");
    EXPECT_EQ(toml_float(-3.0), "-3.0");
}

// significant(x, d) is what an ostream with setprecision(d) writes (the run command's console
// summary and messages were written that way).
TEST(NumberFormat, SignificantIsTheStreamConversion) {
    for (int digits : {3, 4, 6, 10}) {
        for (double x : {0.906899682117, 57735.02691896, 1e-20, 0.000577, 1.0, 89269.34, -4.5e7, std::nan(""),
                         HUGE_VAL}) {
            std::ostringstream s;
            s.precision(digits);
            s << x;
            EXPECT_EQ(significant(x, digits), s.str()) << x << " with " << digits << " digits";
        }
    }
    EXPECT_EQ(significant(0.906899682117, 4), "0.9069");
    EXPECT_EQ(significant(57735.0, 3), "5.77e+04");
}

TEST(NumberFormat, FixedIsPrintfF) {
    EXPECT_EQ(fixed(0.5, 6), std::to_string(0.5));
    EXPECT_EQ(fixed(3.7e9 / 1e9, 1), "3.7");
    EXPECT_EQ(fixed(1e300, 1).size(), 303u);  // no truncation of the largest values
}
