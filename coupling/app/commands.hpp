#pragma once
// Every subcommand of `proppant` is one file coupling/app/cmd_<name>.cpp defining one of these;
// adding a subcommand is a new file plus one line in main.cpp.
namespace CLI { class App; }

namespace proppant::app {
void add_run_command(CLI::App& app);
void add_check_command(CLI::App& app);
void add_verify_command(CLI::App& app);
void add_bench_command(CLI::App& app);
void add_export_foam_command(CLI::App& app);
void add_compare_command(CLI::App& app);
}  // namespace proppant::app
