#pragma once
// Shared pieces of the DEM verification problems (one problem per file in verify/dem/,
// registered in problems.cpp): record helpers and the comparison with the LIGGGHTS figures of
// bench/liggghts/results_liggghts.txt.
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "verify/report.hpp"

namespace proppant::app::dem_problems {

// A record that passes when value is finite and <= tol.
VerifyRecord rec(std::string problem, std::string setting, std::string metric, double value,
                 double tol, double wall);
// A reported figure ("info:" metric, no tolerance).
VerifyRecord info(std::string problem, std::string setting, std::string metric, double value,
                  double wall);
// LIGGGHTS figures for the same scenes (bench/liggghts/scenes.sh): "scene metric value" lines.
std::map<std::string, double> liggghts_results();

// "scene proppant/LIGGGHTS metric" info records and, if LIGGGHTS has the figure, a comparison.
struct LiggghtsComparison {
  std::map<std::string, double> lig = liggghts_results();
  std::vector<VerifyRecord>& out;
  std::optional<double> find(const std::string& scene, const std::string& metric) const {
    const auto it = lig.find(scene + " " + metric);
    return it == lig.end() ? std::nullopt : std::optional<double>(it->second);
  }
  // Relative difference against tol (or absolute difference if `absolute`); tol = NaN: reported
  // only. `lig_scene` names the LIGGGHTS result (default: the same scene).
  void compare(const std::string& problem, const std::string& scene, const std::string& metric,
               double ours, double tol, double wall, bool absolute = false, std::string lig_scene = {});
};

// Particles of the pours (and of their coarse-grained runs).
constexpr std::size_t kPourParticles = 6000;

// PROPPANT_HEAP_PROFILES=DIR: the final heap surface (x, height in kHeapBin bins) of each pour
// goes to DIR/<scene>.profile, for the figures of docs/verification_dem.md.
void write_profile(const std::string& name, const std::vector<double>& h);

// The problems, one file each.
std::vector<VerifyRecord> binary_and_wall_impact(const VerifyOptions& o, bool wall);
std::vector<VerifyRecord> oblique_impact(const VerifyOptions& o);
std::vector<VerifyRecord> incline(const VerifyOptions& o);
std::vector<VerifyRecord> slot_settled_bed(const VerifyOptions& o);
std::vector<VerifyRecord> slot_poured_heap(const VerifyOptions& o);
std::vector<VerifyRecord> coarse_graining(const VerifyOptions& o);

}  // namespace proppant::app::dem_problems
