#pragma once
// Records that `proppant verify` and `proppant bench` print, as a table for people or as one
// JSON array (--json) for scripts. The JSON is emitted with toml++'s json_formatter, so no
// extra dependency is needed.
#include <fstream>
#include <functional>
#include <sys/resource.h>
#include <unistd.h>
#include <iosfwd>
#include <optional>
#include <string>
#include <vector>

#include "coupling/format.hpp"  // format_value, for settings and tables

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
void add_coupled_verify_problems(std::vector<VerifyProblem>& out);  // verify/coupled/problems.cpp
std::vector<VerifyProblem> all_verify_problems();

// Bench subcommands, each adds itself under `proppant bench` (bench_lbm.cpp, bench_dem.cpp).
void add_lbm_bench(CLI::App& bench);
void add_dem_bench(CLI::App& bench);
void add_coupled_bench(CLI::App& bench);   // coupling/app/bench_coupled.cpp: a whole coupled run, time split
void add_coupling_bench(CLI::App& bench);  // coupling/app/bench_exchange.cpp, coupling / DEM time

void print_verify(std::ostream& os, const std::vector<VerifyRecord>& records, bool json);
void print_bench(std::ostream& os, const std::vector<BenchRecord>& records, bool json);


// CPU seconds used so far by the whole machine (/proc/stat) and by this process (getrusage):
// their difference over a timed run is what other processes took of the CPUs meanwhile, which
// decides whether a 2-thread figure on this shared 2-core machine means anything.
struct CpuClock {
  double machine = 0, self = 0;
  static CpuClock now() {
    CpuClock c;
    std::ifstream stat("/proc/stat");
    std::string cpu;
    double user = 0, nice = 0, sys = 0, idle = 0, iowait = 0, irq = 0, softirq = 0, steal = 0;
    if (stat >> cpu >> user >> nice >> sys >> idle >> iowait >> irq >> softirq >> steal)
      c.machine = (user + nice + sys + irq + softirq + steal) / static_cast<double>(sysconf(_SC_CLK_TCK));
    rusage ru{};
    getrusage(RUSAGE_SELF, &ru);
    c.self = static_cast<double>(ru.ru_utime.tv_sec + ru.ru_stime.tv_sec) +
             1e-6 * static_cast<double>(ru.ru_utime.tv_usec + ru.ru_stime.tv_usec);
    return c;
  }
};

// Wall-clock seconds of f().
double time_call(const std::function<void()>& f);

}  // namespace proppant::app
