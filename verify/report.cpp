#include "verify/report.hpp"

#include <chrono>
#include <cstdio>
#include <ostream>
#include <toml++/toml.h>

namespace proppant::app {

std::vector<VerifyProblem> all_verify_problems() {
  std::vector<VerifyProblem> all;
  add_lbm_verify_problems(all);
  add_dem_verify_problems(all);
  add_coupled_verify_problems(all);
  return all;
}

double time_call(const std::function<void()>& f) {
  auto t0 = std::chrono::steady_clock::now();
  f();
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

namespace {
std::string fmt(double v) { return format_value("%.4g", v); }
}  // namespace

void print_verify(std::ostream& os, const std::vector<VerifyRecord>& records, bool json) {
  if (json) {
    toml::array arr;
    for (const auto& r : records)
      arr.push_back(toml::table{{"problem", r.problem}, {"setting", r.setting},
                                {"metric", r.metric}, {"value", r.value},
                                {"tolerance", r.tolerance}, {"passed", r.passed},
                                {"wall_s", r.wall_s}});
    os << toml::json_formatter{arr} << "\n";
    return;
  }
  char line[512];
  std::snprintf(line, sizeof line, "%-28s %-34s %-22s %11s %11s %6s %9s\n", "problem", "setting",
                "metric", "value", "tolerance", "result", "wall_s");
  os << line;
  for (const auto& r : records) {
    std::snprintf(line, sizeof line, "%-28s %-34s %-22s %11s %11s %6s %9.3f\n",
                  r.problem.c_str(), r.setting.c_str(), r.metric.c_str(), fmt(r.value).c_str(),
                  fmt(r.tolerance).c_str(), r.passed ? "pass" : "FAIL", r.wall_s);
    os << line;
  }
}

void print_bench(std::ostream& os, const std::vector<BenchRecord>& records, bool json) {
  if (json) {
    toml::array arr;
    for (const auto& r : records) {
      toml::table t{{"bench", r.bench}, {"variant", r.variant}, {"threads", r.threads},
                    {"value", r.value}, {"unit", r.unit}};
      if (r.roofline) t.insert("roofline", *r.roofline);
      if (r.fraction) t.insert("fraction", *r.fraction);
      arr.push_back(std::move(t));
    }
    os << toml::json_formatter{arr} << "\n";
    return;
  }
  char line[512];
  std::snprintf(line, sizeof line, "%-6s %-44s %7s %12s %-18s %10s %8s\n", "bench", "variant",
                "threads", "value", "unit", "roofline", "fraction");
  os << line;
  for (const auto& r : records) {
    std::snprintf(line, sizeof line, "%-6s %-44s %7d %12s %-18s %10s %8s\n", r.bench.c_str(),
                  r.variant.c_str(), r.threads, fmt(r.value).c_str(), r.unit.c_str(),
                  r.roofline ? fmt(*r.roofline).c_str() : "-",
                  r.fraction ? fmt(*r.fraction).c_str() : "-");
    os << line;
  }
}

}  // namespace proppant::app
