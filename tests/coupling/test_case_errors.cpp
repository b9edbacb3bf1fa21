// The bad-input corpus: every file in tests/data/bad/ must be rejected with one clear message
// that names the file (with line:column where the key has one) and contains the fragment given
// on its first line ("# expect: ..."). The proppant executable must exit with code 2.
#include <doctest/doctest.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <regex>
#include <string>
#include <numbers>
#include <vector>

#include "coupling/app/errors.hpp"
#include "run_cli.hpp"
#include "coupling/app/case_loader.hpp"
#include "coupling/app/setup.hpp"

namespace fs = std::filesystem;
using proppant::app::InputError;
using proppant::app::load_scene;

namespace {

std::string expectation(const fs::path& p) {
  std::ifstream f(p);
  std::string first;
  std::getline(f, first);
  const std::string tag = "# expect: ";
  REQUIRE(first.rfind(tag, 0) == 0);
  return first.substr(tag.size());
}

std::string load_error(const std::string& path, const std::vector<std::string>& sets = {}) {
  try {
    load_scene(path, sets);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}


const std::string data = PROPPANT_TEST_DATA;

}  // namespace

TEST_CASE("the small good case loads") {
  auto s = load_scene(data + "/good_small.toml");
  CHECK(s.grid.count(proppant::lbm::kFluid) == 20u * 4u * 10u);
  CHECK(s.particles.enabled);
  CHECK(*s.particles.rate == 100.0);
}

TEST_CASE("every bad case file is rejected with its expected message, file and position") {
  int n = 0;
  for (const auto& entry : fs::directory_iterator(data + "/bad")) {
    if (entry.path().extension() != ".toml") continue;
    ++n;
    const std::string path = entry.path().string();
    const std::string expect = expectation(entry.path());
    const std::string msg = load_error(path);
    CAPTURE(path);
    CAPTURE(msg);
    CHECK_MESSAGE(msg.find(expect) != std::string::npos, "expected fragment: ", expect);
    CHECK(msg.find(entry.path().filename().string()) != std::string::npos);
    // Positioned messages look like file.toml:LINE:COL (all but the whole-file ones).
    const bool whole_file = msg.find("missing required table") != std::string::npos ||
                            msg.find("bytes but dims") != std::string::npos;
    if (!whole_file) CHECK(std::regex_search(msg, std::regex(R"(\.toml:\d+:\d+: )")));
  }
  CHECK(n >= 20);
}

TEST_CASE("the command line exits with code 2 and prints the message for bad input") {
  auto r = run_cli("check " + data + "/bad/unknown_key_typo.toml");
  CHECK(r.code == 2);
  CHECK(r.out.find("did you mean 'particles.loading_lb_per_gal'") != std::string::npos);
  r = run_cli("check " + data + "/no_such_file.toml");
  CHECK(r.code == 2);
  CHECK(r.out.find("no such case file") != std::string::npos);
}

TEST_CASE("--set overrides keys, and a bad override is named as a command-line value") {
  auto s = load_scene(data + "/good_small.toml", {"boundaries.inlet.0.velocity=0.2", "run.seed=7",
                                                  "lattice.collision=bgk"});
  CHECK(s.inlets[0].velocity == 0.2);
  CHECK(s.run.seed == 7);
  CHECK(s.lattice.collision == "bgk");
  std::string msg = load_error(data + "/good_small.toml", {"particles.restitution=2"});
  CHECK(msg.find("command line --set particles.restitution") != std::string::npos);
  CHECK(msg.find("expected a number in (0, 1]") != std::string::npos);
  msg = load_error(data + "/good_small.toml", {"particles.restitutoin=0.4"});
  CHECK(msg.find("did you mean 'particles.restitution'") != std::string::npos);
  msg = load_error(data + "/good_small.toml", {"nonsense"});
  CHECK(msg.find("expected key.path=value") != std::string::npos);
}

TEST_CASE("all shipped cases load and pass check unmodified, the thesis cases with the configuration stable in the T") {
  int n = 0;
  for (const auto& entry : fs::directory_iterator(PROPPANT_CASES_DIR)) {
    if (entry.path().extension() != ".toml") continue;
    ++n;
    CAPTURE(entry.path().string());
    CHECK(load_error(entry.path().string()).empty());
    auto r = run_cli("check " + entry.path().string());
    CHECK_MESSAGE(r.code == 0, r.out);
    CHECK(r.out.find("REFUSED") == std::string::npos);
  }
  CHECK(n >= 11);
}

TEST_CASE("check accepts the thesis T with recursive regularized plus the Smagorinsky closure at the stability runs' time step, refuses it without") {
  const std::string t = std::string(PROPPANT_CASES_DIR) + "/case2_t.toml";
  // u_lattice_max 0.142 (the case file's) puts the inlet's mean lattice speed at 0.1, as in the
  // 20 s stability runs (tau_min - 1/2 = 9.1e-4); the case file's QR closure is switched off.
  const std::string rr = " --set lattice.collision=recursive_regularized --set lattice.qr=0 --set lattice.u_lattice_max=0.142";
  auto r = run_cli("check " + t + rr);
  CHECK(r.code == 2);
  CHECK(r.out.find("lattice.smagorinsky = 0.1") != std::string::npos);
  CHECK(run_cli("check " + t + rr + " --set lattice.smagorinsky=0.1").code == 0);
  CHECK(run_cli("check " + t + rr + " --set lattice.smagorinsky=0.05").code == 2);
}

TEST_CASE("check accepts the thesis T with central moment plus the QR closure at the stability runs' time step, and the loader refuses the closure with another operator or with Smagorinsky") {
  const std::string t = std::string(PROPPANT_CASES_DIR) + "/case2_t.toml";
  const std::string cm = " --set lattice.collision=central_moment --set lattice.u_lattice_max=0.142";
  CHECK(run_cli("check " + t + cm + " --set lattice.qr=0").code == 2);
  CHECK(run_cli("check " + t + cm + " --set lattice.qr=0.1").code == 0);
  auto r = run_cli("check " + t + " --set lattice.collision=recursive_regularized --set lattice.qr=0.1");
  CHECK(r.code == 2);
  CHECK(r.out.find("central_moment") != std::string::npos);
  CHECK(run_cli("check " + t + cm + " --set lattice.qr=0.1 --set lattice.smagorinsky=0.1").code == 2);
}

TEST_CASE("check prints the error measured against the FV at the shipped thesis settings, and says when settings were not measured") {
  const std::string t = std::string(PROPPANT_CASES_DIR) + "/case2_t.toml";
  auto r = run_cli("check " + t);
  REQUIRE(r.code == 0);
  // Both rows at 0.33 m/s (the T and the planar slot), with the measured speed in the cost line.
  CHECK(r.out.find("accuracy        measured on thesis case 2") != std::string::npos);
  CHECK(r.out.find("accuracy        measured on thesis case 1") != std::string::npos);
  CHECK(r.out.find("MLUPS (measured") != std::string::npos);
  auto fast = run_cli("check " + std::string(PROPPANT_CASES_DIR) + "/case7_velocity_044.toml");
  CHECK(fast.out.find("accuracy        measured on thesis case 2 (T) at 0.44 m/s") != std::string::npos);
  for (const std::string other : {" --set lattice.u_lattice_max=0.12", " --set fluid.mu_min=0.002",
                                  " --set geometry.voxel_size=0.5e-3", " --set lattice.qr=0.2"}) {
    CAPTURE(other);
    auto o = run_cli("check " + t + other + " --force");
    CHECK(o.out.find("accuracy        not measured at these settings") != std::string::npos);
    CHECK(o.out.find("accuracy        measured") == std::string::npos);
  }
  // A developed inlet profile removes the plug's singular edges, next to which the drop is measured.
  std::ifstream in(t);
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const auto at = text.find("profile = \"plug\"");
  REQUIRE(at != std::string::npos);
  text.replace(at, std::string("profile = \"plug\"").size(), "profile = \"power_law\"");
  const fs::path developed = fs::temp_directory_path() / "proppant_check_developed_inlet.toml";
  std::ofstream(developed) << text;
  auto d = run_cli("check " + developed.string());
  CHECK(d.out.find("accuracy        not measured at these settings") != std::string::npos);
  CHECK(d.out.find("accuracy        measured") == std::string::npos);
  // At 12 cells across the developed inlet has a row of its own.
  auto d12 = run_cli("check " + developed.string() + " --set geometry.voxel_size=6.666666666666667e-4");
  CHECK(d12.out.find("accuracy        measured on thesis case 2 (T) at 0.33 m/s, developed inlet") != std::string::npos);
  CHECK(d12.out.find("within the run measured") != std::string::npos);
  fs::remove(developed);
}

TEST_CASE("a scene read from a .vti voxel file gets its patches from the labels") {
  auto s = load_scene(data + "/good_voxel_file.toml");
  CHECK(s.grid.n == std::array<int, 3>{6, 3, 3});
  CHECK(s.grid.count(proppant::lbm::kFluid) == 4u);
  CHECK(s.grid.count(proppant::lbm::inlet_label(0)) == 1u);
  CHECK(s.grid.count(proppant::lbm::outlet_label(0)) == 1u);
  CHECK(s.inlets.at(0).name == "inlet");
}

TEST_CASE("switching the rheology from the command line keeps the other model's keys as notes") {
  auto s = load_scene(std::string(PROPPANT_CASES_DIR) + "/case1_planar.toml",
                      {"fluid.rheology=newtonian", "fluid.viscosity=0.01"});
  CHECK_FALSE(s.fluid.power_law);
  CHECK(s.fluid.viscosity == 0.01);
  REQUIRE(s.notes.size() == 4);
  CHECK(s.notes[0] == "fluid.consistency is not used: rheology = \"newtonian\"");
}

TEST_CASE("a fluid-only case that sets particle-run keys gets a note for each, a case with particles none") {
  const std::vector<std::string> keys = {"run.seed=7", "output.particles=false", "coupling.drag=\"stokes\"",
                                         "dem.skin=0.5", "walls.friction=0.2"};
  auto with = load_scene(data + "/good_small.toml", keys);
  CHECK(with.notes.empty());
  auto sets = keys;
  sets.push_back("particles.enabled=false");
  auto s = load_scene(data + "/good_small.toml", sets);
  const std::vector<std::string> expect = {"[walls] is not used: the case has no particles",
                                           "[dem] is not used: the case has no particles",
                                           "[coupling] is not used: the case has no particles",
                                           "run.seed is not used: the case has no particles",
                                           "output.particles is not used: the case has no particles"};
  CHECK(s.notes == expect);
}

TEST_CASE("thesis loading 0.4 lb/gal at 0.33 m/s through 0.1 m x 8 mm gives the thesis's rate for d ~ 0.65 mm") {
  auto s = load_scene(std::string(PROPPANT_CASES_DIR) + "/case1_planar.toml");
  auto st = proppant::app::make_setup(s);
  const double mass = 2660 * std::numbers::pi / 6 * std::pow(0.65e-3, 3);
  CHECK(st.inlet_flow_rate == doctest::Approx(0.33 * 0.1 * 0.008));
  CHECK(st.particle_rate == doctest::Approx(0.4 * 119.83 * 0.33 * 0.1 * 0.008 / mass));
  // The thesis states 33567 /s, which implies d = 0.647 mm: within 1.5 % at 0.65 mm.
  CHECK(st.particle_rate == doctest::Approx(33567).epsilon(0.015));
}
