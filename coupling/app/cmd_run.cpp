#include <CLI/CLI.hpp>
#include "coupling/app/commands.hpp"
namespace proppant::app {
void add_run_command(CLI::App& app) { app.add_subcommand("run", "Run a scene"); }
}
