// The quick sizes of the LBM verification problems (verify/lbm/) must pass.
#include <doctest/doctest.h>

#include "tests/verify_quick.hpp"

using namespace proppant::app;

namespace {
void run_quick(const std::string& name) {
  std::vector<VerifyProblem> all;
  add_lbm_verify_problems(all);
  testing::run_quick(all, name, 0);
}
}  // namespace

TEST_CASE("verify quick: poiseuille_power_law") { run_quick("poiseuille_power_law"); }
TEST_CASE("verify quick: poiseuille_smagorinsky") { run_quick("poiseuille_smagorinsky"); }
TEST_CASE("verify quick: shear_wave_decay") { run_quick("shear_wave_decay"); }
TEST_CASE("verify quick: mass_conservation") { run_quick("mass_conservation"); }
TEST_CASE("verify quick: t_junction_split") { run_quick("t_junction_split"); }
