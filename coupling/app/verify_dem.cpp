// Verification problems of dem/ (PHYSICS.md section 8), registered for `proppant verify`.
#include "coupling/app/report.hpp"

namespace proppant::app {

void add_dem_verify_problems(std::vector<VerifyProblem>& out) { (void)out; }

}  // namespace proppant::app
