#pragma once
// Power-law (Ostwald-de Waele) relaxation, docs/physics.md section 2, in lattice units:
//   nu(gamma) = k * gamma^(n-1), clamped to [nu_min, nu_max]   (kinematic, rho_f absorbed in k)
//   tau = 1/2 + nu / c_s^2 = 1/2 + 3 nu.
// The shear rate comes from the non-equilibrium second moment: with P = |dev Pi1|_F (Frobenius
// norm of the trace-free part of Pi^neq plus the Guo correction; the trace is compressibility
// noise, not shear), S = -Pi1 / (2 rho c_s^2 tau) gives
//   gamma = sqrt(2 S:S) = A / tau,   A = 3 P / (sqrt(2) rho).
// tau depends on gamma, so gamma * tau(gamma) = A is implicit. For a general n it has no closed
// form (only n = 1/2, 1, 2 do), so it is solved per cell by Newton's method on
//   h(x) = e^x / 2 + 3 k e^(n x) - A,   x = ln gamma,
// which is increasing and convex in x. Starting at or right of the root, Newton then decreases
// monotonically to it; the start x0 = ln min(2A, (A / 3k)^(1/n)) is always >= the root (each term
// alone is <= A) and within ln(2)/n of it (bracket()); a step from the left lands right of the
// root (convexity), so all later steps are monotone. That bracketed Newton (shear_rate()) is the
// reference and the fallback. The kernel itself (warm_tau()) takes two vectorized Halley steps
// from the last step's ln gamma (the flow changes little per step, so the start is close):
// 4 exponentials per cell and no logarithm (A comes from a sqrt). A block with a cell whose step
// was not below warm_tol (start transients, acoustic noise on cells of small A, a cell leaving a
// clamp) repeats the solve vectorized from the bracket (bracketed_tau()); a cell still not
// converged then gets the scalar bracketed Newton.
// The clamp is handled first: g(gamma) = gamma tau(gamma) is continuous and increasing, so
// comparing A with g at the two clamp corners decides the branch without iterating.
#include <algorithm>
#include <cmath>

#include "lbm/fast_math.hpp"

namespace proppant::lbm {

struct PowerLawParams {
  double k = 1.0;         // lattice consistency (kinematic): nu = k gamma^(n-1)
  double n = 1.0;         // flow index
  double nu_min = 0.0;    // lattice kinematic viscosity clamp
  double nu_max = 1e30;
};

// Precomputed corners of the clamped curve, built once per run.
struct PowerLaw {
  PowerLawParams p;
  double gamma_lo = 0, gamma_hi = 0;  // shear rates at the clamp corners (lo < hi)
  double tau_lo = 0, tau_hi = 0;      // tau on the clamped branches gamma <= lo, gamma >= hi
  double g_lo = 0, g_hi = 0;          // gamma * tau at the corners
  double three_k = 0, inv_n = 1, ln_3k = 0, ln_6k = 0, n_three_k = 0, nn_three_k = 0;
  double ln_gamma_lo = -700, ln_gamma_hi = 700;  // warm start stored for clamped cells
  // Kernel solve (warm_tau): accepted when the Halley step |dx| is below this. Halley's error
  // after the step is C dx^3 with C = (h''/2h')^2 - h'''/6h'; for this h, h^(m)/h' lies in
  // [n^(m-1), 1], so |C| <= 1/4 and the error left in ln gamma is below 2.5e-10.
  double warm_tol = 1e-3;
  double warm_first_tol = 0.25;  // |dx| of warm_tau's first step (exp_small's range)
  int max_iter = 30;
  // Stop when |dx| < tol: Newton is quadratic here, so the error left is about dx^2 / 2 < 1e-12.
  double tol = 1e-6;

  PowerLaw() = default;
  explicit PowerLaw(const PowerLawParams& q) : p(q) {
    three_k = 3.0 * p.k;
    inv_n = 1.0 / p.n;
    ln_3k = std::log(three_k);
    ln_6k = std::log(2.0 * three_k);
    const double ga = corner(p.nu_max), gb = corner(p.nu_min);
    // For n < 1 viscosity falls with shear rate: nu_max is reached at the low corner.
    const bool thinning = p.n < 1.0;
    gamma_lo = std::min(ga, gb);
    gamma_hi = std::max(ga, gb);
    tau_lo = 0.5 + 3.0 * (thinning ? p.nu_max : p.nu_min);
    tau_hi = 0.5 + 3.0 * (thinning ? p.nu_min : p.nu_max);
    g_lo = gamma_lo * tau_lo;
    g_hi = gamma_hi * tau_hi;
    n_three_k = p.n * three_k;
    nn_three_k = p.n * n_three_k;
    if (gamma_lo > 0) ln_gamma_lo = std::clamp(std::log(gamma_lo), -700.0, 700.0);
    if (gamma_hi < 1e300) ln_gamma_hi = std::clamp(std::log(gamma_hi), -700.0, 700.0);
  }

  double corner(double nu) const {
    if (nu <= 0) return p.n < 1.0 ? 1e300 : 0.0;
    if (nu >= 1e29) return p.n < 1.0 ? 0.0 : 1e300;
    return std::pow(nu / p.k, 1.0 / (p.n - 1.0));
  }

  double viscosity(double gamma) const {
    return std::clamp(p.k * std::pow(gamma, p.n - 1.0), p.nu_min, p.nu_max);
  }

  // Root bracket in x = ln gamma for the unclamped branch: at the root one of the two terms of
  // h is >= A/2, so  min(ln A, ln(A/6k)/n) <= x* <= min(ln 2A, ln(A/3k)/n) =: x0, a width of at
  // most ln(2)/n.
  [[gnu::always_inline]] void bracket(double A, double& xlo, double& x0) const { bracket_log(fast_log(A), xlo, x0); }
  [[gnu::always_inline]] void bracket_log(double la, double& xlo, double& x0) const {
    xlo = vmin(la, (la - ln_6k) * inv_n);
    x0 = vmin(la + 0.6931471805599453, (la - ln_3k) * inv_n);
  }
  // One Newton step on h(x) = e^x/2 + 3k e^(nx) - A, kept <= x0; returns the step taken.
  [[gnu::always_inline]] double newton_step(double A, double x0, double& x) const {
    const double ex = fast_exp(x), enx = fast_exp(p.n * x);
    const double dx = (0.5 * ex + three_k * enx - A) / (0.5 * ex + p.n * three_k * enx);
    x = vmin(x - dx, x0);
    return dx;
  }
  // tau on the clamped branches, or 0 when A lies on the power-law branch.
  // (Members are read unconditionally so the selects if-convert and the kernel loop vectorizes.)
  [[gnu::always_inline]] double clamped_tau(double A) const {
    const double lo = tau_lo, hi = tau_hi, glo = g_lo, ghi = g_hi;
    const double upper = vless(A, ghi) ? 0.0 : hi;
    return vless(glo, A) ? upper : lo;
  }

  // The Halley step on h from x with ex = e^x, enx = e^(nx) (cubic convergence; h, h' and h''
  // share the two exponentials):  dx = 2 h h' / (2 h'^2 - h h''),  x <- x - dx.
  [[gnu::always_inline]] double halley_dx(double A, double ex, double enx) const {
    const double h = 0.5 * ex + three_k * enx - A;
    const double h1 = 0.5 * ex + n_three_k * enx, h2 = 0.5 * ex + nn_three_k * enx;
    return 2.0 * h * h1 / (2.0 * h1 * h1 - h * h2);
  }
  // One Halley step with both exponentials evaluated at x. Sets ex = e^x; returns dx.
  [[gnu::always_inline]] double halley_step(double A, double& x, double& ex) const {
    ex = fast_exp(x);
    const double dx = halley_dx(A, ex, fast_exp(p.n * x));
    x -= dx;
    return dx;
  }
  // e^t for |t| <= warm_first_tol = 0.25 by its Taylor series to t^10 (remainder
  // 0.25^11 / 11! < 7e-15 relative).
  [[gnu::always_inline]] static double exp_small(double t) { return exp_taylor<10>(t); }

  // The kernel's per-cell solve, branch-free so the lane loop vectorizes. From x (in: the warm
  // start, clipped to [-700, 700]; out: the new warm start, the corner's ln gamma on a clamped
  // branch) two Halley steps. Only the first evaluates exponentials: the second gets
  // e^(x - dx1) = e^x e^(-dx1) (and e^(n(x - dx1)) alike) from exp_small, which is exact to
  // round-off when |dx1| <= warm_first_tol, a condition of acceptance; the final gamma =
  // e^(x - dx2) likewise: two fewer exponentials per cell (docs/lbm.md "Power law"). Returns
  // tau, or 0 when a step was not small enough (or not finite).
  // Two steps: with one, 70 % of the cells of the decaying Taylor-Green box (bench lbm) are
  // rejected (their ln gamma moves by more than 1e-3 per step under its acoustic waves).
  [[gnu::always_inline]] double warm_tau(double A, double& x) const {
    x = vmin(700.0, vmax(-700.0, x));
    double ex = fast_exp(x), enx = fast_exp(p.n * x);
    const double dx1 = halley_dx(A, ex, enx);
    x -= dx1;
    ex *= exp_small(-dx1);
    enx *= exp_small(-p.n * dx1);
    const double dx = halley_dx(A, ex, enx);
    x -= dx;
    const double gamma = ex * (1.0 - dx * (1.0 - dx * (0.5 - dx * (1.0 / 6.0))));
    const double tc = clamped_tau(A), tp = A / gamma;
    // Selects on doubles, one compare each (nested or bool selects defeat GCC's if-conversion).
    const double t_ok1 = vless(dx * dx, warm_tol * warm_tol) ? tp : 0.0;
    const double t_ok = vless(dx1 * dx1, warm_first_tol * warm_first_tol) ? t_ok1 : 0.0;
    const double corner = vless(A, g_hi) ? ln_gamma_lo : ln_gamma_hi;
    x = vless(0.0, tc) ? corner : x;
    return vless(0.0, tc) ? tc : t_ok;
  }

  // The retry for a lane warm_tau() did not accept, still branch-free: the warm start clipped
  // into the root bracket (within ln(2)/n of the root), two full Halley steps, then warm_tau()
  // (error bounds with |C| <= 1/4: 0.95 -> 0.21 -> 2.5e-3, so warm_tau's first step is far inside
  // warm_first_tol and its second below warm_tol). Same return convention as warm_tau().
  [[gnu::always_inline]] double bracketed_tau(double A, double x_prev, double& x) const {
    double xlo, x0;
    bracket_log(fast_log(vmax(A, 1e-300)), xlo, x0);
    x = vmin(x0, vmax(xlo, x_prev));
    double ex;
    halley_step(A, x, ex);
    halley_step(A, x, ex);
    return warm_tau(A, x);
  }

  // Converged shear rate for A = 3 |Pi1| / (sqrt 2 rho); `guess` > 0 is a warm start.
  // Sets tau = 1/2 + 3 nu(gamma) (clamped).
  double shear_rate(double A, double guess, double& tau) const {
    if (const double tc = clamped_tau(A); tc > 0) { tau = tc; return A / tc; }
    double xlo, x0;
    bracket(A, xlo, x0);
    double x = guess > 0 ? std::clamp(std::log(guess), xlo, x0) : x0;
    for (int it = 0; it < max_iter; ++it)
      if (std::abs(newton_step(A, x0, x)) < tol) break;
    const double gamma = fast_exp(x);
    tau = A / gamma;
    return gamma;
  }
};

}  // namespace proppant::lbm
