#pragma once
// D3Q19 lattice descriptor (docs/physics.md section 2): velocities c_q, weights w_q (1/3, 1/18 x 6,
// 1/36 x 12), c_s^2 = 1/3. Ordering: q = 0 rest; then pairs (q, q+1) for odd q are opposite
// directions, so opposite(q) is a bit flip of the pair index. Lattice units throughout lbm/.
#include <array>
#include <type_traits>

namespace proppant::lbm {

inline constexpr int kQ = 19;
inline constexpr double kCs2 = 1.0 / 3.0;

inline constexpr std::array<std::array<int, 3>, kQ> kC{{
    {0, 0, 0},
    {1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1},
    {1, 1, 0}, {-1, -1, 0}, {1, -1, 0}, {-1, 1, 0},
    {1, 0, 1}, {-1, 0, -1}, {1, 0, -1}, {-1, 0, 1},
    {0, 1, 1}, {0, -1, -1}, {0, 1, -1}, {0, -1, 1},
}};

inline constexpr std::array<double, kQ> kW{
    1.0 / 3,
    1.0 / 18, 1.0 / 18, 1.0 / 18, 1.0 / 18, 1.0 / 18, 1.0 / 18,
    1.0 / 36, 1.0 / 36, 1.0 / 36, 1.0 / 36, 1.0 / 36, 1.0 / 36,
    1.0 / 36, 1.0 / 36, 1.0 / 36, 1.0 / 36, 1.0 / 36, 1.0 / 36,
};

constexpr int opposite(int q) { return q == 0 ? 0 : (q % 2 == 1 ? q + 1 : q - 1); }

// Compile-time loop over directions: f(std::integral_constant<int, q>) for q in [Begin, End),
// so c_q and w_q are constants in the kernels (zero components vanish, no table loads).
template <int Begin, int End, int Step = 1, class F>
[[gnu::always_inline]] inline void static_for(F&& f) {
  if constexpr (Begin < End) {
    f(std::integral_constant<int, Begin>{});
    static_for<Begin + Step, End, Step>(f);
  }
}

}  // namespace proppant::lbm
