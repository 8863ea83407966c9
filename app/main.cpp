// vibrogas: event-driven simulations of driven granular gases (Barrat & Trizac, PRE 66, 051303).
#include <exception>
#include <iostream>
#include <new>

#include "app/cli_errors.hpp"
#include "app/commands.hpp"
#include "app/version.hpp"

int main(int argc, char** argv) {
    CLI::App cli{"vibrogas: event-driven MD of vibrated granular gases (inelastic hard disks in 2D)"};
    cli.set_version_flag("--version", std::string(vg::app::kVersion) + " (" + vg::app::kGitRevision + ")");
    cli.require_subcommand(1);

    int exit_code = vg::app::kExitOk;
    vg::app::add_bench_command(cli, exit_code);
    vg::app::add_presets_command(cli, exit_code);
    vg::app::add_explore_command(cli, exit_code);
    vg::app::add_compare_command(cli, exit_code);
    vg::app::add_export_command(cli, exit_code);
    vg::app::add_render_command(cli, exit_code);
    vg::app::add_reproduce_command(cli, exit_code);
    vg::app::add_resume_command(cli, exit_code);
    vg::app::add_run_command(cli, exit_code);
    vg::app::add_sweep_command(cli, exit_code);

    try {
        cli.parse(argc, argv);
    } catch (const CLI::ParseError& e) {
        return vg::app::report_parse_error(cli, e, std::cout, std::cerr);
    } catch (const vg::app::UsageError& e) {
        vg::app::print_error(e.what());
        return vg::app::kExitBadInput;
    } catch (const std::bad_alloc&) {
        vg::app::print_error(
            "out of memory: an allocation failed (see ulimit -v and the machine's free memory); lower "
            "particles.n or the frame size");
        return vg::app::kExitRunFailed;
    } catch (const std::exception& e) {
        vg::app::print_error(e.what());
        return vg::app::kExitRunFailed;
    }
    return exit_code;
}
