// Referee for the developed part of the thesis slot (docs/accuracy.md): fully developed laminar
// flow of the thesis power-law fluid (k = 0.0122 Pa s^n, n = 0.727, mu in [0.001, 0.6] Pa s) in
// the rectangular duct e x H that the slot is once floor and ceiling are counted, solved as
//   d/dy (mu dU/dy) + d/dz (mu dU/dz) = -G,  U = 0 on the four walls,  mu = mu(|grad U|),
// by second-order finite differences on a uniform cell-centred grid (Ny cells across e), Picard
// iteration on mu (under-relaxed by 1/2), G rescaled by (U / mean)^n until the mean velocity is U.
// The 2-D slot formula tau_w = k ((2n+1) U / (n e/2))^n ignores the floor and ceiling; at
// H / e = 12.5 they raise the developed gradient by ~4.6 %, more than the 3-5 % tolerances.
// Build and run:  g++ -O2 -std=c++20 -I/usr/include/eigen3 duct_reference.cpp -o duct_reference
//                 ./duct_reference H U Ny      (H in m, U in m/s; e = 8 mm)
#include <Eigen/Sparse>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <vector>
int main(int argc, char** argv) {
  const double e = 0.008, H = std::atof(argv[1]), U = std::atof(argv[2]);
  const int Ny = std::atoi(argv[3]);
  const double h = e / Ny; const int Nz = int(std::lround(H / h));
  const double k = 0.0122, n = 0.727, mmin = 0.001, mmax = 0.6;
  const int N = Ny * Nz;
  auto id = [&](int j, int kk) { return j + Ny * kk; };
  std::vector<double> u(N, 0.0), mu(N, 0.01);
  double G = 183;
  for (int it = 0; it < 400; ++it) {
    // face viscosity: harmonic-ish mean of cell values (arithmetic)
    std::vector<Eigen::Triplet<double>> T; T.reserve(5 * N);
    Eigen::VectorXd b(N);
    for (int kk = 0; kk < Nz; ++kk) for (int j = 0; j < Ny; ++j) {
      const int c = id(j, kk); double diag = 0;
      auto face = [&](int jj, int k2) {
        if (jj < 0 || jj >= Ny || k2 < 0 || k2 >= Nz) { diag += 2 * mu[c] / (h * h); return; }  // wall at half cell
        const double m = 0.5 * (mu[c] + mu[id(jj, k2)]);
        diag += m / (h * h); T.emplace_back(c, id(jj, k2), -m / (h * h));
      };
      face(j - 1, kk); face(j + 1, kk); face(j, kk - 1); face(j, kk + 1);
      T.emplace_back(c, c, diag); b[c] = G;
    }
    Eigen::SparseMatrix<double> A(N, N); A.setFromTriplets(T.begin(), T.end());
    Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> solver(A);
    Eigen::VectorXd x = solver.solve(b);
    double mean = x.mean();
    // shear rate per cell from central differences (walls: one-sided to u=0 at wall)
    double change = 0;
    for (int kk = 0; kk < Nz; ++kk) for (int j = 0; j < Ny; ++j) {
      auto val = [&](int jj, int k2) { return (jj < 0 || jj >= Ny || k2 < 0 || k2 >= Nz) ? -x[id(j, kk)] : x[id(jj, k2)]; };
      const double dudy = (val(j + 1, kk) - val(j - 1, kk)) / (2 * h), dudz = (val(j, kk + 1) - val(j, kk - 1)) / (2 * h);
      const double gam = std::sqrt(dudy * dudy + dudz * dudz);
      double m = k * std::pow(std::max(gam, 1e-12), n - 1); m = std::min(std::max(m, mmin), mmax);
      const double mnew = 0.5 * mu[id(j, kk)] + 0.5 * m;
      change = std::max(change, std::abs(mnew - mu[id(j, kk)]) / mnew);
      mu[id(j, kk)] = mnew;
    }
    for (int i = 0; i < N; ++i) u[i] = x[i];
    const double Gold = G;
    G *= std::pow(U / mean, n);
    if (it > 20 && change < 1e-9 && std::abs(G / Gold - 1) < 1e-10) break;
  }
  // recompute mean with final G approx: report
  double mean = 0; for (double v : u) mean += v; mean /= N;
  const int jc = Ny / 2, kc = Nz / 2;
  const double uc = 0.25 * (u[id(jc - 1, kc - 1)] + u[id(jc, kc - 1)] + u[id(jc - 1, kc)] + u[id(jc, kc)]);
  std::printf("H=%g U=%g Ny=%d Nz=%d: G = %.3f Pa/m, mean %.5f, centreline u %.5f m/s\n", H, U, Ny, Nz, G, mean, uc);
  std::printf("profile at mid-height (8 bins of 1 mm):");
  const int per = Ny / 8;
  for (int bin = 0; bin < 8; ++bin) { double sum = 0; for (int j = bin * per; j < (bin + 1) * per; ++j) sum += 0.5 * (u[id(j, kc - 1)] + u[id(j, kc)]); std::printf(" %.5f", sum / per); }
  std::printf("\n");
}
