#pragma once
// Referee for the developed part of the thesis slot (docs/accuracy.md): fully developed laminar
// flow of a clamped power-law fluid in the rectangular duct e x H that the slot is once floor
// and ceiling are counted, solved as
//   d/dy (mu dU/dy) + d/dz (mu dU/dz) = -G,  U = 0 on the four walls,  mu = mu(|grad U|),
// by second-order finite differences on a uniform cell-centred grid (ny cells across e), Picard
// iteration on mu (under-relaxed by 1/2), G rescaled by (U / mean)^n until the mean velocity is U.
// Header-only (Eigen) so that the bench program and the LBM tests share it.
#include <Eigen/Sparse>
#include <cmath>
#include <vector>

namespace proppant::bench {

struct DuctFluid {
  double k = 0.0122, n = 0.727, mu_min = 0.001, mu_max = 0.6;  // the thesis fluid (Pa s^n, Pa s)
};

struct DuctReference {
  int ny = 0, nz = 0;
  double h = 0;          // cell size (m)
  double G = 0;          // developed pressure gradient (Pa/m) for the mean velocity asked
  std::vector<double> u; // velocity (m/s) at the cell centres, index j + ny k
  double at(int j, int k) const { return u[std::size_t(j) + std::size_t(ny) * std::size_t(k)]; }
  double mean() const { double m = 0; for (double v : u) m += v; return m / double(u.size()); }
};

inline DuctReference duct_reference(double e, double H, double U, int ny, const DuctFluid& fl = {}) {
  DuctReference r;
  r.ny = ny;
  r.h = e / ny;
  r.nz = int(std::lround(H / r.h));
  const int Ny = ny, Nz = r.nz, N = Ny * Nz;
  const double h = r.h;
  auto id = [&](int j, int kk) { return j + Ny * kk; };
  std::vector<double> u(N, 0.0), mu(N, 0.01);
  double G = 183;
  for (int it = 0; it < 400; ++it) {
    // face viscosity: arithmetic mean of the two cell values; wall at half a cell
    std::vector<Eigen::Triplet<double>> T;
    T.reserve(5 * N);
    Eigen::VectorXd b(N);
    for (int kk = 0; kk < Nz; ++kk)
      for (int j = 0; j < Ny; ++j) {
        const int c = id(j, kk);
        double diag = 0;
        auto face = [&](int jj, int k2) {
          if (jj < 0 || jj >= Ny || k2 < 0 || k2 >= Nz) { diag += 2 * mu[c] / (h * h); return; }
          const double m = 0.5 * (mu[c] + mu[id(jj, k2)]);
          diag += m / (h * h);
          T.emplace_back(c, id(jj, k2), -m / (h * h));
        };
        face(j - 1, kk); face(j + 1, kk); face(j, kk - 1); face(j, kk + 1);
        T.emplace_back(c, c, diag);
        b[c] = G;
      }
    Eigen::SparseMatrix<double> A(N, N);
    A.setFromTriplets(T.begin(), T.end());
    Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> solver(A);
    Eigen::VectorXd x = solver.solve(b);
    const double mean = x.mean();
    // shear rate per cell from central differences (at a wall: one-sided to U = 0 there)
    double change = 0;
    for (int kk = 0; kk < Nz; ++kk)
      for (int j = 0; j < Ny; ++j) {
        auto val = [&](int jj, int k2) { return (jj < 0 || jj >= Ny || k2 < 0 || k2 >= Nz) ? -x[id(j, kk)] : x[id(jj, k2)]; };
        const double dudy = (val(j + 1, kk) - val(j - 1, kk)) / (2 * h), dudz = (val(j, kk + 1) - val(j, kk - 1)) / (2 * h);
        const double gam = std::sqrt(dudy * dudy + dudz * dudz);
        double m = fl.k * std::pow(std::max(gam, 1e-12), fl.n - 1);
        m = std::min(std::max(m, fl.mu_min), fl.mu_max);
        const double mnew = 0.5 * mu[id(j, kk)] + 0.5 * m;
        change = std::max(change, std::abs(mnew - mu[id(j, kk)]) / mnew);
        mu[id(j, kk)] = mnew;
      }
    for (int i = 0; i < N; ++i) u[i] = x[i];
    const double Gold = G;
    G *= std::pow(U / mean, fl.n);
    if (it > 20 && change < 1e-9 && std::abs(G / Gold - 1) < 1e-10) break;
  }
  // u is the solution for the last G used (before its final rescaling, which changed it by < 1e-10)
  r.G = G;
  r.u = std::move(u);
  return r;
}

}  // namespace proppant::bench
