// `proppant verify [NAME...] [--quick] [--json]`: the verification problems with exact or
// published answers (docs/physics.md section 8), so that users can run them too. Exit code 1 when any
// record fails.
#include <CLI/CLI.hpp>
#include <algorithm>
#include <iostream>

#include "coupling/app/commands.hpp"
#include "coupling/app/errors.hpp"
#include "verify/report.hpp"

namespace proppant::app {

void add_verify_command(CLI::App& app) {
  auto* cmd = app.add_subcommand("verify", "Run verification problems; print error, tolerance, wall time");
  struct Opts { std::vector<std::string> names; bool json = false, quick = false, list = false; int threads = 0; };
  auto opts = std::make_shared<Opts>();
  cmd->add_option("names", opts->names, "Problems to run (default: all; see --list)");
  cmd->add_flag("--json", opts->json, "Print one JSON array of records");
  cmd->add_flag("--quick", opts->quick, "Smallest resolutions only (what the test suite runs)");
  cmd->add_flag("--list", opts->list, "List the problems and exit");
  cmd->add_option("--threads", opts->threads, "OpenMP threads (0: default)")->check(CLI::NonNegativeNumber);
  cmd->footer("Examples:\n  proppant verify --list\n  proppant verify --quick\n  proppant verify hertz_binary_impact --json");
  cmd->callback([opts] {
    auto problems = all_verify_problems();
    if (opts->list) {
      for (const auto& p : problems) std::cout << p.name << "  " << p.summary << "\n";
      return;
    }
    for (const auto& n : opts->names)
      if (std::none_of(problems.begin(), problems.end(), [&](const auto& p) { return p.name == n; }))
        throw InputError("verify: unknown problem '" + n + "' (see 'proppant verify --list')");
    VerifyOptions vo{opts->quick, opts->threads};
    std::vector<VerifyRecord> all;
    for (const auto& p : problems) {
      if (!opts->names.empty() &&
          std::find(opts->names.begin(), opts->names.end(), p.name) == opts->names.end())
        continue;
      if (!opts->json) std::cerr << "running " << p.name << " ...\n";
      auto recs = p.run(vo);
      all.insert(all.end(), recs.begin(), recs.end());
    }
    print_verify(std::cout, all, opts->json);
    bool ok = std::all_of(all.begin(), all.end(), [](const auto& r) { return r.passed; });
    if (!ok) throw ExitRequest{1};
  });
}

}  // namespace proppant::app
