#pragma once
// Records that `proppant verify` and `proppant bench` print, as a table for people or as one
// JSON array (--json) for scripts. The JSON is emitted with toml++'s json_formatter, so no
// extra dependency is needed.
#include <functional>
#include <iosfwd>
#include <optional>
#include <string>
#include <vector>

namespace CLI { class App; }

namespace proppant::app {

struct VerifyRecord {
  std::string problem;   // e.g. "poiseuille_power_law"
  std::string setting;   // e.g. "n=0.727 N=16 bgk"
  std::string metric;    // e.g. "rel_L2_error"
  double value = 0;
  double tolerance = 0;  // passed means value <= tolerance unless the problem says otherwise
  bool passed = false;
  double wall_s = 0;
};

struct VerifyOptions {
  bool quick = false;    // smallest resolutions only: what the test suite calls
  int threads = 0;       // 0: OpenMP default
};

struct VerifyProblem {
  std::string name;
  std::string summary;
  std::function<std::vector<VerifyRecord>(const VerifyOptions&)> run;
};

struct BenchRecord {
  std::string bench;     // "lbm", "dem", "membw"
  std::string variant;   // e.g. "bgk-newtonian-double-box128"
  int threads = 1;
  double value = 0;
  std::string unit;      // "MLUPS", "particle-steps/s", "GB/s", ...
  std::optional<double> roofline;  // same unit as value
  std::optional<double> fraction;  // value / roofline
};

// Problem sets, one function per module, each in its own file (verify_lbm.cpp, verify_dem.cpp).
void add_lbm_verify_problems(std::vector<VerifyProblem>& out);
void add_dem_verify_problems(std::vector<VerifyProblem>& out);
void add_coupled_verify_problems(std::vector<VerifyProblem>& out);  // verify_coupled.cpp
std::vector<VerifyProblem> all_verify_problems();

// Bench subcommands, each adds itself under `proppant bench` (bench_lbm.cpp, bench_dem.cpp).
void add_lbm_bench(CLI::App& bench);
void add_dem_bench(CLI::App& bench);
void add_coupling_bench(CLI::App& bench);  // bench_coupling.cpp

void print_verify(std::ostream& os, const std::vector<VerifyRecord>& records, bool json);
void print_bench(std::ostream& os, const std::vector<BenchRecord>& records, bool json);

// Wall-clock seconds of f().
double time_call(const std::function<void()>& f);

}  // namespace proppant::app
