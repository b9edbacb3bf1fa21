// Drag laws: docs/coupling.md section 3 gives each formula, its variables and its source.
#include "coupling/drag/drag_laws.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>

namespace proppant::coupling::drag {

namespace {

double volume(double d) { return std::numbers::pi * d * d * d / 6.0; }

// Wen-Yu's single-sphere drag in the product form C_D Re (finite at Re = 0):
// C_D = 24/Re (1 + 0.15 Re^0.687) below Re = 1000, 0.44 above (docs/coupling.md eq. 3.3).
double cd_re_schiller_naumann(double re) {
  return re < 1000 ? 24.0 * (1.0 + 0.15 * std::pow(re, 0.687)) : 0.44 * re;
}
}  // namespace

double particle_reynolds(const DragInput& in) { return in.eps * in.rho_f * in.slip * in.d / in.mu; }

double stokes(const DragInput& in) { return 3.0 * std::numbers::pi * in.mu * in.d; }

// Ergun branch (eq. 3.2): beta = 150 alpha_s^2 mu / (eps d^2) + 1.75 alpha_s rho_f |u - v| / d,
// c = V beta / alpha_s.
double ergun(const DragInput& in) {
  const double as = 1.0 - in.eps;
  return volume(in.d) * (150.0 * as * in.mu / (in.eps * in.d * in.d) + 1.75 * in.rho_f * in.slip / in.d);
}

// Wen-Yu branch (eq. 3.3): beta = 3/4 C_D eps alpha_s rho_f |u - v| / d eps^-2.65, so
// c = V 3/4 C_D rho_f |u - v| eps^-1.65 / d, and C_D |u - v| = (C_D Re) mu / (eps rho_f d).
double wen_yu(const DragInput& in) {
  const double re = particle_reynolds(in);
  const double cd_slip = cd_re_schiller_naumann(re) * in.mu / (in.eps * in.rho_f * in.d);
  return volume(in.d) * 0.75 * cd_slip * in.rho_f * std::pow(in.eps, -1.65) / in.d;
}

double gidaspow(const DragInput& in) { return 1.0 - in.eps > 0.2 ? ergun(in) : wen_yu(in); }

// Huilin & Gidaspow (2003) blend (eq. 3.4).
double gidaspow_blend(const DragInput& in) {
  const double psi = 0.5 + std::atan(262.5 * (1.0 - in.eps - 0.2)) / std::numbers::pi;
  return (1.0 - psi) * wen_yu(in) + psi * ergun(in);
}

// Di Felice (1994), eq. 3.5: F = 1/2 rho_f C_D (pi d^2/4) eps^2 |u - v| (u - v) eps^-chi with
// C_D = (0.63 + 4.8 / sqrt(Re))^2 (Dallavalle), so c = pi/8 rho_f d^2 C_D |u - v| eps^(2-chi),
// and C_D |u - v| = (0.63 sqrt(Re) + 4.8)^2 mu / (eps rho_f d).
double di_felice(const DragInput& in) {
  const double re = particle_reynolds(in);
  const double s = 0.63 * std::sqrt(re) + 4.8;
  const double cd_slip = s * s * in.mu / (in.eps * in.rho_f * in.d);
  // chi -> 3.7 as Re -> 0 (the Gaussian term vanishes); below 1e-12 log10 is not worth taking.
  const double l = re > 1e-12 ? 1.5 - std::log10(re) : 1e6;
  const double chi = 3.7 - 0.65 * std::exp(-0.5 * l * l);
  return std::numbers::pi / 8.0 * in.rho_f * in.d * in.d * cd_slip * std::pow(in.eps, 2.0 - chi);
}

// Beetstra, van der Hoef & Kuipers (2007), eq. 3.6: F_d = 3 pi mu d eps (u - v) F(phi, Re),
// Re = eps rho_f |u - v| d / mu.
double beetstra(const DragInput& in) {
  const double phi = 1.0 - in.eps, e = in.eps;
  const double re = particle_reynolds(in);
  const double f0 = 10.0 * phi / (e * e) + e * e * (1.0 + 1.5 * std::sqrt(phi));
  double f1 = 0;
  if (re > 0) {
    const double num = 1.0 / e + 3.0 * phi * e + 8.4 * std::pow(re, -0.343);
    const double den = 1.0 + std::pow(10.0, 3.0 * phi) * std::pow(re, -(1.0 + 4.0 * phi) / 2.0);
    f1 = 0.413 * re / (24.0 * e * e) * num / den;
  }
  return 3.0 * std::numbers::pi * in.mu * in.d * e * (f0 + f1);
}

namespace {
constexpr std::array<DragLawInfo, 5> kLaws{{
    {"gidaspow", &gidaspow,
     "Ergun above alpha_s = 0.2, Wen-Yu (Schiller-Naumann C_D, eps^-2.65) below; the thesis's law",
     "D. Gidaspow, Multiphase Flow and Fluidization, Academic Press 1994; C.Y. Wen, Y.H. Yu, "
     "Chem. Eng. Prog. Symp. Ser. 62 (1966) 100; S. Ergun, Chem. Eng. Prog. 48 (1952) 89"},
    {"gidaspow_blend", &gidaspow_blend,
     "Gidaspow's two branches joined by an arctan switch around alpha_s = 0.2 (continuous)",
     "L. Huilin, D. Gidaspow, Ind. Eng. Chem. Res. 42 (2003) 5354"},
    {"di_felice", &di_felice,
     "Dallavalle single-sphere C_D times eps^-chi, chi = 3.7 - 0.65 exp(-(1.5 - log10 Re)^2/2)",
     "R. Di Felice, Int. J. Multiphase Flow 20 (1994) 153"},
    {"beetstra", &beetstra,
     "lattice-Boltzmann fit F(phi, Re) of random arrays of spheres, Re up to 1000, phi up to 0.6",
     "R. Beetstra, M.A. van der Hoef, J.A.M. Kuipers, AIChE J. 53 (2007) 489"},
    {"stokes", &stokes,
     "isolated sphere in creeping flow, 3 pi mu d, no eps or Re dependence (verification)",
     "G.G. Stokes, Trans. Camb. Phil. Soc. 9 (1851) 8"},
}};
}  // namespace

std::span<const DragLawInfo> drag_laws() { return kLaws; }

const DragLawInfo* find_drag_law(std::string_view name) {
  for (const auto& l : kLaws)
    if (l.name == name) return &l;
  return nullptr;
}

std::string drag_law_names() {
  std::string s;
  for (const auto& l : kLaws) {
    if (!s.empty()) s += ", ";
    s += l.name;
  }
  return s;
}

}  // namespace proppant::coupling::drag
