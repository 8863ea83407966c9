#include "app/cli_errors.hpp"

#include <iostream>

#include <CLI/CLI.hpp>

namespace vg::app {

void print_error(const std::string& message) {
    print_error(message, std::cerr);
}

void print_error(const std::string& message, std::ostream& err) {
    err << "vibrogas: error: " << message << '\n';
}

int report_parse_error(const CLI::App& cli, const CLI::ParseError& e, std::ostream& out, std::ostream& err) {
    if (e.get_exit_code() == static_cast<int>(CLI::ExitCodes::Success)) return cli.exit(e, out, err);
    // The subcommand the error came from, if one was reached, for the help to point at.
    std::string help = "vibrogas";
    for (const CLI::App* sub : cli.get_subcommands()) help += " " + sub->get_name();
    print_error(std::string(e.what()) + " (see " + help + " --help)", err);
    return kExitBadInput;
}

}  // namespace vg::app
