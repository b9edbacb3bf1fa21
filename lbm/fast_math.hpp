#pragma once
// exp and log written with plain arithmetic and bit operations so that the compiler vectorizes
// them inside `omp simd` loops (the power-law Newton solve of lbm/power_law.hpp runs per cell per
// step; scalar libm calls would dominate the kernel). Accuracy: relative error below 1e-15 on
// the ranges used (tested in tests/lbm/test_fast_math.cpp against std::exp / std::log).
#include <array>
#include <bit>
#include <cstdint>

namespace proppant::lbm {

// Minimum / maximum / comparison by value with quiet (non-trapping) compares: std::min/max
// take references and `<` may trap on NaN, and either keeps GCC from if-converting and
// vectorizing the kernel loops (without -fno-trapping-math).
[[gnu::always_inline]] inline bool vless(double a, double b) { return __builtin_isless(a, b); }
[[gnu::always_inline]] inline double vmin(double a, double b) { return vless(b, a) ? b : a; }
[[gnu::always_inline]] inline double vmax(double a, double b) { return vless(a, b) ? b : a; }

// 1/i! for i = 0..D, at compile time. They are exact quotients of integers below 2^53 (D <= 18),
// so they round as the written-out literals would.
template <int D>
inline constexpr std::array<double, D + 1> kInvFactorial = [] {
  std::array<double, D + 1> c{};
  double f = 1.0;
  for (int i = 0; i <= D; ++i) {
    if (i > 1) f *= i;
    c[i] = 1.0 / f;
  }
  return c;
}();

// e^r by its Taylor polynomial of degree D (Horner), for small |r|.
template <int D>
[[gnu::always_inline]] inline double exp_taylor(double r) {
  double p = kInvFactorial<D>[D];
#pragma GCC unroll 20
  for (int i = D - 1; i >= 0; --i) p = p * r + kInvFactorial<D>[i];
  return p;
}

// e^x for x in [-700, 700] (clamped): x = k ln2 + r, |r| <= ln2 / 2, e^r by a degree-13 Taylor
// polynomial (remainder < 1e-17), times 2^k assembled in the exponent bits.
[[gnu::always_inline]] inline double fast_exp(double x) {
  x = vmax(-700.0, vmin(700.0, x));
  constexpr double kLog2e = 1.4426950408889634, kLn2Hi = 0.6931471803691238, kLn2Lo = 1.9082149292705877e-10;
  constexpr double kShift = 6755399441055744.0;  // 1.5 * 2^52: adding it rounds to an integer
  const double t = x * kLog2e + kShift;
  const double kf = t - kShift;
  const double r = (x - kf * kLn2Hi) - kf * kLn2Lo;
  const double p = exp_taylor<13>(r);
  const std::int64_t k = std::bit_cast<std::int64_t>(t) - std::bit_cast<std::int64_t>(kShift);
  return p * std::bit_cast<double>((k + 1023) << 52);
}

// ln x for normal positive x: x = m 2^e with m in [sqrt(1/2), sqrt(2)), ln m = 2 atanh(s),
// s = (m - 1)/(m + 1), |s| < 0.172, series to s^21 (remainder < 1e-17).
[[gnu::always_inline]] inline double fast_log(double x) {
  const std::uint64_t bits = std::bit_cast<std::uint64_t>(x);
  const double m1 = std::bit_cast<double>((bits & 0x000FFFFFFFFFFFFFull) | 0x3FF0000000000000ull);
  // Selects on doubles only (an integer select here defeats GCC's if-conversion).
  const double big = vless(1.4142135623730951, m1) ? 1.0 : 0.0;
  const double m = m1 * (1.0 - 0.5 * big);
  const double e = static_cast<double>(static_cast<std::int64_t>(bits >> 52) - 1023) + big;
  const double s = (m - 1.0) / (m + 1.0), s2 = s * s;
  double p = 1.0 / 21;
  p = p * s2 + 1.0 / 19;
  p = p * s2 + 1.0 / 17;
  p = p * s2 + 1.0 / 15;
  p = p * s2 + 1.0 / 13;
  p = p * s2 + 1.0 / 11;
  p = p * s2 + 1.0 / 9;
  p = p * s2 + 1.0 / 7;
  p = p * s2 + 1.0 / 5;
  p = p * s2 + 1.0 / 3;
  p = p * s2 + 1.0;
  return e * 0.6931471805599453 + 2.0 * s * p;
}

}  // namespace proppant::lbm
