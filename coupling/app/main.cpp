// The `proppant` command line. Subcommands live in cmd_*.cpp; this file only assembles them
// and maps errors to exit codes (2: bad input, 1: internal error).
#include <CLI/CLI.hpp>
#include <iostream>

#include "coupling/app/commands.hpp"
#include "coupling/app/errors.hpp"

int main(int argc, char** argv) {
  CLI::App app{"proppant: LBM-DEM simulator of proppant transport in hydraulic fracture networks"};
  app.set_version_flag("--version", std::string("proppant ") + PROPPANT_VERSION);
  app.require_subcommand(1);
  app.footer("Examples:\n  proppant check cases/quickstart.toml\n  proppant run cases/quickstart.toml --out runs/quick\n"
             "  proppant verify --quick\n  proppant bench lbm --threads 2\n"
             "Run 'proppant <command> --help' for each command's options.");
  proppant::app::add_run_command(app);
  proppant::app::add_check_command(app);
  proppant::app::add_verify_command(app);
  proppant::app::add_bench_command(app);
  proppant::app::add_export_foam_command(app);
  proppant::app::add_compare_command(app);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  } catch (const proppant::app::InputError& e) {
    std::cerr << "error: " << e.what() << "\n";
    return 2;
  } catch (const proppant::app::ExitRequest& e) {
    return e.code;
  } catch (const std::exception& e) {
    std::cerr << "internal error: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
