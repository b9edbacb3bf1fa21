#pragma once
// Runs one registered verification problem at its quick size and asserts every record it prints
// passes its own (positive) tolerance; shared by the LBM and coupled verification tests.
#include <doctest/doctest.h>

#include <string>
#include <vector>

#include "verify/report.hpp"

namespace proppant::app::testing {

inline void run_quick(const std::vector<VerifyProblem>& all, const std::string& name, int threads) {
  bool found = false;
  for (const auto& p : all) {
    if (p.name != name) continue;
    found = true;
    const auto recs = p.run(VerifyOptions{true, threads});
    CHECK(!recs.empty());
    for (const auto& r : recs) {
      INFO(r.problem << " " << r.setting << " " << r.metric << " = " << r.value << " (tol " << r.tolerance << ")");
      CHECK(r.passed);
      CHECK(r.tolerance > 0);
    }
  }
  CHECK(found);
}

}  // namespace proppant::app::testing
