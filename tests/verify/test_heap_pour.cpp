// The bed and heap measurements (verify/dem/verification_bed.hpp) on synthetic packings with known
// answers, and the slow pour (verify/dem/verification_pour.hpp): heap-top rule, patch placement,
// exact particle count, and the LIGGGHTS stages.
#include <doctest/doctest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <sstream>

#include "bench/liggghts_io.hpp"
#include "dem/timestep.hpp"
#include "verify/dem/verification_bed.hpp"
#include "verify/dem/verification_pour.hpp"

using namespace proppant::dem;

TEST_CASE("heap measure: a triangular pile of known flank angle") {
  SlotScene s;
  const double d = s.diameter, angle = 22.0 * std::numbers::pi / 180, h0 = 12e-3;
  std::vector<Vec3> x;
  std::vector<double> r;
  // Columns of particles every d/2 along x, stacked up to h(x) = h0 - |x - L/2| tan(angle).
  for (double xc = 0.5 * d; xc < s.length; xc += 0.5 * d) {
    const double h = h0 - std::abs(xc - 0.5 * s.length) * std::tan(angle);
    for (double z = 0.5 * d; z + 0.5 * d <= h; z += d) { x.push_back({xc, 4e-3, z}); r.push_back(0.5 * d); }
  }
  const auto m = measure_heap(x, r, s);
  CHECK(m.angle_left == doctest::Approx(22.0).epsilon(0.05));
  CHECK(m.angle_right == doctest::Approx(22.0).epsilon(0.05));
  CHECK(m.peak == doctest::Approx(h0).epsilon(0.06));
  // The fit spans 20-80 % of the height: 0.6 h0 / tan(angle) on each side.
  CHECK(m.fit_length == doctest::Approx(0.6 * h0 / std::tan(angle)).epsilon(0.2));
}

TEST_CASE("bed measure: a simple cubic packing has solid fraction pi/6 and its layer height") {
  SlotScene s;
  const double d = s.diameter;
  std::vector<Vec3> x;
  std::vector<double> r;
  const int layers = 20;
  for (int k = 0; k < layers; ++k)
    for (double y = 0.5 * d; y + 0.5 * d <= s.aperture; y += d)
      for (double xc = 0.5 * d; xc + 0.5 * d <= s.length; xc += d) {
        x.push_back({xc, y, (k + 0.5) * d});
        r.push_back(0.5 * d);
      }
  const auto m = measure_bed(x, r, s);
  const double ny = std::floor(s.aperture / d);
  // pi/6 per cube, times the fraction of the aperture the cubes fill.
  CHECK(m.solid_fraction == doctest::Approx(std::numbers::pi / 6 * ny * d / s.aperture).epsilon(0.01));
  CHECK(m.height == doctest::Approx(layers * d).epsilon(0.02));
}

TEST_CASE("heap top ignores falling particles and the patch keeps its gap above it") {
  ParticleData pd;
  pd.add({0.1, 4e-3, 1e-3}, {0, 0, 0.01}, 0.325e-3, 2660, 0, 0, 0);   // resting
  pd.add({0.1, 4e-3, 5e-3}, {0, 0, -0.3}, 0.325e-3, 2660, 0, 1, 0);   // falling
  CHECK(heap_top(pd, 0.1) == doctest::Approx(1.325e-3));
  SlotScene s;
  s.pour.count = 10;
  const double dt = 3.6e-6;
  const auto ip = pour_patch(s, dt, 1.325e-3, 0);
  const auto q = pour_schedule(s, dt);
  CHECK(ip.position - q.depth == doctest::Approx(1.325e-3 + s.pour.gap));
  CHECK(ip.side == -1);
  CHECK(q.depth >= s.diameter);
  CHECK(ip.hi.x - ip.lo.x == doctest::Approx(s.pour.patch_width));
}

TEST_CASE("a short pour inserts exactly the requested particles and they come to rest on the floor") {
  SlotScene s;
  s.particles = 0;
  s.pour.count = 150;
  s.pour.rate = 3e4;
  s.pour.stage = 2e-3;  // several stages, so the patch moves
  s.pour.settle = 0.15;
  // The high-friction sand: thesis sand (mu_r = 0.01) keeps rolling on the flat floor for seconds.
  const MaterialTable t = variant_materials(SlotVariant::pour_high_friction);
  DemConfig cfg;
  cfg.dt = auto_timestep(t, 0.5 * s.diameter, 0.0).dt_rayleigh;
  cfg.threads = 1;
  auto sys = make_slot_system(s, t, cfg);
  CHECK(run_pour(sys, s) == 150);
  const auto& pd = sys.particles();
  CHECK(pd.size() == 150);
  double vmax = 0, zmax = 0;
  for (std::size_t i = 0; i < pd.size(); ++i) {
    vmax = std::max(vmax, norm(pd.vel[i]));
    zmax = std::max(zmax, pd.pos[i].z);
    CHECK(pd.pos[i].y > 0);
    CHECK(pd.pos[i].y < s.aperture);
  }
  CHECK(vmax < 0.05);
  CHECK(zmax < 10 * s.diameter);  // a low pile, not a column hanging in the air
}

TEST_CASE("LIGGGHTS pour stages: one region per stage, gap above the heap top, prime seeds") {
  SlotScene s;
  s.pour.count = 1000;
  const double dt = 3.63e-6;
  const auto path = (std::filesystem::temp_directory_path() / "proppant_test_pour.in").string();
  write_liggghts_pour(s, dt, 2660, path);
  std::ifstream f(path);
  std::stringstream ss;
  ss << f.rdbuf();
  const std::string text = ss.str();
  const auto q = pour_schedule(s, dt);
  std::size_t stages = 0, pos = 0;
  while ((pos = text.find("# stage", pos)) != std::string::npos) { ++stages; ++pos; }
  CHECK(stages == (s.pour.count + q.per_stage - 1) / q.per_stage + 3);
  CHECK(text.find("seed 100003 ") != std::string::npos);  // the first prime >= 100003
  CHECK(text.find("insert_every " + std::to_string(q.period_steps) + " ") != std::string::npos);
  CHECK(text.find("nparticles ${need}") != std::string::npos);
  std::filesystem::remove(path);
}
