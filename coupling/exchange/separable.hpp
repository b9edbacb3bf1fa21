#pragma once
// The separable exchange scheme (docs/coupling.md section 6.2).
//
// Deposition of a per-particle quantity q_p (volume, reaction force, drag coefficient):
//   1. trilinear to the 8 cells whose centres surround the particle, the weights renormalized
//      over those of the 8 that are fluid (a particle whose 8 are all solid goes to the nearest
//      fluid cell within the kernel's reach; none: empty, counted as missed);
//   2. three 1D passes of the cosine bell b(o) = (1 + cos(pi o / h)) / 2 at the integer offsets
//      |o| < h, one per axis. A pass moves the value of cell s to the fluid cells t of its line
//      with weight m(t) b(t - s) / N(s), N(s) = sum_t m(t) b(t - s) (m: fluid mask), so every
//      pass keeps the sum to round-off and nothing lands in a solid cell.
// The composite weight W_p(c) of particle p at cell c sums to 1 over the fluid cells.
// Interpolation is the adjoint: f(p) = sum_c W_p(c) f(c), computed as the transposed passes
// (z, y, x: out(s) = sum_t m(t) b(t - s) f(t) / N(s)) followed by the trilinear read.
//
// The passes run over a region per group of particles of equal half-width: the bounding box of
// the cells the groups' corners reach, with one x-y rectangle per z layer, so cells far from
// particles cost nothing. Threads own output lines (every value is a gather in a fixed order),
// and the particle scatter is serial: results do not depend on the thread count.
#include <array>
#include <cstdint>
#include <span>
#include <vector>

#include "coupling/exchange/kernel.hpp"

namespace proppant::coupling::exchange {

class SeparableExchange {
 public:
  static constexpr int kMaxFields = 8;

  void set_grid(const FluidCells& fc);
  // Particles (x: SI centres, h: half-width in cells; skip[p] != 0: empty).
  void set_particles(std::span<const std::array<double, 3>> pos, std::span<const double> half_width,
                     std::span<const unsigned char> skip);
  std::size_t size() const { return part_.size(); }
  std::size_t groups() const { return groups_.size(); }
  bool empty(std::size_t p) const { return part_[p].group < 0; }

  // out[f][c] += sum_p W_p(c) value[f][p] over the fluid cells c (solver order), for
  // 1 <= value.size() == out.size() <= kMaxFields. Returns per field the sum added to the cells.
  std::array<double, kMaxFields> deposit(std::span<const std::span<const double>> value,
                                         std::span<const std::span<double>> out);
  // out[f][p] = sum_c W_p(c) field[f][c] (0 for an empty particle).
  void interpolate(std::span<const std::span<const double>> field, std::span<const std::span<double>> out);
  // Sets bit 1 of needed[c] for every fluid cell that interpolate() reads at the current
  // particles, the region grown by `margin` cells per axis (particles that move before the
  // next set_particles), and with `neighbours` bit 2 for their face neighbours (grad p). Cells
  // not flagged before are appended to `list`, those with bit 1 first; returns their number.
  std::size_t mark_cells(std::span<unsigned char> needed, int margin, std::vector<std::int32_t>& list,
                         bool neighbours = false) const;
  // The fluid cells deposit() writes (all groups' regions; a cell in two groups' regions
  // appears twice).
  const std::vector<std::int32_t>& region_fluid_cells() const { return region_fluid_; }
  // Cells in all groups' regions (the work of one pass per field), for the benchmark.
  std::size_t region_cells() const;

 private:
  struct Particle {
    int group = -1;
    std::array<std::int32_t, 8> local{};  // indices in the group's region
    std::array<double, 8> w{};
  };
  struct Corners {                        // trilinear corners in global cell coordinates
    std::array<std::int32_t, 3> c0{}, c1{};
    std::array<double, 8> w{};            // corner q: bit 0 -> x from c1, bit 1 -> y, bit 2 -> z
    bool ok = false;
  };
  struct Group {
    double h = 0;
    int H = 0;                            // largest integer offset with b(o) > 0
    std::vector<double> tap;              // b(o), o = -H..H
    std::vector<std::uint32_t> members;
    std::array<int, 3> lo{}, len{};
    std::array<bool, 3> wrap{};           // periodic axis covered whole (indices wrap)
    std::vector<int> x0, x1, y0, y1;      // per z layer: the rectangle [x0, x1) x [y0, y1)
    std::vector<double> mask;             // 1 fluid, 0 not
    std::array<std::vector<double>, 3> inv_n;  // 1 / N_a(s) at fluid cells, 0 elsewhere
    std::array<std::array<std::vector<double>, kMaxFields>, 2> buf;
    std::size_t cells = 0;
    bool cache_valid = false;
    void buffers(int nf) {  // the first nf work arrays of both buffers, region-sized
      for (auto& b : buf)
        for (int f = 0; f < nf; ++f) b[f].resize(cells);
    }
  };

  std::size_t index(const Group& g, int i, int j, int k) const {
    return static_cast<std::size_t>(i) + g.len[0] * (static_cast<std::size_t>(j) + g.len[1] * static_cast<std::size_t>(k));
  }
  std::int32_t fluid_cell(const Group& g, int i, int j, int k) const;
  struct Extent {                         // a group's region: box and per-layer rectangles
    std::array<int, 3> lo{}, len{};
    std::array<bool, 3> wrap{};
    std::vector<int> x0, x1, y0, y1;
  };
  bool fluid_at(int i, int j, int k) const;  // global cell coordinates
  // Step 1 (docs/coupling.md section 6.2): the trilinear corners of a particle at x (SI),
  // renormalized over the fluid ones; all solid: the nearest fluid cell within the reach.
  Corners trilinear_corners(const std::array<double, 3>& x, double half_width) const;
  void nearest_fluid_corner(const double (&xl)[3], double half_width, Corners& C) const;
  void form_groups(std::span<const double> half_width);  // groups_ and part_[p].group
  void set_local_corners(const Group& g);  // part_ of the members: corners in the region
  void collect_region_fluid();             // region_fluid_ from all groups' regions
  Extent region_box(const Group& g, std::span<const Corners> corners) const;
  void layer_rectangles(const Group& g, std::span<const Corners> corners, Extent& e) const;
  void build_region(Group& g, std::span<const Corners> corners);
  void build_normalization(Group& g) const;
  // buf[1 - src] = post .* conv_axis(buf[src]) over the region's rectangles; called inside a
  // parallel region by all its threads.
  void pass(Group& g, int axis, const double* post, int src, int nf) const;

  FluidCells fc_;
  std::vector<Particle> part_;
  std::vector<Group> groups_;
  std::vector<Corners> corners_;
  std::vector<std::int32_t> region_fluid_;
  std::size_t region_groups_ = 0;
};

}  // namespace proppant::coupling::exchange
