// Collision operators on one lane block (lbm/collision.hpp): conservation, and the identities
// that tie TRT and regularized to BGK.
#include <doctest/doctest.h>

#include <algorithm>
#include <random>

#include "lbm/collision.hpp"
#include "lbm/collision_central.hpp"
#include "lbm/collision_recursive.hpp"

using namespace proppant::lbm;

namespace {

// A block whose lanes hold equilibrium + random perturbation, with moments filled in like the
// kernel does (u = (j + F/2)/rho).
LaneBlock<double> make_block(bool force, unsigned seed) {
  LaneBlock<double> b{};
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> uni(-1, 1);
  for (int l = 0; l < kLanes; ++l) {
    double f[kQ], rho = 0, j[3] = {};
    for (int q = 0; q < kQ; ++q) {
      f[q] = equilibrium<double>(q, 1.0, 0.03 * uni(rng), 0.03 * uni(rng), 0.03 * uni(rng)) * (1 + 0.01 * uni(rng));
      rho += f[q];
      for (int a = 0; a < 3; ++a) j[a] += kC[q][a] * f[q];
      b.f[q][l] = f[q];
    }
    const double F[3] = {force ? 1e-4 * uni(rng) : 0, force ? 1e-4 * uni(rng) : 0, force ? 1e-4 * uni(rng) : 0};
    b.rho[l] = rho;
    b.fx[l] = F[0]; b.fy[l] = F[1]; b.fz[l] = F[2];
    b.ux[l] = (j[0] + 0.5 * F[0]) / rho;
    b.uy[l] = (j[1] + 0.5 * F[1]) / rho;
    b.uz[l] = (j[2] + 0.5 * F[2]) / rho;
    b.ieps[l] = 1.0;
    b.omega[l] = 1.0 / (0.51 + 0.1 * l);
    b.omega_minus[l] = 1.0 / (0.5 + (3.0 / 16) / (1.0 / b.omega[l] - 0.5));
    b.omega_bulk[l] = b.omega[l];  // no separate trace relaxation unless a test sets it
    for (int q = 0; q < kQ; ++q) b.feq[q][l] = equilibrium<double>(q, rho, b.ux[l], b.uy[l], b.uz[l]);
    for (int m = 0; m < 6; ++m) {
      b.pi[m][l] = 0;
      for (int q = 0; q < kQ; ++q) b.pi[m][l] += kC[q][kPiA[m]] * kC[q][kPiB[m]] * (b.f[q][l] - b.feq[q][l]);
    }
  }
  return b;
}

template <class Op, bool kForce>
void check_conservation() {
  LaneBlock<double> b = make_block(kForce, 3);
  double rho0[kLanes], j0[3][kLanes];
  for (int l = 0; l < kLanes; ++l) {
    rho0[l] = 0;
    for (int a = 0; a < 3; ++a) j0[a][l] = 0;
    for (int q = 0; q < kQ; ++q) {
      rho0[l] += b.f[q][l];
      for (int a = 0; a < 3; ++a) j0[a][l] += kC[q][a] * b.f[q][l];
    }
  }
  Op::template collide<double, kForce>(b);
  for (int l = 0; l < kLanes; ++l) {
    double rho = 0, j[3] = {};
    for (int q = 0; q < kQ; ++q) {
      rho += b.f[q][l];
      for (int a = 0; a < 3; ++a) j[a] += kC[q][a] * b.f[q][l];
    }
    CHECK(rho == doctest::Approx(rho0[l]).epsilon(1e-14));
    const double F[3] = {b.fx[l], b.fy[l], b.fz[l]};
    for (int a = 0; a < 3; ++a) CHECK(j[a] == doctest::Approx(j0[a][l] + F[a]).epsilon(1e-12));
  }
}

}  // namespace

TEST_CASE("collision: BGK, TRT and regularized conserve mass and add F to momentum") {
  check_conservation<BGK, false>();
  check_conservation<BGK, true>();
  check_conservation<TRT, false>();
  check_conservation<TRT, true>();
  check_conservation<Regularized, false>();
  check_conservation<Regularized, true>();
  check_conservation<RecursiveRegularized, false>();
  check_conservation<RecursiveRegularized, true>();
  check_conservation<CentralMoment, false>();
  check_conservation<CentralMoment, true>();
}

TEST_CASE("collision: TRT with omega- = omega+ is BGK") {
  LaneBlock<double> a = make_block(true, 5);
  for (int l = 0; l < kLanes; ++l) a.omega_minus[l] = a.omega[l];
  LaneBlock<double> b = a;
  BGK::collide<double, true>(a);
  TRT::collide<double, true>(b);
  for (int q = 0; q < kQ; ++q)
    for (int l = 0; l < kLanes; ++l) CHECK(a.f[q][l] == doctest::Approx(b.f[q][l]).epsilon(1e-14));
}

TEST_CASE("collision: regularized equals BGK when f - feq is purely second order") {
  LaneBlock<double> a = make_block(false, 9);
  for (int l = 0; l < kLanes; ++l) {
    // Replace f by feq + its own second-order Hermite projection.
    const double tr = a.pi[0][l] + a.pi[1][l] + a.pi[2][l];
    for (int q = 0; q < kQ; ++q) {
      const auto& c = kC[q];
      const double qpi = c[0] * c[0] * a.pi[0][l] + c[1] * c[1] * a.pi[1][l] + c[2] * c[2] * a.pi[2][l] +
                         2 * (c[0] * c[1] * a.pi[3][l] + c[0] * c[2] * a.pi[4][l] + c[1] * c[2] * a.pi[5][l]) - tr / 3;
      a.f[q][l] = a.feq[q][l] + 4.5 * kW[q] * qpi;
    }
  }
  LaneBlock<double> b = a;
  BGK::collide<double, false>(a);
  Regularized::collide<double, false>(b);
  for (int q = 0; q < kQ; ++q)
    for (int l = 0; l < kLanes; ++l) CHECK(a.f[q][l] == doctest::Approx(b.f[q][l]).epsilon(1e-13));
}

namespace {
// Second moments sum_q f_q c_qa c_qb of every lane, and the D3Q19 third moment sum f cx cx cy.
void moments(const LaneBlock<double>& b, double pi[6][kLanes], double m3[kLanes]) {
  for (int l = 0; l < kLanes; ++l) {
    m3[l] = 0;
    for (int m = 0; m < 6; ++m) pi[m][l] = 0;
    for (int q = 0; q < kQ; ++q) {
      for (int m = 0; m < 6; ++m) pi[m][l] += kC[q][kPiA[m]] * kC[q][kPiB[m]] * b.f[q][l];
      m3[l] += kC[q][0] * kC[q][0] * kC[q][1] * b.f[q][l];
    }
  }
}
}  // namespace

TEST_CASE("collision: recursive regularized keeps the regularized second moment, changes the third") {
  LaneBlock<double> a = make_block(true, 11);
  LaneBlock<double> b = a;
  Regularized::collide<double, true>(a);
  RecursiveRegularized::collide<double, true>(b);
  double pa[6][kLanes], pb[6][kLanes], ma[kLanes], mb[kLanes];
  moments(a, pa, ma);
  moments(b, pb, mb);
  for (int l = 0; l < kLanes; ++l) {
    for (int m = 0; m < 6; ++m) CHECK(pb[m][l] == doctest::Approx(pa[m][l]).epsilon(1e-13));
    // Third order: rho ux^2 uy + (1 - omega)(2 ux Pi_xy + uy Pi_xx) (Malaspinas 2015), absent
    // from the projected operator beyond what its second-order equilibrium carries.
    const double w1 = 1 - b.omega[l];
    const double ux = b.ux[l], uy = b.uy[l], uz = b.uz[l], r = b.rho[l];
    const double a_xxy = r * ux * ux * uy + w1 * (2 * ux * b.pi[3][l] + uy * b.pi[0][l]);
    const double a_zzy = r * uz * uz * uy + w1 * (2 * uz * b.pi[5][l] + uy * b.pi[2][l]);
    // sum f H_xxy with H_xxy = cx^2 cy - c_s^2 cy. On D3Q19 H_xxy and H_yzz are not orthogonal
    // (sum w H_xxy H_yzz = -1/27 against the norm 2/27), so the moment is a_xxy - a_yzz / 2.
    double jy = 0;
    for (int q = 0; q < kQ; ++q) jy += kC[q][1] * b.f[q][l];
    CHECK(mb[l] - jy / 3.0 == doctest::Approx(a_xxy - 0.5 * a_zzy).epsilon(1e-12));
  }
}

TEST_CASE("collision: recursive regularized equals regularized at rest") {
  LaneBlock<double> a = make_block(false, 13);
  for (int l = 0; l < kLanes; ++l) a.ux[l] = a.uy[l] = a.uz[l] = 0;  // third-order terms vanish
  LaneBlock<double> b = a;
  Regularized::collide<double, false>(a);
  RecursiveRegularized::collide<double, false>(b);
  for (int q = 0; q < kQ; ++q)
    for (int l = 0; l < kLanes; ++l) CHECK(b.f[q][l] == doctest::Approx(a.f[q][l]).epsilon(1e-14));
}

TEST_CASE("collision: trace relaxation relaxes only the trace of Pi^neq at omega_bulk, both regularized operators") {
  // With forcing: mass, momentum (+F) and the trace-free part of the post-collision second
  // moment are those of omega_bulk = omega; the trace of the post-collision non-equilibrium
  // second moment is (1 - omega_bulk) tr Pi^neq plus the trace of the Guo source's part,
  // (1 - omega_bulk / 2) 2 u.F.
  auto check = [](auto op) {
    using Op = decltype(op);
    LaneBlock<double> a = make_block(true, 17);
    LaneBlock<double> b = a;
    for (int l = 0; l < kLanes; ++l) b.omega_bulk[l] = 1.0;
    const LaneBlock<double> in = a;
    Op::template collide<double, true>(a);
    Op::template collide<double, true>(b);
    double pa[6][kLanes], pb[6][kLanes], ma[kLanes], mb[kLanes];
    moments(a, pa, ma);
    moments(b, pb, mb);
    for (int l = 0; l < kLanes; ++l) {
      double ra = 0, rb = 0, ja[3] = {}, jb[3] = {};
      for (int q = 0; q < kQ; ++q) {
        ra += a.f[q][l]; rb += b.f[q][l];
        for (int c = 0; c < 3; ++c) { ja[c] += kC[q][c] * a.f[q][l]; jb[c] += kC[q][c] * b.f[q][l]; }
      }
      CHECK(rb == doctest::Approx(ra).epsilon(1e-14));
      for (int c = 0; c < 3; ++c) CHECK(jb[c] == doctest::Approx(ja[c]).epsilon(1e-13));
      const double tra = pa[0][l] + pa[1][l] + pa[2][l], trb = pb[0][l] + pb[1][l] + pb[2][l];
      for (int m = 0; m < 3; ++m) CHECK(pb[m][l] - trb / 3 == doctest::Approx(pa[m][l] - tra / 3).epsilon(1e-12));
      for (int m = 3; m < 6; ++m) CHECK(pb[m][l] == doctest::Approx(pa[m][l]).epsilon(1e-12));
      // Trace of the equilibrium second moment: 3 c_s^2 rho + rho u.u (eps = 1).
      const double uu = in.ux[l] * in.ux[l] + in.uy[l] * in.uy[l] + in.uz[l] * in.uz[l];
      const double uF = in.ux[l] * in.fx[l] + in.uy[l] * in.fy[l] + in.uz[l] * in.fz[l];
      const double tr_eq = in.rho[l] + in.rho[l] * uu, tr_ne = in.pi[0][l] + in.pi[1][l] + in.pi[2][l];
      CHECK(trb == doctest::Approx(tr_eq + 0.0 * tr_ne + 0.5 * 2 * uF).epsilon(1e-12));
      CHECK(tra == doctest::Approx(tr_eq + (1 - in.omega[l]) * tr_ne + (1 - 0.5 * in.omega[l]) * 2 * uF).epsilon(1e-12));
    }
  };
  check(Regularized{});
  check(RecursiveRegularized{});
  check(CentralMoment{});
}

TEST_CASE("collision: central moment keeps the regularized second moment, sets the third central moments to zero and the fourth moments free of the D3Q19 aliasing") {
  // With forcing and trace relaxation. Post-collision: sum f c_a c_b as the regularized
  // operator; with K_ab = M_ab - rho u_a u_b, sum f c_a^2 c_b = 2 u_a K_ab + u_b K_aa + rho u_a^2 u_b
  // (third central moments 0) and sum f c_a^2 c_b^2 = (M_aa + M_bb)/3 - rho/9. The second-order
  // equilibrium alone gives M_xxyy = rho/9 + rho (ux^2 + uy^2)/3 - rho uz^2/6: the -rho uz^2/6
  // (-M_zz/6 in general) is what this removes.
  LaneBlock<double> a = make_block(true, 19);
  for (int l = 0; l < kLanes; ++l) a.omega_bulk[l] = 1.0;
  LaneBlock<double> b = a;
  Regularized::collide<double, true>(a);
  CentralMoment::collide<double, true>(b);
  for (int l = 0; l < kLanes; ++l) {
    double M2a[3][3] = {}, M2b[3][3] = {}, M3[3][3] = {}, M4[3][3] = {}, j[3] = {}, rho = 0;
    for (int q = 0; q < kQ; ++q) {
      const auto& c = kC[q];
      rho += b.f[q][l];
      for (int x = 0; x < 3; ++x) {
        j[x] += c[x] * b.f[q][l];
        for (int y = 0; y < 3; ++y) {
          M2a[x][y] += c[x] * c[y] * a.f[q][l];
          M2b[x][y] += c[x] * c[y] * b.f[q][l];
          M3[x][y] += c[x] * c[x] * c[y] * b.f[q][l];
          M4[x][y] += c[x] * c[x] * c[y] * c[y] * b.f[q][l];
        }
      }
    }
    const double u[3] = {b.ux[l], b.uy[l], b.uz[l]}, r = b.rho[l], F[3] = {b.fx[l], b.fy[l], b.fz[l]};
    CHECK(rho == doctest::Approx(r).epsilon(1e-14));
    for (int x = 0; x < 3; ++x) CHECK(j[x] == doctest::Approx(r * u[x] + 0.5 * F[x]).epsilon(1e-12));
    double K[3][3];
    for (int x = 0; x < 3; ++x)
      for (int y = 0; y < 3; ++y) {
        CHECK(M2b[x][y] == doctest::Approx(M2a[x][y]).epsilon(1e-13));
        K[x][y] = M2b[x][y] - r * u[x] * u[y];
      }
    for (int x = 0; x < 3; ++x)
      for (int y = 0; y < 3; ++y) {
        if (x == y) continue;
        CHECK(M3[x][y] == doctest::Approx(2 * u[x] * K[x][y] + u[y] * K[x][x] + r * u[x] * u[x] * u[y]).epsilon(1e-12));
        CHECK(M4[x][y] == doctest::Approx((M2b[x][x] + M2b[y][y]) / 3 - r / 9).epsilon(1e-12));
      }
  }
}
