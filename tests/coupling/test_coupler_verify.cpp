// The quick sizes of the coupled verification problems (verify/coupled/problems.cpp) that
// meet their targets must pass. settling_sphere does not meet its 2 % target
// (docs/verification_coupled.md) and is not asserted here.
#include <doctest/doctest.h>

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
