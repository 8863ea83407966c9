#include "app/cli_errors.hpp"

#include <iostream>

namespace vg::app {

void print_error(const std::string& message) { std::cerr << "vibrogas: error: " << message << '\n'; }

}  // namespace vg::app
