#pragma once
// Drag laws of the unresolved coupling (docs/coupling.md section 3).
//
// Every law is a pure free function with one signature: DragInput -> the per-particle linear
// drag coefficient c (kg/s), so that the drag force on the particle is F_d = c (u_f - v), with
// u_f the interstitial fluid velocity interpolated at the particle and v the particle velocity.
// c is what the DEM's exact drag relaxation takes (dem::DemSystem::drag_coefficient()).
//
// c relates to the momentum-exchange coefficient beta of two-fluid models (force per unit
// volume beta (u_f - v)) by c = V_p beta / alpha_s (docs/coupling.md eq. 3.1); the laws are
// written in whichever form their paper uses and converted once.
//
// Adding a law = one function + one row of drag_laws(); the case loader, setup, verify and
// --help read that table.
#include <span>
#include <string>
#include <string_view>

namespace proppant::coupling::drag {

struct DragInput {
  double d = 0;        // particle diameter, m (the primary grain's, also for a coarse-grained parcel)
  double slip = 0;     // |u_f - v|, m/s, interstitial fluid velocity minus particle velocity
  double eps = 1;      // fluid fraction at the particle (already floored for drag), 0 < eps <= 1
  double mu = 1e-3;    // dynamic viscosity of the fluid at the particle, Pa s
  double rho_f = 1000; // fluid density, kg/m^3
};

using DragLaw = double (*)(const DragInput&);

// Particle Reynolds number on the superficial slip, Re = eps rho_f |u_f - v| d / mu (the one
// that Gidaspow, Di Felice and Beetstra use).
double particle_reynolds(const DragInput& in);

// Stokes drag of an isolated sphere, c = 3 pi mu d (reference, tests, verification).
double stokes(const DragInput& in);
// Gidaspow (1994) as in the thesis: Ergun for alpha_s > 0.2, Wen-Yu below
// (C_D = 24/Re (1 + 0.15 Re^0.687) for Re < 1000, 0.44 above, eps^-2.65). Discontinuous at 0.2.
double gidaspow(const DragInput& in);
// The same two branches blended with Huilin & Gidaspow's (2003) arctan switch
// psi = 1/2 + atan(262.5 (alpha_s - 0.2)) / pi: c = (1 - psi) c_WenYu + psi c_Ergun.
double gidaspow_blend(const DragInput& in);
// Di Felice (1994): single-sphere Dallavalle C_D = (0.63 + 4.8/sqrt(Re))^2 on the superficial
// slip, times eps^-chi, chi = 3.7 - 0.65 exp(-(1.5 - log10 Re)^2 / 2).
double di_felice(const DragInput& in);
// Beetstra, van der Hoef & Kuipers (2007): lattice-Boltzmann fit of the normalized drag
// F(phi, Re), F_d = 3 pi mu d eps (u_f - v) F.
double beetstra(const DragInput& in);

// The branches, exposed for tests and the blend.
double ergun(const DragInput& in);
double wen_yu(const DragInput& in);

struct DragLawInfo {
  std::string_view name;       // as written in a case file: [coupling] drag = "..."
  DragLaw fn;
  std::string_view summary;    // one line for --help and check
  std::string_view reference;  // the paper
};

// The one table of selectable drag laws.
std::span<const DragLawInfo> drag_laws();
// nullptr if no law has that name.
const DragLawInfo* find_drag_law(std::string_view name);
// "gidaspow, gidaspow_blend, ..." for error messages and --help.
std::string drag_law_names();

}  // namespace proppant::coupling::drag
