// `proppant bench lbm`.
#include "coupling/app/report.hpp"

#include <CLI/CLI.hpp>

namespace proppant::app {

void add_lbm_bench(CLI::App& bench) { (void)bench; }

}  // namespace proppant::app
