#pragma once
// The subcommands of `vibrogas`. Each adds itself to the command line and, when chosen, runs and
// stores its exit status in exit_code (0 ok, 1 run failed, 2 bad input).

#include <CLI/CLI.hpp>

namespace vg::app {

void add_bench_command(CLI::App& cli, int& exit_code);
void add_presets_command(CLI::App& cli, int& exit_code);
void add_explore_command(CLI::App& cli, int& exit_code);
void add_compare_command(CLI::App& cli, int& exit_code);
void add_export_command(CLI::App& cli, int& exit_code);
void add_render_command(CLI::App& cli, int& exit_code);
void add_reproduce_command(CLI::App& cli, int& exit_code);
void add_resume_command(CLI::App& cli, int& exit_code);
void add_run_command(CLI::App& cli, int& exit_code);
void add_sweep_command(CLI::App& cli, int& exit_code);

}  // namespace vg::app
