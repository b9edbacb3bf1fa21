// `proppant check CASE`: load and validate a case, print what it becomes (setup.hpp), and refuse
// (exit 2) a setup outside the stable range. No simulation.
#include <CLI/CLI.hpp>
#include <iostream>

#include "coupling/app/commands.hpp"
#include "coupling/app/errors.hpp"
#include "coupling/app/case_loader.hpp"
#include "coupling/app/setup.hpp"

namespace proppant::app {

void add_check_command(CLI::App& app) {
  auto* cmd = app.add_subcommand("check", "Validate a case; print lattice, DEM and dimensionless parameters");
  struct Opts { std::string file; std::vector<std::string> sets; bool force = false; };
  auto o = std::make_shared<Opts>();
  cmd->add_option("case", o->file, "Case file (TOML)")->required();
  cmd->add_option("--set", o->sets, "Override a key: --set particles.loading_lb_per_gal=0.6 (repeatable)")->allow_extra_args(false);
  cmd->add_flag("--force", o->force, "Report a setup outside the stable range but exit 0");
  cmd->footer("Examples:\n  proppant check cases/quickstart.toml\n  proppant check cases/case2_t.toml --set lattice.collision=bgk\n\n" +
              selectable_models_text());
  cmd->callback([o] {
    Scene s = load_scene(o->file, o->sets);
    Setup st = make_setup(s);
    print_setup(std::cout, s, st);
    if (!st.impossible.empty()) {
      std::cerr << "error: " << o->file << ": " << st.impossible.front() << "\n";
      throw ExitRequest{2};
    }
    if (!st.refusals.empty() && !o->force) {
      std::cerr << "error: " << o->file << ": setup outside the stable range (see REFUSED above; --force to override)\n";
      throw ExitRequest{2};
    }
  });
}

}  // namespace proppant::app
