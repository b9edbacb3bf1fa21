// Verification problems of lbm/ (PHYSICS.md section 8), registered for `proppant verify`.
#include "coupling/app/report.hpp"

namespace proppant::app {

void add_lbm_verify_problems(std::vector<VerifyProblem>& out) { (void)out; }

}  // namespace proppant::app
