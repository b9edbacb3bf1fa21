// The verification problems of lbm/ (docs/physics.md section 8), one file each in verify/lbm/,
// registered for `proppant verify` in this order. All in lattice units. --quick runs the
// smallest sizes (what tests/verify calls); the full run does the convergence studies. Every record carries a tolerance that can fail.
#include "verify/lbm/common.hpp"

namespace proppant::app {

using namespace lbm_problems;

void add_lbm_verify_problems(std::vector<VerifyProblem>& out) {
  out.push_back({"poiseuille_power_law", "power-law plane Poiseuille (n=1, n=0.727 clamp on/off), L2 error and order",
                 run_poiseuille});
  out.push_back({"poiseuille_smagorinsky",
                 "plane Poiseuille with the Smagorinsky closure (C=0.1, tau_0-1/2=7.5e-4): error vs its exact profile",
                 run_poiseuille_smagorinsky});
  out.push_back({"shear_wave_decay", "Newtonian shear-wave decay: measured viscosity within 1%", run_shear_wave});
  out.push_back({"mass_conservation", "closed box with force and epsilon fields: mass to round-off", run_mass});
  out.push_back({"t_junction_split", "T-junction outflow split 50/50 within 0.5% and mass balance", run_t_split});
}

}  // namespace proppant::app
