#pragma once
// ContactBatch: the touching pairs (or wall contacts) of a block of neighbour-list rows,
// collected so that the contact law runs as one loop over touching contacts only, vectorized
// across contacts (the sub-models are branch-free for this), instead of once per list entry
// behind an unpredictable "touching?" branch. The force sums are then made in the original
// order (row by row: pairs in list order, then walls), as the one-contact-at-a-time loop did.
//
// Three passes per block of rows (DemSystem::force_range):
//   1. collect: distance test per list entry, touching pairs appended without a branch
//      (write always, advance by the test) with a copy of their spring, springs of opened
//      contacts reset;
//   2. law: contact_law over the collected pairs (pair_law), results stored per pair; it
//      reads the particles by index (gathers) but writes only the batch (GCC 12 does not
//      vectorize the scatter a write-back into the list would be);
//   3. sum: per row, add the pair results to the row's particle and its partners (or queue
//      the reaction for a later thread range), then the row's wall contacts; springs back.
#include <cstdint>
#include <vector>

#include "dem/vec3.hpp"

namespace proppant::dem {

struct ContactBatch {
  // Rows of a block have at most kEntries list entries together (one longer row is a block of
  // its own, and the arrays grow for it): small enough to stay in the L1/L2 cache.
  static constexpr std::size_t kEntries = 512;

  std::vector<std::uint32_t> i, j, k;  // particles and list entry of each touching pair
  std::vector<double> fx, fy, fz;      // force on i (on j: minus it)
  std::vector<double> tix, tiy, tiz, tjx, tjy, tjz;  // torques on i and j
  std::vector<double> hx, hy, hz;      // the pair's spring, copied in and out of the list
  std::vector<double> nx, ny, nz, overlap, arm;  // wall contacts: the geometry from wall_hit
  std::vector<std::uint32_t> row_end;  // per row of the block: end of its pairs

  // Room for `entries` list entries (pairs) and `rows` rows.
  void reserve(std::size_t entries, std::size_t rows) {
    if (i.size() < entries)
      for (auto* v : {&i, &j, &k}) v->resize(entries);
    if (fx.size() < entries)
      for (auto* v : {&fx, &fy, &fz, &tix, &tiy, &tiz, &tjx, &tjy, &tjz, &hx, &hy, &hz, &nx, &ny,
                      &nz, &overlap, &arm})
        v->resize(entries);
    if (row_end.size() < rows) row_end.resize(rows);
  }
  void store(std::size_t c, const Vec3& f, const Vec3& ti, const Vec3& tj) {
    fx[c] = f.x; fy[c] = f.y; fz[c] = f.z;
    tix[c] = ti.x; tiy[c] = ti.y; tiz[c] = ti.z;
    tjx[c] = tj.x; tjy[c] = tj.y; tjz[c] = tj.z;
  }
  void set_spring(std::size_t c, const Vec3& h) { hx[c] = h.x; hy[c] = h.y; hz[c] = h.z; }
  Vec3 spring(std::size_t c) const { return {hx[c], hy[c], hz[c]}; }
  Vec3 force(std::size_t c) const { return {fx[c], fy[c], fz[c]}; }
  Vec3 torque_i(std::size_t c) const { return {tix[c], tiy[c], tiz[c]}; }
  Vec3 torque_j(std::size_t c) const { return {tjx[c], tjy[c], tjz[c]}; }
  std::size_t bytes() const {
    return (i.capacity() + j.capacity() + k.capacity() + row_end.capacity()) * 4 +
           17 * fx.capacity() * sizeof(double);
  }
};

}  // namespace proppant::dem
