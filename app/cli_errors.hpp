#pragma once
// How the program reports bad input: one line on stderr naming what to change, exit code 2.

#include <stdexcept>
#include <string>

namespace vg::app {

inline constexpr int kExitOk = 0;
inline constexpr int kExitRunFailed = 1;
inline constexpr int kExitBadInput = 2;

// Thrown for input the user must change (bad parameter, unreadable file, unwritable folder).
class UsageError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

// Prints "vibrogas: error: <message>" on stderr.
void print_error(const std::string& message);

}  // namespace vg::app
