#pragma once
// Shared pieces of the fluid verification problems (one problem per file in verify/lbm/,
// registered in problems.cpp): the operator names of the records, the plate channel and its
// run to steady state, the observed order of a convergence study. All in lattice units.
#include <string>
#include <vector>

#include "lbm/solver.hpp"
#include "verify/report.hpp"

namespace proppant::app::lbm_problems {

using lbm::Collision;

const char* op_name(Collision c);
VerifyRecord rec(std::string problem, std::string setting, std::string metric, double v, double tol,
                 double wall, bool passed);
// Channel between plates normal to y: n = {1, N + 2, 1}, walls at j = 0 and N + 1, periodic in
// x and z. Half-way bounce-back puts the walls at y = 1 and y = N + 1 (cell centres at j + 1/2).
lbm::LabelGrid plate_channel(int N);
// Steps the plate channel in chunks of 50 until u_x(y) changes by less than rel times its peak
// (or max_steps); returns u_x at j = 1..N. A non-finite profile stops at once (the error then
// comes out non-finite and the record fails).
std::vector<double> run_to_steady(lbm::Solver<double>& s, int N, int max_steps, double rel, int& steps);
// Least-squares slope of log(err) against log(1/N).
double fit_order(const std::vector<int>& Ns, const std::vector<double>& err);

// The problems, one file each.
std::vector<VerifyRecord> run_poiseuille(const VerifyOptions& o);
std::vector<VerifyRecord> run_poiseuille_smagorinsky(const VerifyOptions& o);
std::vector<VerifyRecord> run_shear_wave(const VerifyOptions& o);
std::vector<VerifyRecord> run_mass(const VerifyOptions& o);
std::vector<VerifyRecord> run_t_split(const VerifyOptions& o);

}  // namespace proppant::app::lbm_problems
