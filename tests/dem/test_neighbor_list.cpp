#include <doctest/doctest.h>

#include <set>

#include "dem/insertion.hpp"
#include "dem/neighbor_list.hpp"
#include "verify/dem/scenes.hpp"
#include "dem/system.hpp"

using namespace proppant::dem;

TEST_CASE("Verlet half list equals brute force for a 5:1 size mixture") {
  ParticleData pd;
  Random rng(7);
  for (int i = 0; i < 600; ++i) {
    const double r = rng.uniform() < 0.2 ? 1e-3 : 0.2e-3;  // 10 mesh with 40 mesh: 2.0 / 0.42 mm
    pd.add({0.02 * rng.uniform(), 0.01 * rng.uniform(), 0.02 * rng.uniform()}, {}, r, 2660, 0,
           static_cast<std::uint32_t>(i), 0);
  }
  CellGrid grid;
  const double skin = 0.05e-3;
  const auto order = cell_sort_order(pd, 2e-3 + skin, grid, 2);
  pd.permute(order);
  PairList list;
  build_pair_list(pd, grid, skin, list, 2);
  std::set<std::pair<std::uint32_t, std::uint32_t>> got, want;
  for (std::uint32_t i = 0; i < pd.size(); ++i)
    for (std::uint32_t k = list.offset[i]; k < list.offset[i + 1]; ++k) got.insert({i, list.partner[k]});
  for (std::uint32_t i = 0; i < pd.size(); ++i)
    for (std::uint32_t j = i + 1; j < pd.size(); ++j) {
      const double c = pd.radius[i] + pd.radius[j] + skin;
      if (norm2(pd.pos[i] - pd.pos[j]) < c * c) want.insert({i, j});
    }
  CHECK(got == want);
  CHECK(!want.empty());
  // Sorted along the curve: neighbours in space are close in memory on average.
  double gap = 0;
  for (const auto& p : got) gap += static_cast<double>(p.second - p.first);
  CHECK(gap / got.size() < pd.size() / 8.0);
}

TEST_CASE("contact history survives list rebuilds: same run with and without rebuilds") {
  // A sphere sliding on a slope of fixed spheres keeps a tangential spring across many
  // rebuilds; a tiny skin forces rebuilds every few steps, a huge one none.
  auto run = [](double skin) {
    DemConfig cfg;
    cfg.dt = 2e-6;
    cfg.skin = skin;
    cfg.threads = 1;
    cfg.gravity = {0, 0, -9.81};
    DemSystem sys(MaterialTable({thesis_sand()}, thesis_wall()), WallSet{}, cfg);
    const double r = 0.325e-3;
    for (int i = 0; i < 6; ++i) sys.add_particle({2 * r * i, 0, 0}, {}, r, 0, true);
    sys.add_particle({0.5 * r, 0, 2 * r * 0.999}, {0.05, 0, 0}, r);
    sys.run(3000);
    const auto& pd = sys.particles();
    for (std::size_t i = 0; i < pd.size(); ++i)
      if (pd.inv_mass[i] > 0) return std::make_pair(pd.pos[i], sys.counters().rebuilds);
    return std::make_pair(Vec3{}, sys.counters().rebuilds);
  };
  const auto [x_many, n_many] = run(1e-6);
  const auto [x_none, n_none] = run(1e-2);
  CHECK(n_many > 20);
  CHECK(n_none == 1);
  CHECK(x_many.x == doctest::Approx(x_none.x).epsilon(1e-12));
  CHECK(x_many.z == doctest::Approx(x_none.z).epsilon(1e-12));
}

TEST_CASE("two and three threads give bit-identical settling to one, memory under 1 KiB per particle") {
  SlotScene s;
  s.particles = 3000;
  s.length = 0.03;
  MaterialTable t({thesis_sand()}, thesis_wall());
  auto run = [&](int threads) {
    DemConfig cfg;
    cfg.dt = 3.6e-6;
    cfg.threads = threads;
    auto sys = make_slot_system(s, t, cfg);
    sys.run(400);
    return sys;
  };
  auto a = run(1);
  CHECK(a.counters().pair_contacts > 200);
  // Work chunks depend on N only and queued reactions are added in chunk order, so the sums
  // are made in the same order whatever the thread count: equal to the last bit.
  for (int threads : {2, 3}) {
    auto b = run(threads);
    CHECK(a.counters().pair_contacts == b.counters().pair_contacts);
    std::size_t differ = 0;
    for (std::size_t i = 0; i < a.particles().size(); ++i) {
      const auto &pa = a.particles(), &pb = b.particles();
      for (int k = 0; k < 3; ++k)
        differ += pa.pos[i][k] != pb.pos[i][k] || pa.vel[i][k] != pb.vel[i][k] ||
                  pa.omega[i][k] != pb.omega[i][k];
    }
    CHECK(differ == 0);
    CHECK(static_cast<double>(b.bytes()) / b.particles().size() < 1024);
  }
}
