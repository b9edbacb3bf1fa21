// Developed power-law duct flow (bench/fluid/duct_reference.hpp): prints the gradient, the
// centreline velocity and the mid-height profile in 1 mm bins; the slot's 2-D formula
// tau_w = k ((2n+1) U / (n e/2))^n ignores the floor and ceiling, which at H / e = 12.5 raise the
// developed gradient by ~4.6 %, more than the 3-5 % tolerances (docs/accuracy.md).
// Build and run:  g++ -O2 -std=c++20 -I/usr/include/eigen3 -I. bench/fluid/duct_reference.cpp -o duct_reference
//                 ./duct_reference H U Ny      (H in m, U in m/s; e = 8 mm)
#include "bench/fluid/duct_reference.hpp"

#include <cstdio>
#include <cstdlib>

int main(int argc, char** argv) {
  if (argc < 4) { std::fprintf(stderr, "usage: duct_reference H U Ny\n"); return 2; }
  const double H = std::atof(argv[1]), U = std::atof(argv[2]);
  const int Ny = std::atoi(argv[3]);
  const auto r = proppant::bench::duct_reference(0.008, H, U, Ny);
  const int jc = Ny / 2, kc = r.nz / 2;
  const double uc = 0.25 * (r.at(jc - 1, kc - 1) + r.at(jc, kc - 1) + r.at(jc - 1, kc) + r.at(jc, kc));
  std::printf("H=%g U=%g Ny=%d Nz=%d: G = %.3f Pa/m, mean %.5f, centreline u %.5f m/s\n", H, U, Ny, r.nz, r.G, r.mean(), uc);
  std::printf("profile at mid-height (8 bins of 1 mm):");
  const int per = Ny / 8;
  for (int bin = 0; bin < 8; ++bin) {
    double sum = 0;
    for (int j = bin * per; j < (bin + 1) * per; ++j) sum += 0.5 * (r.at(j, kc - 1) + r.at(j, kc));
    std::printf(" %.5f", sum / per);
  }
  std::printf("\n");
}
