// Drag laws against values computed by hand from the published formulas (docs/coupling.md
// section 3). Each expected value is written out step by step in the comment above it; the
// law's code computes it a different way (C_D Re product form, c = V beta / alpha_s).
#include <doctest/doctest.h>

#include <cmath>
#include <numbers>

#include "coupling/drag/drag_laws.hpp"

using namespace proppant::coupling::drag;

namespace {
// 0.65 mm sand (the thesis's grain) in water, slip 1 cm/s.
DragInput sand(double eps) {
  DragInput in;
  in.d = 0.65e-3;
  in.slip = 0.01;
  in.eps = eps;
  in.mu = 1e-3;
  in.rho_f = 1000;
  return in;
}
}  // namespace

TEST_CASE("drag law gidaspow takes Wen-Yu below alpha_s = 0.2 (hand value)") {
  // eps = 0.9: Re = 0.9 * 1000 * 0.01 * 0.65e-3 / 1e-3 = 5.85
  // C_D = 24/5.85 (1 + 0.15 * 5.85^0.687) = 4.1026 * 1.50479 = 6.17358
  // beta = 3/4 C_D eps alpha_s rho |w| / d eps^-2.65
  //      = 0.75 * 6.17358 * 0.9 * 0.1 * 1000 * 0.01 / 0.65e-3 * 0.9^-2.65 = 6410.5 * 1.32245... kg/m^3/s
  // c = V beta / alpha_s, V = pi d^3 / 6 = 1.43793e-10 m^3  ->  c = 1.218774e-5 kg/s
  CHECK(gidaspow(sand(0.9)) == doctest::Approx(1.2187743e-5).epsilon(1e-6));
  CHECK(wen_yu(sand(0.9)) == doctest::Approx(1.2187743e-5).epsilon(1e-6));
}

TEST_CASE("drag law gidaspow takes Ergun above alpha_s = 0.2 (hand value)") {
  // eps = 0.6, alpha_s = 0.4:
  // beta = 150 alpha_s^2 mu / (eps d^2) + 1.75 alpha_s rho |w| / d
  //      = 150 * 0.16 * 1e-3 / (0.6 * 4.225e-7) + 1.75 * 0.4 * 1000 * 0.01 / 0.65e-3
  //      = 94674.6 + 10769.2 = 105443.8 kg/m^3/s
  // c = V beta / alpha_s = 1.43793e-10 * 105443.8 / 0.4 = 3.790528e-5 kg/s
  CHECK(gidaspow(sand(0.6)) == doctest::Approx(3.7905279e-5).epsilon(1e-6));
  CHECK(ergun(sand(0.6)) == doctest::Approx(3.7905279e-5).epsilon(1e-6));
}

TEST_CASE("drag law wen_yu uses C_D = 0.44 above Re = 1000") {
  // d = 2 mm, slip 1 m/s, eps = 1: Re = 2000; c = V 3/4 * 0.44 * rho |w| / d
  //   = 4.18879e-9 * 0.75 * 0.44 * 1000 * 1 / 2e-3 = 6.911504e-4 kg/s
  DragInput in = sand(1.0);
  in.d = 2e-3;
  in.slip = 1.0;
  CHECK(wen_yu(in) == doctest::Approx(6.911504e-4).epsilon(1e-6));
}

TEST_CASE("drag law wen_yu tends to Stokes drag for an isolated sphere at vanishing Re") {
  // C_D Re -> 24 and eps = 1: c -> V 3/4 * 24 mu / d^2 = 3 pi mu d.
  DragInput in = sand(1.0);
  in.slip = 0;
  CHECK(wen_yu(in) == doctest::Approx(3 * std::numbers::pi * in.mu * in.d).epsilon(1e-12));
  CHECK(gidaspow_blend(in) == doctest::Approx(3 * std::numbers::pi * in.mu * in.d).epsilon(1e-4));  // psi(0) ~ 3e-4
}

TEST_CASE("drag law gidaspow_blend is the mean of the branches at alpha_s = 0.2 and continuous") {
  // psi = 1/2 + atan(0)/pi = 1/2 at eps = 0.8: Wen-Yu c = 1.621820e-5 (Re = 5.2,
  // C_D = 24/5.2 (1 + 0.15 * 5.2^0.687)), Ergun c = V (150 * 0.2 * 1e-3 / (0.8 * 4.225e-7) +
  // 1.75 * 1000 * 0.01 / 0.65e-3) = 1.663408e-5; mean 1.642614e-5 kg/s.
  CHECK(gidaspow_blend(sand(0.8)) == doctest::Approx(1.6426141e-5).epsilon(1e-6));
  // Gidaspow jumps at the switch; the blend does not.
  const double jump = std::abs(gidaspow(sand(0.8 - 1e-9)) - gidaspow(sand(0.8 + 1e-9)));
  const double step = std::abs(gidaspow_blend(sand(0.8 - 1e-9)) - gidaspow_blend(sand(0.8 + 1e-9)));
  CHECK(jump > 1e-7);
  CHECK(step < 1e-11);
}

TEST_CASE("drag law di_felice matches the hand value of the paper's formula") {
  // eps = 0.9: Re = 5.85, C_D = (0.63 + 4.8 / sqrt(5.85))^2 = (0.63 + 1.98456)^2 = 6.83590
  // chi = 3.7 - 0.65 exp(-(1.5 - log10 5.85)^2 / 2) = 3.7 - 0.65 exp(-(0.73283)^2/2) = 3.20307
  // F = 1/2 rho C_D pi d^2/4 (eps |w|)^2 eps^-chi
  //   = 0.5 * 1000 * 6.83590 * 3.31831e-7 * 8.1e-5 * 0.9^-3.20307 = 1.287455e-7 N;  c = F / |w|
  CHECK(di_felice(sand(0.9)) == doctest::Approx(1.2874549e-5).epsilon(1e-6));
}

TEST_CASE("drag law beetstra matches the hand value of the paper's formula") {
  // eps = 0.7, phi = 0.3: Re = 0.7 * 1000 * 0.01 * 0.65e-3 / 1e-3 = 4.55
  // F0 = 10 phi/(1-phi)^2 + (1-phi)^2 (1 + 1.5 sqrt(phi)) = 6.12245 + 0.49 * 1.82158 = 7.01503
  // F1 = 0.413 Re / (24 (1-phi)^2) * (1/(1-phi) + 3 phi (1-phi) + 8.4 Re^-0.343)
  //      / (1 + 10^(3 phi) Re^(-(1 + 4 phi)/2)) = 0.159801 * 6.61926 / 2.34635 = 0.450815
  // c = 3 pi mu d eps (F0 + F1) = 6.12611e-6 * 0.7 * 7.46584 = 3.201557e-5 kg/s
  CHECK(beetstra(sand(0.7)) == doctest::Approx(3.2015566e-5).epsilon(1e-6));
  // Isolated sphere in creeping flow: F -> 1.
  DragInput in = sand(1.0);
  in.slip = 0;
  CHECK(beetstra(in) == doctest::Approx(3 * std::numbers::pi * in.mu * in.d).epsilon(1e-12));
}

TEST_CASE("drag law table has unique names, each found, with summary and reference") {
  const auto laws = drag_laws();
  CHECK(laws.size() >= 4);
  for (const auto& l : laws) {
    CHECK(find_drag_law(l.name) == &l);
    CHECK(!l.summary.empty());
    CHECK(!l.reference.empty());
    CHECK(l.fn(sand(0.7)) > 0);
  }
  CHECK((find_drag_law("gidaspow")->fn == &gidaspow));
  CHECK(find_drag_law("no_such_law") == nullptr);
  CHECK(drag_law_names().find("di_felice") != std::string::npos);
}
