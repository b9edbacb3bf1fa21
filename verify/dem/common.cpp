#include "verify/dem/common.hpp"

#include <cmath>
#include <cstdlib>
#include <fstream>

#include "verify/dem/verification_bed.hpp"

namespace proppant::app::dem_problems {

using dem::kHeapBin;

VerifyRecord rec(std::string problem, std::string setting, std::string metric, double value,
                 double tol, double wall) {
  return {std::move(problem), std::move(setting), std::move(metric), value, tol,
          std::isfinite(value) && value <= tol, wall};
}

VerifyRecord info(std::string problem, std::string setting, std::string metric, double value,
                  double wall) {
  VerifyRecord r{std::move(problem), std::move(setting), "info:" + metric, value, NAN, true, wall};
  return r;
}

std::map<std::string, double> liggghts_results() {
  std::map<std::string, double> m;
  std::ifstream f(std::string(PROPPANT_SOURCE_DIR) + "/bench/liggghts/results_liggghts.txt");
  std::string scene, metric;
  double v = 0;
  while (f >> scene >> metric >> v) m[scene + " " + metric] = v;
  return m;
}

void LiggghtsComparison::compare(const std::string& problem, const std::string& scene,
                                 const std::string& metric, double ours, double tol, double wall,
                                 bool absolute, std::string lig_scene) {

  if (lig_scene.empty()) lig_scene = scene;
  out.push_back(info(problem, scene + " proppant", metric, ours, wall));
  const auto l = find(lig_scene, metric);
  if (!l) return;
  out.push_back(info(problem, lig_scene + " LIGGGHTS", metric, *l, 0));
  const std::string m = metric + (absolute ? "_abs_diff" : "_rel_diff");
  const double d = absolute ? std::abs(ours - *l) : std::abs(ours / *l - 1);
  out.push_back(std::isnan(tol) ? info(problem, scene + " vs LIGGGHTS", m, d, wall)
                                : rec(problem, scene + " vs LIGGGHTS", m, d, tol, wall));
}

void write_profile(const std::string& name, const std::vector<double>& h) {
  const char* dir = std::getenv("PROPPANT_HEAP_PROFILES");
  if (!dir || !*dir) return;
  std::ofstream f(std::string(dir) + "/" + name + ".profile");
  for (std::size_t b = 0; b < h.size(); ++b) f << (b + 0.5) * kHeapBin << " " << h[b] << "\n";
}

}  // namespace proppant::app::dem_problems
