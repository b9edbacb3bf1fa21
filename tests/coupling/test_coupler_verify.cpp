// The quick sizes of the coupled verification problems (verify/coupled/) that meet their
// targets must pass. settling_sphere meets its 2 % target only with the lattice-response
// correction and kernels of 3 d or wider (docs/verification_coupled.md), whose calibrations cost
// too much for the suite: `proppant verify settling_sphere` runs it, not asserted here.
// fluidization meets its 3 % target above u_mf only at the full size (a 20 d bed, 78 s); its
// quick size (an 8 d bed) is held to its measured state (below).
#include <doctest/doctest.h>

#include <cmath>
#include <string>
#include <vector>

#include "tests/verify_quick.hpp"

using namespace proppant::app;

namespace {
void run_quick(const std::string& name) {
  std::vector<VerifyProblem> all;
  add_coupled_verify_problems(all);
  testing::run_quick(all, name, 1);
}
}  // namespace

TEST_CASE("verify quick: exchange_conservation") { run_quick("exchange_conservation"); }
TEST_CASE("verify quick: packed_bed_ergun") { run_quick("packed_bed_ergun"); }
TEST_CASE("verify quick: drag_relinearization") { run_quick("drag_relinearization"); }

namespace {
// The quick records of one problem, by metric.
std::vector<VerifyRecord> quick_records(const std::string& name) {
  std::vector<VerifyProblem> all;
  add_coupled_verify_problems(all);
  for (const auto& p : all)
    if (p.name == name) return p.run(VerifyOptions{true, 1});
  return {};
}
double metric(const std::vector<VerifyRecord>& recs, const std::string& m, const std::string& in_setting = "") {
  for (const auto& r : recs)
    if (r.metric == m && r.setting.find(in_setting) != std::string::npos) return r.value;
  return NAN;
}
}  // namespace

// hindered_settling meets its target against the law (docs/verification_coupled.md): asserted.
TEST_CASE("verify quick: hindered_settling within 5 % of the drag law's own settling velocity (measured 2.2 %)") {
  const auto recs = quick_records("hindered_settling");
  const double e_law = metric(recs, "rel_err_vs_law");
  const double hindered = metric(recs, "info:u_s_over_u_t");
  INFO("rel_err_vs_law = " << e_law << ", u_s/u_t = " << hindered);
  CHECK(e_law < 0.05);
  // Hindering is there: the suspension at alpha_s = 0.1 settles well below a single grain.
  CHECK(hindered < 0.8);
  CHECK(hindered > 0.5);
}

// fluidization's quick size does not meet the target: this guards its measured state so that a
// change that makes it worse fails (the bounds are the documented figures with a margin, not the
// target). What the drop lacks rests on the DEM's distributor: the column's momentum balance
// closes, and the distributor's share is a bottom layer's weight, about the same per area at any
// bed height (docs/verification_coupled.md "fluidization": 4 % of the 8 d bed, 1.6 % of the full
// size's 20 d bed, which meets the target).
TEST_CASE("verify quick: fluidization pressure drop at 3 u_mf within 6 % of the bed's buoyant weight (measured 4.4 %, target 3 %, met by the full size), the distributor's load below 5 % (measured 3.8 %) and closing the balance within 1 %, and at 0.5 u_mf above 0.70 of Ergun (measured 0.74)") {
  const auto recs = quick_records("fluidization");
  const double above = metric(recs, "info:dp_over_weight", "U/u_mf=3");
  const double distributor = metric(recs, "info:distributor_load_over_weight", "U/u_mf=3");
  const double side = metric(recs, "info:side_wall_friction_bound_over_weight", "U/u_mf=3");
  INFO("at 3 u_mf: distributor load / weight = " << distributor << ", side-wall friction bound / weight = " << side);
  // dp + distributor + side-wall friction (between 0 and its bound) = weight, less the grains'
  // momentum change over the averaging window (docs/verification_coupled.md "fluidization").
  CHECK(distributor < 0.05);
  CHECK(above + distributor > 0.99);
  CHECK(above + distributor + side < 1.01);
  const double below = metric(recs, "info:dp_over_weight", "U/u_mf=0.5");
  const double ergun = metric(recs, "info:ergun_over_weight", "U/u_mf=0.5");
  const double ergun_field = metric(recs, "info:ergun_on_deposited_field_over_weight", "U/u_mf=0.5");
  INFO("dp/weight at 3 u_mf = " << above << ", at 0.5 u_mf = " << below << " (Ergun " << ergun
       << ", on the deposited field " << ergun_field << ")");
  CHECK(std::abs(above - 1) < 0.06);
  // Below u_mf the bed rests: its drop is below the weight. The kernel's support ends at the
  // distributor (docs/coupling.md 2.1), so the bottom grains' solid fraction is the bed's: the
  // drop is above 0.70 of Ergun at the bed's core fraction (measured 0.74; the kernel smooths
  // the bed's top and its looser layers along the side walls) and within 15 % of Ergun on the
  // deposited field (measured 9 %).
  CHECK(below < 0.6);
  CHECK(below / ergun > 0.70);
  CHECK(std::abs(below / ergun_field - 1) < 0.15);
}
