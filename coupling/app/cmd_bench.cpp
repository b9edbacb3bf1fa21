// `proppant bench <what>`: throughput benchmarks (never timed unit tests). Each benchmark adds
// itself as a subcommand (bench_lbm.cpp, bench_dem.cpp).
#include <CLI/CLI.hpp>

#include "coupling/app/commands.hpp"
#include "verify/report.hpp"

namespace proppant::app {

void add_bench_command(CLI::App& app) {
  auto* cmd = app.add_subcommand("bench", "Throughput benchmarks (MLUPS, particle-steps/s) with rooflines");
  cmd->require_subcommand(1);
  cmd->footer("Examples:\n  proppant bench lbm --threads 2 --json\n  proppant bench dem --particles 20000\n"
              "  proppant bench coupled --threads 2\n  proppant bench exchange --repeat 3");
  add_lbm_bench(*cmd);
  add_dem_bench(*cmd);
  add_coupled_bench(*cmd);
  add_coupling_bench(*cmd);
}

}  // namespace proppant::app
