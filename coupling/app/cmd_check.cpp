#include <CLI/CLI.hpp>
#include "coupling/app/commands.hpp"
namespace proppant::app {
void add_check_command(CLI::App& app) { app.add_subcommand("check", "Validate a case"); }
}
