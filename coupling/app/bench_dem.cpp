// `proppant bench dem`.
#include "coupling/app/report.hpp"

#include <CLI/CLI.hpp>

namespace proppant::app {

void add_dem_bench(CLI::App& bench) { (void)bench; }

}  // namespace proppant::app
