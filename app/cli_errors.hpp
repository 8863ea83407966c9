#pragma once
// How the program reports bad input: one line on stderr naming what to change, exit code 2.

#include <iosfwd>
#include <stdexcept>
#include <string>

namespace CLI {
class App;
class ParseError;
}  // namespace CLI

namespace vg::app {

inline constexpr int kExitOk = 0;
inline constexpr int kExitRunFailed = 1;
inline constexpr int kExitBadInput = 2;

// Thrown for input the user must change (bad parameter, unreadable file, unwritable folder).
class UsageError : public std::runtime_error {
  public:
    using std::runtime_error::runtime_error;
};

// Prints "vibrogas: error: <message>" on stderr (or `err`).
void print_error(const std::string& message);
void print_error(const std::string& message, std::ostream& err);

// What main does with CLI11's ParseError: help and version are printed by CLI11 (on `out`) and
// give 0; anything else is bad input, printed as one line on `err` naming the help of the
// subcommand it came from, and gives kExitBadInput. (CLI11's own exit() adds a second line,
// "Run with --help for more information.")
int report_parse_error(const CLI::App& cli, const CLI::ParseError& e, std::ostream& out, std::ostream& err);

}  // namespace vg::app
