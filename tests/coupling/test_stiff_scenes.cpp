// Stiff and extreme coupled scenes (cases/stiff/, docs/stability.md "Stiff and extreme scenes"),
// short runs of each: every one either finishes with exact particle accounting and the momentum
// exchanged summing to zero, or stops with the guard's diagnosis and readable outputs. Never a
// crash, never NaN carried on.
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <string>

#include "coupling/vtk_io.hpp"
#include "run_cli.hpp"

namespace fs = std::filesystem;

namespace {

const std::string stiff = std::string(PROPPANT_CASES_DIR) + "/stiff/";

// A finished coupled run: exit 0, exact accounting, momentum to the fluid = - to the particles.
void check_finished(const CliResult& r) {
  INFO(r.out);
  CHECK(r.code == 0);
  CHECK(r.out.find("(accounting exact)") != std::string::npos);
  check_momentum_balance(r.out);
}

CliResult run_scene(const std::string& file, const std::string& name, const std::string& sets) {
  const fs::path out = fs::temp_directory_path() / ("proppant_test_stiff_" + name);
  fs::remove_all(out);
  auto r = run_cli("run " + file + " --threads 1 " + sets + " --out " + out.string());
  fs::remove_all(out);
  return r;
}

// The number after `label` on `proppant check`'s DEM line.
double dem_line_value(const std::string& out, const std::string& label) {
  const auto l = out.find("\nDEM ");
  if (l == std::string::npos) return -1;
  const auto p = out.find(label, l);
  double v = -1;
  if (p != std::string::npos) std::sscanf(out.c_str() + p + label.size(), "%lf", &v);
  return v;
}

}  // namespace

TEST_CASE("grains leaving at an outlet: the momentum exchanged still sums to zero") {
  const auto r = run_scene(std::string(PROPPANT_TEST_DATA) + "/removal_slot.toml", "removal", "");
  check_finished(r);
  int removed = 0;
  const auto p = r.out.find("\nparticles       injected");
  REQUIRE(p != std::string::npos);
  std::sscanf(r.out.c_str() + r.out.find("removed", p) + 8, "%d", &removed);
  CHECK(removed > 50);  // the balance is checked with many removals
}

TEST_CASE("real quartz stiffness: the DEM step shrinks by itself with the Rayleigh time, and the run holds") {
  const auto soft = run_cli("check " + stiff + "quartz_stiffness.toml --set particles.youngs_modulus=2.5e7");
  const auto hard = run_cli("check " + stiff + "quartz_stiffness.toml");
  const double tr_soft = dem_line_value(soft.out, "Rayleigh time "), tr_hard = dem_line_value(hard.out, "Rayleigh time ");
  const double dt_soft = dem_line_value(soft.out, "dt = "), dt_hard = dem_line_value(hard.out, "dt = ");
  INFO(soft.out, hard.out);
  REQUIRE(tr_soft > 0);
  REQUIRE(tr_hard > 0);
  // T_R ~ sqrt(rho / G): sqrt(7e10 / 2.5e7) = 52.9 at the same Poisson ratio; the step follows it
  // (0.2 T_R once the Rayleigh limit is the tighter one).
  CHECK(tr_soft / tr_hard == doctest::Approx(std::sqrt(7e10 / 2.5e7)).epsilon(0.002));
  CHECK(dt_hard == doctest::Approx(0.2 * tr_hard).epsilon(0.002));
  CHECK(dt_hard < dt_soft / 30);
  check_finished(run_scene(stiff + "quartz_stiffness.toml", "quartz", "--set run.end_time=0.004"));
}

TEST_CASE("case 6 size ratio and 100 mesh sand in 0.6 Pa s and 0.6 lb/gal at 0.44 m/s run with exact balances") {
  check_finished(run_scene(stiff + "sizes_10_20_40.toml", "sizes", "--set run.end_time=0.03"));
  check_finished(run_scene(stiff + "mesh100_viscous.toml", "mesh100", "--set run.end_time=0.01"));
  check_finished(run_scene(stiff + "loading_06_044.toml", "loading", "--set run.end_time=0.04"));
}

TEST_CASE("a dense bed lives with the implicit drag reaction at a drag stiffness above 10 where the explicit reaction stops with its diagnosis") {
  // The lattice step 13 times the case's: the bed forming in 0.3 s reaches a measured drag
  // stiffness of ~24.
  const fs::path out = fs::temp_directory_path() / "proppant_test_stiff_dense";
  fs::remove_all(out);
  const std::string sets = " --threads 1 --set lattice.dt=3.3e-3 --set run.end_time=0.3 --out " + out.string();
  const auto r = run_cli("run " + stiff + "dense_bed.toml --set coupling.reaction=explicit" + sets);
  {
    INFO(r.out);
    CHECK(r.code == 3);
    CHECK(r.out.find("drag stiffness") != std::string::npos);
    CHECK(r.out.find("unstable above 2") != std::string::npos);
    CHECK_NOTHROW(proppant::io::read_vti((out / "fluid_000000.vti").string()));
  }
  fs::remove_all(out);
  const auto ok = run_cli("run " + stiff + "dense_bed.toml" + sets);
  check_finished(ok);
  double S = 0;
  const auto at = ok.out.find("drag stiffness  largest ");
  REQUIRE(at != std::string::npos);
  REQUIRE(std::sscanf(ok.out.c_str() + at + 24, "%lf", &S) == 1);
  CHECK(S > 10);
  fs::remove_all(out);
}
